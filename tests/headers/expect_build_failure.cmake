# cmake -DBUILD_DIR=... -DTARGET=... [-DCONFIG=...] -P expect_build_failure.cmake
# Builds one target that must not compile. Prints the build output only when the build
# failed, so the test's PASS_REGULAR_EXPRESSION can only match a real compile failure.
set(config_args "")
if(CONFIG)
  set(config_args --config "${CONFIG}")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${BUILD_DIR}" --target "${TARGET}" ${config_args}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(rc EQUAL 0)
  message(FATAL_ERROR "${TARGET} compiled, but it must be rejected at compile time")
endif()
message("${TARGET} failed to compile, as expected; compiler output:\n${out}")
