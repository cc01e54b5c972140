#pragma once
/// \file steering.hpp
/// \brief The steering-system family: contract, `PaperSteering`.

#include <crosswind/vehicle/steering/paper_steering.hpp>
#include <crosswind/vehicle/steering/steering_contract.hpp>
