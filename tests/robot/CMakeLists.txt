tfservo_add_test(test_kinematics.cpp LIBS tfservo::robot)
tfservo_add_test(test_stepping.cpp LIBS tfservo::robot)
tfservo_add_test(test_options.cpp LIBS tfservo::robot_config)
# What the modules above robot ask of a robot's kind (RobotOptions' questions).
tfservo_add_test(test_questions.cpp LIBS tfservo::robot_config)
if(VISP_FOUND)
  tfservo_add_test(test_visp_afma6.cpp LIBS tfservo::robot ${VISP_LIBRARIES} LABELS visp)
  tfservo_add_test(test_visp_viper850.cpp LIBS tfservo::robot ${VISP_LIBRARIES} LABELS visp)
endif()
# Its own binary: it replaces the global operator new to count allocations.
tfservo_add_test(test_allocations.cpp LIBS tfservo::robot)
# The URDF arms: the loader against urdfdom's own model, the bad inputs of
# tests/data/bad-urdf/; the Simbody model against KDL (built here from
# urdfdom's model, independently of the loader).
# TinyXML, urdfdom's own parser, is the reference of the nesting check.
tfservo_add_test(test_urdf_chain.cpp LIBS tfservo::robot urdfdom::urdfdom_model tinyxml)
tfservo_add_test(test_urdf_kdl.cpp LIBS tfservo::robot urdfdom::urdfdom_model ${orocos_kdl_LIBRARIES})
# servo = dynamic for the arms, against KDL's rigid-body dynamics.
tfservo_add_test(test_arm_dynamics.cpp LIBS tfservo::robot urdfdom::urdfdom_model ${orocos_kdl_LIBRARIES})
