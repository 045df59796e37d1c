;; The wildcard template for a step without outcomes ("turn on the light", "call the
;; neighbour"): Fig. 9 (L)'s ACTION on OBJECT with its observation left out, so it needs
;; no AS / AF.  Placeholders as in template.pddl (ACTION, OBJECT, OTYPE), replaced
;; textually before parsing.
(define (domain shr_conditional_wildcard_step_ACTION_OBJECT)
  (:requirements :strips :typing)
  (:types OTYPE)
  (:predicates
    (ACTION_OBJECT_avail ?ob - OTYPE)
    (ACTION_OBJECT_done ?ob - OTYPE))

  ;; do ACTION on OBJECT
  (:action ACTION_OBJECT
    :parameters (?ob - OTYPE)
    :precondition (ACTION_OBJECT_avail ?ob)
    :effect (ACTION_OBJECT_done ?ob))
)
