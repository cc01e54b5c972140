# The parts of scripts/device_check.sh that need no GPU: comparing a run with a reference
# (scripts/compare_runs.py) and the benchmark tables (scripts/device_report.py), on the
# host's outputs.
if(TARGET truck_gust)
  add_test(NAME smoke.device_check_compare_runs
           COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/check_device_tools.py" compare
                   "${PROJECT_BINARY_DIR}/examples/truck_gust/smoke-les" "${CMAKE_CURRENT_BINARY_DIR}/compare")
  set_tests_properties(smoke.device_check_compare_runs PROPERTIES LABELS smoke FIXTURES_REQUIRED truck_gust_les
                       TIMEOUT 60)
endif()
if(TARGET bench_flow AND TARGET bench_truck_gust)
  add_test(NAME smoke.device_check_report
           COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/check_device_tools.py" report
                   "$<TARGET_FILE:bench_flow>" "$<TARGET_FILE:bench_truck_gust>" "${CMAKE_CURRENT_BINARY_DIR}/report")
  set_tests_properties(smoke.device_check_report PROPERTIES LABELS smoke TIMEOUT 120)
endif()
