inkrig_add_library(io SOURCES
  src/detect_outline_format.cpp
  src/find_foreground.cpp
  src/json_fields.cpp
  src/json_values.cpp
  src/json_writer.cpp
  src/march_squares.cpp
  src/nest_loops.cpp
  src/read_options.cpp
  src/read_outline_json.cpp
  src/read_outlines.cpp
  src/read_svg.cpp
  src/read_whole_file.cpp
  src/simplify_loops.cpp
  src/trace_image.cpp
  src/write_file_atomically.cpp
  src/write_outline_json.cpp)
target_link_libraries(inkrig_io
  PUBLIC inkrig::geometry Qt6::Gui
  PRIVATE Qt6::Svg)
