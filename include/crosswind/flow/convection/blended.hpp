#pragma once
/// \file blended.hpp
/// \brief Linear blend of two schemes with a run-time share:
///   q_f = (1 − β) q_f^A + β q_f^B.
/// The paper uses A = Central2, B = Upwind1, β = 0.05 (5 % upwind flux).

#include <crosswind/core/kokkos_compat.hpp>
#include <crosswind/flow/convection/convection_contract.hpp>

namespace crosswind::flow::convection {

/// \tparam A the main scheme
/// \tparam B the scheme blended in with share `share`
template <class A, class B>
struct Blended {
  static_assert(check_valid_convection_scheme<A>() && check_valid_convection_scheme<B>());
  static constexpr int stencil_half_width =
      A::stencil_half_width < B::stencil_half_width ? B::stencil_half_width : A::stencil_half_width;
  static constexpr const char* name = "blended";

  A first{};
  B second{};
  double share = 0.05;  ///< β, the share of B in [0, 1] [-]; default the paper's 5 %

  Blended() = default;
  /// \param upwind_share β in [0, 1]
  KOKKOS_FORCEINLINE_FUNCTION explicit Blended(double upwind_share, A a = A{}, B b = B{})
      : first(a), second(b), share(upwind_share) {}

  template <class Scalar>
  KOKKOS_FORCEINLINE_FUNCTION Scalar face_value(const FaceStencil<Scalar>& s) const {
    const Scalar b = static_cast<Scalar>(share);
    return (Scalar(1) - b) * first.face_value(s) + b * second.face_value(s);
  }
};

} // namespace crosswind::flow::convection
