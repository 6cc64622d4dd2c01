/*  homekb_mirror.pl -- the Prolog side of the KB mirror: applying change batches.

    The Python KnowledgeBase is the one truth.  Its asserted named graphs
    (ontology, map) are mirrored into rdf_db, each triple in the rdf_db graph
    named by the graph's IRI; its derived graph (computed relations) is
    mirrored into the dynamic predicate derived_triple/3, outside rdf_db, so
    that rdf/3 and rdf_has/3 see asserted triples only while rdf_triple/3
    (knowrob_compat.pl) sees both.

    Changes arrive as N-Quads text, written by homekb.kb.prolog, in which the
    fourth field names the operation and the graph:

        <homekb-op:load:GRAPH>  assert the triple in rdf_db graph GRAPH (full
                                reload into an empty mirror: no duplicate check)
        <homekb-op:add:GRAPH>   assert the triple in GRAPH unless it is there
        <homekb-op:del:GRAPH>   retract it from GRAPH
        <homekb-op:dadd:>       add a derived triple
        <homekb-op:ddel:>       remove a derived triple

    Blank nodes arrive as IRIs `<_:id>`, which rdf_db stores as the atom
    '_:id', its own blank-node form, so a blank node keeps its identity across
    batches.  Literals are read by rdf_ntriples as literal(type(DT, Lex)),
    literal(lang(L, Text)) or literal(Text), the classic rdf_db mapping.

    Order: rdf_db does not keep assertion order once its hash tables are
    resized (checked: 150,000 triples over 97 subjects come back out of order),
    so every asserted triple carries a sequence number as its rdf_db "line"
    (rdf(S, P, O, Graph:Seq)).  Numbers grow with every assertion, so
    asserted_order/4 recovers insertion order; knowrob_compat:rdf_has/3 sorts
    by it.
*/

:- module(homekb_mirror,
          [ mirror_reset/0,
            mirror_apply_file/2,        % +File, -Count
            mirror_apply_text/2,        % +Text, -Count
            mirror_generation/1,        % -Generation
            mirror_counts/2,            % -Asserted, -Derived
            mirror_shutdown/0,
            derived_triple/3,           % ?S, ?P, ?O
            asserted_order/4            % +S, +P, +O, -Seq
          ]).

:- use_module(library(semweb/rdf_db)).
:- use_module(library(semweb/rdf_ntriples)).

:- dynamic derived_triple/3.

%!  derived_triple(?S, ?P, ?O) is nondet.
%
%   A triple of the KB's derived graph (a computed relation), in the order
%   in which it was derived.

%!  mirror_reset is det.
%
%   Empty the mirror: all rdf_db triples and all derived triples.

mirror_reset :-
    rdf_reset_db,
    retractall(derived_triple(_, _, _)),
    flag(homekb_mirror_seq, _, 0).

%!  mirror_apply_file(+File, -Count) is det.
%
%   Apply the change batch in File (N-Quads, UTF-8); Count is the number of
%   quads read.

mirror_apply_file(File, Count) :-
    setup_call_cleanup(
        open(File, read, Stream, [encoding(utf8)]),
        apply_stream(Stream, Count),
        close(Stream)).

%!  mirror_apply_text(+Text, -Count) is det.
%
%   Apply the change batch held in the string Text.

mirror_apply_text(Text, Count) :-
    setup_call_cleanup(
        open_string(Text, Stream),
        apply_stream(Stream, Count),
        close(Stream)).

% The sequence counter is a flag/3, global to all threads (a Python thread
% other than the main one gets its own Prolog engine).
apply_stream(Stream, Count) :-
    flag(homekb_mirror_seq, Seq0, Seq0),
    apply_quads(Stream, Seq0, Seq, 0, Count),
    flag(homekb_mirror_seq, _, Seq).

apply_quads(Stream, Seq0, Seq, N0, N) :-
    read_nquad(Stream, Quad),
    (   Quad == end_of_file
    ->  Seq = Seq0,
        N = N0
    ;   apply_quad(Quad, Seq0, Seq1),
        N1 is N0 + 1,
        apply_quads(Stream, Seq1, Seq, N1, N)
    ).

apply_quad(quad(S, P, O, Op), Seq0, Seq) :-
    (   atom_concat('homekb-op:load:', Graph, Op)
    ->  Seq is Seq0 + 1,
        rdf_assert(S, P, O, Graph:Seq)
    ;   atom_concat('homekb-op:add:', Graph, Op)
    ->  (   rdf(S, P, O, Graph)
        ->  Seq = Seq0
        ;   Seq is Seq0 + 1,
            rdf_assert(S, P, O, Graph:Seq)
        )
    ;   atom_concat('homekb-op:del:', Graph, Op)
    ->  rdf_retractall(S, P, O, Graph),
        Seq = Seq0
    ;   Op == 'homekb-op:dadd:'
    ->  (   derived_triple(S, P, O)
        ->  true
        ;   assertz(derived_triple(S, P, O))
        ),
        Seq = Seq0
    ;   Op == 'homekb-op:ddel:'
    ->  retractall(derived_triple(S, P, O)),
        Seq = Seq0
    ;   domain_error(homekb_mirror_operation, Op)
    ).

%!  asserted_order(+S, +P, +O, -Seq) is det.
%
%   The sequence number under which the asserted triple was mirrored (the
%   smallest one if it is in several graphs); 0 for a triple that was not
%   asserted through the mirror.

asserted_order(S, P, O, Seq) :-
    (   atom(P),
        rdf(S, P, O, _:Seq0)
    ->  Seq = Seq0
    ;   Seq = 0
    ).

%!  mirror_generation(-Generation) is det.
%
%   rdf_db's modification counter.  The Python side records it after each
%   synchronisation: a different value later means something else wrote to
%   rdf_db, and the mirror is reloaded.

mirror_generation(Generation) :-
    rdf_generation(Generation).

%!  mirror_counts(-Asserted, -Derived) is det.
%
%   Number of distinct asserted triples in rdf_db and of derived triples.

mirror_counts(Asserted, Derived) :-
    rdf_statistics(triples(Asserted)),
    predicate_property(derived_triple(_, _, _), number_of_clauses(Derived)).

%!  mirror_shutdown is det.
%
%   Stop rdf_db's garbage-collection thread (it starts once triples have
%   been retracted).  Called by the Python side when the process exits,
%   before pyswip's PL_cleanup(), which crashes now and then while that
%   thread is still running.

mirror_shutdown :-
    (   catch(thread_property(Thread, alias('__rdf_GC')), _, fail)
    ->  catch(( thread_signal(Thread, thread_exit(homekb_shutdown)),
                thread_join(Thread, _)
              ), _, true)
    ;   true
    ).
