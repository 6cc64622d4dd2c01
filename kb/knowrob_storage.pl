/*  knowrob_storage.pl -- storage places, as KnowRob defines them.

      storagePlaceFor(?St, ?Obj)                 St is a storage place for Obj
      storagePlaceForBecause(?St, ?Obj, ?Reason) ... because Obj is a Reason

    A class of St carries the restriction
    typePrimaryFunction-StoragePlaceFor some Filler; Reason is Filler, or a
    member of Filler when it is a union; Obj is an individual of Reason or a
    subclass of it.  The same rule runs in Python and SPARQL
    (homekb.kb.storage); the tests check that both answer alike.
*/

:- module(knowrob_storage,
          [ storagePlaceFor/2,          % ?St, ?Obj
            storagePlaceForBecause/3    % ?St, ?Obj, ?Reason
          ]).

:- use_module(library(semweb/rdf_db), except([rdf_has/3])).
:- use_module(library(semweb/rdfs),
              except([rdfs_individual_of/2, rdfs_subproperty_of/2])).
:- use_module(library(solution_sequences)).
:- use_module(homekb_prefixes).
:- use_module(knowrob_compat, [rdfs_individual_of/2, kb_resource/2]).

:- rdf_meta
    storagePlaceFor(r, r),
    storagePlaceForBecause(r, r, r).

%!  storagePlaceFor(?St, ?Obj) is nondet.

storagePlaceFor(St, Obj) :-
    distinct(St-Obj, storagePlaceForBecause(St, Obj, _)).

%!  storagePlaceForBecause(?St, ?Obj, ?Reason) is nondet.

storagePlaceForBecause(St0, Obj0, Reason0) :-
    kb_resource(St0, St),
    kb_resource(Obj0, Obj),
    kb_resource(Reason0, Reason),
    distinct(St-Obj-Reason, storage_because(St, Obj, Reason)).

storage_because(St, Obj, Reason) :-
    (   nonvar(St)
    ->  rdfs_individual_of(St, StClass),
        storage_restriction(StClass, Reason)
    ;   storage_restriction(StClass, Reason),
        rdfs_individual_of(St, StClass)
    ),
    \+ rdf_is_bnode(St),
    (   rdfs_individual_of(Obj, Reason)
    ;   rdfs_subclass_of(Obj, Reason),
        \+ rdf_is_bnode(Obj)
    ).

%!  storage_restriction(?StorageClass, ?Reason) is nondet.
%
%   StorageClass has a typePrimaryFunction-StoragePlaceFor restriction whose
%   filler is, or (a union) contains, the named class Reason.

storage_restriction(StClass, Reason) :-
    rdf(StClass, rdfs:subClassOf, Restriction),
    rdf(Restriction, owl:onProperty, knowrob:'typePrimaryFunction-StoragePlaceFor'),
    rdf(Restriction, owl:someValuesFrom, Filler),
    (   rdf(Filler, owl:unionOf, List)
    ->  rdfs_list_to_prolog_list(List, Members),
        member(Reason, Members)
    ;   Reason = Filler
    ),
    \+ rdf_is_bnode(Reason).
