"""carebook.skills — the robot's skills: navigation, manipulation, grasping,
perception and communication (seed 001 §4; seed 000 "Skill Layer")."""
