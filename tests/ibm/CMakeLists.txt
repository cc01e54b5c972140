# Immersed-boundary validation (label ibm).
crosswind_add_test(test_ibm_cylinder SOURCES test_ibm_cylinder.cpp LABELS ibm)
crosswind_add_test(test_ibm_frames SOURCES test_ibm_frames.cpp LABELS ibm)
# 3-D, about 10 minutes on two cores: label long (run with ctest -L long).
crosswind_add_test(test_ibm_sphere SOURCES test_ibm_sphere.cpp LABELS long)
