/*  homekb_prefixes.pl -- the RDF prefixes every homekb Prolog module relies on.

    `knowrob:` and `homekb:` are registered here so that `knowrob:'Drawer13'`
    works in clauses of the homekb modules (rdf_meta expansion at compile
    time) and in user queries (expansion at query time, see homekb_query.pl).
    rdf_db registers rdf, rdfs, owl and xsd itself.  The Python side
    (homekb.kb.prolog) additionally registers every prefix of
    homekb.kb.namespaces.PREFIXES when the engine starts, so the two stay
    one list.
*/

:- module(homekb_prefixes,
          [ homekb_prefix/2             % ?Prefix, ?IRI
          ]).

:- use_module(library(semweb/rdf_db)).

%!  homekb_prefix(?Prefix, ?IRI) is nondet.
%
%   The prefixes homekb registers in rdf_db (its own and KnowRob's).

homekb_prefix(knowrob, 'http://knowrob.org/kb/knowrob.owl#').
homekb_prefix(homekb,  'http://homekb.org/ontology#').

:- forall(homekb_prefix(Prefix, IRI),
          rdf_register_prefix(Prefix, IRI, [force(true)])).
