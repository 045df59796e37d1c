;; Preventing wandering at night -- the baseline contingent domain.
;; After seed 000, "Care-protocols" and Figure 7a: the door opened at night -> ask the
;; person not to go out -> check the door sensor -> closed: safe; open -> show the
;; caregiver's pre-recorded video -> check the door -> closed: safe; open -> call the
;; caregiver and emergency personnel.
;; The door is read twice, each time after an intervention; each reading is its own
;; sensor object (door_after_request, door_after_video) with its own unknown state, the
;; standard way to let a deterministic contingent dialect re-sense a changing fact.
;; A door contact sensor is "on" when the door is open.
(define (domain shr_contingent_wandering)
  (:requirements :strips :typing :conditional-effects :universal-preconditions)
  (:types landmark message video phonemessage contact sensor)
  (:predicates
    (robot_at ?l - landmark)
    (door_opened_at_night)
    (sensor_after_notified ?ss - sensor ?msg - message)
    (sensor_after_video ?ss - sensor ?v - video)
    (video_when_on ?v - video ?ss - sensor)
    (available_to_check_s ?ss - sensor)
    (is_on ?ss - sensor)
    (is_off ?ss - sensor)
    (is_safe_when_off ?ss - sensor)
    (phonemessage_about_sensor ?pmsg - phonemessage ?ss - sensor)
    (is_caregiver ?c - contact)
    (is_emergency ?c - contact)
    (notified ?msg - message)
    (video_shown ?v - video)
    (called ?c - contact ?pmsg - phonemessage)
    (is_safe)
    (is_not_safe))

  ;; ask the person not to go out at night
  (:action notify
    :parameters (?msg - message)
    :precondition (door_opened_at_night)
    :effect (and
      (forall (?ss - sensor)
        (when (sensor_after_notified ?ss ?msg) (available_to_check_s ?ss)))
      (notified ?msg)))

  ;; check if sensor ss is on (the door is open)
  (:action check_sensor_on
    :parameters (?ss - sensor)
    :precondition (available_to_check_s ?ss)
    :observe (is_on ?ss))

  ;; check if sensor ss is off (the door is closed)
  (:action check_sensor_off
    :parameters (?ss - sensor)
    :precondition (available_to_check_s ?ss)
    :observe (is_off ?ss))

  ;; the door is closed again: the person is safe
  (:action confirm_safe
    :parameters (?ss - sensor)
    :precondition (and (is_off ?ss) (is_safe_when_off ?ss))
    :effect (and (is_safe) (not (is_not_safe))))

  ;; the request did not work: show the caregiver's pre-recorded video
  (:action show_video
    :parameters (?v - video ?ss - sensor)
    :precondition (and (is_on ?ss) (video_when_on ?v ?ss))
    :effect (and
      (forall (?s2 - sensor)
        (when (sensor_after_video ?s2 ?v) (available_to_check_s ?s2)))
      (video_shown ?v)))

  ;; the video did not work either: call the caregiver ...
  (:action call_caregiver
    :parameters (?c - contact ?pmsg - phonemessage ?ss - sensor)
    :precondition (and (is_on ?ss) (phonemessage_about_sensor ?pmsg ?ss) (is_caregiver ?c))
    :effect (called ?c ?pmsg))

  ;; ... and emergency personnel
  (:action call_emergency
    :parameters (?e - contact ?c - contact ?pmsg - phonemessage)
    :precondition (and (is_emergency ?e) (called ?c ?pmsg) (is_caregiver ?c))
    :effect (and (called ?e ?pmsg) (is_safe) (not (is_not_safe))))
)
