# Install rules and the Debian package (README, "Install").
#
#   cmake --install build --prefix P      P/bin/inkrig, P/bin/inkrig-studio
#                                         P/lib/inkrig/plugins/   the motion plugins
#                                         P/share/inkrig/         sketches/, motions/
#                                         P/share/doc/inkrig/     README.md (and its pictures)
#                                         P/share/man/man1/       inkrig*.1.gz, inkrig-studio.1.gz
#                                         P/share/applications/, icons/hicolor/, mime/packages/
#   cpack -G DEB --config build/CPackConfig.cmake   inkrig_<version>_amd64.deb (prefix /usr)
#
# Every folder is found relative to the executable at run time (the plugin registry, the
# studio's examples), so an installed tree works wherever it is moved. Inkrig's own libraries
# are static and linked into the programs; the RPATH $ORIGIN/../lib would find shared ones
# installed beside them.

set(INKRIG_INSTALL_BINDIR bin)
set(INKRIG_INSTALL_LIBDIR lib)
set(INKRIG_INSTALL_PLUGINDIR lib/inkrig/plugins)
set(INKRIG_INSTALL_DATADIR share/inkrig)
set(INKRIG_INSTALL_DOCDIR share/doc/inkrig)
set(INKRIG_INSTALL_MANDIR share/man/man1)

set_target_properties(inkrig inkrig-studio PROPERTIES
  INSTALL_RPATH "$ORIGIN/../${INKRIG_INSTALL_LIBDIR}")
install(TARGETS inkrig inkrig-studio RUNTIME DESTINATION ${INKRIG_INSTALL_BINDIR})
install(TARGETS inkrig_bvh_plugin LIBRARY DESTINATION ${INKRIG_INSTALL_PLUGINDIR})

install(DIRECTORY "${INKRIG_RESOURCES_DIR}/sketches" "${INKRIG_RESOURCES_DIR}/motions"
  DESTINATION ${INKRIG_INSTALL_DATADIR})
install(FILES "${INKRIG_SOURCE_DIR}/README.md" DESTINATION ${INKRIG_INSTALL_DOCDIR})
install(DIRECTORY "${INKRIG_SOURCE_DIR}/docs" DESTINATION ${INKRIG_INSTALL_DOCDIR}
  FILES_MATCHING PATTERN "*.png")

# The desktop: an entry in the menu, the icon, and .inkrig projects opening in the studio.
install(FILES "${INKRIG_RESOURCES_DIR}/desktop/inkrig-studio.desktop"
  DESTINATION share/applications)
install(FILES "${INKRIG_RESOURCES_DIR}/desktop/inkrig.xml" DESTINATION share/mime/packages)
install(FILES "${INKRIG_RESOURCES_DIR}/icons/inkrig.svg"
  DESTINATION share/icons/hicolor/scalable/apps)
set(INKRIG_ICON_SIZES 16 24 32 48 64 128 256)
set(_icon_outputs "")
foreach(size IN LISTS INKRIG_ICON_SIZES)
  set(png "${CMAKE_BINARY_DIR}/icons/${size}x${size}/inkrig.png")
  add_custom_command(OUTPUT "${png}"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${CMAKE_BINARY_DIR}/icons/${size}x${size}"
    COMMAND inkrig-render-icon "${INKRIG_RESOURCES_DIR}/icons/inkrig.svg" "${png}" ${size}
    DEPENDS inkrig-render-icon "${INKRIG_RESOURCES_DIR}/icons/inkrig.svg"
    COMMENT "Rendering the ${size}x${size} icon" VERBATIM)
  list(APPEND _icon_outputs "${png}")
  install(FILES "${png}" DESTINATION share/icons/hicolor/${size}x${size}/apps)
endforeach()
add_custom_target(inkrig_icons ALL DEPENDS ${_icon_outputs})

