// Circular cylinder in a uniform stream (quasi-2-D): drag at Re = 40, Strouhal number at Re = 100.
#include "ibm_flows.hpp"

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
