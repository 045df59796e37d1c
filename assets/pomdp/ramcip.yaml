# RAMCIP's medication-intake POMDP (seed 001 §5.1, Figure 12, Table 1).
#
# Every probability and reward says where it comes from:
#   * "seed §6 / Table 3: k of 84" — the error counts of the 84 evaluated runs;
#   * "carebook ..." — a figure of this repository (a behaviour profile, a benchmark);
#   * "carebook bench manipulation|perception ...: k of n" — a skill success rate measured
#     by that command, as (k+1)/(n+2) (Laplace's rule: a run of successes is not a 1.0);
#   * "to calibrate from carebook bench ..." — a rate still to be taken from that
#     benchmark (or one it does not measure yet, person detection): a placeholder;
#   * "ours" — a modelling choice the seed leaves open, with the reason.
#
# The state is (stage, medication, fault).  A stage is one row of Table 1 (the state at
# which that row's action is taken), with its level of robot alert (LoRA, §5.1).
# medication is the hidden variable the verdict is about; fault is the internal error
# of Table 1's S{H-0} (any stage with fault is at level High).

discount:
  value: 0.95
  source: "ours: the run has ~15 steps; 0.95 keeps the final reward worth ~half at the end"

stages:   # fixed order; L0 first (absorbing: back to monitoring, the scenario is over)
  L0: {level: low, means: "robot at its parking position, monitoring"}
  L1: {level: low, means: "medication time: the robot must find the person"}
  H1: {level: high, means: "person located: approach the person"}
  M1: {level: medium, means: "robot with the person: remind about the medication"}
  H2: {level: high, means: "reminded: go to the shelf (or stop if already taken)"}
  L2: {level: low, means: "parked at the shelf: detect the pill box"}
  H3: {level: high, means: "pill box seen: grasp it from the shelf"}
  H4: {level: high, means: "holding the pill box: navigate to the table"}
  H5: {level: high, means: "at the table: release the pill box"}
  M2: {level: medium, means: "pill box on the table: ask the person to take the medication"}
  L3: {level: low, means: "asked: recognise the intake activity"}
  M3: {level: medium, means: "intake watched: inform a relative if it was not taken"}
  H6: {level: high, means: "grasp the pill box from the table"}
  H7: {level: high, means: "holding the pill box: put it back on the shelf"}

medication:   # the hidden variable (fixed order)
  - not_taken      # the due dose has not been taken
  - taken_before   # taken on time, before the robot came
  - taken_now      # taken during this session, after the robot asked

profiles:   # the person (carebook/home/behaviour.py BehaviourProfile)
  source: "carebook.home.behaviour profiles: taken_before = 1 - forget_medication, follows_request = follow_reminder"
  default: middle
  early: {taken_before: 0.85, follows_request: 0.95}
  middle: {taken_before: 0.60, follows_request: 0.75}
  late: {taken_before: 0.25, follows_request: 0.45}

