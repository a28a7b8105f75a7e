tfservo_add_module(config
  SOURCES src/ConfigError.cpp src/ConfigText.cpp src/readers.cpp
  PUBLIC mrpt::config Eigen3::Eigen)
