#pragma once
/// \file box_boundary.hpp
/// \brief What happens on each of the six faces of the flow's box: the kind of condition,
/// the velocity of a moving no-slip wall, and the pressure condition that goes with it.
///
/// Faces are numbered 2·axis + side (side 0: the low end, 1: the high end), so
/// 0 x_lo, 1 x_hi, 2 y_lo, 3 y_hi, 4 z_lo, 5 z_hi; the names are the case file's keys.
///
/// Every non-periodic kind prescribes the velocity normal to the face (an outflow after its
/// convective update and the global mass-flux correction), so the pressure increment has a
/// zero normal gradient on every non-periodic face: the Poisson problem is Neumann there and
/// compatible because the boundary fluxes balance (boundary_conditions.hpp).

#include <array>
#include <cmath>
#include <string>
#include <string_view>

#include <crosswind/core/error.hpp>
#include <crosswind/grid/rectilinear_grid.hpp>
#include <crosswind/poisson/poisson_operator.hpp>

namespace crosswind::flow {

/// The kind of condition on one face of the box.
enum class FaceKind {
  periodic,   ///< both faces of a periodic axis of the grid
  no_slip,    ///< wall: velocity = the wall's (tangential, constant) velocity, normal 0
  free_slip,  ///< symmetry plane: normal velocity 0, zero normal gradient of the tangential ones
  dirichlet,  ///< all three components from the inflow callable, at each face position and time
  outflow,    ///< convective outflow of the normal component, zero gradient of the tangential ones
};

/// The case-file spelling of a face kind.
constexpr const char* to_string(FaceKind kind) {
  switch (kind) {
  case FaceKind::periodic: return "periodic";
  case FaceKind::no_slip: return "no_slip";
  case FaceKind::free_slip: return "free_slip";
  case FaceKind::dirichlet: return "dirichlet";
  case FaceKind::outflow: return "outflow";
  }
  return "?";
}

/// Parses a face kind; `where` names the key for the error message.
inline FaceKind face_kind_from_string(std::string_view text, std::string_view where) {
  for (FaceKind k : {FaceKind::periodic, FaceKind::no_slip, FaceKind::free_slip, FaceKind::dirichlet,
                     FaceKind::outflow})
    if (text == to_string(k)) return k;
  CROSSWIND_REQUIRE(false, "{}: unknown boundary kind '{}' (expected periodic, no_slip, free_slip, dirichlet or outflow)",
                    where, text);
  return FaceKind::periodic;
}

/// The case-file name of face 2·axis + side.
constexpr const char* face_name(int face) {
  constexpr const char* names[6] = {"x_lo", "x_hi", "y_lo", "y_hi", "z_lo", "z_hi"};
  return face >= 0 && face < 6 ? names[face] : "?";
}

/// One face's condition.
struct FaceCondition {
  FaceKind kind = FaceKind::no_slip;
  std::array<double, 3> wall_velocity{0.0, 0.0, 0.0};  ///< no_slip only: the wall's velocity [m/s]
};

/// \brief The conditions on the six faces of the box.
struct BoxBoundary {
  std::array<FaceCondition, 6> faces{};

  FaceCondition& face(int axis, int side) { return faces[static_cast<std::size_t>(2 * axis + side)]; }
  const FaceCondition& face(int axis, int side) const { return faces[static_cast<std::size_t>(2 * axis + side)]; }
  FaceKind kind(int face) const { return faces[static_cast<std::size_t>(face)].kind; }

  /// Periodic on the grid's periodic axes, `other` on every other face.
  template <class MemorySpace>
  static BoxBoundary for_grid(const grid::RectilinearGrid<MemorySpace>& grid, FaceKind other = FaceKind::no_slip) {
    BoxBoundary b;
    for (int d = 0; d < 3; ++d)
      for (int s = 0; s < 2; ++s) b.face(d, s).kind = grid.periodic(d) ? FaceKind::periodic : other;
    return b;
  }

  /// True when some face has this kind.
  bool has(FaceKind kind) const {
    for (const auto& f : faces)
      if (f.kind == kind) return true;
    return false;
  }

  /// Throws unless the periodic faces are exactly those of the grid's periodic axes and a
  /// no-slip wall moves only within its plane.
  template <class MemorySpace>
  void check(const grid::RectilinearGrid<MemorySpace>& grid) const {
    for (int f = 0; f < 6; ++f) {
      const int axis = f / 2;
      const bool periodic = kind(f) == FaceKind::periodic;
      CROSSWIND_REQUIRE(periodic == grid.periodic(axis),
                        "boundary.{}: the face is {}, but the grid's {} axis is {}periodic", face_name(f),
                        to_string(kind(f)), "xyz"[axis], grid.periodic(axis) ? "" : "not ");
      const auto& v = faces[static_cast<std::size_t>(f)].wall_velocity;
      for (double c : v)
        CROSSWIND_REQUIRE(std::isfinite(c), "boundary.{}: the wall velocity must be finite", face_name(f));
      CROSSWIND_REQUIRE(kind(f) != FaceKind::no_slip || v[static_cast<std::size_t>(axis)] == 0.0,
                        "boundary.{}: a no-slip wall moves within its plane; its normal velocity must be 0, got {}",
                        face_name(f), v[static_cast<std::size_t>(axis)]);
    }
  }

  /// The pressure increment's conditions: periodic where the flow is, Neumann elsewhere.
  poisson::PoissonBoundary pressure() const {
    poisson::PoissonBoundary b;
    for (int d = 0; d < 3; ++d) {
      b.lo[d] = kind(2 * d) == FaceKind::periodic ? poisson::BoundaryKind::periodic : poisson::BoundaryKind::neumann;
      b.hi[d] = kind(2 * d + 1) == FaceKind::periodic ? poisson::BoundaryKind::periodic : poisson::BoundaryKind::neumann;
    }
    return b;
  }
};

} // namespace crosswind::flow
