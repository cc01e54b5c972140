#pragma once
/// \file moving_body.hpp
/// \brief Two-way mesh motion: the grid translates with the vehicle's centre of gravity, and
/// the body yaws inside it (motion_contract.hpp) — the Cartesian counterpart of the paper's
/// vehicle-fixed frame with its grid deformed by the yaw (ALE).
///
/// The grid origin is the CG, so the body turns about the grid origin only; the grid moves
/// over the ground at the CG's velocity, (Vx, Vy) = R(ψ) (U, V). The body's rigid velocity
/// in the grid is then ω × (x − x_CG) with ω = r: its sideslip and drift reach the flow
/// through the inflow, which is the still air seen from the moving grid.

#include <crosswind/motion/motion_contract.hpp>

namespace crosswind::motion {

/// \brief The grid follows the CG; the body yaws in it.
struct MovingBody {
  static constexpr const char* name = "moving_body";

  FrameKinematics frame(const BodyKinematics& k) const {
    FrameKinematics f = following_cg(k);
    f.body_yaw = k.psi;
    f.body_yaw_rate = k.r;
    return f;
  }
};

static_assert(check_valid_mesh_motion<MovingBody>());

} // namespace crosswind::motion
