inkrig_add_library(viewport SOURCES
  src/mesh_arrays.cpp
  src/orbit_camera.cpp
  src/scene_renderer.cpp)
target_link_libraries(inkrig_viewport
  PUBLIC Eigen3::Eigen Qt6::Gui
  PRIVATE
    VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::RenderingOpenGL2
    VTK::RenderingFreeType VTK::InteractionStyle VTK::FiltersSources
    X11::X11)
# Registers VTK's object factories (vtkRenderWindow::New() → the OpenGL2 X window) from this
# library's sources, which include the VTK headers; the public header includes none.
vtk_module_autoinit(TARGETS inkrig_viewport MODULES
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
