/*  homekb_maps.pl -- semantic-map predicates of KnowRob's knowrob_maps / knowrob_objects.

      object_dimensions(?Obj, -Depth, -Width, -Height)
          numbers (metres) from knowrob:depthOfObject (x), widthOfObject (y)
          and heightOfObject (z), read through rdf_triple/3 so that derived
          or computed sizes count too
      map_root_objects(?Map, -Objs)
          the objects knowrob:describedInMap Map that are not a
          knowrob:properPhysicalParts of anything, sorted (standard order
          of their IRIs, so the answer does not depend on load order)
      map_child_objects(?Parent, -Children)
          everything reachable from Parent over properPhysicalParts (and its
          sub-properties), Parent itself excluded, without repetitions
      map_object_label(?Obj, -Label)
          Obj's rdfs:label (or a sub-property of it) as an atom
      literal_number(+Literal, -Number)
          the number an RDF literal spells (xsd:double lexical forms
          included: "1e-3", ".5", "INF", "NaN")
*/

:- module(homekb_maps,
          [ object_dimensions/4,        % ?Obj, -Depth, -Width, -Height
            map_root_objects/2,         % ?Map, -Objs
            map_child_objects/2,        % ?Parent, -Children
            map_object_label/2,         % ?Obj, -Label
            literal_number/2            % +Literal, -Number
          ]).

:- use_module(library(semweb/rdf_db), except([rdf_has/3])).
:- use_module(library(lists)).
:- use_module(library(solution_sequences)).
:- use_module(homekb_prefixes).
:- use_module(knowrob_compat).

:- rdf_meta
    object_dimensions(r, -, -, -),
    map_root_objects(r, -),
    map_child_objects(r, -),
    map_object_label(r, -).

%!  object_dimensions(?Obj, -Depth, -Width, -Height) is nondet.
%
%   Depth (x), Width (y) and Height (z) of Obj in metres, as numbers.  Fails
%   for an object that lacks one of the three.  With Obj unbound, every
%   object that has all three, once each.

object_dimensions(Obj0, Depth, Width, Height) :-
    kb_resource(Obj0, Obj),
    (   var(Obj)
    ->  distinct(Obj, rdf_triple(knowrob:depthOfObject, Obj, _))
    ;   true
    ),
    dimension(Obj, knowrob:depthOfObject, Depth),
    dimension(Obj, knowrob:widthOfObject, Width),
    dimension(Obj, knowrob:heightOfObject, Height).

dimension(Obj, Property, Value) :-
    once(( rdf_triple(Property, Obj, Literal),
           literal_number(Literal, Value)
         )).

%!  map_root_objects(?Map, -Objs) is nondet.
%
%   Objs are the top-level objects of Map: described in it and not a part of
%   anything, sorted by IRI.  With Map unbound, one answer per map.

map_root_objects(Map0, Objs) :-
    kb_resource(Map0, Map),
    (   var(Map)
    ->  distinct(Map, rdf_has(_, knowrob:describedInMap, Map))
    ;   true
    ),
    findall(Obj,
            ( rdf_has(Obj, knowrob:describedInMap, Map),
              \+ rdf_has(_, knowrob:properPhysicalParts, Obj)
            ),
            Objs0),
    sort(Objs0, Objs).

%!  map_child_objects(?Parent, -Children) is nondet.
%
%   Children are Parent's parts, their parts and so on (properPhysicalParts
%   is transitive in KnowRob), nearest first.  With Parent unbound, one
%   answer per object that has parts.

map_child_objects(Parent0, Children) :-
    kb_resource(Parent0, Parent),
    (   var(Parent)
    ->  distinct(Parent, rdf_has(Parent, knowrob:properPhysicalParts, _))
    ;   true
    ),
    parts_closure([Parent], [Parent], All),
    All = [_|Children].

parts_closure([], Seen, Seen).
parts_closure([Obj|Queue], Seen, All) :-
    findall(Part,
            ( rdf_has(Obj, knowrob:properPhysicalParts, Part),
              \+ memberchk(Part, Seen)
            ),
            Parts0),
    list_to_set(Parts0, Parts),
    append(Seen, Parts, Seen1),
    append(Queue, Parts, Queue1),
    parts_closure(Queue1, Seen1, All).

%!  map_object_label(?Obj, -Label) is nondet.
%
%   Label is the text of an rdfs:label of Obj, as an atom.

map_object_label(Obj0, Label) :-
    kb_resource(Obj0, Obj),
    rdf_has(Obj, rdfs:label, Literal),
    literal_text(Literal, Label).

literal_text(literal(type(_, Value)), Text) :- !, text_atom(Value, Text).
literal_text(literal(lang(_, Value)), Text) :- !, text_atom(Value, Text).
literal_text(literal(Value), Text) :- text_atom(Value, Text).

text_atom(Value, Atom) :-
    (   atom(Value)
    ->  Atom = Value
    ;   format(atom(Atom), '~w', [Value])
    ).

%!  literal_number(+Literal, -Number) is semidet.
%
%   Number is the value of an RDF literal (typed, language-tagged or plain)
%   whose text is a number in XSD or Prolog syntax.

literal_number(literal(type(_, Value)), Number) :- !, lexical_number(Value, Number).
literal_number(literal(lang(_, Value)), Number) :- !, lexical_number(Value, Number).
literal_number(literal(Value), Number) :- lexical_number(Value, Number).

lexical_number(Value, Number) :-
    number(Value),
    !,
    Number = Value.
lexical_number(Value, Number) :-
    atomic(Value),
    atom_string(Value, String0),
    normalize_space(string(String), String0),
    xsd_number(String, Number).

xsd_number("INF", Number) :- !, Number is inf.
xsd_number("+INF", Number) :- !, Number is inf.
xsd_number("-INF", Number) :- !, Number is -inf.
xsd_number("NaN", Number) :- !, Number is nan.
xsd_number(String, Number) :-
    (   sub_string(String, 0, 1, _, "+")
    ->  sub_string(String, 1, _, 0, Unsigned),
        Sign = ""
    ;   sub_string(String, 0, 1, _, "-")
    ->  sub_string(String, 1, _, 0, Unsigned),
        Sign = "-"
    ;   Unsigned = String,
        Sign = ""
    ),
    (   sub_string(Unsigned, 0, 1, _, ".")
    ->  string_concat("0", Unsigned, Digits0)
    ;   Digits0 = Unsigned
    ),
    (   sub_string(Digits0, _, 1, 0, ".")
    ->  string_concat(Digits0, "0", Digits)
    ;   Digits = Digits0
    ),
    string_concat(Sign, Digits, Text),
    catch(number_string(Number, Text), _, fail).
