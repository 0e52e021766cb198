add_executable(inkrig main.cpp batch_command.cpp cli_common.cpp mesh_command.cpp project_commands.cpp
  retarget_command.cpp rig_command.cpp terminal_progress.cpp)
target_link_libraries(inkrig PRIVATE inkrig::io inkrig::document inkrig::plugins inkrig::rig
  inkrig::version Qt6::Gui)
# Motion files are read by plugins: building the tool builds the bundled ones.
add_dependencies(inkrig inkrig_bvh_plugin)
inkrig_set_warnings(inkrig)
target_include_directories(inkrig PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
