# RAMCIP's medication-intake scenario for the plan-tree decider (seed 001 §5, Figure 13),
# bound to the SAME task calls as the POMDP decider's mapping (assets/pomdp/tasks.yaml):
# every action below runs the task, with the arguments, of one Table-1 action, so both
# deciders drive identical calls on identical seeded episodes (carebook trial ramcip
# --compare).  Read by carebook.executive.protocol; the messages and the contact are
# those of assets/pomdp/episode.yaml, whose place symbols (shelf, table, parking) bind
# to the home's furniture when the episode runs on the robot.
protocol: ramcip
domain: domain.pddl
problem: problem.pddl
# The schedule's dose time starts the scenario, as for the POMDP.
trigger:
  - {schedule: medication}
messages:
  medication_reminder: {text: "It is time for your medication. Have you taken it yet?",
                        topic: medication}
  take_medication: {text: "I brought your pill box to the table. Please take your medication now.",
                    topic: medication}
contacts:
  relative: {number: "+1-555-0102"}
call_message: "The care robot: the medication of this evening has not been taken."
# Which task each action runs (the Table-1 action in the comment).  A sensing pair is
# one task whose outcome picks the branch; a plain action whose task reports several
# steps names its success outcome with `true_if` (another outcome is unexpected: the
# decider re-plans, which runs the skill again).
actions:
  look_for_person_found: {task: look_for_person}                          # Perc1
  look_for_person_not_found: {task: look_for_person}
  approach_person: {task: approach_person}                                # Act1
  remind_answer_taken: {task: remind_medication, args: [medication_reminder]}  # Com1
  remind_answer_not_taken: {task: remind_medication, args: [medication_reminder]}
  park_at_storage: {task: fetch_pill_box, args: [navigate, "?p"]}          # Act2
  detect_pill_box: {task: fetch_pill_box, args: [detect, "?p"], true_if: pill_box_detected}  # Perc2
  grasp_pill_box: {task: fetch_pill_box, args: [grasp, "?p"], true_if: pill_box_grasped}     # Act3
  carry_to_table: {task: bring_pill_box, args: [navigate, "?t"]}           # Act4
  put_on_table: {task: bring_pill_box, args: [release, "?t"], true_if: pill_box_released}   # Act5
  request_accepted: {task: request_medication, args: [take_medication]}   # Com2
  request_dismissed: {task: request_medication, args: [take_medication]}
  watch_intake_detected: {task: monitor_intake}                           # Perc3
  watch_intake_not_detected: {task: monitor_intake}
  call_relative_intake_not_seen: {task: call, args: [relative, "-"]}      # Dial1
  call_relative_request_dismissed: {task: call, args: [relative, "-"]}
  call_relative_person_not_found: {task: call, args: [relative, "-"]}
  pick_up_after_intake: {task: return_pill_box, args: [grasp, "?t"]}      # Act6
  pick_up_after_call: {task: return_pill_box, args: [grasp, "?t"]}
  put_back: {task: return_pill_box, args: [release, "?p"], true_if: pill_box_released}      # Act7
  back_to_monitoring_already_taken: {task: monitor, args: ["?d"]}         # Monitor
  back_to_monitoring: {task: monitor, args: ["?d"]}
  back_to_monitoring_person_not_found: {task: monitor, args: ["?d"]}
# The verdict, read from what the plan has made known when it reaches the goal: the
# first fact true in every world still possible decides (seed 001 §6 scores whether the
# robot knows if the dose was taken); none of them: the robot does not know.
verdict:
  medication_taken: [person_says_taken, intake_detected]
  medication_not_taken: [intake_not_detected, person_dismisses]
# The evening the command line runs by default (assets/pomdp/episode.yaml's).
episode: {start: "19:55", hours: 2, script: forgets_medication_2000}
