#pragma once
/// \file quasi_steady_fixed_attitude.hpp
/// \brief The paper's one-way comparison with quasi-steady aerodynamics: the wind and yaw
/// angle are those of a vehicle assumed to run straight along the track at its nominal
/// speed, whatever the vehicle dynamics make of the loads.

#include <cmath>

#include <crosswind/aero/aero_contract.hpp>
#include <crosswind/aero/quasi_steady.hpp>
#include <crosswind/aero/relative_wind.hpp>
#include <crosswind/core/error.hpp>
#include <crosswind/core/exchange.hpp>
#include <crosswind/wind/crosswind_band.hpp>

namespace crosswind::aero {

/// \brief Quasi-steady loads of a vehicle at X(t) = X0 + U0·t, ψ = V = r = 0: the relative
/// wind is a = (−U0, Vcw(X0 + U0·t)).
class QuasiSteadyFixedAttitude {
public:
  static constexpr const char* name = "quasi_steady_fixed_attitude";

  /// \param params coefficients and reference quantities (validated)
  /// \param band the ground-fixed crosswind
  /// \param X0 ground X of the CG at t = 0 [m]
  /// \param U0 nominal forward speed [m/s], >= 0
  QuasiSteadyFixedAttitude(const QuasiSteadyParams& params, const wind::CrosswindBand& band, double X0, double U0)
      : p_(params), band_(band), X0_(X0), U0_(U0) {
    validate(p_);
    CROSSWIND_REQUIRE(std::isfinite(X0), "fixed-attitude start position X0 must be finite, got {} m", X0);
    CROSSWIND_REQUIRE(std::isfinite(U0) && U0 >= 0.0, "fixed-attitude nominal speed U0 must be >= 0, got {} m/s",
                      U0);
  }

  /// \brief Loads at time k.t; the rest of the kinematics is ignored on purpose.
  AeroLoads evaluate(const BodyKinematics& k) const {
    const double Vcw = band_(X0_ + U0_ * k.t, k.t);
    return quasi_steady_loads(p_, relative_wind(Vcw, 0.0, 1.0, U0_, 0.0), Vcw);
  }

  const QuasiSteadyParams& params() const { return p_; }

private:
  QuasiSteadyParams p_;
  wind::CrosswindBand band_;
  double X0_;
  double U0_;
};

static_assert(check_valid_aero_provider<QuasiSteadyFixedAttitude>());

} // namespace crosswind::aero
