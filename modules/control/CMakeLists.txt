# The controller math (features, interaction matrices, cost functions, the
# task-function control law, the target-motion Kalman filter): Eigen and the
# core vocabulary only, so it can be tested and benchmarked alone.
add_library(tfservo_control
  src/features.cpp
  src/secondary.cpp
  src/TargetMotionKalman.cpp
  src/TaskFunctionController.cpp)
add_library(tfservo::control ALIAS tfservo_control)
target_include_directories(tfservo_control PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(tfservo_control
  PUBLIC tfservo::core Eigen3::Eigen
  PRIVATE tfservo_warnings)

# The [controller] and [kalman] INI sections, kept apart so that the math
# above never depends on MRPT.
add_library(tfservo_control_config
  src/ControllerOptions.cpp)
add_library(tfservo::control_config ALIAS tfservo_control_config)
target_link_libraries(tfservo_control_config
  PUBLIC tfservo::control tfservo::config mrpt::config
  PRIVATE tfservo_warnings)
