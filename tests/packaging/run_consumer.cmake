# cmake -DCONSUMER_SOURCE_DIR=... -DCONSUMER_BINARY_DIR=... -DGENERATOR=... -DCXX_COMPILER=...
#       [-DMAKE_PROGRAM=...] [-DBUILD_TYPE=...] [-DCONFIG=...] -DCTEST_COMMAND=...
#       [-DCONSUMER_OPTIONS=-Da=1|-Db=2] [-DEXPECT_CROSSWIND_DIR=...] [-DFORBIDDEN_PATHS=p|q]
#       [-DEXPECT_SUBPROJECT=ON] -P run_consumer.cmake
#
# Configures the consumer project in a fresh build directory, builds it, and runs its test.
#   EXPECT_CROSSWIND_DIR: find_package(crosswind) must have used this directory.
#   FORBIDDEN_PATHS:      the consumer's compile commands must not mention these paths
#                         (an install-tree consumer must not see the source or build tree).
#   EXPECT_SUBPROJECT:    crosswind came in by add_subdirectory: none of its tests, examples
#                         or benchmarks may be configured, only the consumer is built.
# Lists arrive "|"-separated: ctest splits test arguments on ";".
cmake_minimum_required(VERSION 3.21)

string(REPLACE "|" ";" options "${CONSUMER_OPTIONS}")
string(REPLACE "|" ";" forbidden "${FORBIDDEN_PATHS}")
set(generator_args -G "${GENERATOR}")
if(MAKE_PROGRAM)
  list(APPEND generator_args "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}")
endif()
set(config_args "")
if(CONFIG)
  set(config_args --config "${CONFIG}")
endif()

file(REMOVE_RECURSE "${CONSUMER_BINARY_DIR}") # no stale cache may hide a packaging error
execute_process(
  COMMAND "${CMAKE_COMMAND}" -S "${CONSUMER_SOURCE_DIR}" -B "${CONSUMER_BINARY_DIR}" ${generator_args}
          "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}" "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}"
          -DCMAKE_EXPORT_COMPILE_COMMANDS=ON
          # Only what the test names may be found: no package registry entry of an old build.
          -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF
          ${options}
  COMMAND_ECHO STDOUT COMMAND_ERROR_IS_FATAL ANY)

file(STRINGS "${CONSUMER_BINARY_DIR}/CMakeCache.txt" cache)
if(EXPECT_CROSSWIND_DIR)
  list(FILTER cache INCLUDE REGEX "^crosswind_DIR:")
  string(REGEX REPLACE "^[^=]*=" "" found "${cache}")
  file(REAL_PATH "${found}" found)
  file(REAL_PATH "${EXPECT_CROSSWIND_DIR}" expected)
  if(NOT found STREQUAL expected)
    message(FATAL_ERROR "find_package(crosswind) used '${found}', expected '${expected}'")
  endif()
  message(STATUS "crosswind_DIR = ${found}")
endif()
if(EXPECT_SUBPROJECT)
  foreach(dir IN ITEMS tests examples benchmarks)
    if(EXISTS "${CONSUMER_BINARY_DIR}/crosswind-build/${dir}")
      message(FATAL_ERROR "crosswind as a subproject configured its ${dir}/; it must only provide the library")
    endif()
  endforeach()
  foreach(option IN ITEMS TESTS EXAMPLES BENCHMARKS)
    if(NOT "CROSSWIND_BUILD_${option}:BOOL=OFF" IN_LIST cache)
      message(FATAL_ERROR "CROSSWIND_BUILD_${option} is not OFF when crosswind is a subproject")
    endif()
  endforeach()
  message(STATUS "crosswind as a subproject: no tests, examples or benchmarks configured")
endif()

execute_process(COMMAND "${CMAKE_COMMAND}" --build "${CONSUMER_BINARY_DIR}" ${config_args}
                COMMAND_ECHO STDOUT COMMAND_ERROR_IS_FATAL ANY)

if(forbidden AND EXISTS "${CONSUMER_BINARY_DIR}/compile_commands.json")
  file(READ "${CONSUMER_BINARY_DIR}/compile_commands.json" commands)
  foreach(path IN LISTS forbidden)
    string(FIND "${commands}" "${path}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "the consumer compiles with '${path}', which it must not see:\n${commands}")
    endif()
  endforeach()
  message(STATUS "compile commands mention none of: ${forbidden}")
endif()

execute_process(COMMAND "${CTEST_COMMAND}" --test-dir "${CONSUMER_BINARY_DIR}" ${config_args} --output-on-failure -V
                COMMAND_ECHO STDOUT COMMAND_ERROR_IS_FATAL ANY)
