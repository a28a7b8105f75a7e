# The views (modules/viz): the overlay against pixels computed by hand, and,
# through whole runs (modules/experiment), the recorded overlay (trace.csv
# unchanged) and the .3Dscene read back with mrpt::opengl against the
# closed-form camera poses of the trace's joint positions.
tfservo_add_test(test_overlay.cpp LIBS tfservo::viz)
tfservo_add_test(test_run_views.cpp LIBS tfservo::experiment tfservo::viz)
# The scene's MRPT objects: see modules/viz/CMakeLists.txt.
target_compile_options(test_viz_run_views PRIVATE ${TFSERVO_MRPT_OPENGL_NO_ALIGNMENT_CHECK})
# The URDF arm in the scene; urdfdom's own model is the reference of the
# shapes' sizes.
tfservo_add_test(test_arm_drawing.cpp LIBS tfservo::viz tfservo::robot urdfdom::urdfdom_model)
target_compile_options(test_viz_arm_drawing PRIVATE ${TFSERVO_MRPT_OPENGL_NO_ALIGNMENT_CHECK})
