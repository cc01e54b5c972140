#pragma once
/// \file cell_loop.hpp
/// \brief Launch helpers for loops over a box of (i, j, k) cells of LayoutLeft fields.
///
/// On a host execution space (its memory space is HostSpace: Serial, OpenMP, Threads) the
/// box is launched as a RangePolicy over the (j, k) lines, flattened, and each work item
/// runs the whole i-line in an inner loop marked for vectorisation (`omp simd` where OpenMP
/// is on, GCC's `ivdep` otherwise). That gives contiguous, vectorisable inner loops and a
/// cheap static schedule; Kokkos 3.4's MDRangePolicy on OpenMP tiles the box, evaluates the
/// functor through a per-point tile iteration and does not vectorise. On a device the box
/// is a full MDRangePolicy<Rank<3>> with i the fastest index (Iterate::Left), so a warp
/// runs along i (coalesced for LayoutLeft).
///
/// The functor is called as f(i, j, k) (f(i, j, k, acc...) for reductions) with the array
/// indices themselves (the bounds are array indices, ghosts included where asked for).
/// Functors must not carry dependencies between the i of one line (they run as SIMD lanes).
/// Not part of the public interface.

#include <array>
#include <type_traits>

#include <Kokkos_Core.hpp>

#if defined(_OPENMP) && !defined(__CUDA_ARCH__) && !defined(__HIP_DEVICE_COMPILE__)
#define CROSSWIND_PRAGMA(x) _Pragma(#x)
#define CROSSWIND_SIMD _Pragma("omp simd")
#define CROSSWIND_SIMD_SUM(a) CROSSWIND_PRAGMA(omp simd reduction(+ : a))
#define CROSSWIND_SIMD_SUM2(a, b) CROSSWIND_PRAGMA(omp simd reduction(+ : a, b))
#define CROSSWIND_SIMD_MAX(a) CROSSWIND_PRAGMA(omp simd reduction(max : a))
#elif defined(__GNUC__) && !defined(__clang__) && !defined(__CUDA_ARCH__) && !defined(__HIP_DEVICE_COMPILE__)
#define CROSSWIND_SIMD _Pragma("GCC ivdep")
#define CROSSWIND_SIMD_SUM(a) _Pragma("GCC ivdep")
#define CROSSWIND_SIMD_SUM2(a, b) _Pragma("GCC ivdep")
#define CROSSWIND_SIMD_MAX(a)
#else
#define CROSSWIND_SIMD
#define CROSSWIND_SIMD_SUM(a)
#define CROSSWIND_SIMD_SUM2(a, b)
#define CROSSWIND_SIMD_MAX(a)
#endif

