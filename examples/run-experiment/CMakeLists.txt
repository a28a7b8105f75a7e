# An experiment INI run through the apps API, its summary read back: the
# whole of tfservo (tfservo::apps), from the installed package or a build
# tree (cmake -S . -B build -Dtfservo_DIR=<tfservo build>/cmake).
cmake_minimum_required(VERSION 3.25)
project(run-experiment LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(tfservo 0.1 CONFIG REQUIRED COMPONENTS apps)
add_executable(run-experiment main.cpp)
target_link_libraries(run-experiment PRIVATE tfservo::apps)
