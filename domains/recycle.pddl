; The RoboCup ARM challenge recycling domain (MISSION.md section 5).
;
; A manipulator moves between table regions (areas) and bins (positions),
; detects objects in the region it is at, picks one at a time and throws it
; into the bin it is at.  The vocabulary is exactly the challenge's, untyped,
; with the type predicates given as facts, so that problems written for the
; challenge run unchanged.
(define (domain arm_domain)
  (:requirements :strips :negative-preconditions :disjunctive-preconditions :equality)
  (:predicates
    (robot ?r) (object ?o) (area ?a) (position ?p)
    (bottle ?b) (can ?c) (pouch ?p)
    (detected ?o) (at ?x ?p) (hold ?o ?r) (busy ?r))

  ; move the robot (its arm) from a region or bin to another
  (:action move
    :parameters (?r ?from ?to)
    :precondition (and (robot ?r) (at ?r ?from)
                       (or (area ?from) (position ?from))
                       (or (area ?to) (position ?to))
                       (not (= ?from ?to)))
    :effect (and (at ?r ?to) (not (at ?r ?from))))

  ; look for an object in the region the robot is at
  (:action detect
    :parameters (?o ?a ?r)
    :precondition (and (robot ?r) (object ?o) (area ?a)
                       (at ?r ?a) (at ?o ?a) (not (detected ?o)))
    :effect (detected ?o))

  ; grasp a detected object of the robot's region with a free hand
  (:action pick
    :parameters (?o ?a ?r)
    :precondition (and (robot ?r) (object ?o) (area ?a)
                       (at ?r ?a) (at ?o ?a) (detected ?o) (not (busy ?r)))
    :effect (and (hold ?o ?r) (busy ?r) (not (at ?o ?a)) (not (detected ?o))))

  ; drop the held object into the bin the robot is at
  (:action throw
    :parameters (?o ?p ?r)
    :precondition (and (robot ?r) (object ?o) (position ?p)
                       (at ?r ?p) (hold ?o ?r))
    :effect (and (at ?o ?p) (not (hold ?o ?r)) (not (busy ?r)))))
