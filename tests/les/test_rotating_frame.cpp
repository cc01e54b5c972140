// The rotating grid frame: the solver's frame terms (flow::LesSolver::set_frame_rotation)
// on two flows whose discrete solution is known exactly, and the gust inflow seen from a
// turning frame (flow/boundary/gust_inflow.hpp).
//
// Why the tolerances are at the Poisson solver's level, not at a discretization error: on a
// uniform grid the second-order MAC stencils reproduce the fields of both flows exactly —
// the velocity is linear in x, y, so the face interpolations, the four-point averages of
// the Coriolis term, the convective fluxes (products of two linear interpolants, bilinear,
// differenced along one axis) and the (zero) viscous term are exact, and the pressure is
// quadratic, whose centre differences are exactly Ω² times the face coordinate. What is left
// is the projection's residual (relative tolerance 1e-12) and round-off.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include <crosswind/flow/boundary/box_boundary.hpp>
#include <crosswind/flow/boundary/gust_inflow.hpp>
#include <crosswind/flow/convection/central2.hpp>
#include <crosswind/flow/les_solver.hpp>
#include <crosswind/flow/sgs/no_model.hpp>
#include <crosswind/wind/crosswind_band.hpp>
#include <report.hpp>

namespace {
namespace cw = crosswind;
using Grid = cw::grid::RectilinearGrid<>;
using HostField = Kokkos::View<double***, Kokkos::LayoutLeft, Kokkos::HostSpace>;

// An off-centre box (the rotation axis x = y = 0 is not its middle), periodic along z.
Grid grid(int nx, int ny) {
  return Grid({cw::grid::Axis::uniform(-1.0, 1.5, nx), cw::grid::Axis::uniform(-0.5, 1.5, ny),
               cw::grid::Axis::uniform(0.0, 0.5, 4)},
              1, {false, false, true});
}

template <class F>
HostField host(const F& f) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), f);
  HostField out("host", h.extent(0), h.extent(1), h.extent(2));
  for (std::size_t k = 0; k < h.extent(2); ++k)
    for (std::size_t j = 0; j < h.extent(1); ++j)
      for (std::size_t i = 0; i < h.extent(0); ++i) out(i, j, k) = static_cast<double>(h(i, j, k));
  return out;
}

// Largest |p − p̄ − (e − ē)| over the interior cells, e the expected pressure, bars the means.
template <class Solver, class E>
double pressure_error(const Solver& s, const Grid& g, const E& expected) {
  const HostField p = host(s.fields().p);
  const int gh = g.ghosts();
  double mp = 0.0, me = 0.0;
  int n = 0;
  for (int k = 0; k < g.cells(2); ++k)
    for (int j = 0; j < g.cells(1); ++j)
      for (int i = 0; i < g.cells(0); ++i, ++n) {
        mp += p(i + gh, j + gh, k + gh);
        me += expected(g.axis(0).centre(i), g.axis(1).centre(j));
      }
  mp /= n;
  me /= n;
  double err = 0.0;
  for (int k = 0; k < g.cells(2); ++k)
    for (int j = 0; j < g.cells(1); ++j)
      for (int i = 0; i < g.cells(0); ++i)
        err = std::max(err, std::abs(p(i + gh, j + gh, k + gh) - mp -
                                     (expected(g.axis(0).centre(i), g.axis(1).centre(j)) - me)));
  return err;
}

// Largest |u − u_e| (C = 0) or |v − v_e| (C = 1) over all faces of the component, boundary included.
template <int C, class Solver, class E>
double velocity_error(const Solver& s, const Grid& g, const E& expected) {
  const HostField q = host(C == 0 ? s.fields().u : s.fields().v);
  const int gh = g.ghosts();
  const int nx = g.cells(0) + (C == 0 ? 1 : 0), ny = g.cells(1) + (C == 1 ? 1 : 0);
  double err = 0.0;
  for (int k = 0; k < g.cells(2); ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const double x = C == 0 ? g.axis(0).node(i) : g.axis(0).centre(i);
        const double y = C == 1 ? g.axis(1).node(j) : g.axis(1).centre(j);
        err = std::max(err, std::abs(q(i + gh, j + gh, k + gh) - expected(x, y)));
      }
  return err;
}

cw::flow::LesParams params() {
  cw::flow::LesParams p;
  p.nu = 0.01;
  p.poisson.relative_tolerance = 1e-12;
  return p;
}

