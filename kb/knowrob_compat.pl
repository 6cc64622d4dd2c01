/*  knowrob_compat.pl -- KnowRob's triple-level query predicates over the homekb mirror.

    The predicates KnowRob users write queries with, with KnowRob's
    argument orders and meaning:

      rdf_has(?S, ?P, ?O)            asserted triples only, P or any of its
                                     sub-properties (rdf_db's rdf_has/3);
                                     a subject's values of a property come
                                     in the order they were told
      rdf_triple(?P, ?S, ?O)         P and its sub-properties: asserted
                                     triples, then derived triples (the KB's
                                     derived graph), then computables
      rdfs_subproperty_of(?Sub, ?Super)   reflexive, transitive
      rdfs_individual_of(?R, ?Class)      rdf:type plus rdfs:subClassOf
      owl_individual_of(?R, ?Class)       rdfs plus OWL class descriptions:
                                     someValuesFrom and hasValue restrictions,
                                     intersectionOf, unionOf, equivalentClass

    Every predicate accepts `Prefix:Local` for resources both when the goal
    is expanded (rdf_meta) and at run time (a term bound later, as in
    `X = knowrob:'Cup67', rdf_has(X, P, O)`).

    Computables.  rdf_triple/3 asks computable_triple/3 for each
    sub-property after the asserted and derived triples.  It is a multifile
    hook: a Prolog file adds clauses

        knowrob_compat:computable_triple(Property, Subject, Object) :- ...

    (called with Property bound to a concrete property, or unbound when the
    caller leaves the property open), and Python functions registered with
    homekb.kb.prolog.PrologMirror.register_computable answer through the
    foreign predicate homekb_py_computable/4 for the properties listed in
    py_computable_property/1.  Relations computed eagerly (kept up to date
    in the KB's derived graph) need no hook: they are derived_triple/3.
*/

:- module(knowrob_compat,
          [ rdf_has/3,                  % ?S, ?P, ?O
            rdf_triple/3,               % ?P, ?S, ?O
            rdfs_subproperty_of/2,      % ?Sub, ?Super
            rdfs_individual_of/2,       % ?Resource, ?Class
            owl_individual_of/2,        % ?Resource, ?Class
            computable_triple/3,        % ?P, ?S, ?O   (hook)
            py_computable_property/1,   % ?P
            kb_resource/2,              % +Term, -IRI
            kb_object/2                 % +Term, -Object
          ]).

:- use_module(library(semweb/rdf_db), except([rdf_has/3])).
:- use_module(library(semweb/rdf_ntriples), [read_ntriple/2]).
:- use_module(library(semweb/rdfs), except([rdfs_individual_of/2, rdfs_subproperty_of/2])).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(solution_sequences)).
:- use_module(homekb_prefixes).
:- use_module(homekb_mirror).

:- rdf_meta
    rdf_has(r, r, o),
    rdf_triple(r, r, o),
    rdfs_subproperty_of(r, r),
    rdfs_individual_of(r, r),
    owl_individual_of(r, r),
    computable_triple(r, r, o).

:- multifile computable_triple/3.
:- dynamic computable_triple/3.
:- dynamic py_computable_property/1.

%!  computable_triple(?Property, ?Subject, ?Object) is nondet.
%
%   Hook for computed relations (multifile).  The default clause answers
%   through Python functions registered for Property.

computable_triple(P, S, O) :-
    py_computable_property(P),
    current_predicate(homekb_py_computable/4),
    homekb_py_computable(P, S, O, Text),
    (   sub_string(Text, 0, _, _, "!error:")
    ->  sub_string(Text, 7, _, 0, Message),
        throw(error(homekb_computable_error(P, Message), _))
    ;   ntriples_pairs(Text, Pairs),
        member(S-O, Pairs)
    ).

ntriples_pairs(Text, Pairs) :-
    setup_call_cleanup(
        open_string(Text, Stream),
        read_pairs(Stream, Pairs),
        close(Stream)).

read_pairs(Stream, Pairs) :-
    read_ntriple(Stream, Triple),
    (   Triple == end_of_file
    ->  Pairs = []
    ;   Triple = triple(S, _, O),
        Pairs = [S-O|Rest],
        read_pairs(Stream, Rest)
    ).

                 /*******************************
                 *   RUN-TIME PREFIX EXPANSION  *
                 *******************************/

%!  kb_resource(+Term, -IRI) is det.
%
%   IRI is Term with a `Prefix:Local` term expanded; anything else
%   (an atom, an unbound variable) is left as it is.  An unknown prefix
%   raises existence_error(rdf_prefix, Prefix).

