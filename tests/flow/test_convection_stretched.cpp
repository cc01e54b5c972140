// Verification of the convective term on stretched grids beyond its order of convergence
// (issue 24): the mass-consistent advecting velocities (convective_term.hpp) make the net
// flux out of every staggered control volume the volume-weighted mean of the divergences of
// the two cells it overlaps, so a discretely divergence-free field stays divergence-free on
// the u-, v- and w-volumes; the arithmetic-mean face value then conserves kinetic energy on
// any grid; and the error on a smoothly stretched grid is the truncation error of that
// discretization, which a Taylor model here derives independently of the kernel.
//
// Exchanging the two width weights (or taking ½ for both) keeps the scheme second order and
// conservative, so the order and momentum tests of test_convection_verification.cpp do not
// see it; every test below does.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <crosswind/flow/convection.hpp>
#include <crosswind/poisson/projection.hpp>

#include <gtest/gtest.h>
#include <report.hpp>

#include "flow_test_support.hpp"

namespace {

using namespace crosswind::flow::convection;
using namespace crosswind::test::flow;
using crosswind::grid::Axis;

constexpr double eps = std::numeric_limits<double>::epsilon();


/// \brief The scheme S transporting a uniform quantity q = 1 with the advecting velocities
/// of the field.
///
/// convective_term transports each velocity component with itself, so the public call cannot
/// convect a uniform quantity with a non-uniform field; but the kernel hands the scheme the
/// advecting velocity in FaceStencil::a and only the scheme reads the transported values q.
/// This adapter sets them to 1 and asks S for the face value (1 for every member, S
/// reproduces constants), with S's half-width, so the same loop (point by point, or the
/// flux-once tiles for the four-point schemes) assembles the same advecting velocities as
/// for S. Its convective term is then Σ_D (A_{D+} − A_{D−})/L_D: the net flux of the
/// advecting velocities out of the staggered control volume, divided by its volume.
template <class S>
struct UniformlyConvected {
  static constexpr int stencil_half_width = S::stencil_half_width;
  static constexpr const char* name = "uniformly_convected";
  S scheme{};

  template <class Scalar>
  KOKKOS_FORCEINLINE_FUNCTION Scalar face_value(const FaceStencil<Scalar>& s) const {
    FaceStencil<Scalar> one = s;
    for (int k = 0; k < 4; ++k) one.q[k] = Scalar(1);
    return scheme.face_value(one);
  }
};

/// The arithmetic-mean face value q_f = ½(q_i + q_{i+1}) whatever the spacing: with the
/// divergence form it conserves kinetic energy exactly when the advecting velocities are
/// divergence-free on every staggered volume (theory.md, "Kinetic energy").
struct MeanValue {
  static constexpr int stencil_half_width = 1;
  static constexpr const char* name = "mean_value";
  template <class Scalar>
  KOKKOS_FORCEINLINE_FUNCTION Scalar face_value(const FaceStencil<Scalar>& s) const {
    return Scalar(0.5) * (s.q[1] + s.q[2]);
  }
};

static_assert(check_valid_convection_scheme<UniformlyConvected<PaperZoned>>());
static_assert(check_valid_convection_scheme<MeanValue>());

struct Terms {
  FieldView C[3];
};

template <class S>
Terms convect(const Grid& grid, const Velocity& vel, const S& scheme) {
  using namespace crosswind::grid;
  Terms t{{make_field<FaceX>(grid, "test::Cu"), make_field<FaceY>(grid, "test::Cv"),
           make_field<FaceZ>(grid, "test::Cw")}};
  Kokkos::DefaultExecutionSpace exec;
  crosswind::flow::convective_term(exec, grid, scheme, vel.u, vel.v, vel.w, t.C[0], t.C[1], t.C[2]);
  exec.fence();
  return t;
}

template <class View>
auto host(const View& f) {
  return Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), f);
}

// ---------------------------------------------------------------------------------------
// Grids, periodic on all three axes, non-uniform along all three.

