# The device rules of the step loop (no allocation, no host copies), checked on the host
# through the Kokkos Tools callbacks.
crosswind_add_test(test_device_rules SOURCES test_step_loop.cpp LABELS unit)
