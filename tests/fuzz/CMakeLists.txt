# The libFuzzer targets (tests/fuzz/fuzz_config.cpp, fuzz_controller.cpp,
# fuzz_urdf.cpp), a project of its own
# built with clang (Debian's clang-14 and libclang-rt-14-dev), not part of
# the main build: `make fuzz`, or
#   cmake -S tests/fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14
#   cmake --build build-fuzz && tests/fuzz/run.sh build-fuzz check
# Only the sources of the INI -> configuration path (tfservo-fuzz-config),
# of the controller (tfservo-fuzz-controller) and of the URDF loader and arm
# model (tfservo-fuzz-urdf) are compiled in, instrumented, with
# AddressSanitizer and UndefinedBehaviorSanitizer; the MRPT, AprilTag,
# OpenCV, urdfdom and Simbody libraries they call are Debian's.
cmake_minimum_required(VERSION 3.25)
project(tfservo_fuzz LANGUAGES CXX)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "tests/fuzz needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(mrpt-config REQUIRED)
find_package(mrpt-obs REQUIRED)
find_package(mrpt-img REQUIRED)
find_package(mrpt-poses REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
find_package(apriltag REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(console_bridge REQUIRED)
find_package(Simbody REQUIRED)

set(modules ${CMAKE_CURRENT_SOURCE_DIR}/../../modules)
set(sanitizers -fsanitize=fuzzer,address,undefined,float-cast-overflow -fno-sanitize-recover=all)

# A fuzz target: its entry file, the module sources it compiles (paths
# under modules/), the modules whose headers it includes.
function(tfservo_fuzz_target name entry)
  cmake_parse_arguments(arg "" "" "SOURCES;MODULES" ${ARGN})
  list(TRANSFORM arg_SOURCES PREPEND ${modules}/)
  add_executable(${name} ${entry} ${arg_SOURCES})
  foreach(m IN LISTS arg_MODULES)
    target_include_directories(${name} PRIVATE ${modules}/${m}/include)
  endforeach()
  target_compile_options(${name} PRIVATE -O1 -g -fno-omit-frame-pointer ${sanitizers})
  target_link_options(${name} PRIVATE ${sanitizers})
endfunction()

tfservo_fuzz_target(tfservo-fuzz-config fuzz_config.cpp
  SOURCES config/src/ConfigError.cpp config/src/ConfigText.cpp config/src/readers.cpp config/src/paths.cpp
    robot/src/GantryOptions.cpp robot/src/GantryGeometry.cpp robot/src/RobotSchema.cpp
    robot/src/RobotOptions.cpp robot/src/UrdfChain.cpp robot/src/xml_nesting.cpp
    control/src/ControllerSchema.cpp vision/src/VisionSchema.cpp vision/src/TargetOptions.cpp
    vision/src/FeatureOptions.cpp vision/src/line_convention.cpp vision/src/projection.cpp
    experiment/src/ExperimentOptions.cpp experiment/src/ExperimentConfig.cpp experiment/src/KeyConditions.cpp
    record/src/JsonWriter.cpp record/src/atomic_file.cpp
  MODULES core config robot control vision record experiment)
target_link_libraries(tfservo-fuzz-config PRIVATE
  Eigen3::Eigen mrpt::config mrpt::obs mrpt::img mrpt::poses opencv_core apriltag::apriltag
  nlohmann_json::nlohmann_json urdfdom::urdfdom_model console_bridge::console_bridge)
# model = urdf files of the seeds are found beside them or in the source
# tree's share/tfservo/robots/ (a fuzz build installs nothing).
set_source_files_properties(${modules}/config/src/paths.cpp PROPERTIES COMPILE_DEFINITIONS
  "TFSERVO_INSTALL_SHARE_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/../../share/tfservo\"")

tfservo_fuzz_target(tfservo-fuzz-controller fuzz_controller.cpp
  SOURCES control/src/features.cpp control/src/secondary.cpp control/src/TargetMotionKalman.cpp
    control/src/TaskFunctionController.cpp control/src/TaskFactorization.cpp control/src/projection.cpp
    control/src/marey.cpp control/src/sns.cpp control/src/moveit_servo.cpp control/src/limit_policies.cpp
  MODULES core control)
# hostile.h, shared with the property test.
target_include_directories(tfservo-fuzz-controller PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../control)
target_link_libraries(tfservo-fuzz-controller PRIVATE Eigen3::Eigen)

tfservo_fuzz_target(tfservo-fuzz-urdf fuzz_urdf.cpp
  SOURCES robot/src/UrdfChain.cpp robot/src/xml_nesting.cpp robot/src/UrdfArm.cpp robot/src/chain_gradients.cpp
    robot/src/joint_stepping.cpp
  MODULES core robot)
# Simbody's headers must see Debian's build setting (modules/robot/CMakeLists.txt).
set_source_files_properties(${modules}/robot/src/UrdfArm.cpp PROPERTIES COMPILE_OPTIONS -UNDEBUG)
target_include_directories(tfservo-fuzz-urdf SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
target_link_libraries(tfservo-fuzz-urdf PRIVATE
  Eigen3::Eigen ${Simbody_LIBRARIES} urdfdom::urdfdom_model console_bridge::console_bridge)

# The URDF fuzzer's seeds made to size (deep, wide, long), written by run.sh.
add_executable(tfservo-urdf-seeds urdf_seeds.cpp)
target_include_directories(tfservo-urdf-seeds PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support/include)
