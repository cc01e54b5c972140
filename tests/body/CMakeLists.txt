# Signed-distance bodies: closed forms, the truck, STL surfaces (validation, label ibm);
# the body contract, STL input errors and the .vtp export (unit).
crosswind_add_test(test_body_ibm SOURCES test_primitives.cpp test_truck.cpp test_distance_field.cpp
                   test_stl_distance.cpp test_surface_mesher.cpp LABELS ibm)
crosswind_add_test(test_body_unit SOURCES test_body_contract.cpp test_stl_errors.cpp test_vtp.cpp LABELS unit)
