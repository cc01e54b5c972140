# Unit tests of the tire-model family (contract, members, file formats) and the physics
# checks against hand calculations from the PAC2002 formulas (label verification).
crosswind_add_test(test_tire
  SOURCES test_tire_contract.cpp test_tire_linear.cpp test_tire_pac2002_file.cpp test_tire_table.cpp
  LABELS unit)
crosswind_add_test(test_tire_verification
  SOURCES test_tire_verification.cpp
  LABELS verification)
