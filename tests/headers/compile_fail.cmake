# crosswind_add_compile_fail_test(<test name> SOURCE <file.cpp> EXPECT_REGEX <regex>)
#
# A test that passes when <file.cpp> does NOT compile and the compiler's output matches
# <regex> (typically the static_assert message of a policy checker). The source becomes an
# EXCLUDE_FROM_ALL object target linked to crosswind::crosswind, so a normal build never
# tries it; the test builds that one target in this build tree. WILL_FAIL alone would
# also pass on any unrelated error, so the driver prints the compiler output only when the
# build failed, and PASS_REGULAR_EXPRESSION then requires the expected message in it.
function(crosswind_add_compile_fail_test name)
  cmake_parse_arguments(arg "" "SOURCE;EXPECT_REGEX" "" ${ARGN})
  if(NOT arg_SOURCE OR NOT arg_EXPECT_REGEX)
    message(FATAL_ERROR "crosswind_add_compile_fail_test(${name}): SOURCE and EXPECT_REGEX are required")
  endif()
  string(MAKE_C_IDENTIFIER "crosswind_${name}" target)
  add_library(${target} OBJECT EXCLUDE_FROM_ALL "${arg_SOURCE}")
  target_link_libraries(${target} PRIVATE crosswind::crosswind)
  add_test(NAME ${name}
           COMMAND "${CMAKE_COMMAND}" "-DBUILD_DIR=${PROJECT_BINARY_DIR}" "-DTARGET=${target}" "-DCONFIG=$<CONFIG>"
                   -P "${CMAKE_CURRENT_FUNCTION_LIST_DIR}/expect_build_failure.cmake")
  set_tests_properties(${name} PROPERTIES
    LABELS unit
    PASS_REGULAR_EXPRESSION "${arg_EXPECT_REGEX}"
    RESOURCE_LOCK crosswind_build_tree)
endfunction()
