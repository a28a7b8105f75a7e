tfservo_add_test(test_kinematics.cpp LIBS tfservo::robot)
tfservo_add_test(test_stepping.cpp LIBS tfservo::robot)
tfservo_add_test(test_options.cpp LIBS tfservo::robot_config)
if(VISP_FOUND)
  tfservo_add_test(test_visp_afma6.cpp LIBS tfservo::robot ${VISP_LIBRARIES} LABELS visp)
endif()
# Its own binary: it replaces the global operator new to count allocations.
tfservo_add_test(test_allocations.cpp LIBS tfservo::robot)
# The URDF loader against urdfdom's own model, and the bad inputs of
# tests/data/bad-urdf/.
tfservo_add_test(test_urdf_chain.cpp LIBS tfservo::robot urdfdom::urdfdom_model)
