add_executable(truck_gust main.cpp)
target_link_libraries(truck_gust PRIVATE crosswind::crosswind crosswind_build_flags)
target_compile_definitions(truck_gust PRIVATE CROSSWIND_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

add_test(NAME smoke.truck_gust
         COMMAND truck_gust --preset smoke --variants quasi-steady,quasi-steady-fixed,strip
                 --out "${CMAKE_CURRENT_BINARY_DIR}/smoke-out")
set_tests_properties(smoke.truck_gust PROPERTIES LABELS smoke TIMEOUT 120 FIXTURES_SETUP truck_gust_smoke)
add_test(NAME smoke.truck_gust_outputs
         COMMAND "${CMAKE_COMMAND}" "-DOUT=${CMAKE_CURRENT_BINARY_DIR}/smoke-out" -DEND=6
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/check_outputs.cmake")
set_tests_properties(smoke.truck_gust_outputs PROPERTIES LABELS smoke FIXTURES_REQUIRED truck_gust_smoke)
# The case.toml a run writes is a complete case: run from it, the same summary comes out.
add_test(NAME smoke.truck_gust_case_file_reruns
         COMMAND "${CMAKE_COMMAND}" "-DEXE=$<TARGET_FILE:truck_gust>" "-DFIRST=${CMAKE_CURRENT_BINARY_DIR}/smoke-out"
                 "-DSECOND=${CMAKE_CURRENT_BINARY_DIR}/smoke-rerun" -P "${CMAKE_CURRENT_SOURCE_DIR}/check_rerun.cmake")
set_tests_properties(smoke.truck_gust_case_file_reruns PROPERTIES LABELS smoke FIXTURES_REQUIRED truck_gust_smoke
                     TIMEOUT 120)
add_test(NAME smoke.truck_gust_rejects_unknown_key
         COMMAND truck_gust --preset smoke --set vehicle.mas=1 --out "${CMAKE_CURRENT_BINARY_DIR}/smoke-bad")
set_tests_properties(smoke.truck_gust_rejects_unknown_key PROPERTIES LABELS smoke
                     PASS_REGULAR_EXPRESSION "unknown case key 'vehicle.mas'")
# The LES variants on the smoke grid, then a replay of the coupled run's held loads.
add_test(NAME smoke.truck_gust_les
         COMMAND truck_gust --preset smoke --variants coupled,one-way --quiet
                 --out "${CMAKE_CURRENT_BINARY_DIR}/smoke-les")
set_tests_properties(smoke.truck_gust_les PROPERTIES LABELS smoke TIMEOUT 300 FIXTURES_SETUP truck_gust_les)
add_test(NAME smoke.truck_gust_les_outputs
         COMMAND "${CMAKE_COMMAND}" "-DOUT=${CMAKE_CURRENT_BINARY_DIR}/smoke-les" -DEND=6
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/check_les_outputs.cmake")
set_tests_properties(smoke.truck_gust_les_outputs PROPERTIES LABELS smoke FIXTURES_REQUIRED truck_gust_les)
add_test(NAME smoke.truck_gust_replay_reproduces_coupled
         COMMAND "${CMAKE_COMMAND}" "-DEXE=$<TARGET_FILE:truck_gust>" "-DOUT=${CMAKE_CURRENT_BINARY_DIR}/smoke-les" -DEND=6
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/check_replay.cmake")
set_tests_properties(smoke.truck_gust_replay_reproduces_coupled PROPERTIES LABELS smoke FIXTURES_REQUIRED truck_gust_les
                     TIMEOUT 120)
# body.stl replaces the simplified truck in the flow.
add_test(NAME smoke.truck_gust_stl_body
         COMMAND "${CMAKE_COMMAND}" "-DEXE=$<TARGET_FILE:truck_gust>" "-DOUT=${CMAKE_CURRENT_BINARY_DIR}/smoke-stl"
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/check_stl_body.cmake")
set_tests_properties(smoke.truck_gust_stl_body PROPERTIES LABELS smoke TIMEOUT 120)
# The two-way coupled result converges as the flow step is halved (three smoke runs, about 45 s).
add_test(NAME verification.truck_gust_coupled_dt_convergence
         COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/check_dt_convergence.py" "$<TARGET_FILE:truck_gust>"
                 "${CMAKE_CURRENT_BINARY_DIR}/dt-convergence")
set_tests_properties(verification.truck_gust_coupled_dt_convergence PROPERTIES LABELS verification TIMEOUT 600)
# The coupled variant in the rotating frame (les.mesh_motion) on the smoke grid.
add_test(NAME smoke.truck_gust_les_rotating_frame
         COMMAND truck_gust --preset smoke --variants coupled --quiet --set les.mesh_motion=rotating_frame --out "${CMAKE_CURRENT_BINARY_DIR}/smoke-rotating")
set_tests_properties(smoke.truck_gust_les_rotating_frame PROPERTIES LABELS smoke TIMEOUT 300)
# Killed with SIGKILL at five points and restarted each time (two of them past a corrupted
# checkpoint), the smoke run writes the same files as an uninterrupted one, byte for byte.
add_test(NAME smoke.truck_gust_restart_is_bitwise
         COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/check_restart.py" "$<TARGET_FILE:truck_gust>"
                 "${CMAKE_CURRENT_BINARY_DIR}/restart")
set_tests_properties(smoke.truck_gust_restart_is_bitwise PROPERTIES LABELS smoke TIMEOUT 400)
# The blow-up guard stops a variant whose CFL number passes les.cfl_limit (naming the step,
# time and cell), snapshots the flow, keeps the checkpoints; a restart fails alike.
add_test(NAME smoke.truck_gust_blow_up_guard
         COMMAND "${CMAKE_COMMAND}" "-DEXE=$<TARGET_FILE:truck_gust>" "-DOUT=${CMAKE_CURRENT_BINARY_DIR}/blow-up"
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/check_blow_up.cmake")
set_tests_properties(smoke.truck_gust_blow_up_guard PROPERTIES LABELS smoke TIMEOUT 200)
