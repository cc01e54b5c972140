crosswind_add_test(test_io SOURCES test_case_config.cpp test_csv.cpp test_truck_gust_case.cpp LABELS unit)
crosswind_add_test(test_io_checkpoint SOURCES test_checkpoint.cpp LABELS unit)
crosswind_add_test(test_io_output SOURCES test_vtk_output.cpp test_probes.cpp LABELS unit)
