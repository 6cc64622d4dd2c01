/*  homekb_query.pl -- run one user query given as text, answer in JSON.

    run_query(+Text, +Limit, +Seconds, +Bindings, -Json) is the only entry
    point Python calls for user queries.  The query arrives as a Prolog
    string (a value, never pasted into code), is read with read_term/3 and
    variable_names in module homekb_user, its rdf_meta arguments are
    expanded (so knowrob:'Drawer13' works), given variables are bound to
    Bindings (Name = Value terms built by Python), and it is run under
    call_with_time_limit/2 for at most Limit solutions (-1: all).

    Json is a string: {"solutions": [...], "output": Text, "generation": G}
    or {"error": Message, "line": L, "column": C, "generation": G}, where
    Text is what the query printed and G is rdf_db's generation afterwards
    (the Python side reloads the mirror if a query managed to change it).  Each solution maps variable
    names (those not starting with "_" and bound in that solution, as the
    SWI-Prolog toplevel and SPARQL's JSON results leave unbound variables
    out) to a tagged value:

        ["i", IRI]            a resource (atom that is an IRI or Prefix:Local)
        ["b", Id]             a blank node ('_:Id')
        ["l", Lex, DT, Lang]  an RDF literal (DT or Lang null)
        ["n", Number]         a number
        ["s", Text]           a string
        ["a", Text]           another atom
        ["L", [Values]]       a proper list
        ["t", Text]           any other term, written with quotes
        ["v"]                 an unbound variable inside a list
*/

:- module(homekb_query,
          [ run_query/5,                % +Text, +Limit, +Seconds, +Bindings, -Json
            import_query_module/1       % +File
          ]).

