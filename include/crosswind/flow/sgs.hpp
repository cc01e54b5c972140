#pragma once
/// \file sgs.hpp
/// \brief The SGS-model family and the eddy-viscosity kernel.

#include <crosswind/flow/sgs/eddy_viscosity.hpp>
#include <crosswind/flow/sgs/no_model.hpp>
#include <crosswind/flow/sgs/sgs_contract.hpp>
#include <crosswind/flow/sgs/smagorinsky.hpp>
#include <crosswind/flow/sgs/wale.hpp>
