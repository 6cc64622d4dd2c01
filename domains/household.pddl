; A mobile manipulator in a home (homekb's household domain).
;
; The robot drives its base between base places in front of furniture
; (navigate, costed by the shortest collision-free path between them), opens and
; closes drawers and doors it reaches from there with a free hand, picks an
; object from a container it reaches (which must be open) or from a surface, and
; places it into an open container it fits into, with room left, or onto a
; surface. Problems for it are generated from the knowledge base by
; homekb.planning.problem, which adds the ontology's classes as subtypes of
; `item` (homekb:EverydayObject) and `furnishing` (homekb:Furnishing, and any
; other place things are kept in or on).
;
; Costs are in centimetres of driving; each manipulation action is priced as the
; distance the base covers in about the same time.
;
; Tidying up: the goal "each object in one of its storage places" would be a
; conjunction of disjunctions, which Fast Downward's translator multiplies out
; (exponentially many cases). Instead each object o gets static facts
; (storage o f) for the places f it may end in, and the bookkeeping action
; confirm-stored (cost 0) records (stowed o) once o is in or on one of them;
; picking o up again retracts it. The goal is then the conjunction of (stowed o),
; and which storage place each object ends in is still the planner's choice.
;
; Capacity: a container that cannot take every object that may go into it counts
; its free places with (free ?c ?n) over `count` objects n0 < n1 < ... (succ);
; the -counted variants of pick-from and place-in keep that count. Any other
; container is (roomy ?c).
(define (domain household)
  (:requirements :strips :typing :negative-preconditions :disjunctive-preconditions
                 :action-costs)
  (:types
    item furnishing - object    ; movable things; what holds or supports them
    place                       ; a base place in front of furniture
    count)                      ; a number of free places in a container
  (:predicates
    (robot-at ?p - place)
    (hand-free)
    (holding ?o - item)
    (in ?o - item ?c - furnishing)
    (on ?o - item ?s - furnishing)
    (opened ?c - furnishing)
    (openable ?c - furnishing)              ; has a door or drawer front the robot can move
    (container ?c - furnishing)             ; holds things inside
    (surface ?s - furnishing)               ; things stand on it
    (reachable ?f - furnishing ?p - place)  ; the arm reaches ?f from base place ?p
    (path ?from ?to - place)                ; a collision-free base path exists
    (fits ?o - item ?c - furnishing)        ; ?o fits into ?c's interior
    (roomy ?c - furnishing)                 ; ?c has room for all that may go in
    (free ?c - furnishing ?n - count)       ; ?c has room for ?n more objects
    (succ ?n ?m - count)                    ; ?m = ?n + 1
    (storage ?o - item ?f - furnishing)     ; ?f is a place ?o may be put away in or on
    (stowed ?o - item))                     ; ?o is in or on one of its storage places
  (:functions
    (distance ?from ?to - place) - number
    (total-cost) - number)

  (:action navigate
    :parameters (?from ?to - place)
    :precondition (and (robot-at ?from) (path ?from ?to))
    :effect (and (robot-at ?to) (not (robot-at ?from))
                 (increase (total-cost) (distance ?from ?to))))

  (:action open
    :parameters (?c - furnishing ?p - place)
    :precondition (and (robot-at ?p) (reachable ?c ?p) (openable ?c) (not (opened ?c))
                       (hand-free))
    :effect (and (opened ?c) (increase (total-cost) 30)))

  (:action close
    :parameters (?c - furnishing ?p - place)
    :precondition (and (robot-at ?p) (reachable ?c ?p) (openable ?c) (opened ?c) (hand-free))
    :effect (and (not (opened ?c)) (increase (total-cost) 30)))

  (:action pick-from
    :parameters (?o - item ?c - furnishing ?p - place)
    :precondition (and (robot-at ?p) (reachable ?c ?p) (in ?o ?c) (opened ?c) (roomy ?c)
                       (hand-free))
    :effect (and (holding ?o) (not (in ?o ?c)) (not (hand-free)) (not (stowed ?o))
                 (increase (total-cost) 20)))

  (:action pick-from-counted
    :parameters (?o - item ?c - furnishing ?p - place ?n ?m - count)
    :precondition (and (robot-at ?p) (reachable ?c ?p) (in ?o ?c) (opened ?c) (hand-free)
                       (free ?c ?n) (succ ?n ?m))
    :effect (and (holding ?o) (not (in ?o ?c)) (not (hand-free)) (not (stowed ?o))
                 (free ?c ?m) (not (free ?c ?n))
                 (increase (total-cost) 20)))

  (:action pick-up
    :parameters (?o - item ?s - furnishing ?p - place)
    :precondition (and (robot-at ?p) (reachable ?s ?p) (on ?o ?s) (hand-free))
    :effect (and (holding ?o) (not (on ?o ?s)) (not (hand-free)) (not (stowed ?o))
                 (increase (total-cost) 20)))

  (:action place-in
    :parameters (?o - item ?c - furnishing ?p - place)
    :precondition (and (robot-at ?p) (reachable ?c ?p) (holding ?o) (container ?c)
                       (opened ?c) (fits ?o ?c) (roomy ?c))
    :effect (and (in ?o ?c) (hand-free) (not (holding ?o))
                 (increase (total-cost) 20)))

  (:action place-in-counted
    :parameters (?o - item ?c - furnishing ?p - place ?n ?m - count)
    :precondition (and (robot-at ?p) (reachable ?c ?p) (holding ?o) (container ?c)
                       (opened ?c) (fits ?o ?c) (free ?c ?m) (succ ?n ?m))
    :effect (and (in ?o ?c) (hand-free) (not (holding ?o))
                 (free ?c ?n) (not (free ?c ?m))
                 (increase (total-cost) 20)))

  (:action place-on
    :parameters (?o - item ?s - furnishing ?p - place)
    :precondition (and (robot-at ?p) (reachable ?s ?p) (holding ?o) (surface ?s))
    :effect (and (on ?o ?s) (hand-free) (not (holding ?o))
                 (increase (total-cost) 20)))

  ; bookkeeping, no motion: ?o is in or on one of its storage places
  (:action confirm-stored
    :parameters (?o - item ?f - furnishing)
    :precondition (and (storage ?o ?f) (or (in ?o ?f) (on ?o ?f)))
    :effect (and (stowed ?o) (increase (total-cost) 0))))
