inkrig_add_library(anim SOURCES
  src/clip.cpp
  src/motion.cpp
  src/track.cpp)
target_link_libraries(inkrig_anim PUBLIC inkrig::rig)
