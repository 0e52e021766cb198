# Interoperability: files Inkrig writes, opened by other programs (label interop).
find_program(INKRIG_BLENDER blender DOC "Blender, for the interop tests (scripts/setup-debian installs it)")

add_executable(export_rigged_sample export_rigged_sample.cpp)
target_link_libraries(export_rigged_sample PRIVATE inkrig::document inkrig::io)
inkrig_set_warnings(export_rigged_sample)

# interop::blender_<name>: Blender imports a rigged, animated export of the sample, and its
# automatic weights on the same mesh and armature are timed and compared with ours.
function(inkrig_add_blender_test name sketch)
  set(test interop::blender_${name})
  add_test(NAME ${test}
    COMMAND ${CMAKE_COMMAND}
      -DEXPORTER=$<TARGET_FILE:export_rigged_sample>
      -DBLENDER=${INKRIG_BLENDER}
      -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/check_glb.py
      -DSKETCH=${sketch}
      -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/blender/${name}.glb
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_blender_check.cmake)
  # Blender starts in about 2 s here; a slow or loaded machine gets plenty more.
  set_tests_properties(${test} PROPERTIES LABELS interop TIMEOUT 600)
endfunction()

inkrig_add_blender_test(doll "${INKRIG_RESOURCES_DIR}/sketches/doll.json")
inkrig_add_blender_test(robot "${INKRIG_RESOURCES_DIR}/sketches/robot.json")
inkrig_add_blender_test(lobster "${INKRIG_RESOURCES_DIR}/sketches/lobster.json")
# Two shapes: one armature holding both skeletons.
inkrig_add_blender_test(fontawesome_person "${INKRIG_SHARED_DATA_DIR}/shapes/fontawesome_person.svg")
