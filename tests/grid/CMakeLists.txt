crosswind_add_test(test_grid SOURCES test_axis.cpp test_rectilinear_grid.cpp test_halo_exchange.cpp LABELS unit)
