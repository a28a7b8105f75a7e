# Each module is modules/<name>/ with its own CMakeLists.txt defining the
# target tfservo_<name>. Order matters only through target dependencies,
# which CMake resolves lazily, so the modules are added in dependency order.
foreach(module IN ITEMS core config robot control vision record apps)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
