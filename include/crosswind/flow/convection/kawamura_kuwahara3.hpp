#pragma once
/// \file kawamura_kuwahara3.hpp
/// \brief Third-order upwind scheme of Kawamura & Kuwahara (1984), in flux form.
///
/// Kawamura & Kuwahara write, on a uniform grid of spacing h,
///   (a ∂q/∂x)_i ≈ a_i (−q_{i+2} + 8(q_{i+1} − q_{i−1}) + q_{i−2})/(12h)
///               + |a_i| (q_{i+2} − 4q_{i+1} + 6q_i − 4q_{i−1} + q_{i−2})/(4h),
/// a fourth-order central difference plus a fourth-difference dissipation; its modified
/// equation has the numerical hyper-diffusion (|a| h³/4) ∂⁴q/∂x⁴ (three times that of the
/// "standard" third-order upwind with 1/12). The conservative flux form used here gives the
/// same operator for constant a: F_{i+½} = a q_f with
///   q_f = (−q_{i−1} + 7q_i + 7q_{i+1} − q_{i+2})/12 + sign(a) (q_{i+2} − 3q_{i+1} + 3q_i − q_{i−1})/4,
/// i.e. for a > 0, q_f = (−2q_{i−1} + 8q_i − q_{i+1} + q_{i+2})/6.
///
/// Stretched grids. The two parts are written through the cubic p(x) through the four points:
///   q_f = p(x_f) − (h²/24) p''(x_f) + sign(a) (3/2) h³ q[x_{i−1}, x_i, x_{i+1}, x_{i+2}],
/// with h = x_{i+1} − x_i and q[...] the third divided difference. On a uniform grid this is
/// exactly the formula above (p − h²p''/24 is the 4th-order face value; 6h³·q[...] is the
/// third difference); on a smooth stretched grid it keeps the fourth-order central part and
/// a dissipation of the same size, |a| h³/4 ∂⁴q/∂x⁴ with the local spacing.
///
/// In the divergence form of convective_term.hpp the advecting velocity is a second-order
/// average, so the full convective term converges at second order with this scheme; the
/// third-order property is that of the transported-quantity reconstruction.

#include <crosswind/flow/convection/convection_contract.hpp>

namespace crosswind::flow::convection {

struct KawamuraKuwahara3 {
  static constexpr int stencil_half_width = 2;
  static constexpr const char* name = "kawamura_kuwahara3";

  template <class Scalar>
  KOKKOS_FORCEINLINE_FUNCTION Scalar face_value(const FaceStencil<Scalar>& s) const {
    const Scalar* x = s.x;
    const Scalar* q = s.q;
    // Newton divided differences of the cubic through the four points.
    const Scalar d01 = (q[1] - q[0]) / (x[1] - x[0]);
    const Scalar d12 = (q[2] - q[1]) / (x[2] - x[1]);
    const Scalar d23 = (q[3] - q[2]) / (x[3] - x[2]);
    const Scalar d012 = (d12 - d01) / (x[2] - x[0]);
    const Scalar d123 = (d23 - d12) / (x[3] - x[1]);
    const Scalar d0123 = (d123 - d012) / (x[3] - x[0]);
    // p(x) = q0 + d01 (x−x0) + d012 (x−x0)(x−x1) + d0123 (x−x0)(x−x1)(x−x2)
    const Scalar t0 = s.xf - x[0], t1 = s.xf - x[1], t2 = s.xf - x[2];
    const Scalar p = q[0] + d01 * t0 + d012 * t0 * t1 + d0123 * t0 * t1 * t2;
    const Scalar p2 = Scalar(2) * d012 + Scalar(2) * d0123 * (t0 + t1 + t2);
    const Scalar h = x[2] - x[1];
    const Scalar sign = s.a >= Scalar(0) ? Scalar(1) : Scalar(-1);
    return p - h * h / Scalar(24) * p2 + sign * Scalar(1.5) * h * h * h * d0123;
  }
};

} // namespace crosswind::flow::convection
