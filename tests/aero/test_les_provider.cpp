// The LES aero-force provider (aero/les.hpp) with its mesh-motion policies (motion/) and
// the gust inflow (flow/boundary/gust_inflow.hpp), on small boxes.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include <crosswind/aero/les.hpp>
#include <crosswind/body/box.hpp>
#include <crosswind/flow/convection/kawamura_kuwahara3.hpp>
#include <crosswind/flow/convection/upwind1.hpp>
#include <crosswind/flow/les_solver.hpp>
#include <crosswind/flow/sgs/no_model.hpp>
#include <crosswind/ibm/direct_forcing.hpp>
#include <crosswind/motion.hpp>

#include <report.hpp>

namespace {
namespace cw = crosswind;
using Memory = Kokkos::DefaultExecutionSpace::memory_space;
using Grid = cw::grid::RectilinearGrid<Memory>;

// The truck gust case's faces: outlet at x_lo, inlet x_hi, Dirichlet sides, free-slip floor and top.
cw::flow::BoxBoundary gust_boundary() {
  cw::flow::BoxBoundary b;
  b.face(0, 0).kind = cw::flow::FaceKind::outflow;
  b.face(0, 1).kind = cw::flow::FaceKind::dirichlet;
  b.face(1, 0).kind = cw::flow::FaceKind::dirichlet;
  b.face(1, 1).kind = cw::flow::FaceKind::dirichlet;
  b.face(2, 0).kind = cw::flow::FaceKind::free_slip;
  b.face(2, 1).kind = cw::flow::FaceKind::free_slip;
  return b;
}

Grid box_grid(int nx, int ny, int nz, double half_x, double half_y, double height, int ghosts) {
  return Grid({cw::grid::Axis::uniform(-half_x, half_x, nx), cw::grid::Axis::uniform(-half_y, half_y, ny),
               cw::grid::Axis::uniform(0.0, height, nz)},
              ghosts, {false, false, false});
}

// A block standing on stilts above the floor, its CG at (0, 0, 1) in its own frame.
cw::body::Box block() { return cw::body::Box({0.0, 0.0, 1.2}, {1.5, 0.6, 0.6}); }

// MovingBody: the grid follows the CG, so a body driving straight at U in still air is the
// fixed body in a uniform stream −U. Every bookkeeping step of the provider (frame, pose,
// moment centre, inflow, time offset, body-axis loads) must leave the arithmetic exactly
// that of the plain solver with a uniform inflow and the same forcing: the loads agree to
// round-off (the two runs do the same floating-point operations in the same order).
TEST(LesProvider, MovingBodyDrivingStraightIsTheFixedBodyInAUniformStream) {
  using Scheme = cw::flow::convection::Upwind1;
  const Grid grid = box_grid(32, 16, 8, 4.0, 2.0, 3.0, Scheme::stencil_half_width);
  const double U = 10.0, dt = 0.004, rho = 1.2;
  cw::flow::LesParams lp;
  lp.nu = 1e-3;

  cw::aero::LesCouplingParams cp;
  cp.density = rho;
  cp.dt = dt;
  cp.centre_of_gravity = {0.0, 0.0, 1.0};
  using Flow = cw::flow::LesSolver<Scheme, cw::flow::sgs::NoModel, cw::flow::GustInflow>;
  cw::wind::CrosswindBandParams quiet;
  quiet.peak_speed = 0.0;
  const cw::BodyKinematics k0{0.0, 0.0, 0.0, 0.0, U, 0.0, 0.0};
  cw::aero::Les<Flow, cw::motion::MovingBody, cw::body::Box> les(Flow(grid, gust_boundary(), lp), block(),
                                                                  cw::motion::MovingBody{}, cw::wind::CrosswindBand(quiet),
                                                                  cp, k0);

  using Plain = cw::flow::LesSolver<Scheme, cw::flow::sgs::NoModel, cw::flow::UniformInflow>;
  Plain plain(grid, gust_boundary(), lp, Scheme{}, {}, cw::flow::UniformInflow::everywhere({-U, 0.0, 0.0}));
  plain.set_velocity([&](double, double, double) { return -U; }, [](double, double, double) { return 0.0; },
                     [](double, double, double) { return 0.0; });
  cw::ibm::ForcingParams fp;
  fp.density = rho;
  fp.moment_centre = cp.centre_of_gravity;
  fp.interface_ramp = cp.interface_ramp;
  fp.pressure_extension = cp.pressure_extension;
  cw::ibm::RigidMotion pose;
  pose.placement.translation = {0.0, 0.0, 0.0};
  cw::ibm::DirectForcing<cw::body::Box, Memory> forcing(grid, block(), pose, fp);

  const Kokkos::DefaultExecutionSpace exec;
  for (int n = 0; n < 40; ++n) {
    const cw::BodyKinematics k{n * dt, U * n * dt, 0.0, 0.0, U, 0.0, 0.0};
    les.synchronize(k.t, k);
    plain.step(exec, dt, forcing);
    forcing.extend_pressure(exec, plain.fields().p);
  }
  const auto& a = les.body_loads();
  const auto& b = forcing.loads();
  const double scale = std::abs(b.force.x);
  ASSERT_GT(scale, 1.0);  // the block feels its drag
  EXPECT_NEAR(a.force.x, b.force.x, 1e-12 * scale);
  EXPECT_NEAR(a.force.y, b.force.y, 1e-12 * scale);
  EXPECT_NEAR(a.moment.z, b.moment.z, 1e-12 * scale);
  const cw::AeroLoads w = les.evaluate(cw::BodyKinematics{});
  EXPECT_DOUBLE_EQ(w.Fw, a.force.y);  // yaw 0: body y is grid y
  EXPECT_DOUBLE_EQ(w.Mw, a.moment.z);
  cw::test::report("les_provider_straight_drag", b.force.x);
}

// RotatingFrame with r = 0: the grid is turned by ψ over the ground but does not turn, the
// body is aligned with it, and the still air comes at −(U, V) in its axes whatever ψ is —
// the MovingBody run at ψ = 0 with the same body-axis (U, V). The loads agree to round-off
// (R(ψ)ᵀ R(ψ) (U, V) = (U, V) to 1e-15, then the same operations).
TEST(LesProvider, RotatingFrameDrivingStraightAtAnyYawIsTheAlignedBody) {
  using Scheme = cw::flow::convection::Upwind1;
  const Grid grid = box_grid(32, 16, 8, 4.0, 2.0, 3.0, Scheme::stencil_half_width);
  const double U = 10.0, V = 1.0, dt = 0.004, psi = 0.3;
  cw::flow::LesParams lp;
  lp.nu = 1e-3;
  cw::aero::LesCouplingParams cp;
  cp.dt = dt;
  cp.centre_of_gravity = {0.0, 0.0, 1.0};
  using Flow = cw::flow::LesSolver<Scheme, cw::flow::sgs::NoModel, cw::flow::GustInflow>;
  cw::wind::CrosswindBandParams quiet;
  quiet.peak_speed = 0.0;
  const cw::wind::CrosswindBand band(quiet);
  const cw::BodyKinematics k0{0.0, 0.0, 0.0, psi, U, V, 0.0};
  cw::aero::Les<Flow, cw::motion::RotatingFrame, cw::body::Box> turned(Flow(grid, gust_boundary(), lp), block(), {}, band,
                                                                       cp, k0);
  cw::aero::Les<Flow, cw::motion::MovingBody, cw::body::Box> aligned(Flow(grid, gust_boundary(), lp), block(), {}, band,
                                                                     cp, cw::BodyKinematics{0.0, 0.0, 0.0, 0.0, U, V, 0.0});
  const double c = std::cos(psi), s = std::sin(psi);
  for (int n = 0; n < 40; ++n) {
    const double t = n * dt;
    turned.synchronize(t, cw::BodyKinematics{t, (c * U - s * V) * t, (s * U + c * V) * t, psi, U, V, 0.0});
    aligned.synchronize(t, cw::BodyKinematics{t, U * t, V * t, 0.0, U, V, 0.0});
  }
  const auto& a = turned.body_loads();
  const auto& b = aligned.body_loads();
  const double scale = std::abs(b.force.x);
  ASSERT_GT(scale, 1.0);
  ASSERT_GT(std::abs(b.force.y), 1.0);  // the sideslip gives a side force
  EXPECT_NEAR(a.force.x, b.force.x, 1e-9 * scale);
  EXPECT_NEAR(a.force.y, b.force.y, 1e-9 * scale);
  EXPECT_NEAR(a.moment.z, b.moment.z, 1e-9 * scale);
  cw::test::report("les_rotating_straight_rel_diff",
                   std::max({std::abs(a.force.x - b.force.x), std::abs(a.force.y - b.force.y),
                             std::abs(a.moment.z - b.moment.z)}) / scale);
  const cw::AeroLoads w = turned.evaluate(cw::BodyKinematics{});
  EXPECT_DOUBLE_EQ(w.Fw, turned.raw_side_force());  // no filter
  EXPECT_EQ(turned.raw_side_force(), a.force.y);  // body axes are grid axes
  EXPECT_EQ(turned.raw_yaw_moment(), a.moment.z);
}

// A frame spinning up (r = ṙ t): the loads the vehicle gets lose the Euler force the
// forcing spends on the air held inside the body, −ρ Ω̇ ∫_B (x² + y²) dV in the yaw moment
// (aero/les.hpp, step 5), which MovingBody's momentum balance does not count. The block is
// off the CG by 0.5 m along x, so the side force has its share ρ Ω̇ ∫_B x dV too. Expected:
// the sums over the cells whose centre is inside the block, to round-off.
TEST(LesProvider, RotatingFrameLoadsLoseTheInnerAirsEulerForce) {
  using Scheme = cw::flow::convection::Upwind1;
  const Grid grid = box_grid(32, 16, 8, 4.0, 2.0, 3.0, Scheme::stencil_half_width);
  const double U = 10.0, dt = 0.004, r_dot = 2.0, rho = 1.2;
  cw::flow::LesParams lp;
  lp.nu = 1e-3;
  cw::aero::LesCouplingParams cp;
  cp.density = rho;
  cp.dt = dt;
  cp.centre_of_gravity = {-0.5, 0.0, 1.0};  // the block's centre is 0.5 m ahead of the CG
  using Flow = cw::flow::LesSolver<Scheme, cw::flow::sgs::NoModel, cw::flow::GustInflow>;
  cw::wind::CrosswindBandParams quiet;
  quiet.peak_speed = 0.0;
  cw::aero::Les<Flow, cw::motion::RotatingFrame, cw::body::Box> les(Flow(grid, gust_boundary(), lp), block(), {},
                                                                    cw::wind::CrosswindBand(quiet), cp,
                                                                    cw::BodyKinematics{0.0, 0.0, 0.0, 0.0, U, 0.0, 0.0});
  // The block in the grid: its centre at (0.5, 0) from the CG; the cells whose centre is inside.
  double Sx = 0.0, Sy = 0.0, J = 0.0;
  for (int k = 0; k < grid.cells(2); ++k)
    for (int j = 0; j < grid.cells(1); ++j)
      for (int i = 0; i < grid.cells(0); ++i) {
        const double x = grid.axis(0).centre(i), y = grid.axis(1).centre(j), z = grid.axis(2).centre(k);
        if (block().distance(x + cp.centre_of_gravity.x, y, z) >= 0.0) continue;
        const double dv = grid.axis(0).width(i) * grid.axis(1).width(j) * grid.axis(2).width(k);
        Sx += x * dv;
        Sy += y * dv;
        J += (x * x + y * y) * dv;
      }
  ASSERT_GT(J, 1.0);
  for (int n = 0; n < 5; ++n) {
    const double t = n * dt;
    les.synchronize(t, cw::BodyKinematics{t, U * t, 0.0, 0.5 * r_dot * t * t, U, 0.0, r_dot * t});
    const double omega_dot = n == 0 ? 0.0 : r_dot;  // the first step's Ω̇ is that of the spin-up, 0
    const auto& l = les.body_loads();
    EXPECT_NEAR(les.raw_yaw_moment(), l.moment.z + rho * omega_dot * J, 1e-10 * rho * r_dot * J) << "step " << n;
    EXPECT_NEAR(les.raw_side_force(), l.force.y + rho * omega_dot * Sx, 1e-10 * rho * r_dot * J) << "step " << n;
  }
  std::printf("[les] inner air of the block: S = (%.4g, %.4g) m^4, J = %.4g m^5; Euler correction at 2 rad/s^2: %.3g N m\n",
              Sx, Sy, J, rho * r_dot * J);
}

// The gust front convects into the domain with the flow: the half-amplitude point of the
// band's edge, fixed at ground X = x_start, reaches a probe at grid x_p when the frame has
// travelled to X_0 + U t = x_start − x_p, t = (x_start − x_p − X_0)/U. The third-order
// upwind scheme smears the ramp but moves its middle at the flow speed; the tolerance is
// the time the flow takes to cross two cells, 2 h / U (the probe sits between v points and
// the sampled crossing between steps adds half a step).
TEST(LesProvider, GustFrontReachesAProbeWhenDistanceOverSpeedSays) {
  using Scheme = cw::flow::convection::KawamuraKuwahara3;
  const double L = 16.0, U = 20.0, dt = 0.005;
  const int nx = 64;
  const Grid grid = box_grid(nx, 16, 8, L, 4.0, 4.0, Scheme::stencil_half_width);
  const double h = 2.0 * L / nx;
  cw::flow::LesParams lp;
  lp.nu = 1e-3;
  cw::aero::LesCouplingParams cp;
  cp.dt = dt;
  cp.centre_of_gravity = {0.0, 0.0, 1.0};
  cw::wind::CrosswindBandParams g;
  g.x_start = 20.0;
  g.width = 200.0;
  g.peak_speed = 5.0;
  g.rise_length = 2.0;
  using Flow = cw::flow::LesSolver<Scheme, cw::flow::sgs::NoModel, cw::flow::GustInflow>;
  // A small block at the outlet end, out of the probe's way.
  const cw::body::Box small({-12.0, 0.0, 1.0}, {0.5, 0.5, 0.5});
  const cw::BodyKinematics k0{0.0, 0.0, 0.0, 0.0, U, 0.0, 0.0};
  cw::aero::Les<Flow, cw::motion::FixedAttitude, cw::body::Box> les(
      Flow(grid, gust_boundary(), lp, Scheme{}), small, cw::motion::FixedAttitude(0.0, U), cw::wind::CrosswindBand(g), cp, k0);

  const double xp = 8.0;
  // The v point nearest the probe, mid-domain and mid-height.
  const int gh = grid.ghosts();
  int i = 0;
  while (grid.axis(0).centre(i) < xp) ++i;
  const int j = gh + 8, k = gh + 4;
  auto v_at_probe = [&] {
    auto one = Kokkos::subview(les.flow().fields().v, gh + i, j, k);
    auto host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), one);
    return static_cast<double>(host());
  };
  // After the synchronize at t the flow is at t + dt.
  double t_prev = 0.0, v_prev = v_at_probe(), crossing = -1.0;
  for (int n = 0; n < 200 && crossing < 0.0; ++n) {
    const double t = n * dt;
    les.synchronize(t, cw::BodyKinematics{t, U * t, 0.0, 0.0, U, 0.0, 0.0});
    const double v = v_at_probe();
    if (v_prev < 0.5 * g.peak_speed && v >= 0.5 * g.peak_speed)
      crossing = t_prev + dt * (0.5 * g.peak_speed - v_prev) / (v - v_prev);
    t_prev = t + dt;
    v_prev = v;
  }
  const double x_probe = grid.axis(0).centre(i), expected = (g.x_start - x_probe) / U;
  std::printf("[les] gust front at x = %.3f m: measured %.4f s, expected %.4f s (tolerance %.4f s)\n", x_probe, crossing,
              expected, 2.0 * h / U);
  cw::test::report("les_gust_front_arrival_s", crossing);
  EXPECT_NEAR(crossing, expected, 2.0 * h / U);
}

