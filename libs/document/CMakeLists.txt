inkrig_add_library(document SOURCES
  src/write_mesh_file.cpp)
target_link_libraries(inkrig_document
  PUBLIC inkrig::geometry Qt6::Core
  PRIVATE assimp::assimp)