/// tanh clustering (Axis::clustered, ratio 3) with a different band on each axis.
Grid smooth_grid() {
  return Grid({Axis::clustered(0.0, two_pi, 16, 2.0, 3.5, 3.0, 0.5),
               Axis::clustered(0.0, two_pi, 18, 1.0, 2.5, 3.0, 0.5),
               Axis::clustered(0.0, two_pi, 14, 3.5, 5.0, 3.0, 0.5)},
              2, {true, true, true});
}

/// Random widths h·3^U, U uniform in [−1, 1]: neighbouring cells differ by up to 9 times,
/// no smoothness at all.
Grid rough_grid() {
  std::mt19937_64 rng(24);
  std::uniform_real_distribution<double> exponent(-1.0, 1.0);
  auto axis = [&](int cells) {
    std::vector<double> x(1, 0.0);
    for (int i = 0; i < cells; ++i) x.push_back(x.back() + std::pow(3.0, exponent(rng)));
    return Axis::from_nodes(x);
  };
  return Grid({axis(15), axis(17), axis(13)}, 2, {true, true, true});
}

/// A vector potential whose every component depends jointly on the two axes the weights act
/// along for it. The net flux out of the staggered u-volume of the discrete curl brings in the
/// width weights along x only through the mixed differences Δ_x Δ_y A_3 and Δ_x Δ_z A_2 (the
/// v-volume: Δ_y Δ_x A_3, Δ_y Δ_z A_1; the w-volume: Δ_z Δ_x A_2, Δ_z Δ_y A_1). The potential
/// of flow_test_support.hpp mixes x with y in A_1, y with z in A_2 and x with z in A_3 only:
/// all six vanish, and its curl stays divergence-free on the staggered volumes whatever the
/// weights (checked: swapped weights leave it at 8e-16). Hence these product terms.
std::array<double, 3> mixed_potential(double x, double y, double z) {
  std::array<double, 3> a = potential(x, y, z);
  a[0] += 0.6 * std::sin(y + 0.4) * std::cos(z + 1.2) + 0.3 * std::sin(x + 0.8) * std::sin(y - z + 0.1);
  a[1] += 0.7 * std::cos(x - 0.3) * std::sin(z + 0.9) + 0.3 * std::cos(y + 0.2) * std::sin(x + z + 1.4);
  a[2] += 0.5 * std::sin(x + 1.3) * std::sin(y - 0.6) + 0.3 * std::cos(z - 0.5) * std::cos(x - y + 0.3);
  return a;
}

/// u = curl A for the potential above (flow_test_support.hpp's curl_field).
Velocity mixed_curl_field(const Grid& grid) { return curl_field(grid, mixed_potential); }

/// Independent random values on every interior point (not divergence-free).
Velocity random_field(const Grid& grid) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  Velocity vel = make_velocity(grid);
  auto hu = Kokkos::create_mirror_view(vel.u);
  auto hv = Kokkos::create_mirror_view(vel.v);
  auto hw = Kokkos::create_mirror_view(vel.w);
  const decltype(hu) h[3] = {hu, hv, hw};
  const double mean[3] = {0.7, -0.4, 0.2};
  const int g = grid.ghosts();
  for (int c = 0; c < 3; ++c)
    for (int k = g; k < g + grid.cells(2); ++k)
      for (int j = g; j < g + grid.cells(1); ++j)
        for (int i = g; i < g + grid.cells(0); ++i) h[c](i, j, k) = mean[c] + value(rng);
  upload_with_ghosts(grid, vel, hu, hv, hw);  // face n along its own axis: the image of face 0
  return vel;
}

/// The discrete divergence of the project's projection (poisson/projection.hpp), on host.
HostField cell_divergence(const Grid& grid, const Velocity& vel) {
  using namespace crosswind;
  const poisson::Projection<> projection(grid, poisson::PoissonBoundary::for_grid(grid));
  FieldView div = grid::make_field<grid::Cell>(grid, "test::div");
  Kokkos::DefaultExecutionSpace exec;
  projection.divergence(exec, vel.u, vel.v, vel.w, div);
  exec.fence();
  return host(div);
}

