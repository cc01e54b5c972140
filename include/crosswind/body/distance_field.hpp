#pragma once
/// \file distance_field.hpp
/// \brief Fills a cell-centred field with a body's signed distance, ghosts included.
///
/// One kernel over every array index of the field (interior and ghost cells): d(i, j, k) =
/// body.distance(x_c(i), y_c(j), z_c(k)) at the cell centres of `grid.centres`, whose ghost
/// entries continue the axes (rectilinear_grid.hpp). The launch is a flat range over the
/// cells with i fastest (contiguous on a CPU, coalesced on a GPU); on the host it is
/// scheduled dynamically, since a triangle surface's query costs differ from cell to cell.
/// Asynchronous: nothing fences; the field is ready once `exec` has been fenced.

#include <cstdint>

#include <Kokkos_Core.hpp>

#include <crosswind/body/body_contract.hpp>
#include <crosswind/core/error.hpp>
#include <crosswind/grid/location.hpp>
#include <crosswind/grid/rectilinear_grid.hpp>
#include <crosswind/grid/staggered_fields.hpp>

namespace crosswind::body {

/// \brief Fills `field` (at `Cell`, ghosts included) with `body`'s signed distance [m].
/// \param exec  execution space instance the kernel runs on
/// \param grid  the grid `field` belongs to
/// \param body  any type meeting the body contract (body_contract.hpp)
/// \param field extents cells + 2·ghosts per axis (from `grid::make_field<grid::Cell>`)
template <class Exec, class Body, class MemorySpace>
void fill_signed_distance(const Exec& exec, const grid::RectilinearGrid<MemorySpace>& grid, const Body& body,
                          const grid::Field<double, MemorySpace>& field) {
  static_assert(check_valid_body<Body>());
  const int g = grid.ghosts();
  const int nx = grid.cells(0) + 2 * g, ny = grid.cells(1) + 2 * g, nz = grid.cells(2) + 2 * g;
  CROSSWIND_REQUIRE(static_cast<int>(field.extent(0)) == nx && static_cast<int>(field.extent(1)) == ny &&
                        static_cast<int>(field.extent(2)) == nz,
                    "fill_signed_distance: the field '{}' is {}x{}x{}, a cell field of this grid is {}x{}x{}",
                    field.label(), field.extent(0), field.extent(1), field.extent(2), nx, ny, nz);
  const auto xc = grid.centres(0), yc = grid.centres(1), zc = grid.centres(2);
  const std::int64_t nxy = static_cast<std::int64_t>(nx) * ny;
  const std::int64_t n = nxy * nz;
  using Policy = Kokkos::RangePolicy<Exec, Kokkos::Schedule<Kokkos::Dynamic>, Kokkos::IndexType<std::int64_t>>;
  Kokkos::parallel_for(
      "crosswind::body::signed_distance", Policy(exec, 0, n), KOKKOS_LAMBDA(const std::int64_t c) {
        const int i = static_cast<int>(c % nx);
        const int j = static_cast<int>((c / nx) % ny);
        const int k = static_cast<int>(c / nxy);
        field(i, j, k) = body.distance(xc(i), yc(j), zc(k));
      });
}

/// `fill_signed_distance` on a default-constructed instance of the default execution space.
template <class Body, class MemorySpace>
void fill_signed_distance(const grid::RectilinearGrid<MemorySpace>& grid, const Body& body,
                          const grid::Field<double, MemorySpace>& field) {
  fill_signed_distance(Kokkos::DefaultExecutionSpace(), grid, body, field);
}

} // namespace crosswind::body
