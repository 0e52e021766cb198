# Checks shared by the test suites: surface invariants (cross-checked with OpenMesh) and the
# silhouette distance.
add_library(inkrig_test_support STATIC mesh_invariants.cpp)
add_library(inkrig::test_support ALIAS inkrig_test_support)
target_include_directories(inkrig_test_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(inkrig_test_support PUBLIC inkrig::geometry PRIVATE OpenMeshCore)
inkrig_set_warnings(inkrig_test_support)
