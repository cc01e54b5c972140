// libFuzzer target: arbitrary bytes as an STL file, through the parser and then the surface
// checks (closed, oriented, non-degenerate) and the BVH, as read_stl does. Bad input must
// end in a crosswind::Error; a crash, a sanitizer report, another exception or a hang is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>
#include <vector>

#include <Kokkos_Core.hpp>

#include <crosswind/body/stl_reader.hpp>
#include <crosswind/body/triangle_surface.hpp>
#include <crosswind/core/error.hpp>

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // The surface lives in Views. Finalized at exit, after the last input's Views are gone.
  Kokkos::initialize();
  std::atexit([] { Kokkos::finalize(); });
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    const std::vector<crosswind::body::Triangle> triangles = crosswind::body::parse_stl_triangles(bytes, "fuzz.stl");
    const crosswind::body::TriangleSurface<Kokkos::HostSpace> surface(triangles, "fuzz.stl");
  } catch (const crosswind::Error&) {
  }
  return 0;
}