# Table 1's actions, in its groups.  `moves` maps the stage where the action applies to
# the stage it leads to on success; anywhere else the action changes nothing.
# `success` is P(the stage moves | applicable, no fault); `fault` is P(an internal
# error, S{H-0}); `report_success` is P(w1 | the action's target stage reached) and
# `false_success` is P(w1 | not reached).  A faulty robot always reports w2.
actions:
  Perc1:
    group: Perc
    does: "Robot looks for the user"
    moves: {L1: H1}
    w1: "Robot successfully detected the user"
    w2: "Robot failed to detect the user"
    success: {value: 0.90, source: "to calibrate from carebook bench perception (person detection)"}
    fault: {value: 0.005, source: "ours: a perception node crash, rarer than the arm's time-outs"}
    report_success: {value: 0.98, source: "ours: a detection the robot does not report"}
    false_success: {value: 0.02, source: "ours: a person detected where there is none"}
  Act1:
    group: Act
    does: "Robot navigates close to the user"
    moves: {H1: M1}
    w1: "Robot successfully navigated towards the user"
    w2: "Robot failed to navigate successfully"
    success: {value: 0.955, source: "carebook bench navigation --pairs 20 --insertions 1 --seed 0: 20 of 20 seeded start/goal drives in the default home succeeded with the seed's ±5 cm / ±2° localisation error injected (and 20 of 20 without it, 40 of 40 in the apartment); pose-to-pose drives, not the two-step parking; (k+1)/(n+2) = 21/22"}
    fault: {value: 0.005, source: "ours: a navigation node crash"}
    report_success: {value: 0.98, source: "ours"}
    false_success: {value: 0.048, source: "seed §6 / Table 3: 4 of 84 runs parked with the wrong orientation (localization)"}
  Com1:
    group: Com
    does: "Robot reminds the user about the medication"
    moves: {M1: H2}
    w1: "User has already taken the medication"
    w2: "User has not taken the medication"
    success: {value: 1.0, source: "ours: the reminder is always given (the handheld device)"}
    fault: {value: 0.0, source: "ours: the communication planner runs on the handheld device"}
    says_taken: {value: 0.964, source: "seed §6 / Table 3: 3 of 84 runs misheard the answer (communication), 1 - 3/84"}
    says_taken_if_not: {value: 0.036, source: "seed §6 / Table 3: 3 of 84 communication errors, the robot took 'not yet' for 'taken'"}
  Act2:
    group: Act
    does: "Robot navigates to the shelf"
    moves: {H2: L2}
    w1: "Robot navigated and parked successfully wrt the shelf"
    w2: "Robot failed to navigate and park wrt the shelf"
    success: {value: 0.955, source: "carebook bench navigation --pairs 20 --insertions 1 --seed 0: 20 of 20 seeded start/goal drives in the default home succeeded with the seed's ±5 cm / ±2° localisation error injected (and 20 of 20 without it, 40 of 40 in the apartment); pose-to-pose drives, not the two-step parking; (k+1)/(n+2) = 21/22"}
    fault: {value: 0.005, source: "ours: a navigation node crash"}
    report_success: {value: 0.98, source: "ours"}
    false_success: {value: 0.048, source: "seed §6 / Table 3: 4 of 84 runs parked with the wrong orientation (localization)"}
  Perc2:
    group: Perc
    does: "Robot detects the pill box"
    moves: {L2: H3}
    w1: "Robot detected the pill box and inferred a grasp pose"
    w2: "Robot failed to detect the pill box or has not found a graspable pose"
    success: {value: 0.955, source: "carebook bench perception --scenes 20 --sequences 0 --seed 0: the pill box found in 20 of 20 noisy RGB-D scenes; (k+1)/(n+2) = 21/22 keeps room for a miss"}
    fault: {value: 0.005, source: "ours: a perception node crash"}
    report_success: {value: 0.98, source: "ours"}
    false_success: {value: 0.024, source: "seed §6 / Table 3: 2 of 84 runs inferred a wrong pose of a correctly detected pill box (planning)"}
  Act3:
    group: Act
    does: "Robot grasps the pill box"
    moves: {H3: H4}
    w1: "Robot grasped the pill box successfully"
    w2: "Robot failed to grasp the pill box successfully"
    success: {value: 0.90, source: "to calibrate from carebook bench manipulation (shelf grasp): --trials 10 --seed 0 measured 10 of 10 table grasps held (8 of 10 from the high shelf), Laplace 11/12 = 0.917, not adopted yet: with it PBVI at its default options leaves a Bellman residual of 1.39 on its belief set (tests/test_pomdp_solvers.py)"}
    fault: {value: 0.006, source: "seed §6 / Table 3: 2 of 84 arm-trajectory time-outs over the 4 arm actions of a run, 2/84/4"}
    report_success: {value: 0.98, source: "ours"}
    false_success: {value: 0.012, source: "seed §6: 1 of 84 runs a weak grasp slipped after the grasp was reported"}
  Act4:
    group: Act
    does: "Robot navigates towards the table"
    moves: {H4: H5}
    w1: "Robot navigated towards the table successfully"
    w2: "Robot failed to navigate towards the table successfully"
    success: {value: 0.955, source: "carebook bench navigation --pairs 20 --insertions 1 --seed 0: 20 of 20 seeded start/goal drives in the default home succeeded with the seed's ±5 cm / ±2° localisation error injected (and 20 of 20 without it, 40 of 40 in the apartment); pose-to-pose drives, not the two-step parking; (k+1)/(n+2) = 21/22"}
    fault: {value: 0.005, source: "ours: a navigation node crash"}
    report_success: {value: 0.98, source: "ours"}
    false_success: {value: 0.02, source: "ours"}
  Act5:
    group: Act
    does: "Robot releases the pill box to the table"
    moves: {H5: M2}
    w1: "Robot released the pill box to the table correctly"
    w2: "Robot failed to release the pill box to the table"
    success: {value: 0.95, source: "to calibrate from carebook bench manipulation (release on a table)"}
    fault: {value: 0.006, source: "seed §6 / Table 3: 2/84/4 arm-trajectory time-outs"}
    report_success: {value: 0.98, source: "ours"}
    false_success: {value: 0.02, source: "ours"}
  Com2:
    group: Com
    does: "Robot requests from the user to take the medication"
    moves: {M2: L3}
    w1: "The user accepted to take the medication after robot notification"
    w2: "User notified that s/he will not need any further assistance and dismissed the robot"
    success: {value: 1.0, source: "ours: the request is always made"}
    fault: {value: 0.0, source: "ours: the communication planner runs on the handheld device"}
    accepts_if_taking: {value: 0.964, source: "seed §6 / Table 3: 1 - 3/84 communication errors"}
    accepts_if_not_taking: {value: 0.060, source: "seed §6 / Table 3: 3/84 communication + 2/84 'other' (accepted, then began another task)"}
    accepts_if_taken_before: {value: 0.036, source: "seed §6 / Table 3: 3/84 communication errors"}
  Perc3:
    group: Perc
    does: "Robot recognizes the medication adherence activity"
    moves: {L3: M3}
    w1: "Robot detected medication intake activity"
    w2: "Robot failed to detect the medication intake activity"
    success: {value: 1.0, source: "ours: watching always ends (the activity is seen or not)"}
    fault: {value: 0.005, source: "ours: a perception node crash"}
    detects_intake: {value: 0.964, source: "seed §6 / Table 3: 3 of 84 activity-recognition errors, 1 - 3/84"}
    detects_if_no_intake: {value: 0.036, source: "seed §6 / Table 3: 3 of 84 activity-recognition errors"}
  Dial1:
    group: Dial
    does: "Robot informs an external person through a communication channel"
    moves: {M3: H6}
    w1: "Robot established communication with a relative and reported the situation"
    w2: "Robot failed to establish external communication"
    success: {value: 0.90, source: "ours: the relative answers the call"}
    fault: {value: 0.0, source: "ours: the call runs on the handheld device"}
    report_success: {value: 1.0, source: "ours: the call's state is known"}
    false_success: {value: 0.0, source: "ours: the call's state is known"}
  Act6:
    group: Act
    does: "Robot grasps the pill box from the table"
    moves: {H6: H7, M3: H7}   # from M3: the robot does not call anyone
    w1: "Robot grasped the pill box from the table successfully"
    w2: "Robot failed to grasp the pill box from the table"
    success: {value: 0.90, source: "to calibrate from carebook bench manipulation (table grasp): --trials 10 --seed 0 measured 10 of 10 table grasps held (8 of 10 from the high shelf), Laplace 11/12 = 0.917, not adopted yet: with it PBVI at its default options leaves a Bellman residual of 1.39 on its belief set (tests/test_pomdp_solvers.py)"}
    fault: {value: 0.006, source: "seed §6 / Table 3: 2/84/4 arm-trajectory time-outs"}
    report_success: {value: 0.98, source: "ours"}
    false_success: {value: 0.02, source: "ours"}
  Act7:
    group: Act
    does: "Robot releases the pill box at the shelf"
    moves: {H7: L0}
    w1: "Robot released the pill box to the shelf successfully"
    w2: "Robot failed to release the pill box to the shelf"
    success: {value: 0.95, source: "to calibrate from carebook bench manipulation (release on the shelf)"}
    fault: {value: 0.006, source: "seed §6 / Table 3: 2/84/4 arm-trajectory time-outs"}
    report_success: {value: 0.98, source: "ours"}
    false_success: {value: 0.02, source: "ours"}
  Monitor:
    group: Monitor
    does: "Robot navigates to parking position and performs monitoring"
    moves: {}   # from any stage to L0: the scenario ends (see rewards)
    w1: "Robot monitors the user and nothing triggers the medication intake scenario"
    w2: "The medication intake scenario has been triggered"
  SysRes:
    group: SysRes
    does: "Task re-initialized due to internal error"
    moves: {}   # clears a fault (stage kept) or ends the scenario at L0
    w1: "Robot parses the ROS diagnostics and if possible re-initializes the task"
    w2: "Robot parses the ROS diagnostics and if not possible returns to S{L-0}"
    recovers: {value: 0.5, source: "ours: the seed's robot could not recover from its faults (§6), half of them are taken as recoverable"}

rewards:   # §5.1: + from a higher to a lower LoRA, - towards a higher one, uniform medium to medium
  level:   # a potential over the levels: R = level(s') - level(s), so no cycle of states pays
    low: {value: 0.0, source: "seed §5.1: the goal level"}
    medium: {value: -5.0, source: "ours: equal steps between the levels; medium to medium is 0, uniform (§5.1)"}
    high: {value: -10.0, source: "ours: equal steps between the levels"}
  step: {value: -1.0, source: "ours: every action costs the person's time"}
  out_of_place: {value: -4.0, source: "ours: an action where Table 1 does not take it (grasping with nothing to grasp, asking again) disturbs the person on top of its step"}
  resolved: {value: 50.0, source: "seed §6: a run is correct when the robot is back to monitoring, disengaged"}
  abandoned: {value: -30.0, source: "seed §6: a terminated scenario (the robot leaves it unresolved)"}
  missed_dose_unreported: {value: -60.0, source: "seed §2.1: establish communication with an external person when the medication was not taken"}
  needless_call: {value: -10.0, source: "ours: calling a relative when the dose was taken"}
