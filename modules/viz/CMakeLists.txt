# What a person looks at: the feature overlays of the recorded images, the
# 3D scene of a run (.3Dscene) and the live window of tfservo-run --gui.
# Nothing of the loop depends on it: apps calls it when the output asks for it.
tfservo_add_module(viz
  SOURCES src/Overlay.cpp src/RunScene.cpp src/LiveView.cpp src/ArmDrawing.cpp
  PUBLIC tfservo::render tfservo::robot mrpt::opengl mrpt::img opencv_core
  PRIVATE mrpt::io opencv_imgproc tfservo::record ${CMAKE_DL_LIBS})

# The window itself (mrpt::gui, hence wxWidgets, GTK, Qt) is a module that
# LiveView loads with dlopen on --gui only (LiveWindow.h): the commands
# never load those libraries otherwise.
add_library(tfservo_gui MODULE src/gui_module.cpp)
target_include_directories(tfservo_gui PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tfservo_gui PRIVATE mrpt::gui mrpt::opengl X11::X11 tfservo_warnings)
set_target_properties(tfservo_gui PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden)
add_dependencies(tfservo_viz tfservo_gui)
install(TARGETS tfservo_gui LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/tfservo)
target_compile_definitions(tfservo_viz PRIVATE
  TFSERVO_GUI_MODULE_INSTALL="${CMAKE_INSTALL_FULL_LIBDIR}/tfservo/$<TARGET_FILE_NAME:tfservo_gui>")
if(TFSERVO_SOURCE_TREE_FALLBACK)
  target_compile_definitions(tfservo_viz PRIVATE
    TFSERVO_GUI_MODULE_BUILD="$<TARGET_FILE:tfservo_gui>")
endif()

# MRPT's opengl classes inherit their shader bases (CRenderizableShader*)
# virtually, and GCC places such a base at an offset that is not a multiple
# of its 32-byte alignment: UBSan's alignment check fires in MRPT's own
# inline setters on every CFrustum, CBox, ... (three lines with
# CFrustum::Create show it, no tfservo code involved). The sanitizer build
# (make test-sanitize) leaves that one check out where those objects are
# used; the flag does nothing in a build without sanitizers.
set(TFSERVO_MRPT_OPENGL_NO_ALIGNMENT_CHECK -fno-sanitize=alignment CACHE INTERNAL "")
target_compile_options(tfservo_viz PRIVATE ${TFSERVO_MRPT_OPENGL_NO_ALIGNMENT_CHECK})
target_compile_options(tfservo_gui PRIVATE ${TFSERVO_MRPT_OPENGL_NO_ALIGNMENT_CHECK})
