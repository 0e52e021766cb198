# inkrig-make-motions: writes the bundled motion clips in resources/motions.
add_executable(inkrig-make-motions main.cpp bundled_motions.h)
target_link_libraries(inkrig-make-motions PRIVATE inkrig::bvh inkrig::anim)
target_include_directories(inkrig-make-motions PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
inkrig_set_warnings(inkrig-make-motions)
