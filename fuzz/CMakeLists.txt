# libFuzzer targets, built in the sanitizer tree (scripts/sanitize configures it: every library is
# compiled with -fsanitize=fuzzer-no-link, so only these executables link libFuzzer's main).
# scripts/fuzz runs each one for a bounded time on its seed corpus (fuzz/corpus/<name>) with its
# dictionary (fuzz/dict/<name>.dict, when there is one).

# inkrig_add_fuzzer(<name> SOURCES ... LIBS ...): executable fuzz_<name>.
function(inkrig_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  set(target fuzz_${name})
  add_executable(${target} ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE ${ARG_LIBS})
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  inkrig_set_warnings(${target})
endfunction()

add_library(inkrig_fuzz_support STATIC fuzz_support.cpp fuzz_support.h)
target_link_libraries(inkrig_fuzz_support
  PUBLIC inkrig::anim inkrig::rig Qt6::Core
  PRIVATE inkrig::bvh inkrig::document inkrig::io)
target_compile_definitions(inkrig_fuzz_support PRIVATE INKRIG_RESOURCES_DIR="${INKRIG_RESOURCES_DIR}")
inkrig_set_warnings(inkrig_fuzz_support)

inkrig_add_fuzzer(bvh SOURCES fuzz_bvh.cpp LIBS inkrig_fuzz_support inkrig::bvh)
inkrig_add_fuzzer(mapping SOURCES fuzz_mapping.cpp LIBS inkrig_fuzz_support inkrig::document)
inkrig_add_fuzzer(outline_json SOURCES fuzz_outline_json.cpp LIBS inkrig_fuzz_support inkrig::io)
inkrig_add_fuzzer(project SOURCES fuzz_project.cpp LIBS inkrig_fuzz_support inkrig::document)
inkrig_add_fuzzer(svg SOURCES fuzz_svg.cpp LIBS inkrig_fuzz_support inkrig::io)
inkrig_add_fuzzer(image SOURCES fuzz_image.cpp LIBS inkrig_fuzz_support inkrig::io)
