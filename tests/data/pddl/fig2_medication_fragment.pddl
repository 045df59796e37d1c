; Seed 000, Figure 2 (the medication-reminder domain fragment), with the declarations it
; needs (requirements, types, predicates) added around it.  The predicates also cover the
; problem of Figure 3 (fig3_problem.pddl).  The actions are typed in as printed.
(define (domain shr_contingent)
 (:requirements :strips :typing)
 (:types
  landmark message phonemessage sensor
 )
 (:predicates
  (robot_at ?l - landmark)
  (is_home ?l - landmark)
  (message_at ?msg - message ?l - landmark)
  (phonemessage_about_sensor ?pmsg - phonemessage ?ss - sensor)
  (sensor_after_notified ?ss - sensor ?msg - message)
  (is_safe_when_on ?ss - sensor)
  (available_to_check_s ?ss - sensor)
  (is_on ?ss - sensor)
  (is_off ?ss - sensor)
  (notified ?msg - message)
  (person_is_approached)
  (person_is_not_approached)
  (is_safe)
  (is_not_safe)
 )

;; search and approach person success branch
(:action search_and_approach_person_success
 :observe (person_is_approached)
)

;; search and approach person fail branch
(:action search_and_approach_person_fail
 :observe (person_is_not_approached)
)

;; Notify message if person is approached
(:action notify
 :parameters (?msg - message)
 :precondition (person_is_approached)
 :effect (and
 (forall (?ss - sensor) (when
 (sensor_after_notified ?ss ?msg)
 (available_to_check_s ?ss)))
 (notified ?msg))
)

;; check if sensor ss is on
(:action check_sensor_on
 :parameters (?ss - sensor)
 :precondition (available_to_check_s ?ss)
 :observe (is_on ?ss)
)

;; check if sensor ss is off
(:action check_sensor_off
 :parameters (?ss - sensor)
 :precondition (available_to_check_s ?ss)
 :observe (is_off ?ss)
)
)
