// The LES solver's checkpoint state and its blow-up check:
//  - a solver restored from save_state continues bit for bit as the one that wrote it
//    (AB2 history, warm start and wall distance included), and refuses another grid;
//  - local_cfl, the one reduction of the blow-up guard, trips on a NaN or an infinity
//    anywhere (a plain max would skip a NaN), and diagnose() names the quantity and cell.

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include <crosswind/flow/convection/central2.hpp>
#include <crosswind/flow/les_solver.hpp>
#include <crosswind/flow/sgs/smagorinsky.hpp>
#include <crosswind/io/checkpoint.hpp>

#include <test_support.hpp>

using namespace crosswind;

namespace {

using Grid = grid::RectilinearGrid<>;
// Van Driest damping: the solver then also holds a wall distance.
using Solver = flow::LesSolver<flow::convection::Central2, flow::sgs::Smagorinsky<flow::sgs::VanDriest>>;

Grid box(int n) {
  return Grid({grid::Axis::uniform(0, 1, n), grid::Axis::clustered(0, 1, n, 0.0, 0.3, 3.0, 0.2), grid::Axis::uniform(0, 1, n)},
              1, {true, false, true});
}

Solver shear_flow(const Grid& g) {
  flow::LesParams p;
  p.nu = 1e-3;
  Solver s(g, p);
  s.set_velocity([](double, double y, double z) { return std::sin(3.0 * y) * (1.0 + 0.1 * std::cos(6.283185307179586 * z)); },
                 [](double x, double, double) { return 0.05 * std::sin(6.283185307179586 * x); },
                 [](double, double, double) { return 0.0; });
  return s;
}

template <class Field>
void expect_bitwise_equal(const Field& a, const Field& b, const char* what) {
  const auto ha = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a);
  const auto hb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), b);
  ASSERT_EQ(ha.span(), hb.span());
  long differ = 0;
  for (std::size_t n = 0; n < ha.span(); ++n) differ += ha.data()[n] != hb.data()[n] ? 1 : 0;
  EXPECT_EQ(differ, 0) << what << ": values differ";
}

} // namespace

TEST(LesState, RestoredSolverContinuesBitForBit) {
  const Grid g = box(12);
  Solver a = shear_flow(g);
  const double dt = 2e-3;
  for (int n = 0; n < 5; ++n) a.step(dt);
  io::CheckpointWriter w;
  a.save_state(w);
  // Steps of another size after the checkpoint exercise the variable-step AB2 and the
  // rescaled warm start, both of which read the restored history.
  for (int n = 0; n < 4; ++n) a.step(n % 2 ? dt : 1.5 * dt);

  Solver b = shear_flow(g);
  b.step(0.5 * dt);  // a different history, all of which the restore must replace
  io::CheckpointReader r(w.bytes(), "memory");
  b.restore_state(r);
  EXPECT_TRUE(r.at_end());
  for (int n = 0; n < 4; ++n) b.step(n % 2 ? dt : 1.5 * dt);
  EXPECT_EQ(a.time(), b.time());
  EXPECT_EQ(a.steps(), b.steps());
  expect_bitwise_equal(a.fields().u, b.fields().u, "u");
  expect_bitwise_equal(a.fields().v, b.fields().v, "v");
  expect_bitwise_equal(a.fields().w, b.fields().w, "w");
  expect_bitwise_equal(a.fields().p, b.fields().p, "p");
}

TEST(LesState, RefusesTheStateOfAnotherGrid) {
  Solver a = shear_flow(box(12));
  io::CheckpointWriter w;
  a.save_state(w);
  Solver b = shear_flow(box(10));
  io::CheckpointReader r(w.bytes(), "run.ckpt");
  try {
    b.restore_state(r);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("run.ckpt: View 'crosswind::flow::u' has extent 15 along axis 0 in the checkpoint, 13 here (another grid?)"),
              std::string::npos)
        << e.what();
  }
}

TEST(LesState, LocalCflTripsOnNonFiniteValuesAndDiagnoseNamesTheCell) {
  const Grid g = box(8);
  const double dt = 1e-3;
  for (const char* quantity : {"u", "v", "p", "nu_t"}) {
    for (const double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
      Solver s = shear_flow(g);
      s.step(dt);
      const double healthy = s.local_cfl(Kokkos::DefaultExecutionSpace(), dt);
      ASSERT_TRUE(std::isfinite(healthy));
      ASSERT_LT(healthy, 1.0);
      // Cell (5, 2, 3) of the interior: its own face (u, v) or centre (p, ν_t) value.
      const std::string q = quantity;
      auto& f = s.fields();
      const auto& field = q == "u" ? f.u : (q == "v" ? f.v : (q == "p" ? f.p : f.nu_t));
      auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), field);
      const int gh = g.ghosts();
      h(5 + gh, 2 + gh, 3 + gh) = bad;
      Kokkos::deep_copy(field, h);
      const double cfl = s.local_cfl(Kokkos::DefaultExecutionSpace(), dt);
      EXPECT_GE(cfl, Solver::non_finite_cfl * dt * 0.999) << q << " = " << bad;
      const auto d = s.diagnose(dt);
      EXPECT_EQ(d.quantity, q);
      EXPECT_FALSE(std::isfinite(d.value));
      // A face value is read by the cells on both sides; the first one in storage order is
      // the lower neighbour along the face's normal.
      const int expect_i = q == "u" ? 4 : 5, expect_j = q == "v" ? 1 : 2;
      EXPECT_EQ(d.i, expect_i) << q;
      EXPECT_EQ(d.j, expect_j) << q;
      EXPECT_EQ(d.k, 3) << q;
      EXPECT_NEAR(d.x, g.axis(0).centre(expect_i), 1e-15);
      EXPECT_NE(d.where().find(fmt::format("in cell ({}, {}, 3)", expect_i, expect_j)), std::string::npos) << d.where();
    }
  }
}

TEST(LesState, DiagnoseFindsTheCellOfTheLargestCfl) {
  const Grid g = box(8);
  Solver s = shear_flow(g);
  s.step(1e-3);
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.fields().w);
  const int gh = g.ghosts();
  h(2 + gh, 6 + gh, 4 + gh) = 300.0;  // a w face of cells (2, 6, 3) and (2, 6, 4)
  Kokkos::deep_copy(s.fields().w, h);
  const double dt = 1e-3;
  const double cfl = s.local_cfl(Kokkos::DefaultExecutionSpace(), dt);
  const auto d = s.diagnose(dt);
  EXPECT_EQ(d.quantity, "CFL");
  EXPECT_EQ(d.i, 2);
  EXPECT_EQ(d.j, 6);
  EXPECT_TRUE(d.k == 3 || d.k == 4);
  EXPECT_DOUBLE_EQ(d.value, cfl);  // the host recount agrees with the device reduction
  EXPECT_DOUBLE_EQ(d.speed, 300.0);
  EXPECT_GT(cfl, 300.0 * dt / (1.0 / 8.0) * 0.999);
}
