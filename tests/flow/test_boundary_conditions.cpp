// The boundary-condition family against its contract (boundary/boundary_conditions.hpp):
// ghost values per face kind, the normal velocity on the face, the convective outflow
// update, the mass-flux correction, and the errors of BoxBoundary.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <crosswind/flow/boundary/boundary_conditions.hpp>
#include <crosswind/flow/boundary/box_boundary.hpp>
#include <crosswind/flow/boundary/inflow_contract.hpp>
#include <crosswind/flow/boundary/uniform_inflow.hpp>
#include <test_support.hpp>

using namespace crosswind;

namespace {

using Grid = grid::RectilinearGrid<>;
using Field = grid::Field<double, Grid::memory_space>;
using Exec = Kokkos::DefaultExecutionSpace;

// A linear inflow, q_c = c + 1 + x + 2y + 3z + 10t, so that every evaluation point and time
// can be read back from the value.
struct LinearInflow {
  KOKKOS_INLINE_FUNCTION double velocity(int, int c, double t, double x, double y, double z) const {
    return c + 1.0 + x + 2.0 * y + 3.0 * z + 10.0 * t;
  }
};
static_assert(flow::is_inflow_v<LinearInflow>);
static_assert(flow::is_inflow_v<flow::UniformInflow>);
struct NotAnInflow {
  double velocity(int, double) const { return 0.0; }
};
static_assert(!flow::is_inflow_v<NotAnInflow>);

// A stretched 6 × 5 × 4 box, two ghost layers, nothing periodic.
Grid box_grid() {
  return Grid({grid::Axis::from_nodes({0.0, 0.1, 0.25, 0.45, 0.7, 1.0, 1.4}),
               grid::Axis::from_nodes({-1.0, -0.8, -0.5, -0.1, 0.4, 1.0}),
               grid::Axis::from_nodes({2.0, 2.2, 2.5, 2.9, 3.4})},
              2, {false, false, false});
}

template <class Location>
Field filled(const Grid& grid, const char* label, double seed) {
  auto f = grid::make_field<Location>(grid, label);
  auto h = Kokkos::create_mirror_view(f);
  for (std::size_t k = 0; k < h.extent(2); ++k)
    for (std::size_t j = 0; j < h.extent(1); ++j)
      for (std::size_t i = 0; i < h.extent(0); ++i)
        h(i, j, k) = std::sin(seed + 0.7 * i + 1.3 * j + 0.4 * k) + 0.1 * seed;
  Kokkos::deep_copy(f, h);
  return f;
}

struct HostVelocity {
  Field::HostMirror u, v, w;
};
HostVelocity to_host(const Field& u, const Field& v, const Field& w) {
  return {Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), u),
          Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v),
          Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), w)};
}

} // namespace

// A moving no-slip lid on y_hi, free slip on y_lo, resting walls elsewhere: on every face the
// tangential components' ghost and mirror average to the wall's velocity (no slip) or are
// equal (free slip), over both ghost layers; the normal component is 0 on the face and its
// ghosts are the odd reflection about it.
TEST(BoundaryConditions, WallGhostsAndNormalVelocity) {
  const Grid grid = box_grid();
  flow::BoxBoundary box = flow::BoxBoundary::for_grid(grid, flow::FaceKind::no_slip);
  box.face(1, 1).wall_velocity = {1.5, 0.0, -0.5};
  box.face(1, 0).kind = flow::FaceKind::free_slip;
  flow::BoundaryConditions<> bc(grid, box);
  auto u = filled<grid::FaceX>(grid, "u", 0.1), v = filled<grid::FaceY>(grid, "v", 0.2),
       w = filled<grid::FaceZ>(grid, "w", 0.3);
  bc.set_normal_velocity(Exec(), u, v, w, 0.0);
  bc.fill_velocity_ghosts(Exec(), u, v, w, 0.0);
  Kokkos::fence();
  const auto h = to_host(u, v, w);
  const int g = 2, ny = 5;
  // y_hi lid, tangential u and w, both layers, at an interior (i, k)
  for (int m = 1; m <= g; ++m) {
    const int ghost = g + ny - 1 + m, mirror = g + ny - m;
    EXPECT_NEAR(0.5 * (h.u(3, ghost, 3) + h.u(3, mirror, 3)), 1.5, 1e-14);
    EXPECT_NEAR(0.5 * (h.w(3, ghost, 3) + h.w(3, mirror, 3)), -0.5, 1e-14);
    // y_lo free slip: even reflection of u, w
    EXPECT_DOUBLE_EQ(h.u(3, g - m, 3), h.u(3, g + m - 1, 3));
    EXPECT_DOUBLE_EQ(h.w(3, g - m, 2), h.w(3, g + m - 1, 2));
    // x_lo resting wall: v averages to 0 across it
    EXPECT_NEAR(h.v(g - m, 3, 3) + h.v(g + m - 1, 3, 3), 0.0, 1e-14);
    // normal components: zero on the face, odd reflection about it
    EXPECT_NEAR(h.v(3, g + ny - m + 0, 3) + h.v(3, g + ny + m, 3), 2.0 * h.v(3, g + ny, 3), 1e-14);
    EXPECT_NEAR(h.u(g - m, 3, 3), -h.u(g + m, 3, 3), 1e-14);
  }
  EXPECT_EQ(h.v(3, g + ny, 3), 0.0);
  EXPECT_EQ(h.v(3, g, 3), 0.0);
  EXPECT_EQ(h.u(g, 3, 3), 0.0);
  EXPECT_EQ(h.w(3, 3, g + 4), 0.0);
  // edges: a ghost along x and y at once is defined (filled by the later, y, pass)
  EXPECT_TRUE(std::isfinite(h.w(0, 0, 3)));
  EXPECT_NEAR(0.5 * (h.w(0, g + ny, 3) + h.w(0, g + ny - 1, 3)), -0.5, 1e-14);
}