// The loads of one run: every step's filtered Fw, Mw.
struct LoadHistory {
  std::vector<double> t, Fw, Mw;
  // Mean of Fw (which = 0) or Mw over t in [a, b).
  double mean(int which, double a, double b) const {
    double sum = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] >= a && t[i] < b) {
        sum += which == 0 ? Fw[i] : Mw[i];
        ++n;
      }
    return sum / n;
  }
};

// A block driving at constant body-axis (U, V) and yaw rate r from ψ_0: on a circle,
// ψ = ψ_0 + r t, ground velocity R(ψ)(U, V).
template <class Motion>
LoadHistory yawing_block_loads(double U, double V, double r, double psi0, int steps, int refine = 1, double r_dot = 0.0) {
  using Scheme = cw::flow::convection::Upwind1;
  const Grid grid = box_grid(32 * refine, 16 * refine, 8 * refine, 4.0, 2.0, 3.0, Scheme::stencil_half_width);
  const double dt = 0.004 / refine;
  steps *= refine;
  cw::flow::LesParams lp;
  lp.nu = 1e-3;
  cw::aero::LesCouplingParams cp;
  cp.dt = dt;
  cp.centre_of_gravity = {0.0, 0.0, 1.0};
  cp.load_filter = 0.02;
  using Flow = cw::flow::LesSolver<Scheme, cw::flow::sgs::NoModel, cw::flow::GustInflow>;
  cw::wind::CrosswindBandParams quiet;
  quiet.peak_speed = 0.0;
  auto at = [&](double t) {
    if (r_dot != 0.0) {  // r = r_dot t: the ground track by the midpoint rule (it only places the quiet band)
      cw::BodyKinematics k{t, 0.0, 0.0, psi0 + 0.5 * r_dot * t * t, U, V, r_dot * t};
      const int n = 64;
      for (int q = 0; q < n; ++q) {
        const double tm = (q + 0.5) * t / n, p = psi0 + 0.5 * r_dot * tm * tm;
        k.X += (U * std::cos(p) - V * std::sin(p)) * t / n;
        k.Y += (U * std::sin(p) + V * std::cos(p)) * t / n;
      }
      return k;
    }
    const double psi = psi0 + r * t;
    cw::BodyKinematics k{t, 0.0, 0.0, psi, U, V, r};
    if (r != 0.0) {
      k.X = (U * (std::sin(psi) - std::sin(psi0)) + V * (std::cos(psi) - std::cos(psi0))) / r;
      k.Y = (-U * (std::cos(psi) - std::cos(psi0)) + V * (std::sin(psi) - std::sin(psi0))) / r;
    } else {
      k.X = (U * std::cos(psi0) - V * std::sin(psi0)) * t;
      k.Y = (U * std::sin(psi0) + V * std::cos(psi0)) * t;
    }
    return k;
  };
  cw::aero::Les<Flow, Motion, cw::body::Box> les(Flow(grid, gust_boundary(), lp), block(), Motion{},
                                                 cw::wind::CrosswindBand(quiet), cp, at(0.0));
  LoadHistory h;
  for (int n = 0; n < steps; ++n) {
    const cw::BodyKinematics k = at(n * dt);
    les.synchronize(k.t, k);
    const cw::AeroLoads a = les.evaluate(k);
    h.t.push_back(k.t + dt + 1e-9);  // the flow time of the loads, nudged off the window edges
    h.Fw.push_back(a.Fw);
    h.Mw.push_back(a.Mw);
  }
  return h;
}

