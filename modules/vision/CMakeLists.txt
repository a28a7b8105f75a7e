add_library(tfservo_vision
  src/CameraOptions.cpp
  src/TargetOptions.cpp
  src/FeatureOptions.cpp
  src/line_convention.cpp
  src/projection.cpp
  src/Scene.cpp
  src/TagDetector.cpp
  src/LineDetector.cpp
  src/FeatureExtractor.cpp)
add_library(tfservo::vision ALIAS tfservo_vision)
target_include_directories(tfservo_vision PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# OpenCV is public (images are cv::Mat in the interface); AprilTag stays an
# implementation detail of the point detector.
target_link_libraries(tfservo_vision
  PUBLIC tfservo::core tfservo::config mrpt::config mrpt::img
    opencv_core opencv_imgproc Eigen3::Eigen
  PRIVATE apriltag::apriltag tfservo_warnings)
