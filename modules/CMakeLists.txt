# The find_dependency() arguments of the package that provides the imported
# target `target` (empty for tfservo's own modules and plain system
# libraries such as libdl), so that a module declares each dependency once,
# as a target, and its component file finds the package from it.
function(tfservo_package_of out target)
  set(package "")
  if(target MATCHES "^mrpt::(.+)$")
    set(package "mrpt-${CMAKE_MATCH_1}")
  elseif(target MATCHES "^opencv_(.+)$")
    set(package "OpenCV 4 COMPONENTS ${CMAKE_MATCH_1}")
  elseif(target STREQUAL "Eigen3::Eigen")
    set(package "Eigen3 3.4 NO_MODULE")
  elseif(target STREQUAL "apriltag::apriltag")
    set(package "apriltag")
  elseif(target STREQUAL "nlohmann_json::nlohmann_json")
    set(package "nlohmann_json 3")
  elseif(target STREQUAL "ZLIB::ZLIB")
    set(package "ZLIB")
  elseif(target STREQUAL "Threads::Threads")
    set(package "Threads")
  elseif(target MATCHES "^SimTK")
    set(package "Simbody")
  elseif(target MATCHES "^urdfdom")
    set(package "urdfdom")
  elseif(target MATCHES "^console_bridge")
    set(package "console_bridge")
  endif()
  set(${out} "${package}" PARENT_SCOPE)
endfunction()

# tfservo_export(<name> LINKS targets...)
# Installs and exports the target tfservo_<name> as tfservo::<name> in its
# own export set (tfservo-targets-<name>.cmake), and writes
# tfservo-component-<name>.cmake, the file the package config loads for the
# component <name>: the tfservo modules among LINKS first, then
# find_dependency() of the package of every other target it links (private
# ones too: static libraries carry them to the final link; OpenCV once, with
# every component), then its imported target.
function(tfservo_export name)
  cmake_parse_arguments(E "" "" "LINKS" ${ARGN})
  set_target_properties(tfservo_${name} PROPERTIES EXPORT_NAME ${name})
  install(TARGETS tfservo_${name} EXPORT tfservo-targets-${name}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT tfservo-targets-${name} NAMESPACE tfservo::
    DESTINATION ${TFSERVO_CMAKE_INSTALL_DIR})
  export(EXPORT tfservo-targets-${name} NAMESPACE tfservo::
    FILE ${TFSERVO_CMAKE_BUILD_DIR}/tfservo-targets-${name}.cmake)
  set(text "# tfservo::${name}: what it links, then the target (written by modules/CMakeLists.txt).\n")
  string(APPEND text "if(NOT TARGET tfservo::${name})\n")
  set(packages "")
  set(opencv_components "")
  foreach(link IN LISTS E_LINKS)
    if(link MATCHES "^tfservo::(.+)$")
      string(APPEND text "  include(\${CMAKE_CURRENT_LIST_DIR}/tfservo-component-${CMAKE_MATCH_1}.cmake)\n"
        "  if(DEFINED tfservo_FOUND AND NOT tfservo_FOUND)\n    return()\n  endif()\n")
    elseif(link MATCHES "^opencv_(.+)$")
      list(APPEND opencv_components ${CMAKE_MATCH_1})
    else()
      tfservo_package_of(package ${link})
      if(package)
        list(APPEND packages "${package}")
      endif()
    endif()
  endforeach()
  if(opencv_components)
    list(REMOVE_DUPLICATES opencv_components)
    list(JOIN opencv_components " " components)
    list(APPEND packages "OpenCV 4 COMPONENTS ${components}")
  endif()
  list(REMOVE_DUPLICATES packages)
  foreach(package IN LISTS packages)
    string(APPEND text "  find_dependency(${package})\n")
  endforeach()
  string(APPEND text "  include(\${CMAKE_CURRENT_LIST_DIR}/tfservo-targets-${name}.cmake)\nendif()\n"
    "set(tfservo_${name}_FOUND TRUE)\n")
  file(WRITE ${TFSERVO_CMAKE_BUILD_DIR}/tfservo-component-${name}.cmake "${text}")
  install(FILES ${TFSERVO_CMAKE_BUILD_DIR}/tfservo-component-${name}.cmake
    DESTINATION ${TFSERVO_CMAKE_INSTALL_DIR})
  set_property(GLOBAL APPEND PROPERTY TFSERVO_EXPORTED_MODULES ${name})
