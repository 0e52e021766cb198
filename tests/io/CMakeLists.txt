inkrig_add_test(io read_outline_json SOURCES tst_read_outline_json.cpp LIBS inkrig::io)
inkrig_add_test(io trace_image SOURCES tst_trace_image.cpp io_test_support.h LIBS inkrig::io)
inkrig_add_test(io read_svg SOURCES tst_read_svg.cpp io_test_support.h LIBS inkrig::io)
# Needs a QGuiApplication (fonts); ctest runs it on the offscreen platform.
inkrig_add_test(io read_svg_text SOURCES tst_read_svg_text.cpp io_test_support.h LIBS inkrig::io)
inkrig_add_test(io read_outlines SOURCES tst_read_outlines.cpp io_test_support.h LIBS inkrig::io)
inkrig_add_test(io shape_corpus SOURCES tst_shape_corpus.cpp io_test_support.h LIBS inkrig::io)
inkrig_add_test(io write_file_atomically SOURCES tst_write_file_atomically.cpp
  LIBS inkrig::io inkrig::test_support)
