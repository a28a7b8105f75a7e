tfservo_add_module(robot
  SOURCES src/GantryGeometry.cpp src/afma6_closed_form.cpp src/RobotOptions.cpp src/joint_stepping.cpp src/Robot.cpp
    src/GantryOptions.cpp src/Gantry.cpp src/chain_gradients.cpp
    src/UrdfChain.cpp src/xml_nesting.cpp src/UrdfArm.cpp src/ControllerBelief.cpp
  PUBLIC tfservo::core
  PRIVATE ${Simbody_LIBRARIES} urdfdom::urdfdom_model console_bridge::console_bridge)
target_include_directories(tfservo_robot SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
# Debian builds Simbody with CMAKE_BUILD_TYPE=None, i.e. without NDEBUG, and
# some of its inline header classes change layout with NDEBUG: code that
# includes Simbody headers must see the same setting or it crashes in
# realizeTopology(). Gantry.cpp and UrdfArm.cpp are the files that include
# them (through src/simbody_frames.h and src/driven_chain.h).
set_source_files_properties(src/Gantry.cpp src/UrdfArm.cpp PROPERTIES COMPILE_OPTIONS -UNDEBUG)

# The [robot] INI section, kept apart so that the gantry never depends on MRPT.
tfservo_add_module(robot_config
  SOURCES src/RobotSchema.cpp
  PUBLIC tfservo::robot tfservo::config)
