;; The RAMCIP medication-intake problem, as the executive writes it when the schedule's
;; dose time comes (seed 001 §5, Figure 13).  Whether the person is found, what they
;; answer, whether they accept the request and whether the intake is seen are unknown
;; until sensed.  The pill box starts on its storage place; the robot at its parking
;; position.
(define (problem ramcip_medication_intake_evening)
  (:domain ramcip_medication_intake)
  (:objects shelf table parking - place)
  (:init
    (scenario_triggered)
    (robot_at parking)
    (is_storage shelf)
    (is_table table)
    (is_parking parking)
    (box_at shelf)
    (unknown (person_is_found))
    (unknown (person_is_not_found))
    (oneof (person_is_found) (person_is_not_found))
    (unknown (person_says_taken))
    (unknown (person_says_not_taken))
    (oneof (person_says_taken) (person_says_not_taken))
    (unknown (person_accepts))
    (unknown (person_dismisses))
    (oneof (person_accepts) (person_dismisses))
    (unknown (intake_detected))
    (unknown (intake_not_detected))
    (oneof (intake_detected) (intake_not_detected)))
  (:goal (monitoring)))
