#pragma once
/// \file upwind1.hpp
/// \brief First-order upwind scheme: q_f = q_i if a >= 0, else q_{i+1}.
///
/// Numerical diffusion |a| h / 2 (h the point spacing); dissipates kinetic energy.

#include <crosswind/flow/convection/convection_contract.hpp>

namespace crosswind::flow::convection {

struct Upwind1 {
  static constexpr int stencil_half_width = 1;
  static constexpr const char* name = "upwind1";

  template <class Scalar>
  KOKKOS_FORCEINLINE_FUNCTION Scalar face_value(const FaceStencil<Scalar>& s) const {
    return s.a >= Scalar(0) ? s.q[1] : s.q[2];
  }
};

} // namespace crosswind::flow::convection
