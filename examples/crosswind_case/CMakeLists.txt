# crosswind_case: runs a flow case file. One generated translation unit per convection
# scheme (each instantiates the solver with the four SGS models), so the 20 solver types
# build in parallel and never all in one compiler process.
set(crosswind_case_sources main.cpp)
foreach(scheme IN ITEMS central2 upwind1 blended kawamura_kuwahara3 zoned)
  configure_file(run_scheme.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/run_${scheme}.cpp" @ONLY)
  list(APPEND crosswind_case_sources "${CMAKE_CURRENT_BINARY_DIR}/run_${scheme}.cpp")
endforeach()
add_executable(crosswind_case ${crosswind_case_sources})
target_include_directories(crosswind_case PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(crosswind_case PRIVATE crosswind::crosswind crosswind_build_flags)
