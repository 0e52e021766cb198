# The studio's windows and widgets, as a library that the UI tests link too.
add_library(inkrig_studio STATIC
  command_runner.h
  example_files.cpp example_files.h
  filmstrip.cpp filmstrip.h
  key_area.cpp key_area_commands.cpp key_area.h
  main_window.cpp main_window_files.cpp main_window.h
  message_log.cpp message_log.h
  motion_panel.cpp motion_panel.h
  posed_scene.cpp posed_scene.h
  properties_panel.cpp properties_panel.h
  studio_benchmark.cpp studio_benchmark.h
  timeline_layout.cpp timeline_layout.h
  timeline_widget.cpp timeline_widget.h
  viewport_pointer.cpp
  viewport_widget.cpp viewport_widget.h)
target_include_directories(inkrig_studio PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(inkrig_studio PUBLIC inkrig::document inkrig::viewport inkrig::io
  inkrig::plugins inkrig::version Qt6::Widgets PRIVATE Qt6::Concurrent)
# Motion files are read by plugins: the studio builds the bundled ones.
add_dependencies(inkrig_studio inkrig_bvh_plugin)
target_compile_definitions(inkrig_studio PRIVATE INKRIG_RESOURCES_DIR="${INKRIG_RESOURCES_DIR}")
target_include_directories(inkrig_studio PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
set_target_properties(inkrig_studio PROPERTIES AUTOMOC ON)
inkrig_set_warnings(inkrig_studio)

add_executable(inkrig-studio main.cpp)
# The window icon (the desktop's comes from the installed icon theme).
qt_add_resources(inkrig-studio studio_icon PREFIX "/icons" BASE "${INKRIG_RESOURCES_DIR}/icons"
  FILES "${INKRIG_RESOURCES_DIR}/icons/inkrig.svg")
target_link_libraries(inkrig-studio PRIVATE inkrig_studio)
inkrig_set_warnings(inkrig-studio)
target_include_directories(inkrig-studio PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
