cmake_minimum_required(VERSION 3.21)
project(crosswind VERSION 0.1.0 DESCRIPTION "Coupled LES and vehicle dynamics of a truck in crosswind gusts"
        LANGUAGES CXX)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(CROSSWIND_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(CROSSWIND_BUILD_EXAMPLES "Build the example drivers" ${PROJECT_IS_TOP_LEVEL})
option(CROSSWIND_BUILD_BENCHMARKS "Build the Google Benchmark executables" ${PROJECT_IS_TOP_LEVEL})
# Compile-only checks of the headers (tests/headers); the sanitize preset leaves them out,
# as nothing of them runs for a sanitizer to watch.
option(CROSSWIND_BUILD_HEADER_CHECKS "Build the header self-containment and compile-fail tests" ON)
option(CROSSWIND_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (Clang only; scripts/fuzz.sh)" OFF)
# The sanitize preset wants one thread, so that a report names the line and not a worker.
option(CROSSWIND_REQUIRE_SERIAL_KOKKOS "Stop unless the Kokkos found has the Serial backend only" OFF)

# Dependencies. A Kokkos named by the user (Kokkos_ROOT, CMAKE_PREFIX_PATH) wins; otherwise
# the one scripts/setup.sh built into .deps/kokkos; otherwise a system Kokkos.
find_package(Kokkos REQUIRED HINTS "${PROJECT_SOURCE_DIR}/.deps/kokkos")
if(CROSSWIND_REQUIRE_SERIAL_KOKKOS AND NOT Kokkos_DEVICES STREQUAL "SERIAL")
  message(FATAL_ERROR "CROSSWIND_REQUIRE_SERIAL_KOKKOS: the Kokkos in ${Kokkos_DIR} has the backends "
                      "'${Kokkos_DEVICES}'; run scripts/setup.sh --sanitize to build the Serial-only one "
                      "into .deps/kokkos-serial")
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(tomlplusplus REQUIRED)
include(cmake/crosswindKokkosFixup.cmake)

configure_file(cmake/config.hpp.in "${PROJECT_BINARY_DIR}/include/crosswind/config.hpp" @ONLY)

add_library(crosswind INTERFACE)
add_library(crosswind::crosswind ALIAS crosswind)
target_include_directories(crosswind INTERFACE
  "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>"
  "$<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_compile_features(crosswind INTERFACE cxx_std_17)
target_link_libraries(crosswind INTERFACE Kokkos::kokkos Eigen3::Eigen fmt::fmt tomlplusplus::tomlplusplus)
crosswind_fix_kokkos_includes(crosswind)

# Install and export: find_package(crosswind) works from this build tree and from a prefix.
install(TARGETS crosswind EXPORT crosswindTargets)
install(DIRECTORY include/crosswind "${PROJECT_BINARY_DIR}/include/crosswind"
        DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
install(DIRECTORY data/ DESTINATION "${CMAKE_INSTALL_DATADIR}/crosswind")
set(crosswind_cmake_dir "${CMAKE_INSTALL_LIBDIR}/cmake/crosswind")
install(EXPORT crosswindTargets NAMESPACE crosswind:: DESTINATION "${crosswind_cmake_dir}")
export(EXPORT crosswindTargets NAMESPACE crosswind:: FILE "${PROJECT_BINARY_DIR}/crosswindTargets.cmake")
configure_package_config_file(cmake/crosswindConfig.cmake.in "${PROJECT_BINARY_DIR}/crosswindConfig.cmake"
  INSTALL_DESTINATION "${crosswind_cmake_dir}")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/crosswindConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES "${PROJECT_BINARY_DIR}/crosswindConfig.cmake" "${PROJECT_BINARY_DIR}/crosswindConfigVersion.cmake"
              cmake/crosswindKokkosFixup.cmake
        DESTINATION "${crosswind_cmake_dir}")
configure_file(cmake/crosswindKokkosFixup.cmake "${PROJECT_BINARY_DIR}/crosswindKokkosFixup.cmake" COPYONLY)

if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
endif()
# Flags for our own tests, examples and benchmarks only (never exported to users of
# crosswind::crosswind, never a global flag change): warnings, and the host CPU's full
# instruction set. The kernels are compiled here, in these executables (the library is
# header-only), so -march=native decides whether their loops run 2-wide (SSE2, the x86-64
# baseline) or 8-wide (AVX-512); measured on this project's 2-core AMD EPYC at 128^3: the
# convective term 2.5x, the viscous term 1.7x faster (docs/performance.md). A binary built
# so runs only on CPUs with the build machine's instruction set; turn it off to build for
# another machine. -ffp-contract=off: no fused multiply-adds, so that a native build rounds
# as the baseline build does (with FMA, -0.5 + 100 * 0.005 is 1e-17, not 0).
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native CROSSWIND_COMPILER_HAS_MARCH_NATIVE)
set(crosswind_native_default OFF)
if(PROJECT_IS_TOP_LEVEL AND CROSSWIND_COMPILER_HAS_MARCH_NATIVE AND NOT Kokkos_ENABLE_CUDA AND NOT Kokkos_ENABLE_HIP)
  set(crosswind_native_default ON)
endif()
option(CROSSWIND_NATIVE_ARCH "Compile the project's tests, examples and benchmarks with -march=native"
       ${crosswind_native_default})
add_library(crosswind_build_flags INTERFACE)
# -fno-math-errno: sqrt may then compile to the instruction, vectorised, instead of a
# branch to the library for negative arguments to set errno, which nothing here reads (the
# SGS models' loops: Smagorinsky 2.6x, WALE 3.8x faster at 128^3; results unchanged). Host
# compilers only: a CUDA or HIP Kokkos compiles through its own wrapper.
target_compile_options(crosswind_build_flags INTERFACE -Wall -Wextra -Wpedantic)
if(NOT Kokkos_ENABLE_CUDA AND NOT Kokkos_ENABLE_HIP)
  target_compile_options(crosswind_build_flags INTERFACE -fno-math-errno)
endif()
if(CROSSWIND_NATIVE_ARCH)
  target_compile_options(crosswind_build_flags INTERFACE -march=native -ffp-contract=off)
endif()

if(CROSSWIND_BUILD_TESTS)
  enable_testing()  # before the examples and benchmarks, whose smoke tests it registers
endif()
if(CROSSWIND_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(CROSSWIND_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(CROSSWIND_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(CROSSWIND_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
