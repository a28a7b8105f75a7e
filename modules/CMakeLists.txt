# tfservo_add_module(<name> SOURCES ... [PUBLIC deps...] [PRIVATE deps...])
# The library tfservo_<name> (alias tfservo::<name>) with the public headers
# of this module folder's include/, built with tfservo's warnings.
function(tfservo_add_module name)
  cmake_parse_arguments(M "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(tfservo_${name} ${M_SOURCES})
  add_library(tfservo::${name} ALIAS tfservo_${name})
  target_include_directories(tfservo_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(tfservo_${name}
    PUBLIC ${M_PUBLIC}
    PRIVATE ${M_PRIVATE} tfservo_warnings)
endfunction()

# Each module is modules/<name>/ with its own CMakeLists.txt defining the
# target tfservo_<name>. Order matters only through target dependencies,
# which CMake resolves lazily, so the modules are added in dependency order.
foreach(module IN ITEMS core config robot control vision record viz apps)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
