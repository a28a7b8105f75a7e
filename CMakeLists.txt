cmake_minimum_required(VERSION 3.25)
project(tfservo VERSION 0.2.0 LANGUAGES C CXX
  DESCRIPTION "Task-function visual servoing with joint-limit and singularity avoidance (MRPT app module)")

set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# As CTest's BUILD_TESTING: on for a developer's build of this project, off
# when it is a subproject of another; GoogleTest and Google Benchmark are
# needed only when they are on (`make run` turns them off).
option(TFSERVO_BUILD_TESTS "Build the test suite (needs GoogleTest)" ${PROJECT_IS_TOP_LEVEL})
option(TFSERVO_BUILD_BENCHMARKS "Build the Google Benchmark suite" ${PROJECT_IS_TOP_LEVEL})
option(TFSERVO_REQUIRE_VISP "Fail configuration when ViSP (cross-check peer) is missing" OFF)
option(TFSERVO_SOURCE_TREE_FALLBACK
  "Binaries run from the build tree find the shared files (ini/, share/tfservo/) in the source tree" ON)

include(GNUInstallDirs)

# The Python package (modules/python, Debian's pybind11-dev and
# python3-numpy): on for a top-level build that finds both. Its extension
# links the static module libraries into a shared object, so they are then
# compiled as position-independent code.
# Debian's interpreter, whose packages these are, even when another one
# (pyenv, a virtualenv) comes first in PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 CONFIG QUIET)
if(PROJECT_IS_TOP_LEVEL AND pybind11_FOUND AND Python3_NumPy_FOUND)
  set(python_default ON)
else()
  set(python_default OFF)
endif()
option(TFSERVO_BUILD_PYTHON "Build the Python package tfservo (needs pybind11 and numpy)" ${python_default})
if(TFSERVO_BUILD_PYTHON)
  if(NOT pybind11_FOUND OR NOT Python3_NumPy_FOUND)
    message(FATAL_ERROR "TFSERVO_BUILD_PYTHON needs pybind11 (pybind11-dev) and numpy (python3-numpy)")
  endif()
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  # Nothing of tfservo is interposed at run time: GCC may still inline and
  # clone across functions as in the executables' own code.
  add_compile_options(-fno-semantic-interposition)
endif()

# Warnings apply to our targets only, never to the (noisy) dependency headers,
# which are all included as SYSTEM through their imported targets.
add_library(tfservo_warnings INTERFACE)
target_compile_options(tfservo_warnings INTERFACE -Wall -Wextra -Wpedantic)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(mrpt-config REQUIRED)
find_package(mrpt-poses REQUIRED)
find_package(mrpt-system REQUIRED)
find_package(Simbody REQUIRED)
# URDF arms (modules/robot, private): liburdfdom 3 and the console_bridge it
# reports through.
find_package(urdfdom REQUIRED)
find_package(console_bridge REQUIRED)
find_package(mrpt-img REQUIRED)
find_package(mrpt-obs REQUIRED)
find_package(mrpt-io REQUIRED)
# The 3D scene of a run and the live window (modules/viz).
find_package(mrpt-opengl REQUIRED)
find_package(mrpt-gui REQUIRED)
# Xlib: the live window's module asks whether the display opens.
find_package(X11 REQUIRED)
find_package(ZLIB REQUIRED)
# Found here, at the top, so that their imported targets are visible to every
# module and to the tests.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(apriltag REQUIRED)
# Header only (Debian nlohmann-json3-dev): summary.json is written and read
# back through it.
find_package(nlohmann_json 3 REQUIRED)
# MRPT ships TCLAP as headers without a CMake target (libmrpt-tclap-dev).
find_path(TCLAP_INCLUDE_DIR mrpt/3rdparty/tclap/CmdLine.h
  PATHS /usr/include/mrpt/tclap/include REQUIRED)

# ViSP: a peer of the tests and benchmarks only.
if(NOT TFSERVO_BUILD_TESTS AND NOT TFSERVO_BUILD_BENCHMARKS)
  message(STATUS "tfservo: tests and benchmarks off, ViSP not looked for")
elseif(TFSERVO_REQUIRE_VISP)
  find_package(VISP REQUIRED COMPONENTS core robot visual_features vs)
else()
  find_package(VISP QUIET COMPONENTS core robot visual_features vs)
endif()
if(VISP_FOUND)
  message(STATUS "tfservo: ViSP ${VISP_VERSION} found, cross-check tests enabled")
elseif(TFSERVO_BUILD_TESTS OR TFSERVO_BUILD_BENCHMARKS)
  message(STATUS "tfservo: ViSP not found, cross-check tests not built")
endif()

# The shared files, <prefix>/share/tfservo/ once installed: ini/ and the
# contents of share/tfservo/ (gnuplot/ templates, robots/ URDF arms). The
# commands find them by install prefix at run time (tfservo/config/paths.h).
# The build tree mirrors that folder in build/share/tfservo/, with links to
# the source tree, so that uninstalled binaries find them by the same
# relative paths and see edits without a rebuild.
set(TFSERVO_INSTALL_SHARE_DIR "${CMAKE_INSTALL_FULL_DATADIR}/tfservo")
set(TFSERVO_BUILD_SHARE_DIR "${PROJECT_BINARY_DIR}/share/tfservo")
if(TFSERVO_SOURCE_TREE_FALLBACK)
  file(MAKE_DIRECTORY ${TFSERVO_BUILD_SHARE_DIR})
  file(GLOB share_entries LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/share/tfservo/*)
  foreach(entry IN LISTS share_entries ITEMS ${PROJECT_SOURCE_DIR}/ini)
    get_filename_component(entry_name ${entry} NAME)
    file(CREATE_LINK ${entry} ${TFSERVO_BUILD_SHARE_DIR}/${entry_name} SYMBOLIC)
  endforeach()
endif()

# The CMake package of the libraries (find_package(tfservo CONFIG)), written
# by modules/CMakeLists.txt: in <libdir>/cmake/tfservo once installed, in
# build/cmake for the build tree (the examples' tests use it).
set(TFSERVO_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/tfservo)
set(TFSERVO_CMAKE_BUILD_DIR ${PROJECT_BINARY_DIR}/cmake)

add_subdirectory(modules)
add_subdirectory(apps)

if(TFSERVO_BUILD_TESTS OR TFSERVO_BUILD_BENCHMARKS)
  enable_testing()
  add_subdirectory(tests)
endif()

install(DIRECTORY ini/ DESTINATION ${CMAKE_INSTALL_DATADIR}/tfservo/ini)
install(DIRECTORY share/tfservo/ DESTINATION ${CMAKE_INSTALL_DATADIR}/tfservo)
