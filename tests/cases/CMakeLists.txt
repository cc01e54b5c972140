# The flow case files (coupling/flow_case.hpp) and the case runner (examples/crosswind_case).
crosswind_add_test(test_flow_case SOURCES test_flow_case.cpp LABELS unit)
if(TARGET test_flow_case)
  target_compile_definitions(test_flow_case PRIVATE CROSSWIND_CASES_DIR="${PROJECT_SOURCE_DIR}/examples/cases")
endif()

if(TARGET crosswind_case)
  # End to end through the executable: the runner's Taylor–Green error equals the library
  # solver's, and a rerun from the written case.toml reproduces history.csv.
  crosswind_add_test(test_flow_case_runner SOURCES test_flow_case_runner.cpp LABELS smoke)
  target_compile_definitions(test_flow_case_runner PRIVATE
    CROSSWIND_CASE_EXE="$<TARGET_FILE:crosswind_case>"
    CROSSWIND_CASES_DIR="${PROJECT_SOURCE_DIR}/examples/cases"
    CROSSWIND_CASE_OUT="${CMAKE_CURRENT_BINARY_DIR}/runner-out")
  add_dependencies(test_flow_case_runner crosswind_case)

  # A small cavity with every output switched on; check_outputs.cmake reads them back.
  set(cavity_out "${CMAKE_CURRENT_BINARY_DIR}/cavity-smoke")
  add_test(NAME smoke.crosswind_case_cavity
           COMMAND crosswind_case "${PROJECT_SOURCE_DIR}/examples/cases/cavity_re100.toml" --quiet --out "${cavity_out}"
                   --set grid.x.cells=16 --set grid.y.cells=16 --set "domain.hi=[1.0, 1.0, 0.125]"
                   --set time.t_end=0.5 --set output.vtk_interval=0.25 --set output.probe_interval=0.1
                   --set "output.line_points=[17, 9]")
  set_tests_properties(smoke.crosswind_case_cavity PROPERTIES LABELS smoke TIMEOUT 60 FIXTURES_SETUP crosswind_case_cavity)
  add_test(NAME smoke.crosswind_case_cavity_outputs
           COMMAND "${CMAKE_COMMAND}" "-DOUT=${cavity_out}" -DSTEM=cavity_re100 -DEND=0.5
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/check_outputs.cmake")
  set_tests_properties(smoke.crosswind_case_cavity_outputs PROPERTIES LABELS smoke FIXTURES_REQUIRED crosswind_case_cavity)

  # Bad input: exit code 1 and one message naming the key.
  add_test(NAME smoke.crosswind_case_rejects_bad_scheme
           COMMAND crosswind_case "${PROJECT_SOURCE_DIR}/examples/cases/taylor_green_periodic.toml" --quiet
                   --set scheme.convection=quick --out "${CMAKE_CURRENT_BINARY_DIR}/bad-scheme")
  set_tests_properties(smoke.crosswind_case_rejects_bad_scheme PROPERTIES LABELS smoke WILL_FAIL TRUE)
  add_test(NAME smoke.crosswind_case_bad_scheme_message
           COMMAND "${CMAKE_COMMAND}" "-DEXE=$<TARGET_FILE:crosswind_case>" -DRC=1
                   "-DARGS=${PROJECT_SOURCE_DIR}/examples/cases/taylor_green_periodic.toml;--set;scheme.convection=quick"
                   "-DEXPECT=case key 'scheme.convection': unknown value \"quick\" \\(expected \"central2\", \"upwind1\", \"blended\", \"kawamura_kuwahara3\" or \"zoned\"\\)"
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/check_exit.cmake")
  set_tests_properties(smoke.crosswind_case_bad_scheme_message PROPERTIES LABELS smoke)
  # A run that blows up: exit code 2; the blow-up guard (time.cfl_limit, default 1) stops
  # the first step, naming the step, time, cell and position, and snapshots the flow. (A
  # fixed time.dt above the stability limit of the start is bad input, exit code 1,
  # tests/input: the step here is time.cfl = 20 times that limit.)
  add_test(NAME smoke.crosswind_case_reports_blow_up
           COMMAND "${CMAKE_COMMAND}" "-DEXE=$<TARGET_FILE:crosswind_case>" -DRC=2
                   "-DARGS=${PROJECT_SOURCE_DIR}/examples/cases/taylor_green_periodic.toml;--quiet;--set;time.dt=0.0;--set;time.cfl=20.0;--set;time.t_end=200.0;--out;${CMAKE_CURRENT_BINARY_DIR}/blow-up"
                   "-DEXPECT=the run failed at step 1 \\(t = [0-9.]+ s\\): the CFL number reached [0-9.]+ \\(limit time.cfl_limit = 1\\) in cell \\([0-9]+, [0-9]+, [0-9]+\\) at \\(x, y, z\\) = \\([-0-9., ]+\\).* the flow as it failed: .*taylor_green_periodic_failed_000001.vtr"
                   "-DKEPT=${CMAKE_CURRENT_BINARY_DIR}/blow-up/vtk/taylor_green_periodic_failed_000001.vtr"
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/check_exit.cmake")
  # With the guard's limit out of reach, the kinetic-energy check is the fallback: the
  # flow no longer finite, the history so far kept.
  add_test(NAME smoke.crosswind_case_reports_non_finite
           COMMAND "${CMAKE_COMMAND}" "-DEXE=$<TARGET_FILE:crosswind_case>" -DRC=2
                   "-DARGS=${PROJECT_SOURCE_DIR}/examples/cases/taylor_green_periodic.toml;--quiet;--set;time.dt=0.0;--set;time.cfl=20.0;--set;time.t_end=200.0;--set;time.cfl_limit=1e250;--out;${CMAKE_CURRENT_BINARY_DIR}/non-finite"
                   "-DEXPECT=the run failed at step [0-9]+ \\(t = [0-9.e+]+ s\\): the (flow is no longer finite|flow blew up: (u|v|w|p|nu_t) = )"
                   "-DKEPT=${CMAKE_CURRENT_BINARY_DIR}/non-finite/history.csv"
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/check_exit.cmake")
  set_tests_properties(smoke.crosswind_case_reports_blow_up smoke.crosswind_case_reports_non_finite
                       PROPERTIES LABELS smoke TIMEOUT 60)
  # The blow-up guard in a run with checkpoints: a CFL limit the cavity passes at step 27;
  # the message, the snapshot of the failed flow, the checkpoints kept, a restart that
  # meets the same failure.
  add_test(NAME smoke.crosswind_case_blow_up_guard
           COMMAND "${CMAKE_COMMAND}" "-DEXE=$<TARGET_FILE:crosswind_case>"
                   "-DCASE=${PROJECT_SOURCE_DIR}/examples/cases/cavity_re100.toml"
                   "-DOUT=${CMAKE_CURRENT_BINARY_DIR}/blow-up-guard"
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/check_blow_up.cmake")
  set_tests_properties(smoke.crosswind_case_blow_up_guard PROPERTIES LABELS smoke TIMEOUT 60)
  # Killed with SIGKILL at five points and restarted each time (one past a corrupted, one
  # past a truncated checkpoint): every output but timing.csv is byte-identical to an
  # uninterrupted run's.
  add_test(NAME smoke.crosswind_case_restart_is_bitwise
           COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/check_restart.py" "$<TARGET_FILE:crosswind_case>"
                   "${PROJECT_SOURCE_DIR}/examples/cases" "${CMAKE_CURRENT_BINARY_DIR}/restart")
  set_tests_properties(smoke.crosswind_case_restart_is_bitwise PROPERTIES LABELS smoke TIMEOUT 120)
  # Bodies ([[body]]): exit code 1 and the message naming the body, passed through from the
  # forcing (a body outside the domain) or from the schema (an unknown kind, a missing STL).
  set(cyl_case "${PROJECT_SOURCE_DIR}/examples/cases/cylinder_re40.toml")
  add_test(NAME smoke.crosswind_case_body_outside_domain
           COMMAND "${CMAKE_COMMAND}" "-DEXE=$<TARGET_FILE:crosswind_case>" -DRC=1
                   "-DARGS=${cyl_case};--quiet;--out;${CMAKE_CURRENT_BINARY_DIR}/body-outside;--set;body=[{name = \"ball\", kind = \"sphere\", radius = 0.5, position = [100.0, 0.0, 0.0]}]"
                   "-DEXPECT=body\\[0\\] 'ball': ibm: the body reaches no cell of the grid. it is outside the domain"
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/check_exit.cmake")
  add_test(NAME smoke.crosswind_case_body_near_face
           COMMAND "${CMAKE_COMMAND}" "-DEXE=$<TARGET_FILE:crosswind_case>" -DRC=1
                   "-DARGS=${cyl_case};--quiet;--out;${CMAKE_CURRENT_BINARY_DIR}/body-near-face;--set;body=[{name = \"ball\", kind = \"sphere\", radius = 0.9, position = [0.0, 19.6, 0.0]}]"
                   "-DEXPECT=body\\[0\\] 'ball': ibm: the body .* reaches the cell next to the domain boundary"
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/check_exit.cmake")
  add_test(NAME smoke.crosswind_case_body_unknown_kind
           COMMAND "${CMAKE_COMMAND}" "-DEXE=$<TARGET_FILE:crosswind_case>" -DRC=1
                   "-DARGS=${cyl_case};--quiet;--set;body=[{name = \"wing\", kind = \"aerofoil\"}]"
                   "-DEXPECT=body\\[0\\] 'wing': unknown kind \"aerofoil\" \\(expected \"sphere\", \"box\", \"cylinder\", \"truck\" or \"stl\"\\)"
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/check_exit.cmake")
  add_test(NAME smoke.crosswind_case_body_missing_stl
           COMMAND "${CMAKE_COMMAND}" "-DEXE=$<TARGET_FILE:crosswind_case>" -DRC=1
                   "-DARGS=${cyl_case};--quiet;--set;body=[{name = \"hull\", kind = \"stl\", path = \"hull.stl\"}]"
                   "-DEXPECT=body\\[0\\] 'hull': cannot read the STL file '.*/examples/cases/hull.stl'"
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/check_exit.cmake")
  set_tests_properties(smoke.crosswind_case_body_outside_domain smoke.crosswind_case_body_near_face
                       smoke.crosswind_case_body_unknown_kind smoke.crosswind_case_body_missing_stl
                       PROPERTIES LABELS smoke TIMEOUT 60)
  # A moving body that leaves its forcing region: exit code 2, the body named.
  add_test(NAME smoke.crosswind_case_body_leaves_region
           COMMAND "${CMAKE_COMMAND}" "-DEXE=$<TARGET_FILE:crosswind_case>" -DRC=2
                   "-DARGS=${cyl_case};--quiet;--out;${CMAKE_CURRENT_BINARY_DIR}/body-leaves;--set;time.max_steps=400;--set;body=[{name = \"cyl\", kind = \"cylinder\", radius = 0.5, length = 4.0, velocity = [-1.0, 0.0, 0.0], region_lo = [-0.7, -1.0, -1.0], region_hi = [0.7, 1.0, 1.0]}]"
                   "-DEXPECT=the run failed at step [0-9]+ .*body\\[0\\] 'cyl': ibm: the body reaches the edge of its forcing region"
                   "-DKEPT=${CMAKE_CURRENT_BINARY_DIR}/body-leaves/body_cyl.csv"
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/check_exit.cmake")
  set_tests_properties(smoke.crosswind_case_body_leaves_region PROPERTIES LABELS smoke TIMEOUT 60)
endif()
