# inkrig_add_library(<lib> SOURCES ...): target inkrig_<lib>, alias inkrig::<lib>, public headers
# in libs/<lib>/include, private ones in libs/<lib>/src.
function(inkrig_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  add_library(inkrig_${name} STATIC ${ARG_SOURCES})
  add_library(inkrig::${name} ALIAS inkrig_${name})
  target_include_directories(inkrig_${name}
    PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include"
    PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
  inkrig_set_warnings(inkrig_${name})
endfunction()

function(inkrig_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
endfunction()

# inkrig_add_test(<lib> <unit> SOURCES ... LIBS ... [ENV ...] [XVFB] [COST <seconds>]): one
# QtTest executable tst_<lib>_<unit>, registered as <lib>::<unit> with label <lib>. XVFB: the
# test needs an X display (rendering), so it runs under xvfb-run when that is installed (-a
# picks a free server, so parallel tests do not collide); without it the test runs plainly and
# skips what needs the display. COST: about how long the test takes in the sanitizer build
# (scripts/sanitize); ctest starts the costly ones first, so that a long one does not end up
# running alone at the end of a fresh tree's first run (later runs order by measured times).
find_program(INKRIG_XVFB_RUN xvfb-run)
function(inkrig_add_test lib unit)
  cmake_parse_arguments(ARG "XVFB" "COST" "SOURCES;LIBS;ENV" ${ARGN})
  set(target tst_${lib}_${unit})
  add_executable(${target} ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE Qt6::Test ${ARG_LIBS})
  target_compile_definitions(${target} PRIVATE
    INKRIG_RESOURCES_DIR="${INKRIG_RESOURCES_DIR}"
    INKRIG_SHARED_DATA_DIR="${INKRIG_SHARED_DATA_DIR}"
    INKRIG_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  set_target_properties(${target} PROPERTIES AUTOMOC ON)
  inkrig_set_warnings(${target})
  if(ARG_XVFB AND INKRIG_XVFB_RUN)
    add_test(NAME ${lib}::${unit}
      COMMAND ${INKRIG_XVFB_RUN} -a -s "-screen 0 1600x1200x24" $<TARGET_FILE:${target}>)
    # Two xvfb-run -a started at once can pick the same server number: one at a time.
    set_tests_properties(${lib}::${unit} PROPERTIES RESOURCE_LOCK xvfb)
  else()
    add_test(NAME ${lib}::${unit} COMMAND ${target})
  endif()
  set_tests_properties(${lib}::${unit} PROPERTIES LABELS ${lib}
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;${ARG_ENV}")
  if(ARG_COST)
    set_tests_properties(${lib}::${unit} PROPERTIES COST ${ARG_COST})
  endif()
endfunction()

# Every plugin is built into one folder, which the plugin registry searches in a build tree.
set(INKRIG_PLUGIN_OUTPUT_DIR "${CMAKE_BINARY_DIR}/plugins")

# inkrig_add_plugin(<target> SOURCES ... [LIBS ...]): a Qt plugin (a MODULE library with moc)
# built into ${INKRIG_PLUGIN_OUTPUT_DIR}, linking the plugin interface and Qt Core.
function(inkrig_add_plugin target)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_library(${target} MODULE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE inkrig::plugin_interface Qt6::Core ${ARG_LIBS})
  set_target_properties(${target} PROPERTIES
    AUTOMOC ON
    LIBRARY_OUTPUT_DIRECTORY "${INKRIG_PLUGIN_OUTPUT_DIR}")
  inkrig_set_warnings(${target})
endfunction()

# inkrig_check_links_no_qt(<target>...): stops the configuration when a target links a Qt
# target, directly or through the libraries it links (its whole link closure), so that the
# core libraries stay usable without Qt. Generator expressions and plain library names are
# not targets and are passed over.
function(inkrig_check_links_no_qt)
  foreach(root IN LISTS ARGN)
    set(pending ${root})
    set(seen "")
    while(pending)
      list(POP_FRONT pending current)
      if(current IN_LIST seen OR NOT TARGET ${current})
        continue()
      endif()
      list(APPEND seen ${current})
      get_target_property(aliased ${current} ALIASED_TARGET)
      if(aliased)
        list(APPEND pending ${aliased})
        continue()
      endif()
      if(current MATCHES "^Qt[56]?::")
        message(FATAL_ERROR "${root} links ${current}: the core libraries must not link Qt")
      endif()
      get_target_property(type ${current} TYPE)
      set(links "")
      get_target_property(interface ${current} INTERFACE_LINK_LIBRARIES)
      if(interface)
        list(APPEND links ${interface})
      endif()
      if(NOT type STREQUAL "INTERFACE_LIBRARY")
        get_target_property(own ${current} LINK_LIBRARIES)
        if(own)
          list(APPEND links ${own})
        endif()
      endif()
      foreach(link IN LISTS links)
        # $<LINK_ONLY:x> wraps a static library's private links: look inside it.
        string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" link "${link}")
        if(NOT link MATCHES "^\\$<")
          list(APPEND pending ${link})
        endif()
      endforeach()
    endwhile()
  endforeach()
endfunction()
