# Exports SKETCH as a rigged, animated .glb with EXPORTER, then has Blender import it and check
# the armature, vertex groups and action (check_glb.py). Fails, never skips, when Blender is
# missing.
#   cmake -DEXPORTER=... -DBLENDER=... -DSCRIPT=check_glb.py -DSKETCH=... -DOUTPUT=x.glb -P run_blender_check.cmake
foreach(var EXPORTER BLENDER SCRIPT SKETCH OUTPUT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_blender_check.cmake: ${var} is not set")
  endif()
endforeach()
if(NOT BLENDER OR NOT EXISTS "${BLENDER}")
  message(FATAL_ERROR "Blender was not found (BLENDER='${BLENDER}'): run scripts/setup-debian and configure again")
endif()

get_filename_component(dir "${OUTPUT}" DIRECTORY)
file(MAKE_DIRECTORY "${dir}")
file(REMOVE "${OUTPUT}")
execute_process(COMMAND "${EXPORTER}" "${SKETCH}" "${OUTPUT}"
  RESULT_VARIABLE result OUTPUT_VARIABLE counts ERROR_VARIABLE errors)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "export failed (${result}): ${errors}")
endif()
if(NOT counts MATCHES "joints=([0-9]+) vertex_groups=([0-9,]+) weights_ms=([0-9.]+)")
  message(FATAL_ERROR "unexpected exporter output: ${counts}")
endif()
set(joints "${CMAKE_MATCH_1}")
set(groups "${CMAKE_MATCH_2}")
set(weights_ms "${CMAKE_MATCH_3}")
message(STATUS "${OUTPUT}: ${joints} joints, vertex groups per mesh: ${groups}")

# --python-exit-code: a Python exception in the script fails the run too.
execute_process(COMMAND "${BLENDER}" -b --factory-startup --python-exit-code 1
    --python "${SCRIPT}" -- "${OUTPUT}" "${joints}" "${groups}" "${weights_ms}"
  RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "Blender's check failed (${result})")
endif()
