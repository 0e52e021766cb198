inkrig_add_library(viewport SOURCES
  src/orbit_camera.cpp)
target_link_libraries(inkrig_viewport PUBLIC Eigen3::Eigen)
