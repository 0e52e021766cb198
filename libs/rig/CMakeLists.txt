inkrig_add_library(rig SOURCES
  src/attach_pieces.cpp
  src/build_rig.cpp
  src/build_skeleton.cpp
  src/build_spine_tree.cpp
  src/compute_weights.cpp
  src/find_joints.cpp
  src/heat_weights.cpp
  src/joint_edits.cpp
  src/make_demo_motion.cpp
  src/measure_body_field.cpp
  src/pose.cpp
  src/skin_mesh.cpp
  src/symmetrise_joints.cpp)
target_link_libraries(inkrig_rig PUBLIC inkrig::geometry)
