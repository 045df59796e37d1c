;; RAMCIP's medication-intake scenario as a contingent care protocol -- the same
;; scenario the POMDP decider runs (seed 001 §5, Figure 13, Table 1), written for
;; seed 000's plan-tree decider so that both can be compared on identical episodes.
;; The schedule triggers it; the robot looks for the person (sensed: found or not),
;; approaches, reminds (sensed: the person says it was taken or not), fetches the pill
;; box from its storage place (park, detect, grasp), brings it to the table, asks the
;; person to take it (sensed: accepts or dismisses), watches for the intake (sensed:
;; seen or not), calls a relative when the dose was not taken, puts the box back and
;; returns to monitoring.  Goal: (monitoring).
;; What the POMDP treats as noisy observations is sensed here; what it treats as an
;; action that may fail (park, detect, grasp, release) is a plain action whose failure
;; the decider meets as an unexpected outcome and re-plans from (the dispatcher's
;; re-run of the skill).  Standard Contingent-FF dialect: sensing actions carry no
;; effects, no negative preconditions (paired facts instead).
(define (domain ramcip_medication_intake)
  (:requirements :strips :typing)
  (:types place)
  (:predicates
    (scenario_triggered)
    (robot_at ?p - place)
    (is_storage ?p - place)
    (is_table ?p - place)
    (is_parking ?p - place)
    (person_is_found)
    (person_is_not_found)
    (person_is_approached)
    (person_says_taken)
    (person_says_not_taken)
    (box_at ?p - place)
    (box_detected)
    (holding_box)
    (box_on_table)
    (person_accepts)
    (person_dismisses)
    (intake_detected)
    (intake_not_detected)
    (relative_called)
    (intake_resolved)
    (box_returned)
    (monitoring))

  ;; Perc1: look for the person, room by room
  (:action look_for_person_found
    :precondition (scenario_triggered)
    :observe (person_is_found))

  (:action look_for_person_not_found
    :precondition (scenario_triggered)
    :observe (person_is_not_found))

  ;; Act1: approach the person who was found
  (:action approach_person
    :precondition (person_is_found)
    :effect (person_is_approached))

  ;; Com1: remind; the person answers whether the dose was taken
  (:action remind_answer_taken
    :precondition (person_is_approached)
    :observe (person_says_taken))

  (:action remind_answer_not_taken
    :precondition (person_is_approached)
    :observe (person_says_not_taken))

  ;; Act2: park at the pill box's storage place (not taken yet: fetch it)
  (:action park_at_storage
    :parameters (?p - place)
    :precondition (and (person_says_not_taken) (is_storage ?p) (box_at ?p))
    :effect (robot_at ?p))

  ;; Perc2: detect the pill box from there
  (:action detect_pill_box
    :parameters (?p - place)
    :precondition (and (robot_at ?p) (is_storage ?p) (box_at ?p))
    :effect (box_detected))

  ;; Act3: grasp it
  (:action grasp_pill_box
    :parameters (?p - place)
    :precondition (and (box_detected) (robot_at ?p) (box_at ?p) (is_storage ?p))
    :effect (and (holding_box) (not (box_at ?p)) (not (box_detected))))

  ;; Act4: carry it to the table
  (:action carry_to_table
    :parameters (?t - place)
    :precondition (and (holding_box) (is_table ?t))
    :effect (robot_at ?t))

  ;; Act5: put it down at the table's clear spot
  (:action put_on_table
    :parameters (?t - place)
    :precondition (and (holding_box) (robot_at ?t) (is_table ?t))
    :effect (and (box_at ?t) (box_on_table) (not (holding_box))))

  ;; Com2: ask the person to take it now
  (:action request_accepted
    :precondition (box_on_table)
    :observe (person_accepts))

  (:action request_dismissed
    :precondition (box_on_table)
    :observe (person_dismisses))

  ;; Perc3: watch the table for the intake
  (:action watch_intake_detected
    :precondition (person_accepts)
    :observe (intake_detected))

  (:action watch_intake_not_detected
    :precondition (person_accepts)
    :observe (intake_not_detected))

  ;; Dial1: the dose was not taken, or the person cannot be found: call a relative
  (:action call_relative_intake_not_seen
    :precondition (intake_not_detected)
    :effect (and (relative_called) (intake_resolved)))

  (:action call_relative_request_dismissed
    :precondition (person_dismisses)
    :effect (and (relative_called) (intake_resolved)))

  (:action call_relative_person_not_found
    :precondition (person_is_not_found)
    :effect (relative_called))

  ;; Act6: pick the pill box up from the table again once the intake is resolved
  (:action pick_up_after_intake
    :parameters (?t - place)
    :precondition (and (intake_detected) (box_on_table) (box_at ?t) (is_table ?t))
    :effect (and (holding_box) (intake_resolved) (not (box_at ?t)) (not (box_on_table))))

  (:action pick_up_after_call
    :parameters (?t - place)
    :precondition (and (relative_called) (intake_resolved) (box_on_table) (box_at ?t)
                       (is_table ?t))
    :effect (and (holding_box) (not (box_at ?t)) (not (box_on_table))))

  ;; Act7: put it back at its storage place
  (:action put_back
    :parameters (?p - place)
    :precondition (and (holding_box) (intake_resolved) (is_storage ?p))
    :effect (and (box_at ?p) (box_returned) (not (holding_box))))

  ;; Monitor: back to the parking position, watching the home again
  (:action back_to_monitoring_already_taken
    :parameters (?d - place)
    :precondition (and (person_says_taken) (is_parking ?d))
    :effect (monitoring))

  (:action back_to_monitoring
    :parameters (?d - place)
    :precondition (and (box_returned) (is_parking ?d))
    :effect (monitoring))

  (:action back_to_monitoring_person_not_found
    :parameters (?d - place)
    :precondition (and (person_is_not_found) (relative_called) (is_parking ?d))
    :effect (monitoring))
)
