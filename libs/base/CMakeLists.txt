add_library(inkrig_base INTERFACE)
add_library(inkrig::base ALIAS inkrig_base)
target_include_directories(inkrig_base INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_compile_features(inkrig_base INTERFACE cxx_std_23)

# inkrig/base/version.h (target inkrig::version): the project's version and the versions of
# the libraries found, for `inkrig --version` and the studio's About box. A target of its own,
# so that only what reports versions sees the generated folder. Clipper's pkg-config file has
# no version; its header does.
find_file(INKRIG_CLIPPER_HEADER clipper.hpp HINTS ${POLYCLIPPING_INCLUDE_DIRS} NO_CACHE)
set(INKRIG_CLIPPER_VERSION "")
if(INKRIG_CLIPPER_HEADER)
  file(STRINGS "${INKRIG_CLIPPER_HEADER}" _clipper_line REGEX "define CLIPPER_VERSION")
  string(REGEX MATCH "[0-9][0-9.]*" INKRIG_CLIPPER_VERSION "${_clipper_line}")
endif()
configure_file(src/version.h.in "${CMAKE_CURRENT_BINARY_DIR}/generated/inkrig/base/version.h"
  @ONLY)
add_library(inkrig_version INTERFACE)
add_library(inkrig::version ALIAS inkrig_version)
target_include_directories(inkrig_version INTERFACE "${CMAKE_CURRENT_BINARY_DIR}/generated")
