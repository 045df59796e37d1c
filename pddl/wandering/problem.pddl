;; The wandering problem, generated when the front door's contact sensor opens after
;; 21:00 (seed 000, "Care-protocols", Figure 7a).  Each door reading after an
;; intervention is unknown until sensed.
(define (problem task_conditional_wandering)
  (:domain shr_contingent_wandering)
  (:objects
    door kitchen bedroom home - landmark
    wandering_robot_msg - message
    caregiver_video - video
    wandering_phone_msg - phonemessage
    caregiver emergency - contact
    door_after_request door_after_video - sensor)
  (:init
    (robot_at home)
    (door_opened_at_night)
    (sensor_after_notified door_after_request wandering_robot_msg)
    (video_when_on caregiver_video door_after_request)
    (sensor_after_video door_after_video caregiver_video)
    (phonemessage_about_sensor wandering_phone_msg door_after_video)
    (is_caregiver caregiver)
    (is_emergency emergency)
    (is_safe_when_off door_after_request)
    (is_safe_when_off door_after_video)
    (unknown (is_on door_after_request))
    (unknown (is_off door_after_request))
    (oneof (is_on door_after_request) (is_off door_after_request))
    (unknown (is_on door_after_video))
    (unknown (is_off door_after_video))
    (oneof (is_on door_after_video) (is_off door_after_video))
    (is_not_safe))
  (:goal (is_safe)))
