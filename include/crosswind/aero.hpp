#pragma once
/// \file aero.hpp
/// \brief The aero-force provider family: contract, coefficient polynomials and their fit,
/// relative wind, and the quasi-steady, fixed-attitude, strip-theory and replay providers.

#include <crosswind/aero/aero_contract.hpp>
#include <crosswind/aero/odd_polynomial.hpp>
#include <crosswind/aero/quasi_steady.hpp>
#include <crosswind/aero/quasi_steady_fixed_attitude.hpp>
#include <crosswind/aero/relative_wind.hpp>
#include <crosswind/aero/replay.hpp>
#include <crosswind/aero/strip_theory.hpp>
