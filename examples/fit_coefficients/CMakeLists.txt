# fit_coefficients: fits the odd polynomials Cs(beta), Cym(beta) of eqs 13-14 to a yaw sweep.
add_executable(fit_coefficients main.cpp)
target_link_libraries(fit_coefficients PRIVATE crosswind::crosswind crosswind_build_flags)

add_test(NAME smoke.fit_coefficients_paper_sweep
         COMMAND fit_coefficients "${PROJECT_SOURCE_DIR}/data/aero/paper_polynomial_sweep.csv")
set_tests_properties(smoke.fit_coefficients_paper_sweep PROPERTIES LABELS smoke
                     PASS_REGULAR_EXPRESSION "cs = \\[0\\.10042, 9\\.3349e-06, -4\\.9269e-09\\]")