struct StaggeredCheck {
  double worst = 0.0;      // max |C − expected| / scale
  double max_term = 0.0;   // max |C| / scale
  double max_input = 0.0;  // max |expected| / scale (the cells' mean divergence)
};

/// For every unique point of u, v, w: the probe's term C (net advecting flux / volume), the
/// volume-weighted mean (V_lo D_lo + V_hi D_hi)/(V_lo + V_hi) of the projection's divergence
/// D of the two cells the staggered volume overlaps, and the scale
///   s = Σ_D (|A_{D+}| + |A_{D−}|)/L_D, bounded from above by the face velocities that enter A:
/// D = c: (|u_{c,i−1}| + 2|u_{c,i}| + |u_{c,i+1}|)/(2 L_c); D ≠ c: the four u_D of the two
/// faces, each weight being at most 1.
/// Rounding: A costs two products and a sum (3 ε |A|, and ε in the weight), its difference
/// one more, the factor 1/L one rounding in the grid and one in the product, the sum over D
/// two: at most about 8 ε s for the kernel; the reference mean of the divergences the same
/// again. Bound: 32 ε s, twice their sum.
template <class S>
StaggeredCheck staggered_check(const Grid& grid, const Velocity& vel, const S& scheme, double tolerance_in_eps,
                               const std::string& tag) {
  const Terms t = convect(grid, vel, UniformlyConvected<S>{scheme});
  const HostMetrics m(grid);
  const HostField C[3] = {host(t.C[0]), host(t.C[1]), host(t.C[2])};
  const HostField q[3] = {host(vel.u), host(vel.v), host(vel.w)};
  const HostField div = cell_divergence(grid, vel);
  const int g = grid.ghosts();
  auto wrap = [&](int d, int s) { return (s - g + grid.cells(d)) % grid.cells(d) + g; };  // interior cell
  StaggeredCheck r;
  int failures = 0;
  for_each_unique_point(grid, m, [&](int c, int i, int j, int k, double, const double*) {
    const int I[3] = {i, j, k};
    auto at = [&](int comp, int d0, int m0, int d1, int m1) {
      int J[3] = {I[0], I[1], I[2]};
      J[d0] += m0;
      J[d1] += m1;
      return std::abs(q[comp](J[0], J[1], J[2]));
    };
    double scale = 0.0;
    for (int D = 0; D < 3; ++D) {
      if (D == c) {
        const double L = m.centres[D](I[D]) - m.centres[D](I[D] - 1);
        scale += (at(c, D, -1, D, 0) + 2.0 * at(c, D, 0, D, 0) + at(c, D, 1, D, 0)) / (2.0 * L);
      } else {
        scale += (at(D, D, 1, c, -1) + at(D, D, 1, c, 0) + at(D, D, 0, c, -1) + at(D, D, 0, c, 0)) / m.widths[D](I[D]);
      }
    }
    // The two cells: index I[c] − 1 and I[c] along c (the face between them is node I[c]).
    int lo[3] = {I[0], I[1], I[2]}, hi[3] = {I[0], I[1], I[2]};
    lo[c] = wrap(c, I[c] - 1);
    hi[c] = wrap(c, I[c]);
    const double wl = m.widths[c](I[c] - 1), wh = m.widths[c](I[c]);  // the other two widths are shared
    const double expected = (wl * div(lo[0], lo[1], lo[2]) + wh * div(hi[0], hi[1], hi[2])) / (wl + wh);
    const double got = C[c](i, j, k);
    const double dev = std::abs(got - expected) / scale;
    r.worst = std::max(r.worst, dev);
    r.max_term = std::max(r.max_term, std::abs(got) / scale);
    r.max_input = std::max(r.max_input, std::abs(expected) / scale);
    if (dev > tolerance_in_eps * eps && ++failures <= 3)
      ADD_FAILURE() << tag << ": component " << c << " at (" << i << ", " << j << ", " << k << "): net flux " << got
                    << ", expected " << expected << ", scale " << scale << " (" << dev / eps << " eps)";
  });
  EXPECT_EQ(failures, 0) << tag << ": staggered volumes off by more than " << tolerance_in_eps << " eps";
  return r;
}