// Dirichlet faces read the inflow at the right point and time: the normal component at the
// face centre, the tangential ones' ghost/mirror mean at the point of the face plane under
// the ghost.
TEST(BoundaryConditions, DirichletReadsTheInflowAtFacePoints) {
  const Grid grid = box_grid();
  const flow::BoxBoundary box = flow::BoxBoundary::for_grid(grid, flow::FaceKind::dirichlet);
  flow::BoundaryConditions<LinearInflow> bc(grid, box);
  auto u = filled<grid::FaceX>(grid, "u", 0.1), v = filled<grid::FaceY>(grid, "v", 0.2),
       w = filled<grid::FaceZ>(grid, "w", 0.3);
  const double t = 0.25;
  bc.set_normal_velocity(Exec(), u, v, w, t);
  bc.fill_velocity_ghosts(Exec(), u, v, w, t);
  Kokkos::fence();
  const auto h = to_host(u, v, w);
  const LinearInflow in;
  const int g = 2;
  const auto& ax = grid.axis(0);
  const auto& ay = grid.axis(1);
  const auto& az = grid.axis(2);
  // x_hi: u on the face (centre of face (6, j, k)), v's ghost/mirror mean at (x = 1.4, y node, z centre)
  for (int j = 0; j < 5; ++j)
    for (int k = 0; k < 4; ++k) {
      EXPECT_NEAR(h.u(g + 6, g + j, g + k), in.velocity(1, 0, t, 1.4, ay.centre(j), az.centre(k)), 1e-13);
      EXPECT_NEAR(0.5 * (h.v(g + 6, g + j, g + k) + h.v(g + 5, g + j, g + k)),
                  in.velocity(1, 1, t, 1.4, ay.node(j), az.centre(k)), 1e-13);
    }
  // z_lo: w on the face, u's ghost/mirror mean at (x node, y centre, z = 2)
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(h.w(g + i, g + 2, g), in.velocity(4, 2, t, ax.centre(i), ay.centre(2), 2.0), 1e-13);
    EXPECT_NEAR(0.5 * (h.u(g + i, g + 2, g - 1) + h.u(g + i, g + 2, g)),
                in.velocity(4, 0, t, ax.node(i), ay.centre(2), 2.0), 1e-13);
  }
}

