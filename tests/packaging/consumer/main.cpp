// A downstream program: initialises Kokkos, samples the paper's crosswind band in a kernel
// and checks the result, and reports the crosswind version it was built against.
#include <crosswind/config.hpp>
#include <crosswind/core/kokkos_compat.hpp>
#include <crosswind/wind/crosswind_band.hpp>

#include <Kokkos_Core.hpp>

#include <cstdio>
#include <cstring>

int main(int argc, char* argv[]) {
  Kokkos::ScopeGuard guard(argc, argv); // the library never initialises Kokkos itself

  // The paper's band (50.3 m wide, 25.1 m/s) with ideal edges, starting at ground X = 0.
  crosswind::wind::CrosswindBandParams params;
  params.x_start = 0.0;
  params.rise_length = 0.0;
  const crosswind::wind::CrosswindBand band(params);

  // Sample it at X = 0.5, 1.5, ..., 99.5 m: the 50 points with X < 50.3 m see the peak.
  const int n = 100;
  double sum = 0.0;
  Kokkos::parallel_reduce(
      "crosswind::consumer::sample_band", Kokkos::RangePolicy<>(0, n),
      KOKKOS_LAMBDA(const int i, double& s) { s += band(i + 0.5); }, sum);
  const double expected = 50 * 25.1;
  if (crosswind::math::abs(sum - expected) > 1e-9 * expected) {
    std::printf("FAIL: sum of band samples %.17g, expected %.17g\n", sum, expected);
    return 1;
  }
  if (crosswind::math::hypot(3.0, 4.0) != 5.0) {
    std::printf("FAIL: crosswind::math::hypot(3, 4) != 5\n");
    return 1;
  }
#ifdef CROSSWIND_CONSUMER_EXPECTED_VERSION
  if (std::strcmp(CROSSWIND_VERSION_STRING, CROSSWIND_CONSUMER_EXPECTED_VERSION) != 0) {
    std::printf("FAIL: built against crosswind %s, expected %s\n", CROSSWIND_VERSION_STRING,
                CROSSWIND_CONSUMER_EXPECTED_VERSION);
    return 1;
  }
#endif
  std::printf("crosswind %s consumer OK (Kokkos %d, band sum %.3f)\n", CROSSWIND_VERSION_STRING,
              KOKKOS_VERSION, sum);
  return 0;
}
