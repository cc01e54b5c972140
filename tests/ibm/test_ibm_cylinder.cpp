// Circular cylinder in a uniform stream (quasi-2-D): drag at Re = 40, Strouhal number at Re = 100.
#include "ibm_flows.hpp"

#include <algorithm>

#include <crosswind/body/cylinder.hpp>

namespace {
using namespace crosswind::test::ibm_flows;

TEST(IbmCylinder, DragAtRe40) {
  const auto t0 = std::chrono::steady_clock::now();
  StreamSetup s;
  s.reynolds = 40;
  s.cells_per_diameter = 20;
  s.t_end = 30;
  const crosswind::body::Cylinder cyl({0, 0, 0}, {0, 0, 1}, 0.5, 10.0);
  const auto h = run_stream(cyl, s, 0.6, 0.6, 1.5);
  const double lz = 2.0;
  for (double t = 5; t <= s.t_end; t += 5)
    std::printf("t %.0f Cd %.4f\n", t, 2.0 * mean(h, t - 1, t, &LoadSample::fx) / lz);
  const double cd = 2.0 * mean(h, s.t_end - 5, s.t_end, &LoadSample::fx) / lz;
  std::printf("[ibm] cylinder Re 40: Cd %.4f (%.1f s)\n", cd, seconds_since(t0));
  crosswind::test::report("ibm_cylinder_re40_cd", cd);
  EXPECT_NEAR(cd, 1.52, 0.05 * 1.52);
}
} // namespace

namespace {
// Period of the lift from its upward zero crossings over [t0, t1]: the mean spacing of
// the crossings (linearly interpolated between samples); the count through `crossings`.
double lift_period(const std::vector<LoadSample>& h, double t0, double t1, int& crossings) {
  std::vector<double> up;
  for (std::size_t i = 1; i < h.size(); ++i)
    if (h[i].t >= t0 && h[i].t <= t1 && h[i - 1].fy < 0.0 && h[i].fy >= 0.0)
      up.push_back(h[i - 1].t + (h[i].t - h[i - 1].t) * (-h[i - 1].fy) / (h[i].fy - h[i - 1].fy));
  crossings = static_cast<int>(up.size());
  return up.size() >= 2 ? (up.back() - up.front()) / (up.size() - 1) : 0.0;
}

TEST(IbmCylinder, StrouhalAtRe100) {
  const auto t0 = std::chrono::steady_clock::now();
  StreamSetup s;
  s.reynolds = 100;
  s.cells_per_diameter = 16;
  s.t_end = 75;
  s.kick = 0.5;
  const crosswind::body::Cylinder cyl({0, 0, 0}, {0, 0, 1}, 0.5, 10.0);
  const auto h = run_stream(cyl, s, 0.6, 0.6, 1.5);
  int n = 0;
  const double period = lift_period(h, 40, s.t_end, n);
  const double st = period > 0.0 ? 1.0 / period : 0.0;
  double cl_max = 0.0;
  for (const auto& x : h)
    if (x.t > 40) cl_max = std::max(cl_max, std::abs(x.fy));
  std::printf("[ibm] cylinder Re 100: St %.4f from %d crossings, Cl amplitude %.3f, Cd %.4f (%.1f s)\n", st, n,
              cl_max, mean(h, 40, s.t_end, &LoadSample::fx), seconds_since(t0));
  crosswind::test::report("ibm_cylinder_re100_strouhal", st);
  ASSERT_GE(n, 5) << "the wake did not shed steadily";
  EXPECT_NEAR(st, 0.165, 0.03 * 0.165);
}
} // namespace
