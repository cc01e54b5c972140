// Accelerating and turning bodies (issue 24): the immersed boundary's loads on a cylinder
// accelerated from rest, on one oscillating along x and on one spun up about its axis, in
// fluid at rest, against the exact solutions of the unsteady Stokes equations.
//
// What the load is. DirectForcing reports F = ρ [−Σ f ΔV + d/dt Σ_solid u_b ΔV]
// (ibm/direct_forcing.hpp, docs/theory.md): the forcing the fluid receives, reversed, less
// the part of it that accelerates the fluid carried inside the body. That is the force of
// the surrounding fluid on the body's surface, ∮ σ·n dS — the enclosed fluid is not in it
// (a rigid body of mass m_b then obeys m_b dV/dt = F). For a cylinder accelerating through
// fluid at rest it is the added-mass force −C ρπR² a per span (C = 1 in potential flow),
// not −(C + 1) ρπR² a; the momentum-rate term is the difference, ρπR² a. Each test here
// compares with the reference to a few per cent, and the term is 50 % (translation), 70 %
// (spin-up) and 80 % (oscillation, in phase) of the reference, so removing it, flipping its
// sign or scaling its dt fails them.
//
// Why resolved boundary layers, not potential flow at high Re. Runs at ν = 1e-4 (Stokes
// layer thinner than a cell) gave an added-mass coefficient of 1.36, 1.25, 1.18 times the
// potential-flow value at D/h = 20, 32, 48 (constant acceleration), and an elliptic cylinder
// (axes 1 x 0.5) spun up from rest 2.4, 1.9, 1.7 times Lamb's added moment of inertia
// πρ(a² − b²)²/8: the direct forcing makes the fluid next to the surface follow the body
// over a layer about a cell thick, which adds mass like a boundary layer of that thickness
// (the Basset-type term −8ρR a √(πνt) per span with √(νt) ~ h). The tests therefore take
// ν = 0.04 (D = 1), so that the viscous layer spans 3 to 4.5 cells at D/h = 32 over the
// comparison windows, and compare with the exact linear (unsteady Stokes) solution, which
// contains the viscous part; the inviscid part is then about half of the translating load.
//
// The reference solutions, per unit span, in the Laplace variable s (z = R √(s/ν)):
//  - a cylinder translating at U(t) in fluid at rest (Stokes 1851; the stream function
//    U sinθ [A/r + B K1(λr)] with no slip at r = R):
//      F(s) = −ρπR² C(s) s U(s),  C = 1 + 4 K1(z)/(z K0(z)) = 2g − 1,
//    g = 1 + 2 K1/(z K0) the ratio of the far-field dipole to the inviscid one;
//  - the periodic box is a square lattice of such cylinders, spacing 2L, solid fraction
//    c = πR²/(2L)². The dipoles of the images induce at each body a uniform stream
//    W = c g (U − W) (the lattice sum of a dipole array, Rayleigh 1892; with the pressure
//    gradient that accelerates it), so the body moves at U − W relative to a stream W:
//      F = ρπR² [dW/dt − C (dU/dt − dW/dt)]  ⇒  C_lattice = (2g − 1 − c g) / (1 + c g),
//    (1 − c)/(1 + c) in potential flow; the next lattice terms are O(c⁴). Checked by the
//    box size: the measured force follows the change of C_lattice from half-width 1.5 to 2
//    (oscillating, 8 %) and from 2 to 3 (accelerated, 6 %) to 0.1 %;
//  - a cylinder spinning at Ω(t) (the azimuthal flow is exact for the Navier–Stokes
//    equations, no linearisation): u_θ = ΩR K1(λr)/K1(λR), the torque
//      M(s) = −2πρνR² (2 + z K0(z)/K1(z)) Ω(s),
//    −4πρνR²Ω in steady rotation; the images do not matter while √(νt) ≪ L.
// They are inverted numerically (fixed Talbot contour, Abate & Valkó 2004) at each step's
// ends, and the load of a step is compared with their mean over the step: the forcing's
// momentum balance is the impulse of the step divided by dt.
//
// The box: fully periodic, quasi-2-D (2 cells along z, span L_z = 2), uniform, D/h = 32;
// Central2, no SGS model, dt at 40 % of the viscous limit. About 20 s on one core.
#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>

