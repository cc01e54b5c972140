#pragma once
// Shared set-up of the flow tests: periodic grids, discretely divergence-free fields from a
// vector potential, host-side sums over the staggered control volumes.

#include <array>
#include <cmath>
#include <functional>

#include <Kokkos_Core.hpp>

#include <crosswind/flow/convection.hpp>
#include <crosswind/grid/halo_exchange.hpp>
#include <crosswind/grid/staggered_fields.hpp>

namespace crosswind::test::flow {

/// The paper's blend and the zoned scheme, as the convection tests take them.
using Paper = crosswind::flow::convection::Blended<crosswind::flow::convection::Central2, crosswind::flow::convection::Upwind1>;
using PaperZoned = crosswind::flow::convection::Zoned<crosswind::flow::convection::KawamuraKuwahara3, Paper>;

template <class S>
S make_scheme() {
  return S{};
}
template <>
inline PaperZoned make_scheme<PaperZoned>() {
  // A box inside the periodic domain, so both members are exercised. (A region must not
  // cross a periodic seam: a face and its periodic image have coordinates one period apart.)
  crosswind::flow::convection::Box box;
  box.lo[0] = 1.0, box.hi[0] = 3.5;
  box.lo[1] = box.lo[2] = -10.0, box.hi[1] = box.hi[2] = 10.0;
  return PaperZoned(box);
}

using Grid = crosswind::grid::RectilinearGrid<>;
using FieldView = crosswind::grid::Field<double, Grid::memory_space>;
using HostField = typename FieldView::HostMirror;
inline constexpr double two_pi = 6.283185307179586476925;

struct Velocity {
  FieldView u, v, w;
};

inline Velocity make_velocity(const Grid& grid) {
  using namespace crosswind::grid;
  return {make_field<FaceX>(grid, "test::u"), make_field<FaceY>(grid, "test::v"), make_field<FaceZ>(grid, "test::w")};
}

/// Host copies of a grid's metrics.
struct HostMetrics {
  std::array<Kokkos::View<double*, Kokkos::HostSpace>, 3> nodes, centres, widths;
  explicit HostMetrics(const Grid& grid) {
    for (int d = 0; d < 3; ++d) {
      nodes[d] = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), grid.nodes(d));
      centres[d] = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), grid.centres(d));
      widths[d] = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), grid.widths(d));
    }
  }
};

/// Smooth 2π-periodic vector potential (an ABC flow plus modes with other phases).
inline std::array<double, 3> potential(double x, double y, double z) {
  return {0.9 * std::sin(z + 0.3) + 0.7 * std::cos(y + 1.1) + 0.3 * std::sin(x + 2.0 * y + 0.5),
          0.8 * std::sin(x + 0.2) + 0.9 * std::cos(z + 2.1) + 0.25 * std::cos(2.0 * z - y + 0.7),
          0.7 * std::sin(y + 1.7) + 0.8 * std::cos(x + 0.4) + 0.2 * std::sin(x - z + 1.3)};
}

/// Copies host mirrors of u, v, w to the device and fills their periodic ghosts.
template <class Host>
void upload_with_ghosts(const Grid& grid, const Velocity& vel, const Host& hu, const Host& hv, const Host& hw) {
  Kokkos::deep_copy(vel.u, hu);
  Kokkos::deep_copy(vel.v, hv);
  Kokkos::deep_copy(vel.w, hw);
  const crosswind::grid::LocalHalo<> halo(grid);
  Kokkos::DefaultExecutionSpace exec;
  halo.exchange<crosswind::grid::FaceX>(exec, vel.u);
  halo.exchange<crosswind::grid::FaceY>(exec, vel.v);
  halo.exchange<crosswind::grid::FaceZ>(exec, vel.w);
  exec.fence();
}

