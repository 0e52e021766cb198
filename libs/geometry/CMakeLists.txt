inkrig_add_library(geometry SOURCES
  src/build_contours.cpp
  src/build_model.cpp
  src/compute_chordal_axis.cpp
  src/find_self_intersection.cpp
  src/inflate_smooth.cpp
  src/inflate_teddy.cpp
  src/lift_height_field.cpp
  src/nearest_sample_tree.cpp
  src/oval_layout.cpp
  src/polyline.cpp
  src/prune_chordal_axis.cpp
  src/surface.cpp
  src/triangulate_shape.cpp
  src/types.cpp
  src/winding_tree.cpp)
target_link_libraries(inkrig_geometry
  PUBLIC inkrig::base Eigen3::Eigen
  PRIVATE CGAL::CGAL PkgConfig::POLYCLIPPING)
target_compile_definitions(inkrig_geometry PRIVATE _USE_MATH_DEFINES CGAL_DISABLE_ROUNDING_MATH_CHECK)
