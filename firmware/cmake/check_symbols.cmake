# cmake -DNM=<nm> -DREADELF=<readelf> -DFILES=<file>|<file>... -P check_symbols.cmake
#
# Fails if any of the files (objects, static libraries, linked images) defines or refers to
# heap or C++ exception machinery, or carries exception/unwind tables:
#   symbols  malloc, free, calloc, realloc (and newlib's _r variants), _sbrk, operator
#            new/delete, __cxa_*, _Unwind_*, __gxx_personality_*, __aeabi_unwind_cpp_pr*
#   sections .ARM.extab*, .ARM.exidx*, .eh_frame*, .gcc_except_table* of non-zero size
foreach(var NM READELF FILES)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_symbols.cmake: -D${var}=... is required")
  endif()
endforeach()
string(REPLACE "|" ";" files "${FILES}")

set(symbol_regex
    "^(malloc|free|calloc|realloc|reallocf|memalign|posix_memalign|_malloc_r|_free_r|_calloc_r|_realloc_r|_memalign_r|_sbrk|_sbrk_r|_Znw.*|_Zna.*|_Zdl.*|_Zda.*|__cxa_.*|_Unwind_.*|__gxx_personality_.*|__aeabi_unwind_cpp_pr[0-9])$")
set(section_regex "^(\\.ARM\\.extab|\\.ARM\\.exidx|\\.eh_frame|\\.gcc_except_table)")

set(problems "")
foreach(file IN LISTS files)
  if(NOT EXISTS "${file}")
    message(FATAL_ERROR "check_symbols.cmake: no such file: ${file}")
  endif()
  # Symbols, defined or undefined (an undefined reference in an object means the image
  # would link it).
  execute_process(COMMAND "${NM}" -A "${file}" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "check_symbols.cmake: ${NM} failed on ${file}: ${err}")
  endif()
  string(REPLACE "\n" ";" lines "${out}")
  foreach(entry IN LISTS lines)
    # "<file>[:<member>]:[<value>] <type> <name>"
    if(entry MATCHES " ([A-Za-z]) ([^ ]+)$")
      set(type "${CMAKE_MATCH_1}")
      set(name "${CMAKE_MATCH_2}")
      if(name MATCHES "${symbol_regex}")
        list(APPEND problems "symbol ${name} (${type}) in ${entry}")
      endif()
    endif()
  endforeach()
  # Sections (readelf on an archive lists every member).
  execute_process(COMMAND "${READELF}" -S -W "${file}" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "check_symbols.cmake: ${READELF} failed on ${file}: ${err}")
  endif()
  string(REPLACE "\n" ";" lines "${out}")
  set(member "${file}")
  foreach(entry IN LISTS lines)
    if(entry MATCHES "^File: (.*)$")
      set(member "${CMAKE_MATCH_1}")
    elseif(entry MATCHES "^ *\\[ *[0-9]+\\] ([^ ]+) +[A-Z_0-9]+ +[0-9a-f]+ +[0-9a-f]+ +([0-9a-f]+) ")
      set(section "${CMAKE_MATCH_1}")
      set(size "${CMAKE_MATCH_2}")
      if(section MATCHES "${section_regex}" AND NOT size MATCHES "^0+$")
        list(APPEND problems "section ${section} (0x${size} bytes) in ${member}")
      endif()
    endif()
  endforeach()
endforeach()

list(LENGTH files count)
if(problems)
  list(JOIN problems "\n  " text)
  message(FATAL_ERROR "Heap or exception machinery found:\n  ${text}")
endif()
message(STATUS "No heap, no exception machinery in ${count} file(s)")