/// u = curl A on the staggered grid, with A(x, y, z) a vector potential sampled on the cell
/// edges: exactly (to round-off) divergence-free in every cell, on any rectilinear grid
/// periodic along every axis. Interior points set, ghosts by halo. Along each axis node n is
/// node 0 one period on, so the edge values at node n are taken from node 0 (the potential
/// need not be periodic in the grid's own period), and face n is face 0's image.
template <class Potential>
Velocity curl_field(const Grid& grid, const Potential& potential_at) {
  Velocity vel = make_velocity(grid);
  const HostMetrics m(grid);
  const int g = grid.ghosts(), nx = grid.cells(0), ny = grid.cells(1), nz = grid.cells(2);
  auto hu = Kokkos::create_mirror_view(vel.u);
  auto hv = Kokkos::create_mirror_view(vel.v);
  auto hw = Kokkos::create_mirror_view(vel.w);
  auto N = [&](int d, int i) { return m.nodes[d](i + g); };
  auto X = [&](int d, int i) { return m.centres[d](i + g); };
  auto W = [&](int d, int i) { return m.widths[d](i + g); };
  auto A1 = [&](int i, int j, int k) { return potential_at(X(0, i), N(1, j), N(2, k))[0]; };
  auto A2 = [&](int i, int j, int k) { return potential_at(N(0, i), X(1, j), N(2, k))[1]; };
  auto A3 = [&](int i, int j, int k) { return potential_at(N(0, i), N(1, j), X(2, k))[2]; };
  auto node = [&](int d, int i) { return i == grid.cells(d) ? 0 : i; };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int i1 = node(0, i + 1), j1 = node(1, j + 1), k1 = node(2, k + 1);
        hu(i + g, j + g, k + g) = (A3(i, j1, k) - A3(i, j, k)) / W(1, j) - (A2(i, j, k1) - A2(i, j, k)) / W(2, k);
        hv(i + g, j + g, k + g) = (A1(i, j, k1) - A1(i, j, k)) / W(2, k) - (A3(i1, j, k) - A3(i, j, k)) / W(0, i);
        hw(i + g, j + g, k + g) = (A2(i1, j, k) - A2(i, j, k)) / W(0, i) - (A1(i, j1, k) - A1(i, j, k)) / W(1, j);
      }
  upload_with_ghosts(grid, vel, hu, hv, hw);
  return vel;
}

/// The curl of potential() above.
inline Velocity divergence_free_field(const Grid& grid) { return curl_field(grid, potential); }

/// Fills the interior points of each component from point values f_c(x, y, z), ghosts by halo.
inline Velocity sampled_field(const Grid& grid, const std::function<std::array<double, 3>(double, double, double)>& f) {
  Velocity vel = make_velocity(grid);
  const HostMetrics m(grid);
  const int g = grid.ghosts(), nx = grid.cells(0), ny = grid.cells(1), nz = grid.cells(2);
  auto hu = Kokkos::create_mirror_view(vel.u);
  auto hv = Kokkos::create_mirror_view(vel.v);
  auto hw = Kokkos::create_mirror_view(vel.w);
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        const int I = i + g, J = j + g, K = k + g;
        if (j < ny && k < nz) hu(I, J, K) = f(m.nodes[0](I), m.centres[1](J), m.centres[2](K))[0];
        if (i < nx && k < nz) hv(I, J, K) = f(m.centres[0](I), m.nodes[1](J), m.centres[2](K))[1];
        if (i < nx && j < ny) hw(I, J, K) = f(m.centres[0](I), m.centres[1](J), m.nodes[2](K))[2];
      }
  upload_with_ghosts(grid, vel, hu, hv, hw);
  return vel;
}

/// Calls f(c, I, J, K, volume, position) for every unique point of component c on a fully
/// periodic grid (the image face n of a face field along its own axis is skipped).
template <class F>
void for_each_unique_point(const Grid& grid, const HostMetrics& m, F&& f) {
  const int g = grid.ghosts();
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < grid.cells(2); ++k)
      for (int j = 0; j < grid.cells(1); ++j)
        for (int i = 0; i < grid.cells(0); ++i) {
          const int idx[3] = {i + g, j + g, k + g};
          double vol = 1.0, pos[3];
          for (int d = 0; d < 3; ++d) {
            const int s = idx[d];
            vol *= d == c ? m.centres[d](s) - m.centres[d](s - 1) : m.widths[d](s);
            pos[d] = d == c ? m.nodes[d](s) : m.centres[d](s);
          }
          f(c, idx[0], idx[1], idx[2], vol, pos);
        }
}

} // namespace crosswind::test::flow
