# Immersed-boundary validation (label ibm).
crosswind_add_test(test_ibm_cylinder SOURCES test_ibm_cylinder.cpp LABELS ibm)
