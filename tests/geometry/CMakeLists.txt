set(geometry_test_libs inkrig::geometry inkrig::test_support)
inkrig_add_test(geometry contours SOURCES tst_contours.cpp LIBS ${geometry_test_libs})
inkrig_add_test(geometry triangulation SOURCES tst_triangulation.cpp LIBS ${geometry_test_libs})
inkrig_add_test(geometry inflation SOURCES tst_inflation.cpp LIBS ${geometry_test_libs})
inkrig_add_test(geometry corpus COST 120 SOURCES tst_corpus.cpp
  LIBS ${geometry_test_libs} inkrig::io)
