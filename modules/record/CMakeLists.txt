find_package(Threads REQUIRED)
tfservo_add_module(record
  SOURCES src/FlushingGzStream.cpp src/RawlogWriter.cpp src/TraceWriter.cpp
    src/TraceReader.cpp
    src/JsonWriter.cpp src/JsonLines.cpp src/atomic_file.cpp src/gzip.cpp
  PUBLIC tfservo::core mrpt::obs mrpt::io mrpt::img mrpt::poses
  PRIVATE ZLIB::ZLIB nlohmann_json::nlohmann_json Threads::Threads opencv_imgcodecs)
