#pragma once
/// \file boundary.hpp
/// \brief The boundary conditions of the flow's box and the inflow policy family.

#include <crosswind/flow/boundary/boundary_conditions.hpp>
#include <crosswind/flow/boundary/box_boundary.hpp>
#include <crosswind/flow/boundary/inflow_contract.hpp>
#include <crosswind/flow/boundary/uniform_inflow.hpp>
