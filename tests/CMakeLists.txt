find_package(GTest REQUIRED)
include(GoogleTest)

add_library(crosswind_test_main STATIC support/test_main.cpp)
target_link_libraries(crosswind_test_main PUBLIC crosswind::crosswind GTest::gtest crosswind_build_flags)
target_include_directories(crosswind_test_main PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/support")
target_compile_definitions(crosswind_test_main PUBLIC
  CROSSWIND_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# The sanitize preset sets unit;verification: it builds only the executables it runs.
set(CROSSWIND_TEST_LABELS "" CACHE STRING "Build only the test executables of these labels (empty: all)")

# crosswind_add_test(NAME SOURCES a.cpp b.cpp LABELS unit)
# One executable per call, one label per executable (unit, verification, ...); each
# GoogleTest case becomes a CTest test carrying the label.
function(crosswind_add_test name)
  cmake_parse_arguments(arg "" "" "SOURCES;LABELS" ${ARGN})
  list(LENGTH arg_LABELS n_labels)
  if(NOT n_labels EQUAL 1)
    message(FATAL_ERROR "crosswind_add_test(${name}): give exactly one label (got '${arg_LABELS}')")
  endif()
  if(CROSSWIND_TEST_LABELS AND NOT arg_LABELS IN_LIST CROSSWIND_TEST_LABELS)
    return()
  endif()
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE crosswind_test_main)
  # Listing the tests runs the executable, which starts Kokkos: with a CUDA Kokkos that needs
  # a GPU, which the build machine may not have, so the list is made when ctest runs.
  if(Kokkos_ENABLE_CUDA)
    set(discovery PRE_TEST)
  else()
    set(discovery POST_BUILD)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${arg_LABELS}" DISCOVERY_TIMEOUT 60 DISCOVERY_MODE ${discovery})
endfunction()

add_subdirectory(core)
add_subdirectory(vehicle)
add_subdirectory(aero)
add_subdirectory(packaging)
add_subdirectory(tire)
add_subdirectory(io)
add_subdirectory(grid)
if(CROSSWIND_BUILD_HEADER_CHECKS)
  add_subdirectory(headers)
endif()
add_subdirectory(poisson)
add_subdirectory(flow)
add_subdirectory(les)
add_subdirectory(cases)
add_subdirectory(body)
add_subdirectory(ibm)
add_subdirectory(device_rules)
# Bad input to the drivers: exit code 1 and one message (issue 6).
if(TARGET truck_gust AND TARGET crosswind_case AND TARGET yaw_sweep)
  add_subdirectory(input)
endif()
