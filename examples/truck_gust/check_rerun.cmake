# Runs EXE on FIRST/case.toml into SECOND and requires the same summary table (the case
# file line of summary.md names its source, so only the table rows are compared).
#   cmake -DEXE=<truck_gust> -DFIRST=<dir> -DSECOND=<dir> -P check_rerun.cmake
execute_process(COMMAND "${EXE}" "${FIRST}/case.toml" --variants quasi-steady,quasi-steady-fixed,strip --out "${SECOND}" RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "truck_gust ${FIRST}/case.toml failed (${rc})")
endif()
file(STRINGS "${FIRST}/summary.md" a REGEX "^\\| (quasi|strip)")
file(STRINGS "${SECOND}/summary.md" b REGEX "^\\| (quasi|strip)")
if(NOT a STREQUAL b OR a STREQUAL "")
  message(FATAL_ERROR "re-running case.toml changed the summary:\n${a}\n---\n${b}")
endif()
message(STATUS "case.toml re-runs to the same summary")