template <class S>
class ConvectionStretchedFamily : public ::testing::Test {};
using Schemes = ::testing::Types<Central2, Upwind1, Paper, KawamuraKuwahara3, PaperZoned>;
TYPED_TEST_SUITE(ConvectionStretchedFamily, Schemes);

// The property the kernel's comment states: a discretely divergence-free field (the curl of
// mixed_potential on the cell edges; its divergence under the projection's operator is
// round-off) stays divergence-free on every u-, v- and w-volume, on a smoothly stretched and
// on a rough grid: |net flux| / s below 32 ε plus the field's own residual (the largest mean
// divergence of the two cells, itself round-off). Swapped weights: 1e-2 (smooth), 0.28 (rough).
TYPED_TEST(ConvectionStretchedFamily, DivergenceFreeFieldIsDivergenceFreeOnEveryStaggeredVolume) {
  const TypeParam scheme = make_scheme<TypeParam>();
  for (const bool rough : {false, true}) {
    const Grid grid = rough ? rough_grid() : smooth_grid();
    const std::string tag = std::string(TypeParam::name) + (rough ? "_rough" : "_smooth");
    const StaggeredCheck r = staggered_check(grid, mixed_curl_field(grid), scheme, 32.0, tag);
    crosswind::test::report(tag + "_staggered_net_flux_relative", r.max_term);
    crosswind::test::report(tag + "_cell_divergence_relative", r.max_input);
    EXPECT_LT(r.max_term, 32.0 * eps + r.max_input) << tag;
  }
}

// The identity behind it, for any field: the net advecting flux out of a staggered volume is
// the volume-weighted mean of the divergences of the two cells it overlaps (O(1) here: the
// field is random), to 32 ε of the scale (measured 2.4 ε, 5.1 ε). Swapped weights: 7e14 ε,
// 3e15 ε.
TYPED_TEST(ConvectionStretchedFamily, StaggeredNetFluxIsTheMeanOfTheCellDivergences) {
  const TypeParam scheme = make_scheme<TypeParam>();
  for (const bool rough : {false, true}) {
    const Grid grid = rough ? rough_grid() : smooth_grid();
    const std::string tag = std::string(TypeParam::name) + (rough ? "_rough" : "_smooth");
    const StaggeredCheck r = staggered_check(grid, random_field(grid), scheme, 32.0, tag);
    crosswind::test::report(tag + "_staggered_identity_deviation_eps", r.worst / eps);
    crosswind::test::report(tag + "_random_field_divergence_relative", r.max_input);
  }
}

// Kinetic energy. For any face value q_f the balance Σ u_c C_c vol is the sum over the faces
// of area·A·q_f·(q_lo − q_hi); with q_f = ½(q_lo + q_hi) that is ½ Σ_volumes q² (net
// advecting flux out of the volume), zero when the staggered volumes are divergence-free, on
// any grid. Round-off relative to Σ|u_c C_c vol|, as for Central2 on a uniform grid in
// test_convection_verification.cpp: 1e-13. Swapped weights leave 8e-4 (smooth), 7e-3 (rough).
TEST(ConvectionStretchedEnergy, MeanFaceValueConservesKineticEnergyOnStretchedGrids) {
  for (const bool rough : {false, true}) {
    const Grid grid = rough ? rough_grid() : smooth_grid();
    const Velocity vel = mixed_curl_field(grid);
    const Terms t = convect(grid, vel, MeanValue{});
    const HostMetrics m(grid);
    const HostField C[3] = {host(t.C[0]), host(t.C[1]), host(t.C[2])};
    const HostField q[3] = {host(vel.u), host(vel.v), host(vel.w)};
    double energy = 0.0, scale = 0.0;
    for_each_unique_point(grid, m, [&](int c, int i, int j, int k, double vol, const double*) {
      const double ke = q[c](i, j, k) * C[c](i, j, k) * vol;
      energy += ke;
      scale += std::abs(ke);
    });
    const double rel = energy / scale;
    crosswind::test::report(std::string("mean_value_") + (rough ? "rough" : "smooth") + "_energy_relative", rel);
    EXPECT_LT(std::abs(rel), 1e-13) << (rough ? "rough grid" : "smooth grid");
  }
}

