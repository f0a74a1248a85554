; The physical subset of alignbot's household domain (the same semantics as domain/world.py).
; One arm (release before grabbing again), containers that must be open to put in or take out,
; appliances with on/off, heating and boiling while waiting, brewing, filling under a faucet,
; cutting with a held knife. Affordances are static predicates set per object by the problem.
(define (domain alignbot-household)
  (:requirements :typing :negative-preconditions :conditional-effects :universal-preconditions
                 :disjunctive-preconditions :existential-preconditions)
  (:types item)
  (:predicates
    (movable ?x - item) (container ?x - item) (surface ?x - item) (openable ?x - item)
    (switchable ?x - item) (heater ?x - item) (brewer ?x - item) (faucet ?x - item)
    (basin ?x - item) (knife ?x - item) (cuttable ?x - item) (fillable ?x - item)
    (inside ?x - item ?c - item) (ontop ?x - item ?s - item)
    (holding ?x - item) (handempty) (found ?x - item)
    (opened ?x - item) (switchedon ?x - item)
    (heated ?x - item) (boiled ?x - item) (sliced ?x - item) (brewed ?x - item)
    (filled ?x - item))

  (:action find
    :parameters (?x - item)
    :precondition (and)
    :effect (and (found ?x)
                 (forall (?c - item) (when (or (inside ?x ?c) (ontop ?x ?c)) (found ?c)))))

  (:action walktowards
    :parameters (?x - item)
    :precondition (and)
    :effect (and (found ?x)
                 (forall (?c - item) (when (or (inside ?x ?c) (ontop ?x ?c)) (found ?c)))))

  (:action grab
    :parameters (?x - item)
    :precondition (and (handempty) (movable ?x) (found ?x)
                       (not (exists (?c - item)
                              (and (inside ?x ?c) (openable ?c) (not (opened ?c))))))
    :effect (and (holding ?x) (not (handempty))
                 (forall (?c - item) (and (not (inside ?x ?c)) (not (ontop ?x ?c))))))

  (:action putin
    :parameters (?x - item ?c - item)
    :precondition (and (holding ?x) (container ?c) (found ?c)
                       (or (not (openable ?c)) (opened ?c)))
    :effect (and (inside ?x ?c) (handempty) (not (holding ?x)) (found ?x)))

  (:action puton
    :parameters (?x - item ?s - item)
    :precondition (and (holding ?x) (or (surface ?s) (container ?s)) (found ?s))
    :effect (and (ontop ?x ?s) (handempty) (not (holding ?x)) (found ?x)))

  (:action open
    :parameters (?x - item)
    :precondition (and (openable ?x) (not (opened ?x)) (found ?x))
    :effect (opened ?x))

  (:action close
    :parameters (?x - item)
    :precondition (and (openable ?x) (opened ?x) (found ?x))
    :effect (not (opened ?x)))

  (:action switchon
    :parameters (?x - item)
    :precondition (and (switchable ?x) (not (switchedon ?x)) (found ?x)
                       (or (not (openable ?x)) (not (opened ?x))))
    :effect (and (switchedon ?x)
                 (forall (?y - item ?b - item)
                   (when (and (faucet ?x) (basin ?b) (inside ?y ?b) (fillable ?y)) (filled ?y)))))

  (:action switchoff
    :parameters (?x - item)
    :precondition (and (switchable ?x) (switchedon ?x) (found ?x))
    :effect (not (switchedon ?x)))

  (:action cut
    :parameters (?x - item ?k - item)
    :precondition (and (cuttable ?x) (knife ?k) (holding ?k) (found ?x))
    :effect (sliced ?x))

  (:action wait
    :parameters ()
    :precondition (and)
    :effect (and
      (forall (?h - item ?x - item)
        (when (and (heater ?h) (switchedon ?h) (or (ontop ?x ?h) (inside ?x ?h)))
              (heated ?x)))
      (forall (?h - item ?p - item ?x - item)
        (when (and (heater ?h) (switchedon ?h) (ontop ?p ?h) (inside ?x ?p)) (heated ?x)))
      (forall (?h - item)
        (when (and (heater ?h) (fillable ?h) (switchedon ?h)) (heated ?h)))
      (forall (?h - item ?x - item)
        (when (and (heater ?h) (switchedon ?h) (or (ontop ?x ?h) (inside ?x ?h)) (filled ?x))
              (boiled ?x)))
      (forall (?h - item)
        (when (and (heater ?h) (fillable ?h) (switchedon ?h) (filled ?h)) (boiled ?h)))
      (forall (?m - item ?x - item)
        (when (and (brewer ?m) (switchedon ?m) (or (ontop ?x ?m) (inside ?x ?m)) (fillable ?x))
              (brewed ?x)))))
)
