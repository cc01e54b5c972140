# libFuzzer targets (scripts/fuzz.sh, preset `fuzz`): the STL reader and the truck gust case
# parser on arbitrary bytes, under AddressSanitizer and UndefinedBehaviorSanitizer. Whatever
# the input, only a crosswind::Error may come out.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "CROSSWIND_BUILD_FUZZERS needs Clang's libFuzzer: configure with "
                      "-DCMAKE_CXX_COMPILER=clang++-14 (cmake --preset fuzz)")
endif()

function(crosswind_add_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE crosswind::crosswind crosswind_build_flags)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()

crosswind_add_fuzzer(fuzz_stl fuzz_stl.cpp)
crosswind_add_fuzzer(fuzz_truck_gust_case fuzz_truck_gust_case.cpp)
