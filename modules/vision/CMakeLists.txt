# OpenCV is public (images are cv::Mat in the interface); AprilTag stays an
# implementation detail of the point detector.
tfservo_add_module(vision
  SOURCES src/CameraOptions.cpp src/TargetOptions.cpp src/FeatureOptions.cpp
    src/line_convention.cpp src/projection.cpp src/Scene.cpp
    src/TagDetector.cpp src/LineDetector.cpp src/FeatureExtractor.cpp
    src/PrintableTarget.cpp
  PUBLIC tfservo::core mrpt::img opencv_core opencv_imgproc Eigen3::Eigen
  PRIVATE apriltag::apriltag
  FIND mrpt-img "OpenCV 4 COMPONENTS core imgproc" apriltag)

# The [camera], [target] and [features] INI sections, kept apart so that the
# vision core never depends on MRPT's config classes.
tfservo_add_module(vision_config
  SOURCES src/VisionSchema.cpp
  PUBLIC tfservo::vision tfservo::config)
