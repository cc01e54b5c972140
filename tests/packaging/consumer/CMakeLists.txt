# A downstream project, as a user of crosswind writes it. The packaging tests configure,
# build and run it three ways (tests/packaging/CMakeLists.txt):
#   cmake -S . -B b -Dcrosswind_DIR=<crosswind build dir>          # build tree
#   cmake -S . -B b -DCMAKE_PREFIX_PATH=<install prefix>            # install tree
#   cmake -S . -B b -DCROSSWIND_SOURCE_DIR=<crosswind checkout>     # add_subdirectory
# each with -DKokkos_DIR=<the Kokkos crosswind was configured with>.
cmake_minimum_required(VERSION 3.21)
project(crosswind_consumer LANGUAGES CXX)

set(CROSSWIND_SOURCE_DIR "" CACHE PATH "crosswind sources to add_subdirectory (empty: find_package)")
set(CROSSWIND_EXPECTED_VERSION "" CACHE STRING "Version the program must report (empty: any)")

if(CROSSWIND_SOURCE_DIR)
  # crosswind is not the top-level project here: its tests, examples and benchmarks are off.
  add_subdirectory("${CROSSWIND_SOURCE_DIR}" crosswind-build)
else()
  find_package(crosswind ${CROSSWIND_EXPECTED_VERSION} REQUIRED)
endif()

add_executable(crosswind_consumer main.cpp)
target_link_libraries(crosswind_consumer PRIVATE crosswind::crosswind)
if(CROSSWIND_EXPECTED_VERSION)
  target_compile_definitions(crosswind_consumer PRIVATE
    CROSSWIND_CONSUMER_EXPECTED_VERSION="${CROSSWIND_EXPECTED_VERSION}")
endif()

enable_testing()
add_test(NAME crosswind_consumer COMMAND crosswind_consumer)
