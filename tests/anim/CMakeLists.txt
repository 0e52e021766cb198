inkrig_add_test(anim tracks SOURCES tst_tracks.cpp LIBS inkrig::anim)
inkrig_add_test(anim retarget SOURCES tst_retarget.cpp
  LIBS inkrig::anim inkrig::io inkrig::test_support)