// The four runs of the comparison below, on a grid `refine` times finer (and dt that much smaller).
struct YawingComparison {
  LoadHistory moving, rotating, aligned, turned;
  double psi_end;
};

YawingComparison yawing_comparison(int refine) {
  const double U = 10.0, beta = 5.0 * cw::math::pi / 180.0, V = U * std::tan(beta), r = 0.1;
  const int steps = 200;  // 0.8 s
  YawingComparison c;
  c.psi_end = r * steps * 0.004;
  c.moving = yawing_block_loads<cw::motion::MovingBody>(U, V, r, 0.0, steps, refine);
  c.rotating = yawing_block_loads<cw::motion::RotatingFrame>(U, V, r, 0.0, steps, refine);
  c.aligned = yawing_block_loads<cw::motion::MovingBody>(U, V, 0.0, 0.0, steps, refine);
  c.turned = yawing_block_loads<cw::motion::MovingBody>(U, V, 0.0, c.psi_end, steps, refine);
  return c;
}

// Issue 5: RotatingFrame and MovingBody agree for a slowly yawing body. The block (3 × 1.2
// × 1.2 m) drives on a circle at U = 10 m/s with a sideslip β = 5° (V = U tan β) and
// r = 0.1 rad/s, so ψ reaches ψ_end = 4.6° in 0.8 s; physically the flow around it is the
// same in both frames (a steady turn), so both must give the same Fw, Mw.
// The two discretize different things: MovingBody turns the body's staircase in a fixed
// grid (and the stream with it), RotatingFrame keeps it aligned and adds the frame's
// inertial terms. What turning the staircase costs on this grid (h = 0.25 m) is measured
// here: the same block driving straight at the same β, once aligned with the grid
// ("aligned", = RotatingFrame without turn) and once turned by ψ_end in it ("turned"),
// physically identical. It is large: |turned − aligned| reaches 34 N of Fw ≈ −74 N (the
// side force at 5° is a small difference of the drag's direction), 6 N m of Mw ≈ −50 N m.
//  (A) The histories (means over 0.2 s windows after the start): |MB − RF| ≤ that measured
//      orientation error + 15 % of the load scale (MovingBody's class-switch transients as
//      the body yaws, and the turn's own effect, 7–15 % of the loads, resolved differently
//      — moving body surface against frame terms).
//  (B) The turn's effect on the loads, which is what the frame terms add: at the end
//      (ψ ≈ ψ_end), MB − turned against RF − aligned, each against its own straight run at
//      the same staircase, so the orientation error cancels: within 5 % of the load scale
//      (the turn's effect is 7–15 % of the loads; its two discretizations differ at O(h / width)).
// The refinement study (`--gtest_also_run_disabled_tests --gtest_filter=*RotatingVsMoving*`)
// shows both differences shrink with h (docs/validation.md).
TEST(LesProvider, RotatingFrameAndMovingBodyAgreeForASlowlyYawingBody) {
  const YawingComparison r = yawing_comparison(1);
  const double windows[][2] = {{0.2, 0.4}, {0.4, 0.6}, {0.6, 0.8}};
  for (int c = 0; c < 2; ++c) {
    const char* name = c == 0 ? "Fw [N]" : "Mw [N m]";
    double scale = 0.0, orient = 0.0;
    for (const auto& w : windows) {
      scale = std::max(scale, std::abs(r.aligned.mean(c, w[0], w[1])));
      orient = std::max(orient, std::abs(r.turned.mean(c, w[0], w[1]) - r.aligned.mean(c, w[0], w[1])));
    }
    ASSERT_GT(scale, 10.0) << name;  // the sideslip gives loads
    for (const auto& w : windows) {
      const double m = r.moving.mean(c, w[0], w[1]), q = r.rotating.mean(c, w[0], w[1]);
      const double tol = orient + 0.15 * scale;
      std::printf("[les] %s over [%.1f, %.1f) s: moving body %.4g, rotating frame %.4g (straight: aligned %.4g, turned "
                  "%.4g); |MB - RF| %.3g, tolerance %.3g\n",
                  name, w[0], w[1], m, q, r.aligned.mean(c, w[0], w[1]), r.turned.mean(c, w[0], w[1]), std::abs(m - q), tol);
      EXPECT_NEAR(m, q, tol) << name << " over [" << w[0] << ", " << w[1] << ") s";
    }
    const double a = 0.7, b = 0.8;  // ψ from 0.875 ψ_end to ψ_end
    const double turn_mb = r.moving.mean(c, a, b) - r.turned.mean(c, a, b);
    const double turn_rf = r.rotating.mean(c, a, b) - r.aligned.mean(c, a, b);
    std::printf("[les] %s, the turn's effect over [%.1f, %.1f) s: moving body %.3g, rotating frame %.3g; difference %.3g "
                "(%.2f %% of %.3g), tolerance 5 %%\n",
                name, a, b, turn_mb, turn_rf, std::abs(turn_mb - turn_rf), 100.0 * std::abs(turn_mb - turn_rf) / scale, scale);
    EXPECT_NEAR(turn_mb, turn_rf, 0.05 * scale) << name;
    cw::test::report(c == 0 ? "les_rotating_vs_moving_turn_effect_Fw_rel" : "les_rotating_vs_moving_turn_effect_Mw_rel",
                     std::abs(turn_mb - turn_rf) / scale);
  }
}

