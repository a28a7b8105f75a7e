# The task-function controller in the loop of a robot of your own: only
# tfservo::control (Eigen), from the installed package or a build tree
# (cmake -S . -B build -Dtfservo_DIR=<tfservo build>/cmake).
cmake_minimum_required(VERSION 3.25)
project(own-robot LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(tfservo 0.1 CONFIG REQUIRED COMPONENTS control)
add_executable(own-robot main.cpp)
target_link_libraries(own-robot PRIVATE tfservo::control)
