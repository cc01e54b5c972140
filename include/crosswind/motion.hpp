#pragma once
/// \file motion.hpp
/// \brief The mesh-motion policies: how the flow's grid and the body in it follow the vehicle.
#include <crosswind/motion/fixed_attitude.hpp>
#include <crosswind/motion/motion_contract.hpp>
#include <crosswind/motion/moving_body.hpp>
#include <crosswind/motion/rotating_frame.hpp>