#include "ibm_flows.hpp"

#include <crosswind/body/cylinder.hpp>

namespace {
using namespace crosswind;
using namespace crosswind::test::ibm_flows;
using cplx = std::complex<double>;

// ---- the reference solutions ----

// K1(z)/K0(z) for Re z > 0: the power series (A&S 9.6.11, 9.6.13) for |z| <= 8, where they
// lose at most e^{2|z|} ε ≈ 1e-9 to cancellation, the asymptotic expansion (A&S 9.7.2)
// beyond, optimally truncated (error about e^{−2|z|} ≈ 1e-7).
cplx k1_over_k0(cplx z) {
  if (std::abs(z) <= 8.0) {
    const double euler = 0.57721566490153286;
    const cplx q = 0.25 * z * z, lg = std::log(0.5 * z);
    cplx i0 = 0.0, i1 = 0.0, s0 = 0.0, s1 = 0.0, t0 = 1.0, t1 = 1.0;  // t0 = q^k/k!², t1 = q^k/(k!(k+1)!)
    double hk = 0.0;                                                   // the harmonic number H_k
    for (int k = 0; k < 100; ++k) {
      if (k > 0) {
        t0 *= q / (double(k) * k);
        t1 *= q / (double(k) * (k + 1));
        hk += 1.0 / k;
      }
      i0 += t0;
      i1 += t1;
      s0 += hk * t0;                                          // Σ H_k q^k/k!²
      s1 += (2.0 * (hk - euler) + 1.0 / (k + 1)) * t1;        // Σ [ψ(k+1) + ψ(k+2)] q^k/(k!(k+1)!)
      if (k > 4 && std::abs(t0) < 1e-18 * std::abs(i0)) break;
    }
    i1 *= 0.5 * z;
    const cplx k0 = -(lg + euler) * i0 + s0;
    const cplx k1 = 1.0 / z + lg * i1 - 0.25 * z * s1;
    return k1 / k0;
  }
  cplx a0 = 1.0, a1 = 1.0, s0 = 1.0, s1 = 1.0;  // K_n ~ √(π/2z) e^{−z} Σ a_k(n), a_k = a_{k−1} (4n² − (2k−1)²)/(8kz)
  for (int k = 1; k < 40; ++k) {
    const cplx n0 = a0 * (0.0 - (2.0 * k - 1) * (2.0 * k - 1)) / (8.0 * k * z);
    const cplx n1 = a1 * (4.0 - (2.0 * k - 1) * (2.0 * k - 1)) / (8.0 * k * z);
    if (std::abs(n0) > std::abs(a0) || std::abs(n1) > std::abs(a1)) break;
    a0 = n0, a1 = n1;
    s0 += a0, s1 += a1;
  }
  return s1 / s0;
}

// f(t) from its Laplace transform F(s): the fixed Talbot contour s = rθ(cot θ + i),
// r = 2M/(5t). It encloses poles on the imaginary axis up to |s| = πr/2 = πM/(5t): ωt < 8π
// for M = 40 (four periods of an oscillation).
constexpr int talbot_terms = 40;
template <class F>
double talbot(const F& transform, double t) {
  const int M = talbot_terms;
  const double r = 2.0 * M / (5.0 * t);
  double sum = 0.5 * std::real(transform(cplx(r, 0.0)) * std::exp(r * t));
  for (int k = 1; k < M; ++k) {
    const double th = k * M_PI / M, cot = 1.0 / std::tan(th);
    const cplx s = r * th * cplx(cot, 1.0);
    const double sigma = th + (th * cot - 1.0) * cot;
    sum += std::real(std::exp(t * s) * transform(s) * cplx(1.0, sigma));
  }
  return r / M * sum;
}

// C_lattice(s): F(s) = −ρπR² C_lattice s U(s) per span, c the solid fraction of the box.
cplx force_coefficient(cplx s, double R, double nu, double c) {
  const cplx z = R * std::sqrt(s / nu);
  const cplx g = 1.0 + 2.0 * k1_over_k0(z) / z;
  return (2.0 * g - 1.0 - c * g) / (1.0 + c * g);
}
// M(s)/(ρ Ω(s)) per span of the spinning cylinder.
cplx torque_coefficient(cplx s, double R, double nu) {
  const cplx z = R * std::sqrt(s / nu);
  return -2.0 * M_PI * nu * R * R * (2.0 + z / k1_over_k0(z));
}

// The mean over each sample's step [t − dt, t] of the inverse of F(s): (G(t) − G(t − dt))/dt
// with G the inverse of F(s)/s (G(0) = 0).
template <class F>
std::vector<LoadSample> step_means(const std::vector<LoadSample>& h, double dt, double LoadSample::*m, const F& transform) {
  auto G = [&](double t) { return t <= 0.0 ? 0.0 : talbot([&](cplx s) { return transform(s) / s; }, t); };
  std::vector<LoadSample> out(h.size(), LoadSample{});
  for (std::size_t i = 0; i < h.size(); ++i) {
    out[i].t = h[i].t;
    out[i].*m = (G(h[i].t) - G(h[i].t - dt)) / dt;
  }
  return out;
}

// ---- the runs ----

struct StillBox {
  double cells_per_length = 32;  // D/h, D = 1
  double half_box = 2;           // L: the box is [−L, L]² x [−1, 1]
  double nu = 0.04;
  double dt = 0;                 // 0: 40 % of the viscous limit h²/(4ν) (2-D)
  double t_end = 0.5;
  ibm::Vec3 region_lo{-0.8, -0.8, -1.0}, region_hi{0.8, 0.8, 1.0};