// ---------------------------------------------------------------------------------------
// Accuracy on the smoothly stretched grid: the error against the truncation error of the
// discretization, derived independently of the kernel.
//
// Field: the Taylor-Green cell of test_convection_verification.cpp, u = U0 + sin x cos y,
// v = V0 − cos x sin y, w = 0, on x, y tanh-clustered (ratio 3), z uniform (4 cells); the
// exact term is (u·∇)u_c. Each face flux of the discrete term is A·q_f. With the exact
// advecting velocity a and transported value q at the face centre, A = a + δA, q_f = q + δq,
// where (Taylor expansion of the point values about the face centre, to third order in the
// offsets d: f(x_f + d) − f(x_f) ≈ d f′ + d²/2 f″ + d³/6 f‴)
//   δA = Σ_k ω_k [f(x_f + d_k) − f(x_f)], f = a, over the two points A averages and their
//        weights ω: along D, ½ and ½ of the two u_c faces (D = c); along c, the width weights
//        Δ_lo/(Δ_lo + Δ_hi), Δ_hi/(Δ_lo + Δ_hi) of the two u_D faces (D ≠ c), as theory.md
//        states them;
//   δq = Σ_k c_k [f(x_k) − f(x_f)], f = q, with c_k the scheme's face value as a linear
//        combination Σ c_k q_k of its four points (each member is linear in q for a fixed
//        sign of a and a fixed face; c_k from face_value on unit vectors).
// The model term is C_model = Σ_D [F(f+) − F(f−)]/L_D with F = (a + δA)(q + δq) at the two
// faces f± (a, q exact at the actual face positions; the difference quotient itself is not
// expanded). It leaves out the fourth-order Taylor terms only: C − C_model is O(h⁴) on a
// smooth grid (O(h³) where Zoned switches scheme: the jump of an O(h⁴) remainder over one L),
// while C − C_exact is O(h²) (O(h) for Upwind1, and O(1) at Zoned's switch, which the model
// carries). Weights exchanged, or both ½, change A by about (Δ_hi − Δ_lo)/2 ∂_c u_D, or half
// of it: a second-order change, which the model does not contain, so the residual then
// converges at second order and is a sizeable part of the error (the error itself grows by
// 32 %, 50 % for Central2, KK3 at 64 cells with exchanged weights, and with ½ falls for KK3:
// no bound on the error alone could tell).

constexpr double U0 = 0.5, V0 = 0.3;

/// ∂x^mx ∂y^my of component c (0: u, 1: v) of the Taylor-Green field; w = 0, nothing depends on z.
double tg_derivative(int c, int mx, int my, double x, double y) {
  const double quarter = 0.25 * two_pi;
  double f = c == 0 ? std::sin(x + mx * quarter) * std::cos(y + my * quarter)
                    : -std::cos(x + mx * quarter) * std::sin(y + my * quarter);
  if (mx == 0 && my == 0) f += c == 0 ? U0 : V0;
  return f;
}
double tg_along(int c, int axis, int order, const double* r) {
  if (axis == 2) return order == 0 ? tg_derivative(c, 0, 0, r[0], r[1]) : 0.0;
  return tg_derivative(c, axis == 0 ? order : 0, axis == 1 ? order : 0, r[0], r[1]);
}
std::array<double, 3> tg(double x, double y, double) {
  return {tg_derivative(0, 0, 0, x, y), tg_derivative(1, 0, 0, x, y), 0.0};
}
double tg_convection(int c, const double* r) {
  return tg_derivative(0, 0, 0, r[0], r[1]) * tg_derivative(c, 1, 0, r[0], r[1]) +
         tg_derivative(1, 0, 0, r[0], r[1]) * tg_derivative(c, 0, 1, r[0], r[1]);
}

