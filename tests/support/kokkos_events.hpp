#pragma once
// What Kokkos does while a KokkosEvents lives, recorded through the Kokkos Tools callbacks
// (the same names and signatures in Kokkos 3.4 and 4.x): allocations, deep copies and
// kernel launches. On a host build the solver's Views live in host memory, so a host copy
// that a GPU build would make cannot be told from a device-to-device one by its memory
// space; it can be told by its kind: a copy into or out of a host scalar, a fill, or a copy
// between two Views. One recorder at a time (the callbacks are global).

#include <cstdint>
#include <string>
#include <vector>

#include <Kokkos_Core.hpp>

namespace crosswind::test {

class KokkosEvents {
public:
  struct Copy {
    std::string dst, src;  // View labels; Kokkos names a scalar side "Scalar" or "(none)"
    std::uint64_t bytes;
  };
  struct Recorded {
    std::vector<std::string> allocations;  // labels of the Views allocated
    std::vector<Copy> copies;
    long launches = 0;  // parallel_for, parallel_reduce and parallel_scan, fills included
  };

  KokkosEvents() {
    record() = {};
    namespace kt = Kokkos::Tools::Experimental;
    kt::set_allocate_data_callback(on_allocate);
    kt::set_begin_deep_copy_callback(on_deep_copy);
    kt::set_begin_parallel_for_callback(on_launch);
    kt::set_begin_parallel_reduce_callback(on_launch);
    kt::set_begin_parallel_scan_callback(on_launch);
  }
  ~KokkosEvents() {
    namespace kt = Kokkos::Tools::Experimental;
    kt::set_allocate_data_callback(nullptr);
    kt::set_begin_deep_copy_callback(nullptr);
    kt::set_begin_parallel_for_callback(nullptr);
    kt::set_begin_parallel_reduce_callback(nullptr);
    kt::set_begin_parallel_scan_callback(nullptr);
  }
  KokkosEvents(const KokkosEvents&) = delete;
  KokkosEvents& operator=(const KokkosEvents&) = delete;

  const Recorded& recorded() const { return record(); }

  /// A side of a copy that is a host scalar (a reduced value, or a fill's value).
  static bool is_scalar(const std::string& label) { return label == "Scalar" || label == "(none)"; }

private:
  static Recorded& record() {
    static Recorded r;
    return r;
  }
  static void on_allocate(Kokkos_Profiling_SpaceHandle, const char* label, const void*, std::uint64_t) {
    record().allocations.emplace_back(label);
  }
  static void on_deep_copy(Kokkos_Profiling_SpaceHandle, const char* dst, const void*, Kokkos_Profiling_SpaceHandle,
                           const char* src, const void*, std::uint64_t bytes) {
    record().copies.push_back({dst, src, bytes});
  }
  static void on_launch(const char*, std::uint32_t, std::uint64_t* id) {
    *id = static_cast<std::uint64_t>(record().launches++);
  }
};

} // namespace crosswind::test