// Outflow: the normal velocity follows the implicit upwind update with the face's mean
// outward speed; the tangential ghosts have zero gradient; the mass-flux correction puts
// the net flux to zero by shifting the outflow face alone.
TEST(BoundaryConditions, OutflowUpdateAndMassFluxCorrection) {
  const Grid grid = box_grid();
  flow::BoxBoundary box = flow::BoxBoundary::for_grid(grid, flow::FaceKind::free_slip);
  box.face(0, 0).kind = flow::FaceKind::dirichlet;
  box.face(0, 1).kind = flow::FaceKind::outflow;
  const flow::UniformInflow in = flow::UniformInflow::everywhere({2.0, 0.0, 0.0});
  flow::BoundaryConditions<> bc(grid, box, in);
  auto u = grid::make_field<grid::FaceX>(grid, "u"), v = filled<grid::FaceY>(grid, "v", 0.2),
       w = filled<grid::FaceZ>(grid, "w", 0.3);
  // u = 1 everywhere but 3 on the outflow face
  Kokkos::deep_copy(u, 1.0);
  const int g = 2, nx = 6;
  auto hu = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), u);
  for (std::size_t k = 0; k < hu.extent(2); ++k)
    for (std::size_t j = 0; j < hu.extent(1); ++j) hu(g + nx, j, k) = 3.0;
  Kokkos::deep_copy(u, hu);
  const double dt = 0.05, area = 2.0 * 1.4, width = 0.4;
  EXPECT_NEAR(bc.face_flux(Exec(), u, 1), 3.0 * area, 1e-12);
  bc.advance_outflow(Exec(), u, v, w, dt);
  const double lambda = dt * 3.0 / width, expected = (3.0 + lambda * 1.0) / (1.0 + lambda);
  Kokkos::deep_copy(hu, u);
  EXPECT_NEAR(hu(g + nx, g + 1, g + 2), expected, 1e-14);
  bc.set_normal_velocity(Exec(), u, v, w, 0.0);
  const double imbalance = bc.correct_mass_flux(Exec(), u, v, w);
  EXPECT_NEAR(imbalance, (expected - 2.0) * area, 1e-12);
  EXPECT_NEAR(bc.net_outflow(Exec(), u, v, w), 0.0, 1e-13);
  Kokkos::deep_copy(hu, u);
  EXPECT_NEAR(hu(g + nx, g + 3, g + 1), 2.0, 1e-13);  // the outflow now carries the inflow
  EXPECT_NEAR(hu(g, g + 3, g + 1), 2.0, 1e-14);       // the inflow face is untouched
  bc.fill_velocity_ghosts(Exec(), u, v, w, 0.0);
  Kokkos::fence();
  const auto h = to_host(u, v, w);
  for (int m = 1; m <= g; ++m) EXPECT_DOUBLE_EQ(h.v(g + nx - 1 + m, 3, 3), h.v(g + nx - m, 3, 3));
}

// Cell fields get zero-gradient ghosts at every non-periodic face.
TEST(BoundaryConditions, CellGhostsHaveZeroGradient) {
  const Grid grid = box_grid();
  flow::BoundaryConditions<> bc(grid, flow::BoxBoundary::for_grid(grid));
  auto p = filled<grid::Cell>(grid, "p", 0.5);
  bc.fill_cell_ghosts(Exec(), p);
  Kokkos::fence();
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p);
  for (int m = 1; m <= 2; ++m) {
    EXPECT_DOUBLE_EQ(h(2 - m, 3, 3), h(2 + m - 1, 3, 3));
    EXPECT_DOUBLE_EQ(h(3, 2 + 5 - 1 + m, 3), h(3, 2 + 5 - m, 3));
    EXPECT_DOUBLE_EQ(h(3, 3, 2 + 4 - 1 + m), h(3, 3, 2 + 4 - m));
  }
}

TEST(BoxBoundary, ErrorsNameTheFace) {
  const Grid periodic_x({grid::Axis::uniform(0, 1, 4), grid::Axis::uniform(0, 1, 4), grid::Axis::uniform(0, 1, 4)}, 1,
                        {true, false, false});
  flow::BoxBoundary b = flow::BoxBoundary::for_grid(periodic_x);
  b.face(0, 1).kind = flow::FaceKind::outflow;
  auto msg = test::error_of([&] { b.check(periodic_x); });
  EXPECT_TRUE(test::contains(msg, "boundary.x_hi")) << msg;
  EXPECT_TRUE(test::contains(msg, "periodic")) << msg;
  b = flow::BoxBoundary::for_grid(periodic_x);
  b.face(2, 1).wall_velocity = {0.0, 0.0, 0.3};
  msg = test::error_of([&] { b.check(periodic_x); });
  EXPECT_TRUE(test::contains(msg, "boundary.z_hi")) << msg;
  EXPECT_TRUE(test::contains(msg, "normal velocity")) << msg;
  msg = test::error_of([] { flow::face_kind_from_string("slip", "case.toml: boundary.y_lo.kind"); });
  EXPECT_TRUE(test::contains(msg, "boundary.y_lo.kind")) << msg;
  EXPECT_TRUE(test::contains(msg, "'slip'")) << msg;
  EXPECT_EQ(flow::face_kind_from_string("outflow", "x"), flow::FaceKind::outflow);
  EXPECT_EQ(b.pressure().lo[0], poisson::BoundaryKind::periodic);
  EXPECT_EQ(b.pressure().hi[1], poisson::BoundaryKind::neumann);
}
