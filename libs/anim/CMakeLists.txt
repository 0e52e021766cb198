inkrig_add_library(anim SOURCES
  src/choose_sketch_views.cpp
  src/chain_wave.cpp
  src/clip.cpp
  src/face_motion_forward.cpp
  src/find_body_plan.cpp
  src/leg_roles.cpp
  src/find_motion_chains.cpp
  src/foreshorten_joints.cpp
  src/layer_limbs_in_depth.cpp
  src/layer_model.cpp
  src/make_procedural_motion.cpp
  src/map_motion_to_skeleton.cpp
  src/measure_interpenetration.cpp
  src/measure_retarget_quality.cpp
  src/motion.cpp
  src/performer_view.cpp
  src/plant_feet.cpp
  src/prepare_motion_for_retarget.cpp
  src/rebase_on_standing_frame.cpp
  src/retarget_motion.cpp
  src/retarget_plan.cpp
  src/sketch_views.cpp
  src/track.cpp)
target_link_libraries(inkrig_anim PUBLIC inkrig::rig)
