#pragma once
/// \file point_interpolation.hpp
/// \brief Trilinear interpolation of a staggered field at any point of the grid, inside
/// kernels: locating the point among a variable's points by bisection, then the tensor
/// product of three 1-D linear interpolations over the 8 surrounding points.
///
/// Each variable is interpolated from its own points: along axis d, the nodes where it is
/// staggered along d (u along x), the cell centres otherwise — both indexed by array index,
/// ghosts included (rectilinear_grid.hpp). The result reproduces fields linear in x, y, z
/// (and their bilinear and trilinear products) exactly on any rectilinear grid. Within half
/// a cell of a boundary the first ghost layer is read, so ghosts must be filled.

#include <Kokkos_Core.hpp>

namespace crosswind::grid {

/// Trilinear interpolation in the cell (i, j, k)…(i+1, j+1, k+1) of `f`, with weights a, b, c
/// of the upper neighbours.
template <class View>
KOKKOS_INLINE_FUNCTION double trilinear(const View& f, int i, int j, int k, double a, double b, double c) {
  const double lo = (1.0 - b) * ((1.0 - a) * f(i, j, k) + a * f(i + 1, j, k)) +
                    b * ((1.0 - a) * f(i, j + 1, k) + a * f(i + 1, j + 1, k));
  const double hi = (1.0 - b) * ((1.0 - a) * f(i, j, k + 1) + a * f(i + 1, j, k + 1)) +
                    b * ((1.0 - a) * f(i, j + 1, k + 1) + a * f(i + 1, j + 1, k + 1));
  return (1.0 - c) * lo + c * hi;
}

/// The index s with c(s) <= x < c(s + 1) among the increasing points c (clamped to
/// [0, n − 2]), and the weight (x − c(s)) / (c(s + 1) − c(s)) of the upper one.
template <class Points>
KOKKOS_INLINE_FUNCTION int locate(const Points& c, double x, double& weight) {
  int lo = 0, hi = static_cast<int>(c.extent(0)) - 1;
  while (hi - lo > 1) {
    const int mid = (lo + hi) / 2;
    if (c(mid) <= x) lo = mid;
    else hi = mid;
  }
  weight = (x - c(lo)) / (c(lo + 1) - c(lo));
  return lo;
}

/// f at (x, y, z), with X, Y, Z the points of f's variable along each axis.
template <class View, class Points>
KOKKOS_INLINE_FUNCTION double interpolate(const View& f, const Points& X, const Points& Y, const Points& Z, double x,
                                          double y, double z) {
  double a, b, c;
  const int i = locate(X, x, a), j = locate(Y, y, b), k = locate(Z, z, c);
  return trilinear(f, i, j, k, a, b, c);
}

} // namespace crosswind::grid
