# Third-party packages, all from Debian 12 (scripts/setup-debian installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Svg Widgets Concurrent Test)
find_package(PkgConfig REQUIRED)
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET polyclipping)
# CGAL ships a FindOpenMesh.cmake that breaks the plain call: ask for the config file.
find_package(OpenMesh CONFIG REQUIRED)
find_package(CGAL 5.5 REQUIRED)
find_package(assimp 5.2 REQUIRED)
# The viewport's renderer. Debian's VTK config needs the C language (project() enables it) and
# named components; its Qt module is built against Qt 5 and is not used (DESIGN.md).
if(INKRIG_BUILD_STUDIO)
  find_package(VTK 9.1 REQUIRED COMPONENTS
    CommonCore CommonDataModel RenderingCore RenderingOpenGL2 RenderingFreeType
    InteractionStyle FiltersSources)
  # The renderer asks the X server for GLX before VTK opens a window (which aborts without one).
  find_package(X11 REQUIRED)
endif()
if(INKRIG_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
