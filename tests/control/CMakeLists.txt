# Unit tests of the control module, each against an independent reference
# (finite differences, closed forms, Eigen's own pseudo-inverse, ViSP).
tfservo_add_test(test_features.cpp LIBS tfservo::control)
tfservo_add_test(test_secondary.cpp LIBS tfservo::control)
# A cost of the user's own, the recipe's test-only example (user_costs.h).
tfservo_add_test(test_user_cost.cpp LIBS tfservo::control tfservo::robot)
# A velocity term and a limit policy of the user's own, the recipe's
# test-only examples (user_strategies.h).
tfservo_add_test(test_user_strategies.cpp LIBS tfservo::control tfservo::robot)
tfservo_add_test(test_controller.cpp LIBS tfservo::control tfservo::robot)
tfservo_add_test(test_kalman.cpp LIBS tfservo::control tfservo::robot)
# Own binary: it replaces the global operator new to count allocations.
tfservo_add_test(test_no_alloc.cpp LIBS tfservo::control tfservo::robot)
tfservo_add_test(test_options.cpp LIBS tfservo::control_config)
tfservo_add_test(test_sns.cpp LIBS tfservo::control)
tfservo_add_test(test_marey.cpp LIBS tfservo::control)
tfservo_add_test(test_moveit_servo.cpp LIBS tfservo::control)
tfservo_add_test(test_contract.cpp LIBS tfservo::control tfservo::robot)
tfservo_add_test(test_stages.cpp LIBS tfservo::control)

if(VISP_FOUND)
  foreach(file IN ITEMS test_visp_features.cpp test_visp_servo.cpp test_visp_strategies.cpp)
    tfservo_add_test(${file} LIBS tfservo::control tfservo::robot ${VISP_LIBRARIES} LABELS visp)
  endforeach()
  # Its cases written for the Python package's cross-check (controller_cases.h).
  target_link_libraries(test_control_visp_servo PRIVATE tfservo::control_config nlohmann_json::nlohmann_json)
endif()
