inkrig_add_test(document write_mesh_file SOURCES tst_write_mesh_file.cpp
  LIBS inkrig::document inkrig::test_support assimp::assimp)
