add_executable(tfservo-gantry main.cpp)
target_link_libraries(tfservo-gantry PRIVATE tfservo::apps mrpt::poses tfservo_warnings)
target_include_directories(tfservo-gantry SYSTEM PRIVATE ${TCLAP_INCLUDE_DIR})
install(TARGETS tfservo-gantry RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
