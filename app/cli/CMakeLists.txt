add_executable(inkrig main.cpp mesh_command.cpp)
target_link_libraries(inkrig PRIVATE inkrig::io inkrig::document Qt6::Gui)
inkrig_set_warnings(inkrig)
