add_library(tfservo_record
  src/FlushingGzStream.cpp
  src/RawlogWriter.cpp
  src/TraceWriter.cpp
  src/JsonWriter.cpp)
add_library(tfservo::record ALIAS tfservo_record)
target_include_directories(tfservo_record PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(tfservo_record
  PUBLIC tfservo::core mrpt::obs mrpt::io mrpt::img mrpt::poses
  PRIVATE ZLIB::ZLIB tfservo_warnings)
