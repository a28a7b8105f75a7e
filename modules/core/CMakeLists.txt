# Header-only vocabulary shared by robot and control: fixed-size joint types,
# joint limits and the paper's display units. Eigen only.
add_library(tfservo_core INTERFACE)
add_library(tfservo::core ALIAS tfservo_core)
target_include_directories(tfservo_core INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(tfservo_core INTERFACE Eigen3::Eigen)
tfservo_export(core FIND "Eigen3 3.4 NO_MODULE")
