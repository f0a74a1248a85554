; The physical subset of alignbot's household domain (the same semantics as domain/world.py).
; One arm (release before grabbing again), containers that must be open to put in or take out,
; appliances with on/off (an oven runs shut, a laptop open), heating and boiling while waiting
; (food in a pot of water boils with it), brewing, filling under a faucet (in its basin, or held
; under it), pouring a held vessel into the one the robot is at (a boiled kettle onto tea bags
; in a mug brews them), cutting with a held knife. Affordances are static predicates set per
; object by the problem.
(define (domain alignbot-household)
  (:requirements :typing :negative-preconditions :conditional-effects :universal-preconditions
                 :disjunctive-preconditions :existential-preconditions :equality)
  (:types item)
  (:predicates
    (movable ?x - item) (container ?x - item) (surface ?x - item) (openable ?x - item)
    (switchable ?x - item) (heater ?x - item) (brewer ?x - item) (faucet ?x - item)
    (basin ?x - item) (knife ?x - item) (cuttable ?x - item) (fillable ?x - item)
    (runs_closed ?x - item) (infusion ?x - item) (near ?x - item)
    (inside ?x - item ?c - item) (ontop ?x - item ?s - item)
    (holding ?x - item) (handempty) (found ?x - item)
    (opened ?x - item) (switchedon ?x - item)
    (heated ?x - item) (boiled ?x - item) (sliced ?x - item) (brewed ?x - item)
    (filled ?x - item) (nested ?x - item ?c - item))
  ; (nested ?x ?c): ?x is in something that is in ?c (two or more levels down), set by the
  ; problem. "(shut_in ?x)" below is not a predicate: domain/pddl.py expands it to "in a
  ; closed container, directly or nested" (the validator's "open the cupboard first"); the
  ; PDDL reader in use has no derived predicates.

  (:action find
    :parameters (?x - item)
    :precondition (and)
    :effect (and (found ?x) (near ?x)
                 (forall (?c - item) (when (or (inside ?x ?c) (ontop ?x ?c)) (found ?c)))
                 (forall (?y - item) (when (not (= ?y ?x)) (not (near ?y))))
                 (forall (?y - item)
                   (when (and (faucet ?x) (switchedon ?x) (holding ?y) (fillable ?y))
                         (filled ?y)))))

  (:action walktowards
    :parameters (?x - item)
    :precondition (and)
    :effect (and (found ?x) (near ?x)
                 (forall (?c - item) (when (or (inside ?x ?c) (ontop ?x ?c)) (found ?c)))
                 (forall (?y - item) (when (not (= ?y ?x)) (not (near ?y))))
                 (forall (?y - item)
                   (when (and (faucet ?x) (switchedon ?x) (holding ?y) (fillable ?y))
                         (filled ?y)))))

  (:action grab
    :parameters (?x - item)
    :precondition (and (handempty) (movable ?x) (found ?x) (not (shut_in ?x)))
    :effect (and (holding ?x) (not (handempty))
                 (forall (?c - item)
                   (and (not (inside ?x ?c)) (not (ontop ?x ?c)) (not (nested ?x ?c))))))

  (:action putin
    :parameters (?x - item ?c - item)
    :precondition (and (holding ?x) (container ?c) (found ?c) (not (= ?x ?c))
                       (or (not (openable ?c)) (opened ?c)) (not (shut_in ?c)))
    :effect (and (inside ?x ?c) (handempty) (not (holding ?x)) (found ?x)
                 (forall (?f - item)
                   (when (and (faucet ?f) (switchedon ?f) (basin ?c) (fillable ?x)) (filled ?x)))))

  (:action puton
    :parameters (?x - item ?s - item)
    :precondition (and (holding ?x) (or (surface ?s) (container ?s)) (found ?s) (not (= ?x ?s))
                       (not (shut_in ?s)))
    :effect (and (ontop ?x ?s) (handempty) (not (holding ?x)) (found ?x)
                 (forall (?f - item)
                   (when (and (faucet ?f) (switchedon ?f) (basin ?s) (fillable ?x)) (filled ?x)))))

  (:action open
    :parameters (?x - item)
    :precondition (and (openable ?x) (not (opened ?x)) (found ?x) (not (shut_in ?x)))
    :effect (opened ?x))

  (:action close
    :parameters (?x - item)
    :precondition (and (openable ?x) (opened ?x) (found ?x) (not (shut_in ?x)))
    :effect (not (opened ?x)))

  (:action switchon
    :parameters (?x - item)
    :precondition (and (switchable ?x) (not (switchedon ?x)) (found ?x) (not (shut_in ?x))
                       (or (not (runs_closed ?x)) (not (opened ?x))))
    :effect (and (switchedon ?x)
                 (forall (?y - item ?b - item)
                   (when (and (faucet ?x) (basin ?b) (or (inside ?y ?b) (ontop ?y ?b)) (fillable ?y))
                         (filled ?y)))
                 (forall (?y - item)
                   (when (and (faucet ?x) (holding ?y) (fillable ?y)) (filled ?y)))))

  (:action switchoff
    :parameters (?x - item)
    :precondition (and (switchable ?x) (switchedon ?x) (found ?x) (not (shut_in ?x)))
    :effect (not (switchedon ?x)))

  (:action cut
    :parameters (?x - item ?k - item)
    :precondition (and (cuttable ?x) (knife ?k) (holding ?k) (found ?x))
    :effect (sliced ?x))

  ; pouring: tilt the held vessel over the one the robot is at (the scene's tilt has one argument)
  (:action tilt
    :parameters (?x - item ?c - item)
    :precondition (and (holding ?x) (filled ?x) (near ?c) (fillable ?c) (not (holding ?c))
                       (not (shut_in ?c)))
    :effect (and (filled ?c)
                 (when (or (heated ?x) (boiled ?x)) (heated ?c))
                 (forall (?i - item)
                   (when (and (boiled ?x) (infusion ?i) (or (inside ?i ?c) (ontop ?i ?c)))
                         (and (brewed ?c) (brewed ?i))))))

  (:action wait
    :parameters ()
    :precondition (and)
    :effect (and
      (forall (?h - item ?x - item)
        (when (and (heater ?h) (switchedon ?h) (or (ontop ?x ?h) (inside ?x ?h)))
              (heated ?x)))
      (forall (?h - item ?p - item ?x - item)
        (when (and (heater ?h) (switchedon ?h) (ontop ?p ?h) (inside ?x ?p)) (heated ?x)))
      (forall (?h - item ?p - item ?x - item)
        (when (and (heater ?h) (switchedon ?h) (ontop ?p ?h) (inside ?x ?p) (filled ?p))
              (boiled ?x)))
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