// Air turning with the frame (at rest in it, walls all round) is held by the centrifugal
// pressure: 0 = Ω² (x, y) − ∇p, so p = ½ Ω² (x² + y²) + const, u = 0.
TEST(RotatingFrame, AirTurningWithTheFrameHoldsTheCentrifugalPressure) {
  using Solver = cw::flow::LesSolver<cw::flow::convection::Central2>;
  const Grid g = grid(20, 16);
  const double omega = 2.0, dt = 0.01;
  Solver s(g, params());
  s.set_velocity([](double, double, double) { return 0.0; }, [](double, double, double) { return 0.0; },
                 [](double, double, double) { return 0.0; });
  s.set_frame_rotation(omega, 0.0);
  for (int n = 0; n < 20; ++n) s.step(dt);
  const auto zero = [](double, double) { return 0.0; };
  const double eu = velocity_error<0>(s, g, zero), ev = velocity_error<1>(s, g, zero);
  const double ep = pressure_error(s, g, [&](double x, double y) { return 0.5 * omega * omega * (x * x + y * y); });
  const double p_scale = 0.5 * omega * omega * (1.5 * 1.5 + 1.5 * 1.5);  // its largest value on the box
  std::printf("[rotating frame] co-rotating air: max |u| %.3g, |v| %.3g m/s; max pressure error %.3g of %.3g m^2/s^2\n", eu,
              ev, ep, p_scale);
  cw::test::report("rotating_frame_centrifugal_pressure_error", ep / p_scale);
  EXPECT_LT(ep, 1e-9 * p_scale);
  EXPECT_LT(std::max(eu, ev), 1e-9 * omega * 1.5);
}

// Still air seen from a frame that translates at V (ground axes, yaw ψ_o) and turns at Ω:
// u = −W − Ω ẑ × x, W = R(ψ_o)ᵀ V, held in frame axes (the frame drives on a circle, as a
// steadily turning vehicle: its origin accelerates at a = Ω ẑ × W, so f_r = −a). The air
// is at rest in the inertial frame, so the pressure is uniform; the field is steady in the
// frame. The gust inflow (quiet band) gives the Dirichlet faces.
TEST(RotatingFrame, StillAirSeenFromATurningFrameStaysSteady) {
  using Solver = cw::flow::LesSolver<cw::flow::convection::Central2, cw::flow::sgs::NoModel, cw::flow::GustInflow>;
  const Grid g = grid(20, 16);
  cw::flow::BoxBoundary b = cw::flow::BoxBoundary::for_grid(g);  // periodic along z
  for (int d = 0; d < 2; ++d)
    for (int side = 0; side < 2; ++side) b.face(d, side).kind = cw::flow::FaceKind::dirichlet;
  cw::wind::CrosswindBandParams quiet;
  quiet.peak_speed = 0.0;
  cw::flow::GustInflow in;
  in.band = cw::wind::CrosswindBand(quiet);
  in.Vx = 3.0;
  in.Vy = 1.0;
  in.frame_yaw = 0.4;
  in.frame_yaw_rate = 1.5;
  const double omega = in.frame_yaw_rate, dt = 0.01;
  const double c = std::cos(in.frame_yaw), s0 = std::sin(in.frame_yaw);
  const double Wx = c * in.Vx + s0 * in.Vy, Wy = -s0 * in.Vx + c * in.Vy;
  const auto ue = [&](double, double y) { return -Wx + omega * y; };
  const auto ve = [&](double x, double) { return -Wy - omega * x; };

  auto run = [&](bool frame_terms) {
    Solver s(g, b, params(), {}, {}, in);
    s.set_velocity([&](double x, double y, double) { return ue(x, y); }, [&](double x, double y, double) { return ve(x, y); },
                   [](double, double, double) { return 0.0; });
    if (frame_terms) {
      s.set_frame_rotation(omega, 0.0);
      s.set_body_force({omega * Wy, -omega * Wx, 0.0});  // −Ω ẑ × W
    }
    for (int n = 0; n < 20; ++n) s.step(dt);
    return std::array<double, 3>{velocity_error<0>(s, g, ue), velocity_error<1>(s, g, ve),
                                 pressure_error(s, g, [](double, double) { return 0.0; })};
  };
  const auto with = run(true);
  const double u_scale = std::hypot(Wx, Wy) + omega * 2.0;
  std::printf("[rotating frame] still air: max |u - u_e| %.3g, |v - v_e| %.3g m/s (scale %.3g), pressure %.3g m^2/s^2\n",
              with[0], with[1], u_scale, with[2]);
  cw::test::report("rotating_frame_still_air_velocity_error", std::max(with[0], with[1]) / u_scale);
  EXPECT_LT(std::max(with[0], with[1]), 1e-9 * u_scale);
  EXPECT_LT(with[2], 1e-9 * u_scale * u_scale);
  // The check has teeth, in the pressure: for a plane divergence-free field at constant Ω
  // the Coriolis and centrifugal terms are gradients (ẑ × u has zero curl when ∇·u = 0), so
  // without them the velocity stays the same and only the pressure, which then has to
  // balance the still air's convective acceleration instead, is wrong — by O(Ω |W| L).
  const auto without = run(false);
  std::printf("[rotating frame] without the frame terms: max |u - u_e| %.3g, |v - v_e| %.3g m/s, pressure %.3g m^2/s^2\n",
              without[0], without[1], without[2]);
  EXPECT_GT(without[2], 0.1 * omega * std::hypot(Wx, Wy));
}

