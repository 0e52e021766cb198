inkrig_add_test(anim tracks SOURCES tst_tracks.cpp LIBS inkrig::anim)
