crosswind_add_test(test_core SOURCES test_math_compat.cpp test_crosswind_band.cpp test_cell_loop.cpp LABELS unit)
