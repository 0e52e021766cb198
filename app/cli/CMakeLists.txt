add_executable(inkrig main.cpp cli_common.cpp mesh_command.cpp project_commands.cpp rig_command.cpp)
target_link_libraries(inkrig PRIVATE inkrig::io inkrig::document inkrig::rig Qt6::Gui)
inkrig_set_warnings(inkrig)
target_include_directories(inkrig PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
