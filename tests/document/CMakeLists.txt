inkrig_add_test(document write_mesh_file SOURCES tst_write_mesh_file.cpp
  LIBS inkrig::document inkrig::test_support assimp::assimp)
inkrig_add_test(document write_rigged_gltf SOURCES tst_write_rigged_gltf.cpp
  LIBS inkrig::document inkrig::io inkrig::test_support assimp::assimp)
# Runs the Khronos validator (node tools/gltf-validator/validate.js) on the exports.
inkrig_add_test(document gltf_validator SOURCES tst_gltf_validator.cpp
  LIBS inkrig::document inkrig::io inkrig::test_support)
target_compile_definitions(tst_document_gltf_validator PRIVATE
  INKRIG_GLTF_VALIDATOR="${INKRIG_SOURCE_DIR}/tools/gltf-validator/validate.js")
inkrig_add_test(document commands SOURCES tst_document_commands.cpp
  LIBS inkrig::document inkrig::test_support)
inkrig_add_test(document project_file COST 45 SOURCES tst_project_file.cpp
  LIBS inkrig::document inkrig::test_support)
inkrig_add_test(document random_walk COST 100 SOURCES tst_document_random_walk.cpp
  LIBS inkrig::document inkrig::test_support)
inkrig_add_test(document autosave SOURCES tst_autosave.cpp
  LIBS inkrig::document inkrig::test_support)
inkrig_add_test(document files SOURCES tst_document_files.cpp
  LIBS inkrig::document inkrig::test_support assimp::assimp)