kb_resource(Term, IRI) :-
    (   compound(Term),
        Term = Prefix:Local,
        atom(Prefix)
    ->  rdf_global_id(Prefix:Local, IRI)
    ;   IRI = Term
    ).

%!  kb_object(+Term, -Object) is det.
%
%   Like kb_resource/2, for the object position: also expands the type of
%   literal(type(Prefix:Local, Value)).

kb_object(Term, Object) :-
    (   var(Term)
    ->  Object = Term
    ;   Term = literal(_)
    ->  rdf_global_object(Term, Object)
    ;   kb_resource(Term, Object)
    ).

                 /*******************************
                 *            TRIPLES           *
                 *******************************/

%!  rdf_has(?S, ?P, ?O) is nondet.
%
%   S has P (or a sub-property of P) with value O, asserted in the ontology
%   or map graph: never a derived or computed triple, as in KnowRob.
%   Solutions are sorted by the triples' mirror sequence numbers, so one
%   subject's values of one property come in the order in which they were
%   told to the KB (the points of a trajectory come in order), after a full
%   load and after incremental updates alike; across different subjects the
%   order is insertion order on the incremental path and arbitrary after a
%   full load (as rdflib's).  Sorting means collecting the solutions before
%   the first is given, which only matters for patterns with very many
%   answers.  With P unbound each triple comes once, under its own property.

rdf_has(S0, P0, O0) :-
    kb_resource(S0, S),
    kb_resource(P0, P),
    kb_object(O0, O),
    (   var(P)
    ->  asserted(S, P, O)
    ;   ground(S-O)
    ->  rdf_db:rdf_has(S, P, O)
    ;   findall(Seq-t(S, P, O),
                ( rdf_db:rdf_has(S, P, O, RealP),
                  asserted_order(S, RealP, O, Seq)
                ),
                Pairs),
        keysort(Pairs, Sorted),
        member(_-t(S, P, O), Sorted)
    ).

%!  rdf_triple(?P, ?S, ?O) is nondet.
%
%   KnowRob's rdf_triple/3 (property first): for P and each of its
%   sub-properties, the asserted triples (in insertion order), the derived
%   triples, then what computable_triple/3 answers.

rdf_triple(P0, S0, O0) :-
    kb_resource(P0, P),
    kb_resource(S0, S),
    kb_object(O0, O),
    (   var(P)
    ->  (   rdf_has(S, P, O)
        ;   derived_triple(S, P, O)
        ;   computable_triple(P, S, O)
        )
    ;   rdfs_subproperty_of(SubP, P),
        (   asserted(S, SubP, O)
        ;   derived_triple(S, SubP, O)
        ;   computable_triple(SubP, S, O)
        )
    ).

% asserted(?S, ?P, ?O): the asserted triples of exactly P (or of any
% property), in insertion order.
asserted(S, P, O) :-
    (   ground(S-P-O)
    ->  rdf(S, P, O)
    ;   findall(Seq-t(S, P, O),
                ( rdf(S, P, O),
                  asserted_order(S, P, O, Seq)
                ),
                Pairs),
        keysort(Pairs, Sorted),
        member(_-t(S, P, O), Sorted)
    ).

                 /*******************************
                 *          HIERARCHIES         *
                 *******************************/

%!  rdfs_subproperty_of(?Sub, ?Super) is nondet.
%
%   Sub is Super or (transitively) an rdfs:subPropertyOf it.

rdfs_subproperty_of(Sub0, Super0) :-
    kb_resource(Sub0, Sub),
    kb_resource(Super0, Super),
    (   var(Sub),
        var(Super)
    ->  rdf_current_predicate(Sub),
        rdf_reachable(Sub, rdfs:subPropertyOf, Super)
    ;   rdf_reachable(Sub, rdfs:subPropertyOf, Super)
    ).

%!  rdfs_individual_of(?Resource, ?Class) is nondet.
%
%   Resource has rdf:type Class or a subclass of it (SWI-Prolog's RDFS
%   semantics, as KnowRob uses it).  With both arguments unbound, every
%   typed resource with every class it belongs to.

rdfs_individual_of(R0, C0) :-
    kb_resource(R0, R),
    kb_resource(C0, C),
    (   var(R),
        var(C)
    ->  distinct(R, rdf_has(R, rdf:type, _)),
        rdfs:rdfs_individual_of(R, C)
    ;   rdfs:rdfs_individual_of(R, C)
    ).

                 /*******************************
                 *              OWL             *
                 *******************************/

%!  owl_individual_of(?Resource, ?Class) is nondet.
%
%   Resource is an individual of Class under RDFS (rdfs_individual_of/2) or
%   because it satisfies an OWL class description that is Class, equivalent
%   to Class or a subclass of it: an owl:someValuesFrom restriction (a value
%   of the property, through rdf_triple/3 so computed relations count, that
%   is an individual of the filler class), an owl:hasValue restriction, an
%   owl:intersectionOf (all members) or an owl:unionOf (any member).
%   Each answer is given once.

owl_individual_of(R0, C0) :-
    kb_resource(R0, R),
    kb_resource(C0, C),
    (   nonvar(R), nonvar(C)
    ->  once(individual_of(R, C, []))
    ;   nonvar(C)
    ->  distinct(R, individual_of(R, C, []))
    ;   nonvar(R)
    ->  distinct(C, classes_of(R, C))
    ;   distinct(R, rdf_has(R, rdf:type, _)),
        distinct(C, classes_of(R, C))
    ).

% individual_of(?R, +C, +Visited): Visited holds the descriptions being
% proved, so that cyclic definitions fail instead of looping.
individual_of(R, C, _) :-
    rdf_equal(C, owl:'Thing'),
    !,
    (   nonvar(R)
    ->  true
    ;   rdf_has(R, rdf:type, _)
    ).
individual_of(R, C, _) :-
    rdfs:rdfs_individual_of(R, C).
individual_of(R, C, Visited) :-
    sub_description(D, C),
    \+ memberchk(D, Visited),
    satisfies(R, D, [D|Visited]).

% sub_description(-D, +C): D is C, equivalent to C, or below C in
% rdfs:subClassOf (through equivalences), and is an OWL class expression.
sub_description(D, C) :-
    descriptions_below(C, Ds),
    member(D, Ds),
    class_expression(D).

descriptions_below(C, Ds) :-
    below([C], [C], Ds).

below([], Seen, Seen).
below([C|Queue], Seen, Ds) :-
    findall(D,
            ( ( rdf_has(D, rdfs:subClassOf, C)
              ; rdf_has(D, owl:equivalentClass, C)
              ; rdf_has(C, owl:equivalentClass, D)
              ),
              \+ memberchk(D, Seen)
            ),
            New0),
    list_to_set(New0, New),
    append(Seen, New, Seen1),
    append(Queue, New, Queue1),
    below(Queue1, Seen1, Ds).

class_expression(D) :-
    (   rdf_has(D, owl:onProperty, _)
    ;   rdf_has(D, owl:intersectionOf, _)
    ;   rdf_has(D, owl:unionOf, _)
    ),
    !.

satisfies(R, D, Visited) :-
    rdf_has(D, owl:onProperty, P),
    (   rdf_has(D, owl:someValuesFrom, Filler)
    ->  rdf_triple(P, R, V),
        filler_member(V, Filler, Visited)
    ;   rdf_has(D, owl:hasValue, V)
    ->  rdf_triple(P, R, V)
    ).
satisfies(R, D, Visited) :-
    rdf_has(D, owl:intersectionOf, List),
    rdfs_list_to_prolog_list(List, [First|Rest]),
    individual_of(R, First, Visited),
    forall(member(C, Rest), once(individual_of(R, C, Visited))).
satisfies(R, D, Visited) :-
    rdf_has(D, owl:unionOf, List),
    rdfs_list_to_prolog_list(List, Members),
    member(C, Members),
    individual_of(R, C, Visited).

filler_member(V, Filler, Visited) :-
    (   V = literal(_)
    ->  true                            % a data range: any literal value
    ;   once(individual_of(V, Filler, Visited))
    ).

% classes_of(+R, -C): every class R belongs to.
classes_of(R, C) :-
    rdfs:rdfs_individual_of(R, C).
classes_of(R, C) :-
    distinct(D, ( rdf_has(D, owl:onProperty, _)
                ; rdf_has(D, owl:intersectionOf, _)
                ; rdf_has(D, owl:unionOf, _)
                )),
    once(satisfies(R, D, [D])),
    above(D, C).

% above(+D, -C): D itself and every class D is a subclass of or equivalent to.
above(D, C) :-
    above([D], [D], Cs),
    member(C, Cs).

above([], Seen, Seen).
above([C|Queue], Seen, Cs) :-
    findall(S,
            ( ( rdf_has(C, rdfs:subClassOf, S)
              ; rdf_has(C, owl:equivalentClass, S)
              ; rdf_has(S, owl:equivalentClass, C)
              ),
              \+ memberchk(S, Seen)
            ),
            New0),
    list_to_set(New0, New),
    append(Seen, New, Seen1),
    append(Queue, New, Queue1),
    above(Queue1, Seen1, Cs).
