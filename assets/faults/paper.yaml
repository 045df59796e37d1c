# The `paper` fault model: RAMCIP's failures in seed 001 §6 (Table 3), per skill.
#
# Each kind strikes one task call (task, step = its first argument) with probability
# `rate` per call.  `target` is how many of the seed's 84 runs the kind ended (Table 3;
# planning's 4 are split as the text tells them: two arm-trajectory time-outs, one grasp
# aborted on a wrong pose, one pill box that slipped).
#
# How the rates were calibrated (carebook.trials.calibration.calibrate, reproduced by
# tests/test_trials_calibration.py): the POMDP decider runs fault-free seeded episodes
# of the pipeline *without* carebook's recovery; for each kind the share of episodes
# that reach a call it strikes is measured (`reach`: every run hears the reminder, only
# runs where the dose was not taken before fetch the pill box).  In the pipeline's order
# a kind ends an episode when it strikes and nothing earlier did, so
#     rate_k = (target_k / 84) / (reach_k * prod_{j before k} (1 - rate_j * reach_j)),
# which makes P(an episode fails by kind k) = target_k / 84 and P(correct) = 68/84.
# The formula ignores what a kind does to the path after it strikes (a misheard answer
# sends the robot to fetch a box it would not have fetched; the POMDP may watch twice),
# so `refine` then runs the calibrated model over 2,000 episodes and scales each rate by
# target / observed, twice.  The rates below: calibrate(paper, 2000, seed 0) then
# refine(passes=2), rounded -- except misheard_answer, which every run meets once, so the
# formula's rate (3/84) is exact; refining pushed it to 0.046 and 1,000 runs then showed
# 59 communication errors for the 36 of 3/84.
#
# `recovery` is carebook's strategy beyond the seed (issue 13, item 4), one of
# carebook.trials.recovery's, and the simulated seconds its diagnosis costs (ours: the
# seed gives no figure).  With recovery on, the skill's diagnostics catch the fault and
# the strategy re-runs the skill in the world, where the faults strike again at their
# rates: how often it works is measured, not written here.  `reports: internal_error`:
# a caught time-out leaves the arm's controller faulted until SysRes re-initialises it.
name: paper
about: "RAMCIP's failures of seed 001 §6, Table 3, calibrated to Table 2's 68 of 84"
targets: {localisation: 4, action_recognition: 3, planning: 4, communication: 3, other: 2}
faults:
  misheard_answer:
    skill: communication
    task: remind_medication
    step: medication_reminder
    category: communication
    effect: flip
    rate: 0.0357
    target: 3
    source: "seed §6: 3 of 84 runs the robot interpreted the answer erroneously (noise)"
    recovery: {strategy: confirmation_question, seconds: 15}
  wrong_parking_orientation:
    skill: navigation
    task: fetch_pill_box
    step: navigate
    category: localisation
    effect: terminate
    rate: 0.1178
    target: 4
    source: "seed §6: 4 of 84 runs parked with the wrong orientation; the pill box was not detected"
    recovery: {strategy: relocalise_and_repark, seconds: 40}
  grasp_pose_error:
    skill: grasping
    task: fetch_pill_box
    step: grasp
    category: planning
    effect: terminate
    rate: 0.0396
    target: 1
    source: "seed §6: an erroneous pill-box pose gave a grasp in collision; the grasp was aborted"
    recovery: {strategy: detect_again_and_regrasp, seconds: 30}
  arm_planning_timeout:
    skill: manipulation
    task: fetch_pill_box
    step: grasp
    category: planning
    effect: terminate
    rate: 0.0702
    target: 2
    source: "seed §6: 2 of 84 arm trajectories timed out in a tight workspace (inverse kinematics)"
    reports: internal_error
    recovery: {strategy: replan_from_another_parking_pose, seconds: 45}
  pill_box_slip:
    skill: grasping
    task: bring_pill_box
    step: navigate
    category: planning
    effect: terminate
    rate: 0.0267
    target: 1
    source: "seed §6: a weak grasp, the pill box slipped; no recovery from the floor was foreseen"
    recovery: {strategy: pick_up_again_from_the_floor, seconds: 60}
  unexpected_behaviour:
    skill: communication
    task: request_medication
    step: take_medication
    category: other
    effect: terminate
    rate: 0.0943
    target: 2
    source: "seed §6: 2 of 84 runs the person started another task and did not return"
    recovery: {strategy: replan_when_the_person_returns, seconds: 180}
  activity_misrecognised:
    skill: perception
    task: monitor_intake
    category: action_recognition
    effect: flip
    rate: 0.146
    target: 3
    source: "seed §6: 3 of 84 runs the intake activity was not recognised correctly (occlusion)"
    recovery: {strategy: observe_again, seconds: 60}
sensors:   # for the care-protocol trials on the home (seed 001 reports no hub faults: ours)
  dropout: {rate: 0.02, probability: 0.5}
  stuck: {rate: 0.01}
