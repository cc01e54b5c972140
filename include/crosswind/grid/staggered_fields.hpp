#pragma once
/// \file staggered_fields.hpp
/// \brief The staggered (MAC) field set of the flow: u, v, w on the faces normal to x, y, z;
/// pressure and eddy viscosity at cell centres; ghost layers included.
///
/// Layout: LayoutLeft, so i (along x) is the fastest index — contiguous for a CPU's inner
/// loop and coalesced across a GPU warp.

#include <string>

#include <Kokkos_Core.hpp>

#include <crosswind/grid/location.hpp>
#include <crosswind/grid/rectilinear_grid.hpp>

namespace crosswind::grid {

/// A scalar field over a grid, ghosts included.
template <class Scalar, class MemorySpace>
using Field = Kokkos::View<Scalar***, Kokkos::LayoutLeft, MemorySpace>;

/// Allocates a field at `Location` for `grid` (zero-initialised), labelled `crosswind::<label>`.
template <class Location, class Scalar = double, class MemorySpace>
Field<Scalar, MemorySpace> make_field(const RectilinearGrid<MemorySpace>& grid, const std::string& label) {
  const int g = grid.ghosts();
  return Field<Scalar, MemorySpace>("crosswind::" + label, points_along<Location>(0, grid.cells(0)) + 2 * g,
                                    points_along<Location>(1, grid.cells(1)) + 2 * g,
                                    points_along<Location>(2, grid.cells(2)) + 2 * g);
}

/// \brief u, v, w, p and ν_t of the flow solver.
template <class Scalar = double, class MemorySpace = Kokkos::DefaultExecutionSpace::memory_space>
struct StaggeredFields {
  using field_type = Field<Scalar, MemorySpace>;
  field_type u;     ///< velocity x-component on FaceX [m/s]
  field_type v;     ///< velocity y-component on FaceY [m/s]
  field_type w;     ///< velocity z-component on FaceZ [m/s]
  field_type p;     ///< kinematic pressure P of eq 2 at Cell centres [m²/s²]
  field_type nu_t;  ///< SGS eddy viscosity at Cell centres [m²/s]

  explicit StaggeredFields(const RectilinearGrid<MemorySpace>& grid)
      : u(make_field<FaceX, Scalar>(grid, "flow::u")),
        v(make_field<FaceY, Scalar>(grid, "flow::v")),
        w(make_field<FaceZ, Scalar>(grid, "flow::w")),
        p(make_field<Cell, Scalar>(grid, "flow::p")),
        nu_t(make_field<Cell, Scalar>(grid, "flow::nu_t")) {}
};

} // namespace crosswind::grid
