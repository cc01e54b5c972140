#pragma once
/// \file driver.hpp
/// \brief The driver-model family: contract, `None`, `Yoshimoto`.

#include <crosswind/vehicle/driver/driver_contract.hpp>
#include <crosswind/vehicle/driver/none.hpp>
#include <crosswind/vehicle/driver/yoshimoto.hpp>
