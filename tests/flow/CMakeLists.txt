crosswind_add_test(test_flow_contracts SOURCES test_convection_contract.cpp test_sgs_contract.cpp
                   test_boundary_conditions.cpp test_flux_form_loop.cpp LABELS unit)
crosswind_add_test(test_flow_verification SOURCES test_convection_verification.cpp test_convection_stretched.cpp
                   test_sgs_verification.cpp
                   LABELS verification)
