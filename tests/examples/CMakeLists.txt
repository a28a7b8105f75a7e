# The examples, each a project of its own, configured, built and run against
# this build tree's CMake package (build/cmake), as a user builds them
# against the installed one (the packaging test does that).
set(example_options -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
  -Dtfservo_DIR=${TFSERVO_CMAKE_BUILD_DIR} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER})
if(CMAKE_CXX_COMPILER_LAUNCHER)
  list(APPEND example_options -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER})
endif()
set(own-robot_args "")
set(run-experiment_args ${PROJECT_SOURCE_DIR}/ini/paper/table1_thresholds.ini
  ${CMAKE_CURRENT_BINARY_DIR}/run-experiment-out)
foreach(example IN ITEMS own-robot run-experiment)
  add_test(NAME example_${example}
    COMMAND ${CMAKE_CTEST_COMMAND}
      --build-and-test ${PROJECT_SOURCE_DIR}/examples/${example} ${CMAKE_CURRENT_BINARY_DIR}/${example}
      --build-generator ${CMAKE_GENERATOR}
      --build-options ${example_options}
      --test-command ${CMAKE_CURRENT_BINARY_DIR}/${example}/${example} ${${example}_args})
  set_tests_properties(example_${example} PROPERTIES LABELS examples TIMEOUT 900)
endforeach()