  double h() const { return 1.0 / cells_per_length; }
  double step() const { return dt > 0 ? dt : 0.4 * h() * h() / (4.0 * nu); }
  double solid_fraction(double R) const { return M_PI * R * R / (4.0 * half_box * half_box); }
};

// Fluid at rest in the periodic box; the body follows motion_at(t), set for t^{n+1} before
// each step (as the coupling does). Returns the loads of every step.
template <class Body>
std::vector<LoadSample> run_still(const Body& body, const StillBox& r,
                                  const std::function<ibm::RigidMotion(double)>& motion_at) {
  const double L = r.half_box;
  const int n = static_cast<int>(std::lround(2 * L * r.cells_per_length));
  const Grid grid({grid::Axis::uniform(-L, L, n), grid::Axis::uniform(-L, L, n), grid::Axis::uniform(-1, 1, 2)}, 1,
                  {true, true, true});
  flow::LesParams params;
  params.nu = r.nu;
  params.poisson.relative_tolerance = 1e-8;
  Solver solver(grid, flow::BoxBoundary::for_grid(grid), params);
  solver.set_velocity([](double, double, double) { return 0.0; }, [](double, double, double) { return 0.0; },
                      [](double, double, double) { return 0.0; });
  ibm::ForcingParams fp;
  fp.region_lo = r.region_lo;
  fp.region_hi = r.region_hi;
  ibm::DirectForcing<Body> forcing(grid, body, motion_at(0.0), fp);
  std::vector<LoadSample> out;
  const Kokkos::DefaultExecutionSpace exec;
  const double dt = r.step();
  while (solver.time() < r.t_end - 1e-9) {
    forcing.set_motion(motion_at(solver.time() + dt));
    const auto st = solver.step(exec, dt, forcing);
    EXPECT_TRUE(st.poisson.converged) << "t = " << solver.time();
    const auto& l = forcing.loads();
    out.push_back({l.time, l.force.x, l.force.y, l.force.z, l.moment.x, l.moment.y, l.moment.z});
  }
  std::printf("[ibm] %d x %d x 2 cells, D/h = %.0f, dt = %.3e, %zu steps\n", n, n, r.cells_per_length, dt, out.size());
  return out;
}

constexpr double R = 0.5, span = 2.0;  // the cylinder's radius and the box's span [m]

// The reference's own checks: K1/K0 on the real axis (A&S tables; 7.9 and 8.1 from
// libstdc++'s std::cyl_bessel_k), the two branches of k1_over_k0 meeting at |z| = 8 off the
// axis, and the Talbot inversion of 1/s² and ω/(s² + ω²) up to two periods.
TEST(IbmAccelerating, ReferenceSolution) {
  const double x[5] = {0.3, 2.0, 7.9, 8.1, 20.0};
  const double ratio[5] = {2.226652797638, 1.228036929819, 1.061501702253, 1.060021965253, 1.024702017018};
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(std::real(k1_over_k0(cplx(x[i], 0.0))), ratio[i], 1e-7) << "x = " << x[i];
  for (double arg : {0.0, 0.785, 1.5}) {
    const cplx a = k1_over_k0(std::polar(8.0 - 1e-9, arg)), b = k1_over_k0(std::polar(8.0 + 1e-9, arg));
    EXPECT_LT(std::abs(a - b), 1e-6) << "arg z = " << arg;
  }
  const double w = 2 * M_PI;
  for (double t : {0.01, 0.3, 1.0, 2.0}) {
    EXPECT_NEAR(talbot([](cplx s) { return 1.0 / (s * s); }, t), t, 1e-8 * t);
    EXPECT_NEAR(talbot([w](cplx s) { return w / (s * s + w * w); }, t), std::sin(w * t), 1e-7);
  }
}

// A cylinder accelerated from rest at a = 0.4 along x: at t = 0.5 it has moved 0.05 = R/10
// at 0.2 (Re = 5). The comparison window t in [0.2, 0.5] (√(νt) = 2.9 to 4.5 cells).
// Tolerance 3 % of the reference: its discretisation error measured +4.0, +2.4, +1.0, +0.7 %
// at D/h = 20, 24, 32, 48; at D/h = 32 it moves by up to 1.3 % with a in 0.2 … 0.8 (the
// convective terms the reference leaves out, O(x/R), and the surface crossing grid lines)
// and by 0.2 % when dt is halved: 1.0 + 1.3 + 0.2 ≈ 2.5 %. The momentum-rate term is
// ρπR² L_z a, 0.52 of the reference.
TEST(IbmAccelerating, CylinderAcceleratedFromRest) {
  const auto t0 = std::chrono::steady_clock::now();
  StillBox r;
  const double a = 0.4, nu = r.nu, c = r.solid_fraction(R);
  const body::Cylinder cyl({0, 0, 0}, {0, 0, 1}, R, 10.0);
  const auto h = run_still(cyl, r, [a](double t) {
    ibm::RigidMotion m;
    m.placement.translation = {0.5 * a * t * t, 0.0, 0.0};
    m.velocity = {a * t, 0.0, 0.0};
    return m;
  });
  const double m = M_PI * R * R * span;  // the displaced mass (ρ = 1)
  const auto ref = step_means(h, r.step(), &LoadSample::fx, [&](cplx s) { return -m * a * force_coefficient(s, R, nu, c) / s; });
  for (double t = 0.1; t <= r.t_end + 1e-9; t += 0.1)
    std::printf("[ibm] t in [%.1f, %.1f]: -Fx/(rho pi R^2 Lz a) = %.4f, reference %.4f\n", t - 0.1, t,
                -mean(h, t - 0.1, t, &LoadSample::fx) / (m * a), -mean(ref, t - 0.1, t, &LoadSample::fx) / (m * a));
  const double w0 = 0.2, w1 = r.t_end;
  const double f = mean(h, w0, w1, &LoadSample::fx), f_ref = mean(ref, w0, w1, &LoadSample::fx);
  std::printf("[ibm] accelerated cylinder, t in [%.1f, %.1f]: Fx = %.5f, reference %.5f (ratio %.4f; inviscid lattice "
              "value %.4f, the enclosed fluid's term %.5f) (%.1f s)\n",
              w0, w1, f, f_ref, f / f_ref, -m * a * (1 - c) / (1 + c), -m * a, seconds_since(t0));
  crosswind::test::report("ibm_accelerated_cylinder_force_ratio", f / f_ref);
  EXPECT_LT(f_ref, 0.0);
  EXPECT_NEAR(f / f_ref, 1.0, 0.03);
  EXPECT_LT(std::abs(mean(h, w0, w1, &LoadSample::fy)), 1e-6 * std::abs(f)) << "the motion is symmetric about y = 0";
}

// A cylinder oscillating along x, x = X (1 − cos ωt), from rest: X = 0.05 (KC = 2πX/D =
// 0.31), ω = 2π, β = D²/(νT) = 25, Stokes layer √(2ν/ω) = 0.11 = 3.6 cells; half-width 1.5
// (c = 0.087). The load over the second period projected on the acceleration (in phase,
// the added mass with its viscous part, Re C) and on the velocity (the damping, −Im C), in
// units of ρπR² L_z X ω², against the same projection of the reference (which carries the
// start-up's transient too; the steady value is C = 1.2235 − 0.4086 i).
// Tolerance 5 % on each: discretisation error, measured in phase +6.7, +4.8, +2.8, +1.3 %
// and in quadrature −7.4, −5.7, −3.6, −1.8 % at D/h = 20, 24, 32, 48; at D/h = 32 halving
// dt moves them by 0.1-0.2 %, halving X (the nonlinear terms, O(KC²) in the first
// harmonic) by 0.2 %. The momentum-rate term is 1 in these units, 0.82 of the reference's
// in-phase part; it has no quadrature part.
TEST(IbmAccelerating, OscillatingCylinder) {
  const auto t0 = std::chrono::steady_clock::now();
  StillBox r;
  r.half_box = 1.5;
  const double X = 0.05, w = 2 * M_PI, T = 2 * M_PI / w, nu = r.nu, c = r.solid_fraction(R);
  r.dt = T / std::ceil(T / r.step());  // whole periods of steps
  r.t_end = 2 * T;
  ASSERT_LT(w * r.t_end, 0.8 * M_PI * talbot_terms / 5.0) << "the Talbot contour must enclose ±iω";
  const body::Cylinder cyl({0, 0, 0}, {0, 0, 1}, R, 10.0);
  const auto h = run_still(cyl, r, [X, w](double t) {
    ibm::RigidMotion m;
    m.placement.translation = {X * (1 - std::cos(w * t)), 0.0, 0.0};
    m.velocity = {X * w * std::sin(w * t), 0.0, 0.0};
    return m;
  });
  const double m = M_PI * R * R * span, scale = m * X * w * w;
  // U(s) = X ω²/(s² + ω²), F = −m C s U.
  const auto ref = step_means(h, r.dt, &LoadSample::fx,
                              [&](cplx s) { return -m * force_coefficient(s, R, nu, c) * s * X * w * w / (s * s + w * w); });
  // The acceleration is X ω² cos ωt and F ≈ −m X ω² (Re C cos ωt − Im C sin ωt): projections
  // over [T, 2T], each step's mean at its middle.
  auto project = [&](const std::vector<LoadSample>& f, double& in_phase, double& quadrature) {
    double sc = 0.0, ss = 0.0;
    for (const auto& x : f)
      if (x.t > T + 1e-9 && x.t <= 2 * T + 1e-9) {
        const double tm = x.t - 0.5 * r.dt;
        sc += r.dt * x.fx * std::cos(w * tm);
        ss += r.dt * x.fx * std::sin(w * tm);
      }
    in_phase = -2.0 / T * sc / scale;
    quadrature = -2.0 / T * ss / scale;
  };
  double ci, cq, ci_ref, cq_ref;
  project(h, ci, cq);
  project(ref, ci_ref, cq_ref);
  const cplx steady = force_coefficient(cplx(0.0, w), R, nu, c);
  std::printf("[ibm] oscillating cylinder, second period: in phase %.4f (reference %.4f), quadrature %.4f (reference "
              "%.4f); steady C = %.4f %+.4fi, inviscid %.4f (%.1f s)\n",
              ci, ci_ref, cq, cq_ref, steady.real(), steady.imag(), (1 - c) / (1 + c), seconds_since(t0));
  crosswind::test::report("ibm_oscillating_cylinder_inertia_ratio", ci / ci_ref);
  crosswind::test::report("ibm_oscillating_cylinder_damping_ratio", cq / cq_ref);
  EXPECT_NEAR(ci / ci_ref, 1.0, 0.05);
  EXPECT_NEAR(cq / cq_ref, 1.0, 0.05);
}

// A cylinder spun up from rest about its axis at α = 1 (the moment centre on the axis): at
// t = 0.5 it has turned 0.125 rad, the rim moves at 0.25. Window t in [0.2, 0.5]. No
// pressure torque: the reference is all viscous, and exact for the Navier–Stokes equations.
// Tolerance 5 % of the reference: discretisation error measured +4.6, +3.5, +2.9, +1.0 % at
// D/h = 20, 24, 32, 48 (halving dt: < 0.1 %; α = 4: the same to 0.1 %). The momentum-rate
// term is ρ (πR⁴/2) L_z α, 0.71 of the reference.
TEST(IbmAccelerating, CylinderSpunUpFromRest) {
  const auto t0 = std::chrono::steady_clock::now();
  StillBox r;
  const double alpha = 1.0, nu = r.nu;
  const body::Cylinder cyl({0, 0, 0}, {0, 0, 1}, R, 10.0);
  const auto h = run_still(cyl, r, [alpha](double t) {
    ibm::RigidMotion m;
    m.placement.yaw = 0.5 * alpha * t * t;
    m.angular_velocity = {0.0, 0.0, alpha * t};
    return m;
  });
  const double inertia = M_PI * std::pow(R, 4) / 2 * span;  // of the enclosed fluid about the axis (ρ = 1)
  const auto ref = step_means(h, r.step(), &LoadSample::mz,
                              [&](cplx s) { return span * torque_coefficient(s, R, nu) * alpha / (s * s); });
  for (double t = 0.1; t <= r.t_end + 1e-9; t += 0.1)
    std::printf("[ibm] t in [%.1f, %.1f]: Mz/(rho I alpha) = %.4f, reference %.4f\n", t - 0.1, t,
                mean(h, t - 0.1, t, &LoadSample::mz) / (inertia * alpha),
                mean(ref, t - 0.1, t, &LoadSample::mz) / (inertia * alpha));
  const double w0 = 0.2, w1 = r.t_end;
  const double mz = mean(h, w0, w1, &LoadSample::mz), mz_ref = mean(ref, w0, w1, &LoadSample::mz);
  std::printf("[ibm] spun-up cylinder, t in [%.1f, %.1f]: Mz = %.5f, reference %.5f (ratio %.4f; the enclosed fluid's "
              "term %.5f) (%.1f s)\n",
              w0, w1, mz, mz_ref, mz / mz_ref, -inertia * alpha, seconds_since(t0));
  crosswind::test::report("ibm_spun_up_cylinder_moment_ratio", mz / mz_ref);
  EXPECT_LT(mz_ref, 0.0);
  EXPECT_NEAR(mz / mz_ref, 1.0, 0.05);
  const double f = std::hypot(mean(h, w0, w1, &LoadSample::fx), mean(h, w0, w1, &LoadSample::fy));
  EXPECT_LT(f, 1e-6 * std::abs(mz) / R) << "a cylinder spinning about its axis feels no net force";
}
} // namespace