/// The first three derivatives of component c along `axis` at r.
std::array<double, 3> derivatives(int c, int axis, const double* r) {
  return {tg_along(c, axis, 1, r), tg_along(c, axis, 2, r), tg_along(c, axis, 3, r)};
}
/// f(r + d e_axis) − f(r) to third order in d, from f's derivatives along the axis at r.
double taylor(double d, const std::array<double, 3>& f) { return d * (f[0] + d / 2.0 * (f[1] + d / 3.0 * f[2])); }

Grid tg_grid(int n, bool stretched) {
  auto axis = [&] {
    return stretched ? Axis::clustered(0.0, two_pi, n, 2.0, 3.5, 3.0, 0.8) : Axis::uniform(0.0, two_pi, n);
  };
  return Grid({axis(), axis(), Axis::uniform(0.0, 4.0 * two_pi / n, 4)}, 2, {true, true, true});
}

struct Accuracy {
  double error = 0.0;     // max |C − C_exact| over u and v
  double residual = 0.0;  // max |C − C_model|
  double model = 0.0;     // max |C_model − C_exact|, the predicted error
};

/// The model flux F = (a + δA)(q + δq) through the upper face along D of the control volume
/// of component c at array index I, of the point with index s = I[D] + shift along D; the
/// face's coordinate along D in *face_D.
template <class S>
double model_flux(const S& scheme, const HostMetrics& m, int c, int D, const int* I, int shift, double* face_D) {
  const int s = I[D] + shift;
  double r[3];  // the face centre
  for (int e = 0; e < 3; ++e) r[e] = e == c ? m.nodes[e](I[e]) : m.centres[e](I[e]);
  r[D] = D == c ? m.centres[D](s) : m.nodes[D](s + 1);
  *face_D = r[D];
  const double a = tg_along(D, 0, 0, r), q = tg_along(c, 0, 0, r);
  // δA: the two points averaged, their weights and offsets along the averaging axis.
  const int along = D == c ? D : c;
  double weight[2], offset[2];
  if (D == c) {
    weight[0] = weight[1] = 0.5;
    offset[0] = m.nodes[D](s) - r[D];
    offset[1] = m.nodes[D](s + 1) - r[D];
  } else {
    const double lo = m.widths[c](I[c] - 1), hi = m.widths[c](I[c]);
    weight[0] = lo / (lo + hi);
    weight[1] = hi / (lo + hi);
    offset[0] = m.centres[c](I[c] - 1) - r[c];
    offset[1] = m.centres[c](I[c]) - r[c];
  }
  const std::array<double, 3> da = derivatives(D, along, r), dq_dx = derivatives(c, D, r);
  double dA = 0.0;
  for (int k = 0; k < 2; ++k) dA += weight[k] * taylor(offset[k], da);
  // δq: the scheme's stencil (as the kernel fills it) and its coefficients.
  FaceStencil<double> st;
  const auto& xs = D == c ? m.nodes[D] : m.centres[D];
  for (int k = 0; k < 4; ++k) st.x[k] = xs(s - 1 + k);
  if (S::stencil_half_width < 2) st.x[0] = st.x[1], st.x[3] = st.x[2];
  st.xf = r[D];
  st.t = (st.xf - st.x[1]) / (st.x[2] - st.x[1]);
  st.a = a + dA;  // the discrete A's sign, but where A is within O(h⁴) of zero
  for (int e = 0; e < 3; ++e) st.position[e] = r[e];
  double dq = 0.0, sum = 0.0;
  for (int k = 0; k < 4; ++k) {
    for (int l = 0; l < 4; ++l) st.q[l] = l == k ? 1.0 : 0.0;
    const double coefficient = scheme.face_value(st);
    sum += coefficient;
    dq += coefficient * taylor(st.x[k] - st.xf, dq_dx);
  }
  EXPECT_NEAR(sum, 1.0, 1e-12) << "the face value does not reproduce constants";
  return (a + dA) * (q + dq);
}