:- use_module(library(semweb/rdf_db), except([rdf_has/3])).
:- use_module(library(http/json)).
:- use_module(library(time)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(homekb_prefixes).
:- use_module(homekb_user).
:- use_module(knowrob_compat, [kb_resource/2]).

%!  import_query_module(+File) is det.
%
%   Load the Prolog module File and make its exports callable from queries.

import_query_module(File) :-
    homekb_user:use_module(File).

%!  run_query(+Text, +Limit, +Seconds, +Bindings, -Json) is det.

run_query(Text, Limit, Seconds, Bindings, Json) :-
    catch(answer(Text, Limit, Seconds, Bindings, Reply0),
          Error,
          error_reply(Error, Text, Seconds, Reply0)),
    rdf_generation(Generation),
    put_dict(generation, Reply0, Generation, Reply),
    with_output_to(string(Json),
                   json_write_dict(current_output, Reply, [width(0)])).

answer(Text, Limit, Seconds, Bindings, _{solutions: Solutions, output: Output}) :-
    parse(Text, Goal0, VarNames),
    bind(Bindings, VarNames),
    expand(Goal0, Goal),
    include(answer_variable, VarNames, Shown),
    with_output_to(string(Output),
                   solutions(Goal, Shown, Limit, Seconds, Raw)),
    maplist(encode_solution, Raw, Solutions).

                 /*******************************
                 *            PARSING           *
                 *******************************/

parse(Text, Goal, VarNames) :-
    split_string(Text, "", " \t\r\n", [Trimmed]),
    (   Trimmed == ""
    ->  throw(homekb_query_error("empty Prolog query"))
    ;   true
    ),
    (   sub_string(Trimmed, _, 1, 0, ".")
    ->  Source = Text
    ;   string_concat(Text, " .", Source)
    ),
    setup_call_cleanup(
        open_string(Source, Stream),
        read_query(Stream, Term, VarNames),
        close(Stream)),
    (   Term = (?- Goal)
    ->  true
    ;   Term = (:- _)
    ->  throw(homekb_query_error("a directive (:- ...) is not a query"))
    ;   Goal = Term
    ).

read_query(Stream, Term, VarNames) :-
    read_term(Stream, Term, [ variable_names(VarNames),
                              module(homekb_user),
                              syntax_errors(error)
                            ]),
    (   Term == end_of_file
    ->  throw(homekb_query_error("empty Prolog query"))
    ;   true
    ),
    stream_property(Stream, position(After)),
    read_term(Stream, Next, [module(homekb_user), syntax_errors(error)]),
    (   Next == end_of_file
    ->  true
    ;   stream_position_data(line_count, After, Line),
        stream_position_data(line_position, After, LinePos),
        Column is LinePos + 1,
        throw(homekb_query_error("one query expected; join goals with ',' instead of '.'",
                                 Line, Column))
    ).

bind([], _).
bind([Name=Value|Bindings], VarNames) :-
    (   memberchk(Name=Var, VarNames)
    ->  Var = Value
    ;   format(string(Message), "binding for ~w, which is not a variable of the query",
               [Name]),
        throw(homekb_query_error(Message))
    ),
    bind(Bindings, VarNames).

% expand(+Goal0, -Goal): goal expansion as if the query were a clause body
% in homekb_user, which expands Prefix:Local arguments of rdf_meta
% predicates (also those inside findall/3, forall/2, \+ ...).
expand(Goal0, Goal) :-
    setup_call_cleanup(
        '$set_source_module'(Old, homekb_user),
        expand_goal(Goal0, Goal),
        '$set_source_module'(Old)).

answer_variable(Name=_) :-
    \+ sub_atom(Name, 0, _, _, '_').

                 /*******************************
                 *            RUNNING           *
                 *******************************/

solutions(Goal, Shown, Limit, Seconds, Raw) :-
    (   Limit < 0
    ->  Run = findall(Shown, homekb_user:Goal, Raw)
    ;   Run = findall(Shown, limit(Limit, homekb_user:Goal), Raw)
    ),
    (   number(Seconds), Seconds > 0, Seconds =\= inf
    ->  call_with_time_limit(Seconds, Run)
    ;   call(Run)
    ).

                 /*******************************
                 *           ENCODING           *
                 *******************************/

encode_solution(Bindings0, Dict) :-
    exclude(unbound, Bindings0, Bindings),
    maplist(encode_binding, Bindings, Pairs),
    dict_pairs(Dict, json, Pairs).

unbound(_=Value) :-
    var(Value).

encode_binding(Name=Value, Name-Json) :-
    encode(Value, Json).

encode(V, ["v"]) :-
    var(V),
    !.
encode(V, ["n", V]) :-
    integer(V),
    !.
encode(V, Json) :-
    float(V),
    !,
    (   V =:= V, V =\= inf, V =\= -inf
    ->  Json = ["n", V]
    ;   format(string(S), "~w", [V]),
        Json = ["t", S]
    ).
encode(V, ["s", V]) :-
    string(V),
    !.
encode(V, Json) :-
    atom(V),
    !,
    atom_string(V, S),
    (   sub_atom(V, 0, 2, _, '_:')
    ->  sub_string(S, 2, _, 0, Id),
        Json = ["b", Id]
    ;   iri_atom(V)
    ->  Json = ["i", S]
    ;   Json = ["a", S]
    ).
encode(V, ["L", Items]) :-
    is_list(V),
    !,
    maplist(encode, V, Items).
encode(literal(L), Json) :-
    literal_json(L, Json),
    !.
encode(Prefix:Local, ["i", S]) :-
    atom(Prefix), atom(Local),
    catch(rdf_global_id(Prefix:Local, IRI), _, fail),
    !,
    atom_string(IRI, S).
encode(V, ["t", S]) :-
    format(string(S), "~q", [V]).

literal_json(type(Type0, Value), ["l", Lex, T, null]) :-
    catch(kb_resource(Type0, Type), _, fail),
    atom(Type),
    lexical(Value, Lex),
    atom_string(Type, T).
literal_json(lang(Lang, Value), ["l", Lex, null, L]) :-
    atom(Lang),
    lexical(Value, Lex),
    atom_string(Lang, L).
literal_json(Value, ["l", Lex, null, null]) :-
    lexical(Value, Lex).

lexical(Value, Lex) :-
    (   atom(Value) ; string(Value) ; number(Value) ),
    !,
    format(string(Lex), "~w", [Value]).

% iri_atom(+Atom): Atom starts with an IRI scheme ("http:", "urn:" ...).
iri_atom(Atom) :-
    sub_atom(Atom, Before, 1, _, ':'),
    Before > 0,
    !,
    sub_atom(Atom, 0, Before, _, Scheme),
    atom_codes(Scheme, [First|Rest]),
    code_type(First, alpha),
    forall(member(C, Rest),
           ( code_type(C, alnum) ; memberchk(C, `+-.`) )).

                 /*******************************
                 *            ERRORS            *
                 *******************************/

error_reply(Error, Text, Seconds, _{error: Message, line: Line, column: Column}) :-
    (   describe(Error, Text, Seconds, Message0, Line0, Column0)
    ->  true
    ;   generic_message(Error, Message0),
        Line0 = null,
        Column0 = null
    ),
    one_line(Message0, Message),
    Line = Line0,
    Column = Column0.

describe(homekb_query_error(Message), _, _, Message, null, null).
describe(homekb_query_error(Message, Line, Column), _, _, Message, Line, Column).
describe(error(syntax_error(What), stream(_, Line, LinePos, _)), _, _, Message, Line, Column) :-
    Column is LinePos + 1,
    syntax_message(What, Message).
describe(error(syntax_error(What), string(_, CharNo)), Text, _, Message, Line, Column) :-
    position(Text, CharNo, Line, Column),
    syntax_message(What, Message).
describe(error(existence_error(procedure, PI0), _), _, _, Message, null, null) :-
    strip_module(PI0, _, PI),
    format(string(Message), "unknown procedure ~q", [PI]).
describe(error(existence_error(rdf_prefix, Prefix), _), _, _, Message, null, null) :-
    format(string(Message), "unknown prefix ~q", [Prefix]).
describe(time_limit_exceeded, _, Seconds, Message, null, null) :-
    format(string(Message), "time limit of ~w s exceeded", [Seconds]).
describe(error(homekb_computable_error(P, Why), _), _, _, Message, null, null) :-
    format(string(Message), "computable for ~w failed: ~w", [P, Why]).

syntax_message(What, Message) :-
    (   catch('$messages':translate_message(error(syntax_error(What), _), Lines, []), _, fail),
        Lines \== []
    ->  lines_text(Lines, Text),
        format(string(Message), "~w", [Text])
    ;   format(string(Message), "syntax error: ~w", [What])
    ).

generic_message(Error, Message) :-
    (   catch('$messages':translate_message(Error, Lines, []), _, fail),
        Lines \== []
    ->  lines_text(Lines, Message)
    ;   format(string(Message), "~q", [Error])
    ).

lines_text(Lines, Text) :-
    with_output_to(string(Text), print_message_lines(current_output, '', Lines)).

one_line(Message0, Message) :-
    split_string(Message0, "\n", " \t", Parts0),
    exclude(==(""), Parts0, Parts),
    atomic_list_concat(Parts, '; ', Atom),
    atom_string(Atom, Message).

% position(+Text, +CharNo, -Line, -Column): 1-based line and column of the
% 0-based character offset CharNo.
position(Text, CharNo, Line, Column) :-
    string_length(Text, Length),
    End is min(CharNo, Length),
    sub_string(Text, 0, End, _, Before),
    split_string(Before, "\n", "", Lines),
    length(Lines, Line),
    last(Lines, Last),
    string_length(Last, LastLength),
    Column is LastLength + 1.
