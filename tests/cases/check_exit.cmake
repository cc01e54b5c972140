# Runs EXE with ARGS (a ;-list) and requires exit code RC and the regular expression EXPECT
# in its output (stdout and stderr); with KEPT, that file must exist afterwards.
#   cmake -DEXE=<exe> -DARGS=<a;b;c> -DRC=<n> -DEXPECT=<regex> [-DKEPT=<file>] -P check_exit.cmake
execute_process(COMMAND "${EXE}" ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL RC)
  message(FATAL_ERROR "exit code ${rc}, expected ${RC}\n${out}\n${err}")
endif()
if(NOT "${out}${err}" MATCHES "${EXPECT}")
  message(FATAL_ERROR "output does not match '${EXPECT}':\n${out}\n${err}")
endif()
if(DEFINED KEPT AND NOT EXISTS "${KEPT}")
  message(FATAL_ERROR "missing ${KEPT}")
endif()
message(STATUS "exit code ${rc} with the expected message")