template <class S>
Accuracy accuracy(int n, const S& scheme, bool stretched) {
  const Grid grid = tg_grid(n, stretched);
  const Velocity vel = sampled_field(grid, tg);
  const Terms t = convect(grid, vel, scheme);
  const HostMetrics m(grid);
  const HostField C[2] = {host(t.C[0]), host(t.C[1])};
  Accuracy acc;
  for_each_unique_point(grid, m, [&](int c, int i, int j, int k, double, const double* pos) {
    if (c == 2) return;  // w = 0 and nothing depends on z: C_w = 0 exactly
    const int I[3] = {i, j, k};
    double model = 0.0;
    for (int D = 0; D < 2; ++D) {  // along z, a = w = 0: no flux
      double upper = 0.0, lower = 0.0;
      const double Fu = model_flux(scheme, m, c, D, I, 0, &upper), Fl = model_flux(scheme, m, c, D, I, -1, &lower);
      model += (Fu - Fl) / (upper - lower);
    }
    const double exact = tg_convection(c, pos), got = C[c](i, j, k);
    acc.error = std::max(acc.error, std::abs(got - exact));
    acc.residual = std::max(acc.residual, std::abs(got - model));
    acc.model = std::max(acc.model, std::abs(model - exact));
  });
  return acc;
}

// The error on the stretched grid is the derived truncation error, for every scheme:
//  - the residual C − C_model converges at more than order 2.5 from 64 to 128 cells (the
//    model's remainder is fourth order, third at Zoned's switch; a wrong weight leaves a
//    second-order remainder: order 2);
//  - at 128 cells max|C − C_model| <= h_max² max|C_model − C_exact|, h_max the widest cell
//    (0.072 stretched, 0.049 uniform): the derivatives of every order being of the same size
//    for a unit wavenumber, the neglected d⁴/24 terms stand to the leading d²/2 ones as
//    d²/12, d the offsets: up to h/2 for the averages (h²/48) and 3h/2 in the four-point
//    stencils (3h²/16); h_max² covers both. For Upwind1, first order, the ratio is smaller
//    still. So |C − C_exact| <= (1 + h_max²) max|C_model − C_exact|.
// The uniform grid is checked the same way (there every weight is ½: this validates the model).
TYPED_TEST(ConvectionStretchedFamily, StretchedGridErrorIsItsTruncationError) {
  const TypeParam scheme = make_scheme<TypeParam>();
  for (const bool stretched : {false, true}) {
    const std::string tag = std::string(TypeParam::name) + (stretched ? "_stretched" : "_uniform");
    const Accuracy a64 = accuracy(64, scheme, stretched), a128 = accuracy(128, scheme, stretched);
    const double order = std::log2(a64.residual / a128.residual);
    const double h_max = tg_grid(128, stretched).axis(0).max_width();
    crosswind::test::report(tag + "_error_64", a64.error);
    crosswind::test::report(tag + "_error_128", a128.error);
    crosswind::test::report(tag + "_model_error_128", a128.model);
    crosswind::test::report(tag + "_model_residual_64", a64.residual);
    crosswind::test::report(tag + "_model_residual_128", a128.residual);
    crosswind::test::report(tag + "_residual_over_model_error_128", a128.residual / a128.model);
    crosswind::test::report(tag + "_residual_order_64_128", order);
    crosswind::test::report(tag + "_h_max_128", h_max);
    EXPECT_GT(order, 2.5) << tag;
    EXPECT_LE(a128.residual, h_max * h_max * a128.model) << tag;
  }
}

} // namespace
