# RAMCIP's task planner (seed 001 §5.2, Figure 13): each POMDP action of Table 1 runs one
# task of carebook's task layer; the task's Outcome symbol comes back as the action's
# observation w1 or w2.  Where a task of the task layer covers several Table-1 actions
# (fetch_pill_box = navigate to the shelf, detect, grasp) its first argument names the
# step.  Any task may also return `internal_error` (its ROS-style diagnostics reported
# a fault): that is observed as the action's w2, and the diagnostics are kept in the
# decision log for SysRes (Table 1, S{H-0}).
#
# Every task named here must be registered in carebook.tasks (carebook/tasks/ramcip.py holds
# the RAMCIP ones); the episode refuses a mapping that names an unregistered task.
#
# action: {task: NAME, args: [...], w1: SYMBOL, w2: SYMBOL}
Perc1: {task: look_for_person, args: [], w1: person_is_found, w2: person_is_not_found}
Act1: {task: approach_person, args: [], w1: person_is_approached, w2: person_is_not_approached}
Com1: {task: remind_medication, args: [medication_reminder], w1: person_says_taken, w2: person_says_not_taken}
Act2: {task: fetch_pill_box, args: [navigate, shelf], w1: parked_at_shelf, w2: not_parked_at_shelf}
Perc2: {task: fetch_pill_box, args: [detect, shelf], w1: pill_box_detected, w2: pill_box_not_detected}
Act3: {task: fetch_pill_box, args: [grasp, shelf], w1: pill_box_grasped, w2: pill_box_not_grasped}
Act4: {task: bring_pill_box, args: [navigate, table], w1: parked_at_table, w2: not_parked_at_table}
Act5: {task: bring_pill_box, args: [release, table], w1: pill_box_released, w2: pill_box_not_released}
Com2: {task: request_medication, args: [take_medication], w1: person_accepts, w2: person_dismisses}
Perc3: {task: monitor_intake, args: [], w1: intake_detected, w2: intake_not_detected}
Dial1: {task: call, args: [relative, "-"], w1: called, w2: call_failed}
Act6: {task: return_pill_box, args: [grasp, table], w1: pill_box_grasped, w2: pill_box_not_grasped}
Act7: {task: return_pill_box, args: [release, shelf], w1: pill_box_released, w2: pill_box_not_released}
Monitor: {task: monitor, args: [parking], w1: nothing_triggered, w2: medication_scenario_triggered}
SysRes: {task: reset_task, args: [], w1: task_reinitialised, w2: task_not_reinitialised}
