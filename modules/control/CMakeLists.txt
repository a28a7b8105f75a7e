# The controller math (features, interaction matrices, cost functions, the
# task-function control law, the target-motion Kalman filter): Eigen and the
# core vocabulary only, so it can be tested and benchmarked alone.
tfservo_add_module(control
  SOURCES src/features.cpp src/secondary.cpp src/TargetMotionKalman.cpp
    src/TaskFunctionController.cpp src/TaskFactorization.cpp src/projection.cpp src/marey.cpp src/sns.cpp
    src/moveit_servo.cpp src/limit_policies.cpp
  PUBLIC tfservo::core Eigen3::Eigen)

# The [controller] and [kalman] INI sections, kept apart so that the math
# above never depends on MRPT.
tfservo_add_module(control_config
  SOURCES src/ControllerSchema.cpp
  PUBLIC tfservo::control tfservo::config mrpt::config)
