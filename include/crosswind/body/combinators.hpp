#pragma once
/// \file combinators.hpp
/// \brief Bodies made of two bodies: `Union<A, B>` and `Difference<A, B>`.
///
/// The usual min/max forms. `Union` (min(d_A, d_B)) is exact outside the union (the nearest
/// surface point of the union is the nearer of the two nearest points) and a bound inside,
/// where the overlap of A and B lies deeper than either says. `Difference` (A minus B,
/// max(d_A, −d_B)) is a bound everywhere: |d| never exceeds the true distance, its zero set
/// is the exact surface and its sign is exact. Bounds are what the immersed boundary needs
/// (the sign, the surface and the distance near it); where the exact distance matters far
/// from a concave junction, build the body from disjoint parts.

#include <crosswind/body/body_contract.hpp>
#include <crosswind/core/kokkos_compat.hpp>

namespace crosswind::body {

/// \brief The union of two bodies: min(d_A, d_B).
template <class A, class B>
struct Union {
  static_assert(check_valid_body<A>() && check_valid_body<B>());
  A a;  ///< first body
  B b;  ///< second body

  KOKKOS_INLINE_FUNCTION double distance(double x, double y, double z) const {
    return math::min(a.distance(x, y, z), b.distance(x, y, z));
  }
};

/// \brief A minus B: max(d_A, −d_B).
template <class A, class B>
struct Difference {
  static_assert(check_valid_body<A>() && check_valid_body<B>());
  A a;  ///< the body cut from
  B b;  ///< the body cut away

  KOKKOS_INLINE_FUNCTION double distance(double x, double y, double z) const {
    return math::max(a.distance(x, y, z), -b.distance(x, y, z));
  }
};

/// The union of `a` and `b`.
template <class A, class B>
Union<A, B> make_union(const A& a, const B& b) {
  return Union<A, B>{a, b};
}
/// `a` with `b` cut away.
template <class A, class B>
Difference<A, B> make_difference(const A& a, const B& b) {
  return Difference<A, B>{a, b};
}

} // namespace crosswind::body
