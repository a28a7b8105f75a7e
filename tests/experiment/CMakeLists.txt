# One run (modules/experiment): the paper's experiments end to end through
# the library, the strategies after the paper in closed loop, summary.json,
# the stop rule, the key tables of docs/experiments.md, the loop's
# feature extraction (rendered images + detectors against exact projection),
# and the programs it starts (argument vectors) with the figures' text.
tfservo_add_test(test_paper_experiments.cpp LIBS tfservo::experiment)
tfservo_add_test(test_program.cpp LIBS tfservo::experiment)
tfservo_add_test(test_strategies.cpp LIBS tfservo::experiment)
tfservo_add_test(test_summary.cpp LIBS tfservo::experiment nlohmann_json::nlohmann_json)
tfservo_add_test(test_docs.cpp LIBS tfservo::experiment)
tfservo_add_test(test_stop_rule.cpp LIBS tfservo::experiment)
tfservo_add_test(test_feature_accuracy.cpp LIBS tfservo::experiment)
tfservo_add_test(test_feature_tracking.cpp LIBS tfservo::experiment)
# The shipped arms in closed loop, one run against KDL's kinematics.
tfservo_add_test(test_arms.cpp LIBS tfservo::experiment urdfdom::urdfdom_model ${orocos_kdl_LIBRARIES})
# The examples of CONTRIBUTING.md's recipes, run as they say: "Add a robot"'s
# toy arm (tests/data/urdf/toy_arm.urdf) in closed loop, against urdfdom's
# limits and KDL's camera pose.
tfservo_add_test(test_recipes.cpp LIBS tfservo::experiment urdfdom::urdfdom_model ${orocos_kdl_LIBRARIES})
tfservo_add_test(test_perturbations.cpp LIBS tfservo::experiment)
# The joint-space keys of [controller] on the gantry and the arms.
tfservo_add_test(test_joint_keys.cpp LIBS tfservo::experiment)
# Every key of the schemas against the runs: it acts where KeyConditions says,
# nowhere else (a key set where it has no effect is warned of).
tfservo_add_test(test_key_effects.cpp LIBS tfservo::experiment nlohmann_json::nlohmann_json LABELS keys)
# One writer per output folder, within a process and across a fork.
tfservo_add_test(test_output_lock.cpp LIBS tfservo::experiment)
# The closed loop's parts alone (plant, feature source, task, accumulator,
# clock), and its seams each with a part of CONTRIBUTING.md's recipes.
tfservo_add_test(test_loop_parts.cpp LIBS tfservo::experiment)