# Man pages from the programs' own --help (help2man), gzipped as Debian keeps them.
find_program(INKRIG_HELP2MAN help2man)
find_program(INKRIG_GZIP gzip)
if(INKRIG_HELP2MAN AND INKRIG_GZIP)
  set(_man_dir "${CMAKE_BINARY_DIR}/man")
  set(_commands mesh rig batch new export info retarget)
  set(_see_also "inkrig(1), inkrig-studio(1)")
  foreach(command IN LISTS _commands)
    string(APPEND _see_also ", inkrig-${command}(1)")
  endforeach()
  file(WRITE "${_man_dir}/see-also.h2m"
    "[SEE ALSO]\n${_see_also}.\n\nThe full documentation is the README, installed as\n"
    "/usr/share/doc/inkrig/README.md (or <prefix>/share/doc/inkrig/README.md).\n")
  set(_man_outputs "")
  # inkrig_add_man_page(<page> <name> <command line>...): <page>.1.gz from `<command> --help`.
  function(inkrig_add_man_page page name)
    set(out "${_man_dir}/${page}.1")
    add_custom_command(OUTPUT "${out}.gz"
      COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen
        ${INKRIG_HELP2MAN} --no-info --no-discard-stderr --section=1
        "--version-string=${page} ${PROJECT_VERSION}" --name=${name}
        --include=${_man_dir}/see-also.h2m --output=${out} ${ARGN}
      COMMAND ${INKRIG_GZIP} -9nf "${out}"
      DEPENDS inkrig inkrig-studio "${_man_dir}/see-also.h2m"
      COMMENT "Writing the man page ${page}(1)" VERBATIM)
    set(_man_outputs ${_man_outputs} "${out}.gz" PARENT_SCOPE)
    install(FILES "${out}.gz" DESTINATION ${INKRIG_INSTALL_MANDIR})
  endfunction()
  inkrig_add_man_page(inkrig "turn a sketched outline into a rigged, animated 3D character"
    $<TARGET_FILE:inkrig>)
  inkrig_add_man_page(inkrig-studio "the Inkrig desktop studio" $<TARGET_FILE:inkrig-studio>)
  set(_about_mesh "inflate an outline into a mesh")
  set(_about_rig "inflate, rig and skin an outline into rigged glTF")
  set(_about_batch "rig many drawings at once, on several threads")
  set(_about_new "make an Inkrig project from an outline")
  set(_about_export "export an Inkrig project")
  set(_about_info "describe an Inkrig project")
  set(_about_retarget "make a drawing perform a motion-capture clip")
  foreach(command IN LISTS _commands)
    # help2man runs "<program> --help" through the shell, so the command rides along.
    inkrig_add_man_page(inkrig-${command} "${_about_${command}}"
      "$<TARGET_FILE:inkrig> ${command}")
  endforeach()
  add_custom_target(inkrig_man_pages ALL DEPENDS ${_man_outputs})
else()
  message(WARNING "help2man or gzip not found: no man pages (scripts/setup-debian installs it)")
endif()

# The Debian package: files under /usr, the dependencies found by dpkg-shlibdeps from what the
# programs and plugins link.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME inkrig)
set(CPACK_PACKAGE_VENDOR "Inkrig")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "turn a sketched outline into a rigged, animated 3D character")
set(CPACK_PACKAGE_DESCRIPTION
  "Inkrig inflates a drawn outline into a 3D model, finds its skeleton and joints\n"
  "automatically, binds the skin to curved bones, and lets you pose it, key-frame it or\n"
  "make it perform a motion-capture clip (BVH), then export it as rigged, animated glTF.\n"
  "This package has the studio (inkrig-studio), the command-line tool (inkrig, with batch\n"
  "rigging), the BVH motion plugin and the bundled sample sketches and clips.")
string(REPLACE ";" "" CPACK_PACKAGE_DESCRIPTION "${CPACK_PACKAGE_DESCRIPTION}")
set(CPACK_PACKAGE_CONTACT "Inkrig developers <inkrig@invalid>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_COMPRESSION_TYPE xz)
include(CPack)
