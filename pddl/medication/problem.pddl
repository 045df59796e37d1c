;; The medication reminder problem, as the executive generates it when motion is
;; detected near the medication spot (seed 000, Figure 3).  Whether the person can be
;; found and whether the medication sensor is triggered are unknown until sensed.
(define (problem task_conditional_medical)
  (:domain shr_contingent)
  (:objects
    door kitchen bedroom home - landmark
    medicine_robot_msg - message
    medicine_phone_msg person_not_found_phone_msg - phonemessage
    mediciness - sensor)
  (:init
    (robot_at home)
    (is_home home)
    (message_at medicine_robot_msg kitchen)
    (phonemessage_about_sensor medicine_phone_msg mediciness)
    (phonemessage_about_person person_not_found_phone_msg)
    (sensor_after_notified mediciness medicine_robot_msg)
    (is_safe_when_on mediciness)
    (unknown (person_is_approached))
    (unknown (person_is_not_approached))
    (oneof (person_is_approached) (person_is_not_approached))
    (unknown (is_on mediciness))
    (unknown (is_off mediciness))
    (oneof (is_on mediciness) (is_off mediciness))
    (is_not_safe))
  (:goal (is_safe)))
