inkrig_add_test(viewport orbit_camera SOURCES tst_orbit_camera.cpp LIBS inkrig::viewport)