namespace crosswind::detail {

/// True for execution spaces that run on the host (their memory is HostSpace).
template <class Exec>
inline constexpr bool is_host_exec_v = std::is_same_v<typename Exec::memory_space, Kokkos::HostSpace>;

/// The box [lo, hi) of array indices, per axis.
struct CellBox {
  std::array<int, 3> lo{0, 0, 0};
  std::array<int, 3> hi{0, 0, 0};
  bool empty() const { return hi[0] <= lo[0] || hi[1] <= lo[1] || hi[2] <= lo[2]; }
};

/// f(args...) called on a copy of f on the stack. GCC keeps the View data pointers of a
/// functor reached through `this` in memory and reloads them at every iteration of an
/// inner loop (the loop's own stores might change them), which turns a vectorised loop into
/// gathers and scatters; a local copy, whose address nothing else holds, has them hoisted
/// (measured at 128^3 with AVX-512: a volume-weighted dot product 6x faster). The line
/// loops below copy their functor per line for the same reason.
template <class F>
struct OnLocalCopy {
  F f;
  template <class... Args>
  KOKKOS_INLINE_FUNCTION void operator()(const Args... args) const {
    const F local = f;
    local(args...);
  }
};
template <class F>
OnLocalCopy<F> on_local_copy(const F& f) {
  return OnLocalCopy<F>{f};
}

template <class F>
struct LineLoop {
  F f;
  int i0, i1, j0, nj, k0;
  KOKKOS_INLINE_FUNCTION void operator()(const int line) const {
    const int j = j0 + line % nj, k = k0 + line / nj;
    const int a = i0, b = i1;
    const F fl = f;
    CROSSWIND_SIMD
    for (int i = a; i < b; ++i) fl(i, j, k);
  }
};

// The cells of one colour of a line: every other i, from the first whose i + j + k +
// parity is even. A loop of stride 2 with no branch in it, which vectorises (a bounds test
// per cell in the functor, as a box over half-indices needs, does not).
template <class F>
struct ColourLineLoop {
  F f;
  int i0, i1, j0, nj, k0, parity;
  KOKKOS_INLINE_FUNCTION void operator()(const int line) const {
    const int j = j0 + line % nj, k = k0 + line / nj;
    const int a = i0 + ((i0 + j + k + parity) & 1), b = i1;
    const F fl = f;
    CROSSWIND_SIMD
    for (int i = a; i < b; i += 2) fl(i, j, k);
  }
};

// Device: one work item per pair of cells along i, the colour's cell of the pair.
template <class F>
struct ColourCell {
  F f;
  int i0, i1, parity;
  KOKKOS_INLINE_FUNCTION void operator()(const int ih, const int j, const int k) const {
    const int i = i0 + 2 * ih + ((i0 + j + k + parity) & 1);
    if (i < i1) f(i, j, k);
  }
};

template <class F>
struct LineSum {
  F f;
  int i0, i1, j0, nj, k0;
  KOKKOS_INLINE_FUNCTION void operator()(const int line, double& acc) const {
    const int j = j0 + line % nj, k = k0 + line / nj;
    const int a = i0, b = i1;
    double s = 0.0;
    const F fl = f;
    CROSSWIND_SIMD_SUM(s)
    for (int i = a; i < b; ++i) fl(i, j, k, s);
    acc += s;
  }
};

template <class F>
struct LineSum2 {
  F f;
  int i0, i1, j0, nj, k0;
  KOKKOS_INLINE_FUNCTION void operator()(const int line, double& acc0, double& acc1) const {
    const int j = j0 + line % nj, k = k0 + line / nj;
    const int a = i0, b = i1;
    double s0 = 0.0, s1 = 0.0;
    const F fl = f;
    CROSSWIND_SIMD_SUM2(s0, s1)
    for (int i = a; i < b; ++i) fl(i, j, k, s0, s1);
    acc0 += s0;
    acc1 += s1;
  }
};

template <class F>
struct LineMax {
  F f;
  int i0, i1, j0, nj, k0;
  KOKKOS_INLINE_FUNCTION void operator()(const int line, double& acc) const {
    const int j = j0 + line % nj, k = k0 + line / nj;
    const int a = i0, b = i1;
    double m = acc;
    const F fl = f;
    CROSSWIND_SIMD_MAX(m)
    for (int i = a; i < b; ++i) fl(i, j, k, m);
    if (m > acc) acc = m;
  }
};

// The three staggered components of one (j, k) line, one after the other: the lines of
// u, v and w a stencil reads around (j, k) are then still in cache for the next component.
template <class F0, class F1, class F2>
struct StaggeredLineLoop {
  F0 f0;
  F1 f1;
  F2 f2;
  int n0, n1, n2;
  KOKKOS_INLINE_FUNCTION void operator()(const int line) const {
    const int j = line % (n1 + 1), k = line / (n1 + 1);
    const int nu = n0 + 1, nv = n0;
    if (j < n1 && k < n2) {
      const F0 l0 = f0;
      CROSSWIND_SIMD
      for (int i = 0; i < nu; ++i) l0(i, j, k);
    }
    if (k < n2) {
      const F1 l1 = f1;
      CROSSWIND_SIMD
      for (int i = 0; i < nv; ++i) l1(i, j, k);
    }
    if (j < n1) {
      const F2 l2 = f2;
      CROSSWIND_SIMD
      for (int i = 0; i < nv; ++i) l2(i, j, k);
    }
  }
};

template <class Exec>
Kokkos::MDRangePolicy<Exec, Kokkos::Rank<3, Kokkos::Iterate::Left, Kokkos::Iterate::Left>> device_box(
    const Exec& exec, const CellBox& box) {
  return Kokkos::MDRangePolicy<Exec, Kokkos::Rank<3, Kokkos::Iterate::Left, Kokkos::Iterate::Left>>(
      exec, {box.lo[0], box.lo[1], box.lo[2]}, {box.hi[0], box.hi[1], box.hi[2]});
}

/// f(i, j, k) for every (i, j, k) of `box`; launches on `exec`, does not fence.
template <class Exec, class F>
void for_each_cell(const char* label, const Exec& exec, const CellBox& box, const F& f) {
  if (box.empty()) return;
  if constexpr (is_host_exec_v<Exec>) {
    const int nj = box.hi[1] - box.lo[1], nk = box.hi[2] - box.lo[2];
    Kokkos::parallel_for(label, Kokkos::RangePolicy<Exec>(exec, 0, nj * nk),
                         LineLoop<F>{f, box.lo[0], box.hi[0], box.lo[1], nj, box.lo[2]});
  } else {
    Kokkos::parallel_for(label, device_box(exec, box), f);
  }
}

/// The three components of a staggered field set in one launch: f0(i, j, k) for the points
/// of FaceX, [0, n0 + 1) × [0, n1) × [0, n2), f1 for FaceY, [0, n0) × [0, n1 + 1) × [0, n2),
/// f2 for FaceZ, [0, n0) × [0, n1) × [0, n2 + 1), with n the cell counts and the indices
/// counted from the first interior point (the functors add the ghost offset). A kernel
/// that reads u, v and w around each point of each component (the convective and viscous
/// terms) then streams them from memory once rather than three times. On a device, three
/// launches (each coalesced along i). Launches on `exec`, does not fence.
template <class Exec, class F0, class F1, class F2>
void for_each_face_point(const char* label, const Exec& exec, const std::array<int, 3>& n, const F0& f0,
                         const F1& f1, const F2& f2) {
  if (n[0] <= 0 || n[1] <= 0 || n[2] <= 0) return;
  if constexpr (is_host_exec_v<Exec>) {
    Kokkos::parallel_for(label, Kokkos::RangePolicy<Exec>(exec, 0, (n[1] + 1) * (n[2] + 1)),
                         StaggeredLineLoop<F0, F1, F2>{f0, f1, f2, n[0], n[1], n[2]});
  } else {
    for_each_cell(label, exec, CellBox{{0, 0, 0}, {n[0] + 1, n[1], n[2]}}, f0);
    for_each_cell(label, exec, CellBox{{0, 0, 0}, {n[0], n[1] + 1, n[2]}}, f1);
    for_each_cell(label, exec, CellBox{{0, 0, 0}, {n[0], n[1], n[2] + 1}}, f2);
  }
}

/// f(i, j, k) for the cells of `box` with i + j + k + parity even (one colour of a red-black
/// ordering; parity 0 or 1); launches on `exec`, does not fence.
template <class Exec, class F>
void for_each_colour_cell(const char* label, const Exec& exec, const CellBox& box, int parity, const F& f) {
  if (box.empty()) return;
  const int nj = box.hi[1] - box.lo[1], nk = box.hi[2] - box.lo[2];
  if constexpr (is_host_exec_v<Exec>) {
    Kokkos::parallel_for(label, Kokkos::RangePolicy<Exec>(exec, 0, nj * nk),
                         ColourLineLoop<F>{f, box.lo[0], box.hi[0], box.lo[1], nj, box.lo[2], parity & 1});
  } else {
    const CellBox half{{0, box.lo[1], box.lo[2]}, {(box.hi[0] - box.lo[0] + 1) / 2, box.hi[1], box.hi[2]}};
    Kokkos::parallel_for(label, device_box(exec, half), ColourCell<F>{f, box.lo[0], box.hi[0], parity & 1});
  }
}

/// Σ f(i, j, k, acc) over `box` (f adds its term to acc); blocks (returns a host value).
template <class Exec, class F>
double sum_cells(const char* label, const Exec& exec, const CellBox& box, const F& f) {
  double s = 0.0;
  if (box.empty()) return s;
  if constexpr (is_host_exec_v<Exec>) {
    const int nj = box.hi[1] - box.lo[1], nk = box.hi[2] - box.lo[2];
    Kokkos::parallel_reduce(label, Kokkos::RangePolicy<Exec>(exec, 0, nj * nk),
                            LineSum<F>{f, box.lo[0], box.hi[0], box.lo[1], nj, box.lo[2]}, Kokkos::Sum<double>(s));
  } else {
    Kokkos::parallel_reduce(label, device_box(exec, box), f, Kokkos::Sum<double>(s));
  }
  return s;
}

/// The two sums Σ f(i, j, k, a, b) over `box` in one pass; blocks.
template <class Exec, class F>
void sum2_cells(const char* label, const Exec& exec, const CellBox& box, const F& f, double& a, double& b) {
  a = b = 0.0;
  if (box.empty()) return;
  if constexpr (is_host_exec_v<Exec>) {
    const int nj = box.hi[1] - box.lo[1], nk = box.hi[2] - box.lo[2];
    Kokkos::parallel_reduce(label, Kokkos::RangePolicy<Exec>(exec, 0, nj * nk),
                            LineSum2<F>{f, box.lo[0], box.hi[0], box.lo[1], nj, box.lo[2]}, Kokkos::Sum<double>(a),
                            Kokkos::Sum<double>(b));
  } else {
    Kokkos::parallel_reduce(label, device_box(exec, box), f, Kokkos::Sum<double>(a), Kokkos::Sum<double>(b));
  }
}

/// max(0, max f(i, j, k, acc)) over `box` (f raises acc to its value); blocks.
template <class Exec, class F>
double max_cells(const char* label, const Exec& exec, const CellBox& box, const F& f) {
  double m = 0.0;
  if (box.empty()) return m;
  if constexpr (is_host_exec_v<Exec>) {
    const int nj = box.hi[1] - box.lo[1], nk = box.hi[2] - box.lo[2];
    Kokkos::parallel_reduce(label, Kokkos::RangePolicy<Exec>(exec, 0, nj * nk),
                            LineMax<F>{f, box.lo[0], box.hi[0], box.lo[1], nj, box.lo[2]}, Kokkos::Max<double>(m));
  } else {
    Kokkos::parallel_reduce(label, device_box(exec, box), f, Kokkos::Max<double>(m));
  }
  return m > 0.0 ? m : 0.0;
}

} // namespace crosswind::detail
