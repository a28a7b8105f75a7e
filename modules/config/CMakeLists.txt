add_library(tfservo_config
  src/ConfigError.cpp
  src/ConfigText.cpp
  src/readers.cpp)
add_library(tfservo::config ALIAS tfservo_config)
target_include_directories(tfservo_config PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(tfservo_config
  PUBLIC mrpt::config Eigen3::Eigen
  PRIVATE tfservo_warnings)
