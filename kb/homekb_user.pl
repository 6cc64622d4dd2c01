/*  homekb_user.pl -- the module in which users' Prolog queries run.

    It sees KnowRob's vocabulary of query predicates (knowrob_compat,
    homekb_maps), the read-only part of rdf_db and library(semweb/rdfs), and
    the usual libraries (lists, apply, aggregate ... through autoloading).
    The mirror is read-only: the KB is changed through Python
    (KnowledgeBase.tell / forget), so rdf_db's write predicates (and those
    that change how it answers: rdf_set_predicate/2, prefix registration)
    are replaced here by ones that raise a permission error naming the way
    to do it.  A write that goes around this module (rdf_db:rdf_assert/4)
    changes rdf_db's generation, and the Python side then reloads the
    mirror from the KB before the next query.
    Further modules (for example the computables of a later issue) are
    imported with homekb_query:import_query_module/1.
*/

:- module(homekb_user, []).

:- use_module(library(semweb/rdf_db),
              except([ rdf_has/3,
                       rdf_assert/3, rdf_assert/4,
                       rdf_retractall/3, rdf_retractall/4,
                       rdf_update/4, rdf_update/5,
                       rdf_reset_db/0,
                       rdf_load/1, rdf_load/2, rdf_load_db/1,
                       rdf_unload/1, rdf_unload_graph/1,
                       rdf_set_predicate/2,
                       rdf_register_prefix/2, rdf_register_prefix/3
                     ])).
:- use_module(library(semweb/rdfs),
              except([ rdfs_individual_of/2, rdfs_subproperty_of/2,
                       rdfs_assert_list/2, rdfs_assert_list/3
                     ])).
:- use_module(homekb_prefixes).
:- use_module(knowrob_compat,
              [ rdf_has/3, rdf_triple/3, rdfs_subproperty_of/2,
                rdfs_individual_of/2, owl_individual_of/2
              ]).
:- use_module(homekb_maps).
:- use_module(knowrob_storage).

read_only(PI) :-
    throw(error(permission_error(modify, homekb_mirror, PI),
                context(PI, 'the Prolog mirror is read-only; change the KB through \c
                             KnowledgeBase.tell/forget'))).

rdf_assert(_, _, _) :- read_only(rdf_assert/3).
rdf_assert(_, _, _, _) :- read_only(rdf_assert/4).
rdf_retractall(_, _, _) :- read_only(rdf_retractall/3).
rdf_retractall(_, _, _, _) :- read_only(rdf_retractall/4).
rdf_update(_, _, _, _) :- read_only(rdf_update/4).
rdf_update(_, _, _, _, _) :- read_only(rdf_update/5).
rdf_reset_db :- read_only(rdf_reset_db/0).
rdf_load(_) :- read_only(rdf_load/1).
rdf_load(_, _) :- read_only(rdf_load/2).
rdf_unload(_) :- read_only(rdf_unload/1).
rdf_unload_graph(_) :- read_only(rdf_unload_graph/1).
rdf_load_db(_) :- read_only(rdf_load_db/1).
rdf_set_predicate(_, _) :- read_only(rdf_set_predicate/2).
rdf_register_prefix(_, _) :- read_only(rdf_register_prefix/2).
rdf_register_prefix(_, _, _) :- read_only(rdf_register_prefix/3).
rdfs_assert_list(_, _) :- read_only(rdfs_assert_list/2).
rdfs_assert_list(_, _, _) :- read_only(rdfs_assert_list/3).
