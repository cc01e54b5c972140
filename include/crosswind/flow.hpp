#pragma once
/// \file flow.hpp
/// \brief The LES flow solver with its policy families: convection schemes, SGS models,
/// boundary conditions, and the exact Taylor–Green field for verification.

#include <crosswind/flow/boundary.hpp>
#include <crosswind/flow/convection.hpp>
#include <crosswind/flow/convective_term.hpp>
#include <crosswind/flow/diffusion.hpp>
#include <crosswind/flow/les_solver.hpp>
#include <crosswind/flow/sgs.hpp>
#include <crosswind/flow/taylor_green.hpp>