// The Euler term −Ω̇ ẑ × x, the one with a curl: still air seen from a frame whose rotation
// speeds up, Ω(t) = Ω_0 + Ω̇ t, is u = −W − Ω(t) ẑ × x — the relative velocity changes at
// −Ω̇ ẑ × x, every step by exactly dt times that (AB2 of a constant), the pressure stays
// uniform (the frame's origin moves on the circle, f_r = −Ω(t) ẑ × W, set every step).
struct SpinningUpFrame {
  double Wx, Wy, omega0, omega_dot;
  KOKKOS_INLINE_FUNCTION double velocity(int, int c, double t, double x, double y, double) const {
    const double omega = omega0 + omega_dot * t;
    return c == 0 ? -Wx + omega * y : (c == 1 ? -Wy - omega * x : 0.0);
  }
};

TEST(RotatingFrame, StillAirSeenFromASpinningUpFrameFollowsTheEulerTerm) {
  using Solver = cw::flow::LesSolver<cw::flow::convection::Central2, cw::flow::sgs::NoModel, SpinningUpFrame>;
  const Grid g = grid(20, 16);
  cw::flow::BoxBoundary b = cw::flow::BoxBoundary::for_grid(g);
  for (int d = 0; d < 2; ++d)
    for (int side = 0; side < 2; ++side) b.face(d, side).kind = cw::flow::FaceKind::dirichlet;
  const SpinningUpFrame in{2.0, -1.0, 0.5, 3.0};
  const double dt = 0.01;
  const int steps = 20;
  auto run = [&](bool euler) {
    Solver s(g, b, params(), {}, {}, in);
    s.set_velocity([&](double x, double y, double z) { return in.velocity(0, 0, 0.0, x, y, z); },
                   [&](double x, double y, double z) { return in.velocity(0, 1, 0.0, x, y, z); },
                   [](double, double, double) { return 0.0; });
    for (int n = 0; n < steps; ++n) {
      const double omega = in.omega0 + in.omega_dot * s.time();
      s.set_frame_rotation(omega, euler ? in.omega_dot : 0.0);
      s.set_body_force({omega * in.Wy, -omega * in.Wx, 0.0});
      s.step(dt);
    }
    const double t = s.time();
    return std::array<double, 3>{
        velocity_error<0>(s, g, [&](double x, double y) { return in.velocity(0, 0, t, x, y, 0.0); }),
        velocity_error<1>(s, g, [&](double x, double y) { return in.velocity(0, 1, t, x, y, 0.0); }),
        pressure_error(s, g, [](double, double) { return 0.0; })};
  };
  const auto with = run(true);
  const double change = in.omega_dot * steps * dt * 2.0;  // how much the field changed at |x| = 2 m
  std::printf("[rotating frame] spinning up: max |u - u_e| %.3g, |v - v_e| %.3g m/s (the field changed by up to %.3g), "
              "pressure %.3g m^2/s^2\n",
              with[0], with[1], change, with[2]);
  cw::test::report("rotating_frame_euler_velocity_error", std::max(with[0], with[1]) / change);
  EXPECT_LT(std::max(with[0], with[1]), 1e-9 * change);
  EXPECT_LT(with[2], 1e-9 * change * change);
  const auto without = run(false);  // teeth: without Ω̇ the interior lags the boundary
  std::printf("[rotating frame] spinning up without the Euler term: max |u - u_e| %.3g, |v - v_e| %.3g m/s\n", without[0],
              without[1]);
  EXPECT_GT(std::max(without[0], without[1]), 0.1 * change);
}

