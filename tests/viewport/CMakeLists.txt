inkrig_add_test(viewport orbit_camera SOURCES tst_orbit_camera.cpp LIBS inkrig::viewport)
# The renderer's pixel checks need an X display with GLX: under xvfb-run when it is installed;
# without a display the test checks that the renderer fails softly and skips them.
inkrig_add_test(viewport scene_renderer SOURCES tst_scene_renderer.cpp LIBS inkrig::viewport XVFB)
