#pragma once
/// \file convection.hpp
/// \brief The convection-scheme family and the convective-term kernel.

#include <crosswind/flow/convection/blended.hpp>
#include <crosswind/flow/convection/central2.hpp>
#include <crosswind/flow/convection/convection_contract.hpp>
#include <crosswind/flow/convection/kawamura_kuwahara3.hpp>
#include <crosswind/flow/convection/upwind1.hpp>
#include <crosswind/flow/convection/zoned.hpp>
#include <crosswind/flow/convective_term.hpp>
