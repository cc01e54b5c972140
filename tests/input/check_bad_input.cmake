# One bad input to a driver: it must end with exit code 1 and a short message, without a
# crash, and leave the output folder as it was.
#   cmake -DEXE=<exe> -DARGS=<a;b;c> -DEXPECT=<regex> [-DOUT=<folder>] [-DSENTINELS=<n1;n2>]
#         [-DMAX_LINES=4] -P check_bad_input.cmake
# Checks, in order:
#  - the exit code is 1 (a crash gives a signal name here, not a number);
#  - stdout + stderr match EXPECT;
#  - they hold at most MAX_LINES non-empty lines (the tests run with OMP_PROC_BIND=false,
#    so Kokkos prints no start-up warning: every line counted is the driver's own), and
#    nothing of a crash or an uncaught exception (terminate, abort, a stack trace);
#  - with OUT and SENTINELS: the folder OUT is emptied and seeded with one file per name
#    (the outputs a previous run left) before the run; afterwards each still holds exactly
#    what it held, and no other file has appeared (validation comes before any write).
if(NOT DEFINED MAX_LINES)
  set(MAX_LINES 4)
endif()
if(DEFINED OUT AND DEFINED SENTINELS)
  file(REMOVE_RECURSE "${OUT}")
  file(MAKE_DIRECTORY "${OUT}")
  foreach(name IN LISTS SENTINELS)
    file(WRITE "${OUT}/${name}" "sentinel: ${name} from an earlier run\n")
  endforeach()
endif()

execute_process(COMMAND "${EXE}" ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
set(all "${out}${err}")
if(NOT rc STREQUAL "1")
  message(FATAL_ERROR "exit code '${rc}', expected 1\n${all}")
endif()
if(NOT all MATCHES "${EXPECT}")
  message(FATAL_ERROR "output does not match '${EXPECT}':\n${all}")
endif()
foreach(crash IN ITEMS "terminate called" "Aborted" "Segmentation fault" "core dumped" "stack trace" "Backtrace"
                       "what\\(\\)" "Kokkos::abort")
  if(all MATCHES "${crash}")
    message(FATAL_ERROR "output shows a crash ('${crash}'):\n${all}")
  endif()
endforeach()
string(REGEX REPLACE "\n+$" "" trimmed "${all}")
string(REGEX REPLACE "\n\n+" "\n" trimmed "${trimmed}")
string(REGEX MATCHALL "\n" newlines "${trimmed}")
list(LENGTH newlines n)
math(EXPR lines "${n} + 1")
if(lines GREATER MAX_LINES)
  message(FATAL_ERROR "${lines} lines of output, at most ${MAX_LINES} expected:\n${all}")
endif()
if(DEFINED OUT AND DEFINED SENTINELS)
  foreach(name IN LISTS SENTINELS)
    if(NOT EXISTS "${OUT}/${name}")
      message(FATAL_ERROR "the earlier output ${OUT}/${name} is gone")
    endif()
    file(READ "${OUT}/${name}" text)
    if(NOT text STREQUAL "sentinel: ${name} from an earlier run\n")
      message(FATAL_ERROR "the earlier output ${OUT}/${name} was overwritten:\n${text}")
    endif()
  endforeach()
  file(GLOB present RELATIVE "${OUT}" "${OUT}/*" "${OUT}/.*")
  list(SORT present)
  set(expected ${SENTINELS})
  list(SORT expected)
  if(NOT present STREQUAL expected)
    message(FATAL_ERROR "the failed run changed the files in ${OUT}: now '${present}', before '${expected}'")
  endif()
endif()
message(STATUS "exit code 1, ${lines} line(s): ${all}")