// Spinning up: r = r_dot t from rest of yaw, β = 5°, to ψ = 4.6° in 0.4 s (r_dot = 1 rad/s²),
// on the comparison's grid and on one twice as fine.
TEST(LesProvider, DISABLED_RotatingVsMovingSpinUpStudy) {
  const double U = 10.0, beta = 5.0 * cw::math::pi / 180.0, V = U * std::tan(beta), r_dot = 1.0;
  for (const int refine : {1, 2}) {
    const LoadHistory moving = yawing_block_loads<cw::motion::MovingBody>(U, V, 0.0, 0.0, 100, refine, r_dot);
    const LoadHistory rotating = yawing_block_loads<cw::motion::RotatingFrame>(U, V, 0.0, 0.0, 100, refine, r_dot);
    const LoadHistory aligned = yawing_block_loads<cw::motion::MovingBody>(U, V, 0.0, 0.0, 100, refine);
    const LoadHistory turned = yawing_block_loads<cw::motion::MovingBody>(U, V, 0.0, 0.08, 100, refine);
    for (int c = 0; c < 2; ++c) {
      const double a = 0.35, b = 0.401;
      const double m = moving.mean(c, a, b), q = rotating.mean(c, a, b), al = aligned.mean(c, a, b), tu = turned.mean(c, a, b);
      std::printf("spin-up refine %d %s [%.2f, %.2f): MB %.4g RF %.4g aligned %.4g turned %.4g | turn effect MB %.3g RF %.3g\n",
                  refine, c == 0 ? "Fw" : "Mw", a, b, m, q, al, tu, m - tu, q - al);
    }
  }
}

