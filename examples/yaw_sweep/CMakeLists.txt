# yaw_sweep: steady yawed LES of the truck, Cs(beta), Cym(beta) fitted as eqs 13-14, and the
# side-force distribution along the body for the strip-theory provider.
add_executable(yaw_sweep main.cpp)
target_link_libraries(yaw_sweep PRIVATE crosswind::crosswind crosswind_build_flags)

# The smoke preset (3 angles on the 32 x 16 x 16 grid), then its outputs checked and read back
# by truck_gust's quasi-steady and strip variants (check_sweep.py says what and why).
add_test(NAME smoke.yaw_sweep
         COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/check_sweep.py" "$<TARGET_FILE:yaw_sweep>"
                 "$<TARGET_FILE:truck_gust>" "${CMAKE_CURRENT_BINARY_DIR}/smoke-out")
set_tests_properties(smoke.yaw_sweep PROPERTIES LABELS smoke TIMEOUT 300)
add_test(NAME smoke.yaw_sweep_rejects_bad_key
         COMMAND yaw_sweep --preset smoke --set sweep.beta=[0.0] --out "${CMAKE_CURRENT_BINARY_DIR}/smoke-bad")
set_tests_properties(smoke.yaw_sweep_rejects_bad_key PROPERTIES LABELS smoke
                     PASS_REGULAR_EXPRESSION "unknown case key 'sweep.beta'")
add_test(NAME smoke.yaw_sweep_rejects_bad_angles
         COMMAND yaw_sweep --preset smoke --set "sweep.beta_deg=[0.0, 30.0, 15.0]" --out "${CMAKE_CURRENT_BINARY_DIR}/smoke-bad")
set_tests_properties(smoke.yaw_sweep_rejects_bad_angles PROPERTIES LABELS smoke
                     PASS_REGULAR_EXPRESSION "sweep.beta_deg must be increasing")