// ψ = Ω = 0: the translating grid's inflow, to the bit.
TEST(RotatingFrame, GustInflowWithoutYawIsTheTranslatingOne) {
  cw::wind::CrosswindBandParams g;
  g.x_start = 10.0;
  g.width = 20.0;
  g.peak_speed = 8.0;
  g.rise_length = 4.0;
  cw::flow::GustInflow in;
  in.band = cw::wind::CrosswindBand(g);
  in.X_origin = 3.0;
  in.t_origin = 0.2;
  in.Vx = 20.0;
  in.Vy = -0.7;
  for (const double t : {0.2, 0.35})
    for (const double x : {-4.0, 0.5, 9.25})
      for (const double y : {-3.0, 2.0}) {
        EXPECT_EQ(in.velocity(0, 0, t, x, y, 1.0), -in.Vx);
        EXPECT_EQ(in.velocity(0, 1, t, x, y, 1.0), in.band(in.X_origin + in.Vx * (t - in.t_origin) + x) - in.Vy);
        EXPECT_EQ(in.velocity(0, 2, t, x, y, 1.0), 0.0);
        EXPECT_EQ(in.ground_X(t, x, y), in.ground_X(t, x));
      }
}

// A turned, turning frame: the velocity relative to the frame, put back into ground axes
// and added to the frame's own motion there, is the ground's air — still, plus the band at
// the point's ground X. At t_o: R(ψ_o) (u + Ω ẑ × x) + V = (0, w_cw(X)); later the frame's
// axes have turned to ψ(t) = ψ_o + Ω (t − t_o) and its velocity with them (held in frame axes).
TEST(RotatingFrame, GustInflowSeenFromATurningFrameIsTheGroundsAir) {
  cw::wind::CrosswindBandParams g;
  g.x_start = 0.0;
  g.width = 20.0;
  g.peak_speed = 8.0;
  g.rise_length = 6.0;
  cw::flow::GustInflow in;
  in.band = cw::wind::CrosswindBand(g);
  in.X_origin = 2.0;
  in.t_origin = 1.0;
  in.Vx = 20.0;
  in.Vy = 1.5;
  in.frame_yaw = 0.3;
  in.frame_yaw_rate = 0.2;
  for (const double t : {1.0, 1.5})
    for (const double x : {-4.0, 0.5, 6.0})
      for (const double y : {-3.0, 2.0}) {
        const double yaw = in.frame_yaw + in.frame_yaw_rate * (t - in.t_origin), c = std::cos(yaw), s = std::sin(yaw);
        const double c0 = std::cos(in.frame_yaw), s0 = std::sin(in.frame_yaw);
        const double Wx = c0 * in.Vx + s0 * in.Vy, Wy = -s0 * in.Vx + c0 * in.Vy;  // the frame's velocity, frame axes
        const double X = in.X_origin + in.Vx * (t - in.t_origin) + c * x - s * y;
        EXPECT_NEAR(in.ground_X(t, x, y), X, 1e-12);
        // Relative velocity plus the frame's rigid motion Ω ẑ × x plus its translation, all in frame axes, …
        const double ax = in.velocity(0, 0, t, x, y, 0.0) - in.frame_yaw_rate * y + Wx;
        const double ay = in.velocity(0, 1, t, x, y, 0.0) + in.frame_yaw_rate * x + Wy;
        // … turned to ground axes, is the band's wind.
        EXPECT_NEAR(c * ax - s * ay, 0.0, 1e-12);
        EXPECT_NEAR(s * ax + c * ay, in.band(X), 1e-12);
      }
  in.frozen = true;  // a spin-up: the frame neither advances nor turns
  EXPECT_EQ(in.yaw_at(5.0), in.frame_yaw);
  EXPECT_EQ(in.ground_X(5.0, 1.0, 0.0), in.X_origin + std::cos(in.frame_yaw));
}

} // namespace
