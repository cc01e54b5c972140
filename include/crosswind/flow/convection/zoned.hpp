#pragma once
/// \file zoned.hpp
/// \brief One scheme inside an axis-aligned box, another elsewhere. The paper applies
/// third-order upwind upstream of the truck (to keep the gust's step sharp) and the blended
/// central scheme everywhere else: `Zoned<KawamuraKuwahara3, Blended<Central2, Upwind1>>`.
///
/// A face belongs to the box when its centre lies in [lo, hi] on all three axes. The switch
/// is abrupt; each face flux is still single-valued, so momentum stays conserved. The box
/// must not cross a periodic seam: the two images of a face on a periodic axis have
/// coordinates one period apart and would otherwise fall on different sides of it.

#include <crosswind/flow/convection/convection_contract.hpp>

namespace crosswind::flow::convection {

/// \brief Axis-aligned box [lo, hi] [m].
struct Box {
  double lo[3] = {0.0, 0.0, 0.0};
  double hi[3] = {0.0, 0.0, 0.0};

  template <class Scalar>
  KOKKOS_FORCEINLINE_FUNCTION bool contains(const Scalar* p) const {
    return p[0] >= lo[0] && p[0] <= hi[0] && p[1] >= lo[1] && p[1] <= hi[1] && p[2] >= lo[2] && p[2] <= hi[2];
  }
};

/// \tparam Inner scheme used inside `region`
/// \tparam Outer scheme used elsewhere
template <class Inner, class Outer>
struct Zoned {
  static_assert(check_valid_convection_scheme<Inner>() && check_valid_convection_scheme<Outer>());
  static constexpr int stencil_half_width = Inner::stencil_half_width < Outer::stencil_half_width
                                                ? Outer::stencil_half_width
                                                : Inner::stencil_half_width;
  static constexpr const char* name = "zoned";

  Inner inner{};
  Outer outer{};
  Box region{};  ///< where `inner` applies [m]

  Zoned() = default;
  KOKKOS_FORCEINLINE_FUNCTION Zoned(const Box& box, Inner in = Inner{}, Outer out = Outer{})
      : inner(in), outer(out), region(box) {}

  template <class Scalar>
  KOKKOS_FORCEINLINE_FUNCTION Scalar face_value(const FaceStencil<Scalar>& s) const {
    return region.contains(s.position) ? inner.face_value(s) : outer.face_value(s);
  }
};

} // namespace crosswind::flow::convection
