find_package(benchmark REQUIRED)

execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                OUTPUT_VARIABLE crosswind_git_hash OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT crosswind_git_hash)
  set(crosswind_git_hash "unknown")
endif()

add_executable(bench_vehicle bench_vehicle.cpp)
target_link_libraries(bench_vehicle PRIVATE crosswind::crosswind benchmark::benchmark crosswind_build_flags)
target_compile_definitions(bench_vehicle PRIVATE CROSSWIND_GIT_HASH="${crosswind_git_hash}"
                                                 CROSSWIND_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# Keeps the benchmarks compiling and running; measures nothing worth reading.
add_test(NAME smoke.bench_vehicle COMMAND bench_vehicle --benchmark_min_time=0.01)
set_tests_properties(smoke.bench_vehicle PROPERTIES LABELS smoke TIMEOUT 120)

add_executable(bench_flow bench_flow.cpp)
target_link_libraries(bench_flow PRIVATE crosswind::crosswind benchmark::benchmark crosswind_build_flags)
target_compile_definitions(bench_flow PRIVATE CROSSWIND_GIT_HASH="${crosswind_git_hash}")
add_test(NAME smoke.bench_flow COMMAND bench_flow --benchmark_min_time=0.001 "--benchmark_filter=Triad|/32/|/64/")
set_tests_properties(smoke.bench_flow PROPERTIES LABELS smoke TIMEOUT 300)

add_executable(bench_body bench_body.cpp)
target_link_libraries(bench_body PRIVATE crosswind::crosswind benchmark::benchmark crosswind_build_flags)
target_compile_definitions(bench_body PRIVATE CROSSWIND_GIT_HASH="${crosswind_git_hash}")
add_test(NAME smoke.bench_body COMMAND bench_body --benchmark_min_time=0.001 "--benchmark_filter=/64|Build|/16")
set_tests_properties(smoke.bench_body PROPERTIES LABELS smoke TIMEOUT 120)

add_executable(bench_truck_gust bench_truck_gust.cpp)
target_link_libraries(bench_truck_gust PRIVATE crosswind::crosswind benchmark::benchmark crosswind_build_flags)
target_compile_definitions(bench_truck_gust PRIVATE CROSSWIND_GIT_HASH="${crosswind_git_hash}")
add_test(NAME smoke.bench_truck_gust COMMAND bench_truck_gust --benchmark_min_time=0.001 "--benchmark_filter=/0/6")
set_tests_properties(smoke.bench_truck_gust PROPERTIES LABELS smoke TIMEOUT 120)
