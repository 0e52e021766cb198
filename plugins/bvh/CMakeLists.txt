# The BVH reader and writer (no Qt), linked by the plugin, the tests and the benchmarks.
add_library(inkrig_bvh STATIC
  include/inkrig/bvh/read_bvh.h
  include/inkrig/bvh/write_bvh.h
  src/bvh_hierarchy.cpp
  src/bvh_hierarchy.h
  src/bvh_motion.cpp
  src/bvh_motion.h
  src/bvh_text.cpp
  src/bvh_text.h
  src/bvh_tokens.h
  src/half_angle_sin_cos.cpp
  src/half_angle_sin_cos.h
  src/read_bvh.cpp
  src/write_bvh.cpp)
add_library(inkrig::bvh ALIAS inkrig_bvh)
target_include_directories(inkrig_bvh PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(inkrig_bvh PUBLIC inkrig::plugin_interface inkrig::anim)
inkrig_set_warnings(inkrig_bvh)
# Lets the angle loop use vector blends (see the file).
set_source_files_properties(src/half_angle_sin_cos.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)

inkrig_add_plugin(inkrig_bvh_plugin SOURCES src/bvh_plugin.cpp src/bvh_plugin.h src/bvh_plugin.json
  LIBS inkrig::bvh)
