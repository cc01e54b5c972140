#pragma once
/// \file tire.hpp
/// \brief The tire-model policy family: the contract (`is_tire_model_v`,
/// `check_valid_tire_model`) and its members `Linear`, `MagicFormula` (PAC2002, with the
/// TOML loader `load_pac2002`) and `Table` (bilinear lookup from CSV).

#include <crosswind/vehicle/tire/linear.hpp>
#include <crosswind/vehicle/tire/magic_formula.hpp>
#include <crosswind/vehicle/tire/pac2002_file.hpp>
#include <crosswind/vehicle/tire/pac2002_params.hpp>
#include <crosswind/vehicle/tire/table.hpp>
#include <crosswind/vehicle/tire/tire_contract.hpp>
