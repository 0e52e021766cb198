# cmake -DNM=<nm> -DOBJECTS=<a.o|b.o|...> -P CheckKernelObjects.cmake
#
# Fails when an object compiled for an instruction set the processor may lack defines code that
# other objects could end up calling: a weak function (an inline function or a template of a
# shared header, of which the linker keeps any one object's copy) or a global function outside
# inkrig::rig::kernels. Each such symbol is listed. Weak data (typeinfo that UBSan emits, a static
# of an inline function) holds no instructions and is let be.
string(REPLACE "|" ";" objects "${OBJECTS}")
set(found "")
foreach(object IN LISTS objects)
  execute_process(COMMAND "${NM}" --defined-only -C "${object}"
    OUTPUT_VARIABLE listing RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${NM} could not read ${object}")
  endif()
  string(REPLACE "\n" ";" lines "${listing}")
  set(entries 0)
  foreach(line IN LISTS lines)
    if(NOT line MATCHES "^[0-9a-fA-F]* *([A-Za-z]) (.*)$")
      continue()
    endif()
    set(type "${CMAKE_MATCH_1}")
    set(name "${CMAKE_MATCH_2}")
    if(type MATCHES "^[Wi]$")
      list(APPEND found "${object}: ${type} ${name} (shared: the linker may keep this copy)")
    elseif(type STREQUAL "T")
      if(name MATCHES "^inkrig::rig::kernels::")
        math(EXPR entries "${entries} + 1")
      else()
        list(APPEND found "${object}: ${type} ${name} (a function outside inkrig::rig::kernels)")
      endif()
    endif()
  endforeach()
  if(entries EQUAL 0)
    list(APPEND found "${object}: no entry point in inkrig::rig::kernels (is nm reading it?)")
  endif()
endforeach()
if(found)
  list(JOIN found "\n" report)
  message(FATAL_ERROR "The vector kernels' objects share code:\n${report}")
endif()
list(LENGTH objects count)
message(STATUS "${count} kernel objects, no shared code")
