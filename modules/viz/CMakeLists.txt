# What a person looks at: the feature overlays of the recorded images, the
# 3D scene of a run (.3Dscene) and the live window of tfservo-run --gui.
# Nothing of the loop depends on it: apps calls it when the output asks for it.
tfservo_add_module(viz
  SOURCES src/Overlay.cpp src/RunScene.cpp src/LiveView.cpp
  PUBLIC tfservo::vision mrpt::opengl mrpt::img opencv_core
  PRIVATE mrpt::gui mrpt::io opencv_imgproc tfservo::record)
