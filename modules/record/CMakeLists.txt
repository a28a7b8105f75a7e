tfservo_add_module(record
  SOURCES src/FlushingGzStream.cpp src/RawlogWriter.cpp src/TraceWriter.cpp
    src/TraceReader.cpp
    src/JsonWriter.cpp
  PUBLIC tfservo::core mrpt::obs mrpt::io mrpt::img mrpt::poses
  PRIVATE ZLIB::ZLIB)