endfunction()

# tfservo_add_module(<name> SOURCES ... [PUBLIC deps...] [PRIVATE deps...])
# The library tfservo_<name> (alias tfservo::<name>) with the public headers
# of this module folder's include/, C++17 as a PUBLIC compile feature (so
# that whatever links it, an installed example included, gets it), built
# with tfservo's warnings, installed and exported (tfservo_export finds the
# packages of its dependencies from the targets themselves).
function(tfservo_add_module name)
  cmake_parse_arguments(M "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(tfservo_${name} ${M_SOURCES})
  add_library(tfservo::${name} ALIAS tfservo_${name})
  target_include_directories(tfservo_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(tfservo_${name} PUBLIC cxx_std_17)
  target_link_libraries(tfservo_${name} PUBLIC ${M_PUBLIC} PRIVATE ${M_PRIVATE})
  # tfservo_warnings' options rather than the target itself, which a static
  # library would carry into its export.
  target_compile_options(tfservo_${name} PRIVATE
    $<TARGET_PROPERTY:tfservo_warnings,INTERFACE_COMPILE_OPTIONS>)
  tfservo_export(${name} LINKS ${M_PUBLIC} ${M_PRIVATE})
endfunction()

# Each module is modules/<name>/ with its own CMakeLists.txt defining the
# target tfservo_<name> (and, for robot, control and vision, the target
# tfservo_<name>_config of its INI schema), and its headers in
# include/tfservo/<name>/. The list is in dependency order: a module links
# only modules before it (docs/architecture.md draws the arrows; the lint
# test, tests/lint, holds the includes to them and keeps that table equal
# to this list).
set(TFSERVO_MODULES core config robot control vision render record viz experiment campaign executors cli)
foreach(module IN ITEMS ${TFSERVO_MODULES})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
    install(DIRECTORY ${module}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
endforeach()

# The Python package (not a library of the C++ package: it links them).
if(TFSERVO_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# The package: tfservoConfig.cmake loads the components asked for (all of
# them by default) and their dependencies; a version file beside it.
include(CMakePackageConfigHelpers)
get_property(TFSERVO_EXPORTED_MODULES GLOBAL PROPERTY TFSERVO_EXPORTED_MODULES)
list(JOIN TFSERVO_EXPORTED_MODULES " " TFSERVO_COMPONENT_WORDS)
foreach(tree IN ITEMS build install)
  if(tree STREQUAL "build")
    set(config_dir ${TFSERVO_CMAKE_BUILD_DIR})
    set(config_file ${TFSERVO_CMAKE_BUILD_DIR}/tfservoConfig.cmake)
    set(prefix ${PROJECT_BINARY_DIR})
  else()
    set(config_dir ${TFSERVO_CMAKE_INSTALL_DIR})
    set(config_file ${PROJECT_BINARY_DIR}/cmake-install/tfservoConfig.cmake)
    set(prefix ${CMAKE_INSTALL_PREFIX})
  endif()
  configure_package_config_file(tfservoConfig.cmake.in ${config_file}
    INSTALL_DESTINATION ${config_dir} INSTALL_PREFIX ${prefix})
endforeach()
# 0.x: a minor version may change the interfaces.
write_basic_package_version_file(${TFSERVO_CMAKE_BUILD_DIR}/tfservoConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake-install/tfservoConfig.cmake
  ${TFSERVO_CMAKE_BUILD_DIR}/tfservoConfigVersion.cmake
  DESTINATION ${TFSERVO_CMAKE_INSTALL_DIR})
