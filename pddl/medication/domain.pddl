;; Medication reminder care protocol -- the baseline contingent domain.
;; After seed 000, "Care-protocols" and Figure 2 (fragment of the baseline domain):
;; search and approach the person (found / not found); not found -> call the caregiver;
;; found -> notify the reminder -> check the medication sensor -> taken: safe;
;; not taken -> call the caregiver.  Goal (is_safe), see Figures 3 and 6a.
;; Standard Contingent-FF dialect: sensing actions carry no effects, no negative
;; preconditions (paired facts such as is_on / is_off instead).
(define (domain shr_contingent)
  (:requirements :strips :typing :conditional-effects :universal-preconditions)
  (:types landmark message phonemessage sensor)
  (:predicates
    (robot_at ?l - landmark)
    (is_home ?l - landmark)
    (message_at ?msg - message ?l - landmark)
    (person_is_approached)
    (person_is_not_approached)
    (phonemessage_about_person ?pmsg - phonemessage)
    (phonemessage_about_sensor ?pmsg - phonemessage ?ss - sensor)
    (sensor_after_notified ?ss - sensor ?msg - message)
    (available_to_check_s ?ss - sensor)
    (is_on ?ss - sensor)
    (is_off ?ss - sensor)
    (is_safe_when_on ?ss - sensor)
    (notified ?msg - message)
    (called ?pmsg - phonemessage)
    (is_safe)
    (is_not_safe))

  ;; search and approach person success branch
  (:action search_and_approach_person_success
    :observe (person_is_approached))

  ;; search and approach person fail branch
  (:action search_and_approach_person_fail
    :observe (person_is_not_approached))

  ;; notify message if person is approached
  (:action notify
    :parameters (?msg - message)
    :precondition (person_is_approached)
    :effect (and
      (forall (?ss - sensor)
        (when (sensor_after_notified ?ss ?msg) (available_to_check_s ?ss)))
      (notified ?msg)))

  ;; check if sensor ss is on
  (:action check_sensor_on
    :parameters (?ss - sensor)
    :precondition (available_to_check_s ?ss)
    :observe (is_on ?ss))

  ;; check if sensor ss is off
  (:action check_sensor_off
    :parameters (?ss - sensor)
    :precondition (available_to_check_s ?ss)
    :observe (is_off ?ss))

  ;; the sensor shows what the reminder asked for: the person is safe
  (:action confirm_safe
    :parameters (?ss - sensor)
    :precondition (and (is_on ?ss) (is_safe_when_on ?ss))
    :effect (and (is_safe) (not (is_not_safe))))

  ;; the medication was not taken: call the caregiver about it
  (:action call_caregiver
    :parameters (?pmsg - phonemessage ?ss - sensor)
    :precondition (and (is_off ?ss) (phonemessage_about_sensor ?pmsg ?ss))
    :effect (and (called ?pmsg) (is_safe) (not (is_not_safe))))

  ;; the person could not be found: call the caregiver
  (:action call_caregiver_person_not_found
    :parameters (?pmsg - phonemessage)
    :precondition (and (person_is_not_approached) (phonemessage_about_person ?pmsg))
    :effect (and (called ?pmsg) (is_safe) (not (is_not_safe))))
)