// At higher constant yaw rates, each run ending at ψ = 4.6° (the comparison at r = 0.1
// rad/s, then 0.2 and 0.4 on both grids): the turn's effect in the last eighth of the run.
TEST(LesProvider, DISABLED_RotatingVsMovingFastTurnStudy) {
  const double U = 10.0, beta = 5.0 * cw::math::pi / 180.0, V = U * std::tan(beta);
  for (const int refine : {1, 2})
  for (const double r : {0.1, 0.2, 0.4}) {
    if (refine == 2 && r < 0.15) continue;
    const int steps = static_cast<int>(std::lround(0.08 / r / 0.004));
    const LoadHistory moving = yawing_block_loads<cw::motion::MovingBody>(U, V, r, 0.0, steps, refine);
    const LoadHistory rotating = yawing_block_loads<cw::motion::RotatingFrame>(U, V, r, 0.0, steps, refine);
    const LoadHistory aligned = yawing_block_loads<cw::motion::MovingBody>(U, V, 0.0, 0.0, steps, refine);
    const LoadHistory turned = yawing_block_loads<cw::motion::MovingBody>(U, V, 0.0, 0.08, steps, refine);
    const double T = steps * 0.004;
    for (int c = 0; c < 2; ++c) {
      const double a = 0.875 * T, b = T + 0.001;
      const double m = moving.mean(c, a, b), q = rotating.mean(c, a, b), al = aligned.mean(c, a, b), tu = turned.mean(c, a, b);
      std::printf("refine %d r %.1f %s [%.3f, %.3f): MB %.4g RF %.4g aligned %.4g turned %.4g | turn effect MB %.3g RF %.3g\n", refine, r,
                  c == 0 ? "Fw" : "Mw", a, b, m, q, al, tu, m - tu, q - al);
    }
  }
}

// The comparison above on its grid and on one twice as fine (about 80 s): the differences
// that come from the staircase shrink with h.
TEST(LesProvider, DISABLED_RotatingVsMovingStudy) {
  for (const int refine : {1, 2}) {
    const YawingComparison r = yawing_comparison(refine);
    for (int c = 0; c < 2; ++c)
      for (const double a : {0.2, 0.4, 0.6, 0.7}) {
        const double b = a < 0.65 ? a + 0.2 : 0.8;
        const double m = r.moving.mean(c, a, b), q = r.rotating.mean(c, a, b), al = r.aligned.mean(c, a, b),
                     tu = r.turned.mean(c, a, b);
        std::printf("refine %d %s [%.1f, %.1f): MB %.4g RF %.4g aligned %.4g turned %.4g | MB-RF %.3g, turned-aligned "
                    "%.3g, turn effect MB %.3g RF %.3g\n",
                    refine, c == 0 ? "Fw" : "Mw", a, b, m, q, al, tu, m - q, tu - al, m - tu, q - al);
      }
  }
}

} // namespace
