# The installed tree and the Debian package (cmake/InkrigInstall.cmake). Both read the finished
# build: every program, plugin, icon and man page.
set(_installed inkrig inkrig-studio inkrig_bvh_plugin inkrig_icons)
if(TARGET inkrig_man_pages)
  list(APPEND _installed inkrig_man_pages)
endif()

inkrig_add_test(install prefix SOURCES tst_prefix.cpp LIBS Qt6::Gui)
target_compile_definitions(tst_install_prefix PRIVATE
  CMAKE_COMMAND="${CMAKE_COMMAND}" INKRIG_BINARY_DIR="${CMAKE_BINARY_DIR}"
  INKRIG_VERSION="${PROJECT_VERSION}")
add_dependencies(tst_install_prefix ${_installed})

inkrig_add_test(install deb SOURCES tst_deb.cpp)
target_compile_definitions(tst_install_deb PRIVATE
  CPACK_COMMAND="${CMAKE_CPACK_COMMAND}" INKRIG_CPACK_CONFIG="${CMAKE_BINARY_DIR}/CPackConfig.cmake"
  INKRIG_VERSION="${PROJECT_VERSION}")
add_dependencies(tst_install_deb ${_installed})
