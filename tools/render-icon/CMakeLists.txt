# inkrig-render-icon: renders resources/icons/inkrig.svg to the PNG sizes the desktop icon
# needs, at build time (cmake/InkrigInstall.cmake).
add_executable(inkrig-render-icon main.cpp)
target_link_libraries(inkrig-render-icon PRIVATE Qt6::Gui Qt6::Svg)
inkrig_set_warnings(inkrig-render-icon)
