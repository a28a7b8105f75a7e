set(vision_libs tfservo::vision Eigen3::Eigen)
find_package(mrpt-poses REQUIRED)
tfservo_add_test(test_vision_options SOURCES test_vision_options.cpp LIBS tfservo::vision_config)
tfservo_add_test(test_vision_geometry SOURCES test_vision_geometry.cpp LIBS ${vision_libs} mrpt::poses)
tfservo_add_test(test_vision_accuracy SOURCES test_vision_accuracy.cpp LIBS ${vision_libs})
tfservo_add_test(test_vision_tracking SOURCES test_vision_tracking.cpp LIBS ${vision_libs})
# Writes docs/images/vision_*.png when TFSERVO_WRITE_DOC_IMAGES is set.
tfservo_add_test(test_vision_doc_images SOURCES test_vision_doc_images.cpp
  LIBS ${vision_libs} opencv_imgcodecs)
# libapriltag itself, as the reference of the detector's limits.
tfservo_add_test(test_detector_limits SOURCES test_detector_limits.cpp LIBS ${vision_libs} apriltag::apriltag)
