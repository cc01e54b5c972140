#pragma once
/// \file wale.hpp
/// \brief The WALE model (Nicoud & Ducros 1999):
///   ν_t = (C_w Δ)² (S^d_ij S^d_ij)^{3/2} / [ (S_ij S_ij)^{5/2} + (S^d_ij S^d_ij)^{5/4} ],
///   S^d_ij = ½(g²_ij + g²_ji) − ⅓ δ_ij g²_kk,  g²_ij = g_ik g_kj,  C_w = 0.5.
/// It vanishes for pure shear (g² = 0) and goes as y³ at a wall without damping.

#include <crosswind/core/kokkos_compat.hpp>
#include <crosswind/flow/sgs/sgs_contract.hpp>

namespace crosswind::flow::sgs {

struct Wale {
  static constexpr const char* name = "wale";
  static constexpr bool needs_wall_distance = false;

  double cw = 0.5;  ///< C_w [-] (Nicoud & Ducros' value; 0.325 is also common)

  template <class Scalar>
  KOKKOS_FORCEINLINE_FUNCTION Scalar nu_t(const CellState<Scalar>& s) const {
    Scalar g2[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        g2[i][j] = 0;
        for (int k = 0; k < 3; ++k) g2[i][j] += s.grad[i][k] * s.grad[k][j];
      }
    const Scalar trace = (g2[0][0] + g2[1][1] + g2[2][2]) / Scalar(3);
    Scalar sdsd = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const Scalar sd = Scalar(0.5) * (g2[i][j] + g2[j][i]) - (i == j ? trace : Scalar(0));
        sdsd += sd * sd;
      }
    const Scalar ss = strain_rate_squared(s);
    const Scalar den = ss * ss * math::sqrt(ss) + sdsd * math::sqrt(math::sqrt(sdsd));
    if (!(den > Scalar(0))) return Scalar(0);
    const Scalar l = static_cast<Scalar>(cw) * s.delta;
    return l * l * sdsd * math::sqrt(sdsd) / den;
  }
};

} // namespace crosswind::flow::sgs
