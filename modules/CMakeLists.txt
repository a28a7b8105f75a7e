# tfservo_export(<name> [LINKS targets...] [FIND "package args"...])
# Installs and exports the target tfservo_<name> as tfservo::<name> in its
# own export set (tfservo-targets-<name>.cmake), and writes
# tfservo-component-<name>.cmake, the file the package config loads for the
# component <name>: the tfservo modules among LINKS
# first, then find_dependency(<args>) for each FIND entry (every package it
# links, private ones too: static libraries carry them to the final link),
# then its imported target.
function(tfservo_export name)
  cmake_parse_arguments(E "" "" "LINKS;FIND" ${ARGN})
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
  foreach(link IN LISTS E_LINKS)
    if(link MATCHES "^tfservo::(.+)$")
      string(APPEND text "  include(\${CMAKE_CURRENT_LIST_DIR}/tfservo-component-${CMAKE_MATCH_1}.cmake)\n"
        "  if(DEFINED tfservo_FOUND AND NOT tfservo_FOUND)\n    return()\n  endif()\n")
    endif()
  endforeach()
  foreach(find IN LISTS E_FIND)
    string(APPEND text "  find_dependency(${find})\n")
  endforeach()
  string(APPEND text "  include(\${CMAKE_CURRENT_LIST_DIR}/tfservo-targets-${name}.cmake)\nendif()\n"
    "set(tfservo_${name}_FOUND TRUE)\n")
  file(WRITE ${TFSERVO_CMAKE_BUILD_DIR}/tfservo-component-${name}.cmake "${text}")
  install(FILES ${TFSERVO_CMAKE_BUILD_DIR}/tfservo-component-${name}.cmake
    DESTINATION ${TFSERVO_CMAKE_INSTALL_DIR})
  set_property(GLOBAL APPEND PROPERTY TFSERVO_EXPORTED_MODULES ${name})
endfunction()

# tfservo_add_module(<name> SOURCES ... [PUBLIC deps...] [PRIVATE deps...]
#                    [FIND "package args"...])
# The library tfservo_<name> (alias tfservo::<name>) with the public headers
# of this module folder's include/, built with tfservo's warnings, installed
# and exported (tfservo_export: FIND lists the packages of its PUBLIC and
# PRIVATE dependencies other than tfservo's own).
function(tfservo_add_module name)
  cmake_parse_arguments(M "" "" "SOURCES;PUBLIC;PRIVATE;FIND" ${ARGN})
  add_library(tfservo_${name} ${M_SOURCES})
  add_library(tfservo::${name} ALIAS tfservo_${name})
  target_include_directories(tfservo_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(tfservo_${name} PUBLIC ${M_PUBLIC} PRIVATE ${M_PRIVATE})
  # tfservo_warnings' options rather than the target itself, which a static
  # library would carry into its export.
  target_compile_options(tfservo_${name} PRIVATE
    $<TARGET_PROPERTY:tfservo_warnings,INTERFACE_COMPILE_OPTIONS>)
  tfservo_export(${name} LINKS ${M_PUBLIC} ${M_PRIVATE} FIND ${M_FIND})
endfunction()

# Each module is modules/<name>/ with its own CMakeLists.txt defining the
# target tfservo_<name>, and its headers in include/tfservo/<name>/.
# Order matters only through target dependencies, which CMake resolves
# lazily, so the modules are added in dependency order.
foreach(module IN ITEMS core config robot control vision record viz apps)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
    install(DIRECTORY ${module}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
endforeach()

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
