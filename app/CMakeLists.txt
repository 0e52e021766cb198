add_subdirectory(cli)
if(INKRIG_BUILD_STUDIO)
  add_subdirectory(studio)
endif()
