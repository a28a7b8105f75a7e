# The Python package `tfservo` (docs/python.md): the extension tfservo._tfservo
# (pybind11, numpy arrays in and out) and the pure-Python layer beside it in
# tfservo/. The build tree holds the package as it is installed,
# build/python/tfservo/ (the extension, and links to the .py and .pyi files),
# so that PYTHONPATH=build/python imports it; the install puts it in
# TFSERVO_PYTHON_INSTALL_DIR (Debian's dist-packages).
pybind11_add_module(tfservo_python MODULE
  src/module.cpp src/arrays.cpp src/controller.cpp src/robots.cpp src/runs.cpp src/campaigns.cpp src/runs_jsonl.cpp)
set_target_properties(tfservo_python PROPERTIES
  OUTPUT_NAME _tfservo
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/tfservo)
target_link_libraries(tfservo_python PRIVATE tfservo::executors nlohmann_json::nlohmann_json tfservo_warnings)

file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/python/tfservo)
file(GLOB python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tfservo/*)
foreach(source IN LISTS python_sources)
  get_filename_component(source_name ${source} NAME)
  file(CREATE_LINK ${source} ${PROJECT_BINARY_DIR}/python/tfservo/${source_name} SYMBOLIC)
endforeach()

set(TFSERVO_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
  "Where the Python package tfservo is installed, under the prefix (Debian: lib/python3/dist-packages)")
install(TARGETS tfservo_python LIBRARY DESTINATION ${TFSERVO_PYTHON_INSTALL_DIR}/tfservo)
install(FILES ${python_sources} DESTINATION ${TFSERVO_PYTHON_INSTALL_DIR}/tfservo)
