inkrig_add_library(document SOURCES
  include/inkrig/document/document.h
  include/inkrig/document/autosave.h
  src/autosave.cpp
  src/document.cpp
  src/document_joints.cpp
  src/document_keys.cpp
  src/document_strokes.cpp
  src/document_files.cpp
  src/document_state.cpp
  src/glb_builder.cpp
  src/motion_mapping_file.cpp
  src/project_file.cpp
  src/write_project.cpp
  src/write_mesh_file.cpp
  src/write_rigged_gltf.cpp)
set_target_properties(inkrig_document PROPERTIES AUTOMOC ON)
target_link_libraries(inkrig_document
  PUBLIC inkrig::geometry inkrig::rig inkrig::anim Qt6::Core Qt6::Gui
  PRIVATE inkrig::io)
