# inkrig-bench: every number the issues ask for, measured with Google Benchmark.
add_executable(inkrig-bench inkrig_bench.cpp anim_bench.cpp bvh_bench.cpp bare_cdt.cpp document_bench.cpp geometry_bench.cpp retarget_bench.cpp rig_bench.cpp)
target_link_libraries(inkrig-bench PRIVATE inkrig::geometry inkrig::rig inkrig::anim inkrig::bvh assimp::assimp inkrig::io inkrig::document benchmark::benchmark CGAL::CGAL OpenMeshCore)
target_compile_definitions(inkrig-bench PRIVATE INKRIG_RESOURCES_DIR="${INKRIG_RESOURCES_DIR}")
inkrig_set_warnings(inkrig-bench)
