# The experiment and campaign applications as library classes (the
# mrpt::apps pattern); apps/<exe>/main.cpp only calls them.
add_library(tfservo_apps
  src/ExperimentOptions.cpp
  src/ExperimentConfig.cpp
  src/Experiment.cpp
  src/RunApp.cpp)
add_library(tfservo::apps ALIAS tfservo_apps)
target_include_directories(tfservo_apps PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(tfservo_apps
  PUBLIC tfservo::robot tfservo::control_config tfservo::vision tfservo::record
    tfservo::config mrpt::system
  PRIVATE tfservo_warnings)
target_include_directories(tfservo_apps SYSTEM PRIVATE ${TCLAP_INCLUDE_DIR})
target_compile_definitions(tfservo_apps PRIVATE
  TFSERVO_VERSION="${PROJECT_VERSION}")
