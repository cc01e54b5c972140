#pragma once
/// \file central2.hpp
/// \brief Second-order central scheme: linear interpolation between points i and i+1.
///
///   q_f = q_i + (q_{i+1} − q_i)(x_f − x_i)/(x_{i+1} − x_i).
///
/// With the divergence form and the mass-consistent advecting velocities of
/// convective_term.hpp this conserves momentum on any grid and kinetic energy on a uniform
/// grid (the discrete operator is skew-symmetric there). On a stretched grid the faces of a
/// staggered control volume in the transverse directions (cell-centre to cell-centre) are not
/// midway between the points, the weights differ from ½ and the kinetic-energy balance has a
/// residual that scales with the local stretching rate; the arithmetic mean would restore it
/// at the cost of first-order interpolation error there.

#include <crosswind/flow/convection/convection_contract.hpp>

namespace crosswind::flow::convection {

struct Central2 {
  static constexpr int stencil_half_width = 1;
  static constexpr const char* name = "central2";

  template <class Scalar>
  KOKKOS_FORCEINLINE_FUNCTION Scalar face_value(const FaceStencil<Scalar>& s) const {
    return s.q[1] + (s.q[2] - s.q[1]) * s.t;  // t = (x_f − x_i)/(x_{i+1} − x_i), precomputed
  }
};

} // namespace crosswind::flow::convection
