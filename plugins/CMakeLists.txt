# The plugin interface (headers only: what a plugin implements and returns). A plugin is a Qt
# plugin (QtPlugin, QString in the importer's interface), so the interface links Qt Core.
add_library(inkrig_plugin_interface INTERFACE)
add_library(inkrig::plugin_interface ALIAS inkrig_plugin_interface)
target_include_directories(inkrig_plugin_interface INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(inkrig_plugin_interface INTERFACE inkrig::anim Qt6::Core)

# The plugin host: finds, loads and lists plugins (Qt Core only).
add_library(inkrig_plugins STATIC
  include/inkrig/plugins/motion_import.h
  include/inkrig/plugins/motion_importer.h
  include/inkrig/plugins/plugin_registry.h
  src/plugin_registry.cpp)
add_library(inkrig::plugins ALIAS inkrig_plugins)
target_link_libraries(inkrig_plugins PUBLIC inkrig::plugin_interface Qt6::Core)
target_compile_definitions(inkrig_plugins PRIVATE
  INKRIG_BUILD_PLUGIN_DIR="${INKRIG_PLUGIN_OUTPUT_DIR}" INKRIG_BUILD_DIR="${CMAKE_BINARY_DIR}")
inkrig_set_warnings(inkrig_plugins)

add_subdirectory(bvh)
