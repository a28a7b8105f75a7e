# Unit tests of the control module, each against an independent reference
# (finite differences, closed forms, Eigen's own pseudo-inverse, ViSP).
tfservo_add_test(test_control_features SOURCES test_features.cpp
  LIBS tfservo::control)
tfservo_add_test(test_control_secondary SOURCES test_secondary.cpp
  LIBS tfservo::control)
tfservo_add_test(test_control_controller SOURCES test_controller.cpp
  LIBS tfservo::control tfservo::robot)
tfservo_add_test(test_control_kalman SOURCES test_kalman.cpp
  LIBS tfservo::control tfservo::robot)
# Own binary: it replaces the global operator new to count allocations.
tfservo_add_test(test_control_no_alloc SOURCES test_no_alloc.cpp
  LIBS tfservo::control tfservo::robot)
tfservo_add_test(test_control_options SOURCES test_controller_options.cpp
  LIBS tfservo::control_config)
tfservo_add_test(test_control_sns SOURCES test_sns.cpp
  LIBS tfservo::control)

if(VISP_FOUND)
  tfservo_add_test(test_control_visp
    SOURCES test_visp_features.cpp test_visp_servo.cpp test_visp_strategies.cpp
    LIBS tfservo::control tfservo::robot ${VISP_LIBRARIES}
    LABELS visp)
endif()
