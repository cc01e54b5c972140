#pragma once
/// \file kokkos_compat.hpp
/// \brief The one place where crosswind bridges API differences between Kokkos 3.4 and 4.x/5.x.
///
/// Kokkos 3.4 spells its math functions `Kokkos::Experimental::sqrt`, 3.7+ `Kokkos::sqrt`,
/// and 4.3 removed the Experimental spellings, so no single spelling compiles everywhere.
/// 3.4 also lacks `abs`, `min`, `max`, `clamp` and `numbers::pi`. Everything that runs in a
/// kernel calls `crosswind::math::…` instead.

#include <Kokkos_Core.hpp>

namespace crosswind::math {

#if KOKKOS_VERSION < 30700
#define CROSSWIND_KOKKOS_MATH_NS Kokkos::Experimental
#else
#define CROSSWIND_KOKKOS_MATH_NS Kokkos
#endif

#define CROSSWIND_FORWARD_UNARY(name)                                        \
  KOKKOS_INLINE_FUNCTION double name(double x) { return CROSSWIND_KOKKOS_MATH_NS::name(x); } \
  KOKKOS_INLINE_FUNCTION float name(float x) { return CROSSWIND_KOKKOS_MATH_NS::name(x); }

CROSSWIND_FORWARD_UNARY(sqrt)
CROSSWIND_FORWARD_UNARY(cbrt)
CROSSWIND_FORWARD_UNARY(exp)
CROSSWIND_FORWARD_UNARY(log)
CROSSWIND_FORWARD_UNARY(sin)
CROSSWIND_FORWARD_UNARY(cos)
CROSSWIND_FORWARD_UNARY(tan)
CROSSWIND_FORWARD_UNARY(atan)
CROSSWIND_FORWARD_UNARY(tanh)
CROSSWIND_FORWARD_UNARY(floor)
CROSSWIND_FORWARD_UNARY(ceil)
CROSSWIND_FORWARD_UNARY(fabs)

KOKKOS_INLINE_FUNCTION double atan2(double y, double x) { return CROSSWIND_KOKKOS_MATH_NS::atan2(y, x); }
KOKKOS_INLINE_FUNCTION double pow(double x, double y) { return CROSSWIND_KOKKOS_MATH_NS::pow(x, y); }
KOKKOS_INLINE_FUNCTION double hypot(double x, double y) { return CROSSWIND_KOKKOS_MATH_NS::sqrt(x * x + y * y); }

#undef CROSSWIND_FORWARD_UNARY
#undef CROSSWIND_KOKKOS_MATH_NS

// Missing from Kokkos 3.4 altogether; trivial enough to own.
template <class T>
KOKKOS_INLINE_FUNCTION constexpr T abs(T x) { return x < T(0) ? -x : x; }
template <class T>
KOKKOS_INLINE_FUNCTION constexpr T min(T a, T b) { return b < a ? b : a; }
template <class T>
KOKKOS_INLINE_FUNCTION constexpr T max(T a, T b) { return a < b ? b : a; }
template <class T>
KOKKOS_INLINE_FUNCTION constexpr T clamp(T x, T lo, T hi) { return x < lo ? lo : (hi < x ? hi : x); }
template <class T>
KOKKOS_INLINE_FUNCTION constexpr T sign(T x) { return x < T(0) ? T(-1) : T(1); }

inline constexpr double pi = 3.14159265358979323846;

} // namespace crosswind::math
