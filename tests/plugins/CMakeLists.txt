inkrig_add_test(plugins read_bvh SOURCES tst_read_bvh.cpp LIBS inkrig::bvh assimp::assimp)
inkrig_add_test(plugins write_bvh SOURCES tst_write_bvh.cpp LIBS inkrig::bvh inkrig::test_support)
# Loads the built BVH plugin from the build tree's plugin folder.
inkrig_add_test(plugins plugin_registry SOURCES tst_plugin_registry.cpp LIBS inkrig::plugins)
add_dependencies(tst_plugins_plugin_registry inkrig_bvh_plugin)
target_compile_definitions(tst_plugins_plugin_registry PRIVATE
  INKRIG_PLUGIN_OUTPUT_DIR="${INKRIG_PLUGIN_OUTPUT_DIR}"
  INKRIG_BVH_PLUGIN_FILE="$<TARGET_FILE:inkrig_bvh_plugin>")
inkrig_add_test(plugins bundled_motions SOURCES tst_bundled_motions.cpp
  LIBS inkrig::bvh inkrig::anim)
target_include_directories(tst_plugins_bundled_motions PRIVATE
  "${INKRIG_SOURCE_DIR}/tools/make-motions")
# The real clips of ../shared/data/bvh retargeted onto the doll: the quality measures.
inkrig_add_test(plugins retarget_corpus COST 220 SOURCES tst_retarget_corpus.cpp
  LIBS inkrig::bvh inkrig::anim inkrig::io inkrig::test_support)
