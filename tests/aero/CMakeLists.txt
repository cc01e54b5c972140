# Unit tests of the aero-force providers (label unit), and their physics checks (label
# verification) in a second executable that building test_aero also builds.
crosswind_add_test(test_aero
  SOURCES test_contract.cpp test_odd_polynomial.cpp test_relative_wind.cpp test_quasi_steady.cpp
          test_replay.cpp test_load_distribution.cpp test_motion.cpp test_yaw_sweep.cpp
  LABELS unit)
crosswind_add_test(test_aero_verification
  SOURCES test_strip_theory.cpp test_fit.cpp test_mirror.cpp test_les_provider.cpp
  LABELS verification)
if(TARGET test_aero AND TARGET test_aero_verification)
  add_dependencies(test_aero test_aero_verification)
endif()

# The compile-fail test of the contract checker lives in tests/headers (compile_fail.aero_provider_without_evaluate).
