#pragma once
/// \file rotating_frame.hpp
/// \brief Two-way mesh motion in a vehicle-fixed frame: the grid's origin follows the
/// vehicle's centre of gravity and its axes turn with the vehicle (motion_contract.hpp) —
/// the paper's vehicle-fixed frame, without its grid deformation.
///
/// The grid origin is the CG and the grid axes are the body axes: frame yaw ψ_f = ψ, rate
/// Ω = r. The body is therefore fixed in the grid (body yaw 0, rate 0), so neither its
/// staircase nor the SGS wall distance changes as the vehicle yaws. The price is the
/// rotating frame's inertial terms in the flow (−2Ω×u − Ω×(Ω×x) − Ω̇×x besides the origin's
/// −a_O; flow::LesSolver::set_frame_rotation), and the inflow of still air seen from a
/// turning frame, R(ψ)ᵀ(−V) − Ω ẑ × x (flow/boundary/gust_inflow.hpp).

#include <crosswind/motion/motion_contract.hpp>

namespace crosswind::motion {

/// \brief The grid follows the CG and turns with the body; the body is fixed in it.
struct RotatingFrame {
  static constexpr const char* name = "rotating_frame";

  FrameKinematics frame(const BodyKinematics& k) const {
    FrameKinematics f = following_cg(k);
    f.frame_yaw = k.psi;
    f.frame_yaw_rate = k.r;
    return f;
  }
};

static_assert(check_valid_mesh_motion<RotatingFrame>());

} // namespace crosswind::motion
