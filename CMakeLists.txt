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
# With a CUDA Kokkos the C++ compiler must be the host compiler: Kokkos' launcher then sends
# the translation units that use Kokkos to nvcc_wrapper and the TOML parser, which nvcc
# cannot compile, to the host compiler (docs/architecture.md, "Host and device code").
get_filename_component(crosswind_cxx_name "${CMAKE_CXX_COMPILER}" NAME)
if(Kokkos_ENABLE_CUDA AND crosswind_cxx_name STREQUAL "nvcc_wrapper")
  message(FATAL_ERROR "CMAKE_CXX_COMPILER is nvcc_wrapper: with a CUDA Kokkos, give crosswind the host compiler "
                      "instead (e.g. -DCMAKE_CXX_COMPILER=g++-11, or the compiler nvcc_wrapper wraps); Kokkos' "
                      "kokkos_launch_compiler compiles the kernels with nvcc_wrapper, and the TOML parser "
                      "(crosswind_toml_parser) must be compiled by the host compiler")
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(tomlplusplus REQUIRED)
include(cmake/crosswindKokkosFixup.cmake)

configure_file(cmake/config.hpp.in "${PROJECT_BINARY_DIR}/include/crosswind/config.hpp" @ONLY)

# The TOML parser (io/toml_parser.hpp, the only header that includes toml++): one translation
# unit compiled by the host compiler, without Kokkos, as toml++ does not compile with nvcc and
# a CUDA Kokkos sends every translation unit that links it to nvcc. The headers reach it
# through the declarations in io/case_node.hpp.
file(CONFIGURE OUTPUT "${PROJECT_BINARY_DIR}/src/toml_parser.cpp"
     CONTENT "#include <crosswind/io/toml_parser.hpp>\n")
add_library(crosswind_toml_parser STATIC "${PROJECT_BINARY_DIR}/src/toml_parser.cpp")
add_library(crosswind::toml_parser ALIAS crosswind_toml_parser)
set_target_properties(crosswind_toml_parser PROPERTIES EXPORT_NAME toml_parser POSITION_INDEPENDENT_CODE ON)
target_include_directories(crosswind_toml_parser PUBLIC
  "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>"
  "$<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_compile_features(crosswind_toml_parser PUBLIC cxx_std_17)
target_link_libraries(crosswind_toml_parser PUBLIC fmt::fmt PRIVATE tomlplusplus::tomlplusplus)
if(PROJECT_IS_TOP_LEVEL)
  target_compile_options(crosswind_toml_parser PRIVATE -Wall -Wextra -Wpedantic)
endif()
if(CROSSWIND_BUILD_FUZZERS)
  # Coverage-instrumented and sanitized as the fuzz targets are (tests/fuzz), which parse
  # their input through it.
  target_compile_options(crosswind_toml_parser PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                                                       -fno-sanitize-recover=all)
  target_link_options(crosswind_toml_parser INTERFACE -fsanitize=address,undefined)
endif()

add_library(crosswind INTERFACE)
add_library(crosswind::crosswind ALIAS crosswind)
target_include_directories(crosswind INTERFACE
  "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>"
  "$<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_compile_features(crosswind INTERFACE cxx_std_17)
target_link_libraries(crosswind INTERFACE Kokkos::kokkos Eigen3::Eigen fmt::fmt crosswind_toml_parser)
crosswind_fix_kokkos_includes(crosswind)

# Install and export: find_package(crosswind) works from this build tree and from a prefix.
install(TARGETS crosswind crosswind_toml_parser EXPORT crosswindTargets)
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
if(Kokkos_ENABLE_CUDA)
  # nvcc (through Kokkos' nvcc_wrapper, which hands -W options to the host compiler): no
  # -Wpedantic, which warns on every line marker of nvcc's generated host code. A host
  # function called from a kernel is a warning to nvcc (#20011, #20014; #20013 a constexpr
  # host function such as std::max or std::numeric_limits) that would crash or miscompute
  # on the GPU: here it is an error.
  target_compile_options(crosswind_build_flags INTERFACE -Wall -Wextra
                         "SHELL:-Xcudafe --diag_error=20011" "SHELL:-Xcudafe --diag_error=20013"
                         "SHELL:-Xcudafe --diag_error=20014" "SHELL:-Xcudafe --display_error_number")
else()
  target_compile_options(crosswind_build_flags INTERFACE -Wall -Wextra -Wpedantic)
endif()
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
if(CROSSWIND_BUILD_TESTS AND NOT CROSSWIND_TEST_LABELS)
  add_subdirectory(tests/tools)  # after the drivers and benchmarks whose outputs it checks
endif()
if(CROSSWIND_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
