inkrig_add_library(document SOURCES
  src/assimp_export.cpp
  src/write_mesh_file.cpp
  src/write_rigged_gltf.cpp)
target_link_libraries(inkrig_document
  PUBLIC inkrig::geometry inkrig::rig Qt6::Core
  PRIVATE assimp::assimp)
