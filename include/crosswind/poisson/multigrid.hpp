#pragma once
/// \file multigrid.hpp
/// \brief Geometric multigrid V-cycle for the Poisson operator on a rectilinear grid, used
/// as the preconditioner of the conjugate-gradient solve.
///
/// One V-cycle z = V r, from z = 0 on every level l (l = 0 the given grid):
///  1. pre-smoothing: `pre_sweeps` Gauss-Seidel sweeps on L_l z_l = b_l. The default
///     smoother (`Smoother::automatic`) chooses per level: zebra line Gauss-Seidel along the
///     axes whose coupling somewhere exceeds `line_coupling_ratio` (default 2.25) times
///     another axis's (below), red-black point Gauss-Seidel where no axis does.
///     `Smoother::line` is zebra line Gauss-Seidel along all three: along x, then y, then z,
///     the lines of one colour (the parity of their two other indices) are solved exactly by
///     the Thomas algorithm (its pivots factored once, when the preconditioner is built),
///     then those of the other colour; one sweep is all the line directions. Line solves
///     keep the smoother effective where stretching makes the cells locally anisotropic
///     (a point smoother only damps errors along the axis with the smallest cells).
///     `Smoother::point` is red-black point Gauss-Seidel on every level (a cell is red when
///     i + j + k is even);
///  2. residual r_l = b_l - L_l z_l, restricted by the volume-weighted average of the
///     children: b_{l+1,I} = sum_{f in I} V_f r_{l,f} / V_I (so sum V b is kept, and a
///     singular problem stays consistent on every level);
///  3. recursion to level l + 1, `cycle_index` times (1, the default: a V-cycle; 2: a
///     W-cycle, whose second visit solves for the correction left by the first, from its
///     residual); on the coarsest level `coarsest_sweeps` sweeps instead;
///  4. prolongation z_l += P z_{l+1}, P trilinear in the cell centres (tensor product of
///     1-D linear interpolation in the real, stretched coordinates; at a Neumann face the
///     coarse value is continued constant, at a Dirichlet face linearly to 0 on the face,
///     across a periodic face from the periodic ghost);
///  5. post-smoothing: `post_sweeps` sweeps in the reverse order (directions z, y, x and
///     colours swapped), the adjoint of the pre-smoother.
///
/// Coarse levels. An axis is halved (coarse nodes = every other fine node, so a stretched
/// axis coarsens into the same stretched axis) when its cell count is even and >= 4 (or 2,
/// while another axis still has 4 or more and two axes keep 2 or more: thin axes collapse
/// to one cell) and its
/// smallest cell width is at most `semicoarsening_ratio` (default 1.5) times the smallest
/// width among the axes that can still be halved (semi-coarsening). Rationale: a point
/// smoother damps the high frequencies only along the strongly coupled axes, those with the
/// smallest cells (the coupling goes as 1/h^2); halving exactly those axes makes the next
/// level more isotropic, until all axes are halved together. 1.5 rather than 2: fully
/// coarsening a level whose smallest widths differ by 1.7 keeps that anisotropy on every
/// coarser level (measured on a truck-like grid: 0.37 per V-cycle with 1.5, 0.65 with 2).
/// Coarse operators are rediscretised on the coarse grid with the same boundary conditions.
///
/// Why a W-cycle. On a clustered grid the coarse levels keep cells that are long along one
/// axis and short along the two others (far from the band along one axis, inside it along
/// the others; on the truck grid's fully coarsened levels up to 5 times, at the top wall
/// above the truck). There the error that is smooth along the two short axes and oscillates
/// along the long one is damped by none of the three line directions (each holds one of the
/// two strong couplings explicitly), and the next level cannot represent it once the long
/// axis is halved. Such a level's two-grid factor (exact coarse solve) grows with the number
/// of cells the region spans: on the truck grid 0.06, 0.20, 0.39, 0.44 for the levels of
/// 16x8x4, 32x16x8, 64x32x16, 128x64x32 cells, while the finest level's stays 0.04 (its
/// first coarsening halves only the short z cells). A V-cycle passes those levels' errors on:
/// 0.10, 0.20, 0.24 per cycle at 32^3, 64^3, 128^3 (geometric mean of cycles 3-10). Two
/// visits of each coarse level square their error: 0.03, 0.04, 0.05, and 4-5 PCG iterations
/// instead of 6-7, at about 1.5 times the time of a V-cycle per cycle (the semi-coarsened
/// levels are large): about 9 % more per solve at 128^3. A uniform cube: 0.05 per V-cycle,
/// 0.04 per W-cycle. The V-cycle stays the default until the truck case is measured with
/// both: on small quasi-2-D boxes the W-cycle's extra launches on tiny levels doubled the
/// time of a 32^2 cavity run on this CPU (7.9 s -> 15.3 s).

#include <algorithm>
#include <array>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Kokkos_Core.hpp>

#include <crosswind/core/detail/cell_loop.hpp>
#include <crosswind/core/error.hpp>
#include <crosswind/grid/axis.hpp>
#include <crosswind/grid/halo_exchange.hpp>
#include <crosswind/grid/rectilinear_grid.hpp>
#include <crosswind/poisson/poisson_operator.hpp>

namespace crosswind::poisson {

/// Smoother of the V-cycle.
enum class Smoother {
  point,      ///< red-black point Gauss-Seidel
  line,       ///< zebra line Gauss-Seidel along x, then y, then z (one sweep = all three)
  automatic,  ///< per level: lines along the strongly coupled axes, point where there are none
};

/// Line directions of the automatic smoother on a level. The coupling of a cell along axis
/// d is the larger of its two face coefficients along d (the larger, so that a boundary
/// face's zero does not count as weak coupling); on a rectilinear grid the extreme ratio of
/// two axes' couplings over all cells is (max over the axis d) / (min over the axis e), as
/// the indices are independent. Axis d gets line solves when that ratio exceeds `ratio`
/// for one of the two other axes e: somewhere the cells are so much shorter along d that
/// a point smoother would leave the error smooth across d and rough along d undamped.
/// An axis without coupling (one cell between two walls) is no reference. Rationale for
/// 2.25 (the default): it is the square of the semicoarsening ratio 1.5, the widths ratio
/// at which the coarsening starts treating two axes as different (the coupling goes as 1/h²).
/// max_coupling[d], min_coupling[d]: over the cells of the axis (no units; any common scale).
inline std::array<bool, 3> line_axes(const std::array<double, 3>& max_coupling, const std::array<double, 3>& min_coupling,
                                     double ratio) {
  std::array<bool, 3> line{};
  for (int d = 0; d < 3; ++d)
    for (int e = 0; e < 3; ++e)
      if (e != d && min_coupling[e] > 0.0 && max_coupling[d] > ratio * min_coupling[e]) line[d] = true;
  return line;
}

/// Parameters of the V-cycle (no units).
struct MultigridParams {
  Smoother smoother = Smoother::automatic;  ///< lines where the cells are anisotropic, point elsewhere
  double line_coupling_ratio = 2.25;        ///< automatic: lines along d where d's coupling > this x another's (>= 1)
  int pre_sweeps = 2;                 ///< smoothing sweeps before restriction (>= 0)
  int post_sweeps = 2;                ///< sweeps after prolongation (>= 0)
  int coarsest_sweeps = 0;            ///< sweeps on the coarsest level; 0: 2 n_max^2 within [20, 2000]
  int max_levels = 30;                ///< levels, the given grid included (>= 1)
  double semicoarsening_ratio = 1.5;  ///< halve an axis whose smallest cell <= this x the smallest (>= 1)
  int cycle_index = 1;                ///< coarse-level cycles per visit of a level (1: V-cycle, 2: W-cycle; >= 1)
};

/// \brief The V-cycle of the module comment as a linear operator z = V r.
///
/// Built once from the grid (all levels and work arrays are allocated in the
/// constructor); `apply` launches kernels on the given execution space and blocks only on
/// a singular coarsest level (a mean reduction there).
/// \tparam Scalar the value type of every level's fields, stencil coefficients and
///         prolongation weights (the smoothers compute in it); the level grids' metrics stay
///         double, the coefficients being computed from them in double and then rounded.
template <class MemorySpace = Kokkos::DefaultExecutionSpace::memory_space, class Scalar = double>
class MultigridPreconditioner {
public:
  using memory_space = MemorySpace;
  using scalar_type = Scalar;
  using field_type = grid::Field<Scalar, MemorySpace>;
  using grid_type = grid::RectilinearGrid<MemorySpace>;
  using operator_type = PoissonOperator<MemorySpace, Scalar>;
  using stencil_type = typename operator_type::stencil_type;

  MultigridPreconditioner(const grid_type& grid, const PoissonBoundary& boundary, const MultigridParams& params = {})
      : params_(params) {
    CROSSWIND_REQUIRE(params.pre_sweeps >= 0 && params.post_sweeps >= 0 && params.coarsest_sweeps >= 0,
                      "multigrid: sweep counts must be >= 0 (pre {}, post {}, coarsest {})", params.pre_sweeps,
                      params.post_sweeps, params.coarsest_sweeps);
    CROSSWIND_REQUIRE(params.cycle_index >= 1, "multigrid: cycle_index must be >= 1, got {}", params.cycle_index);
    CROSSWIND_REQUIRE(params.max_levels >= 1, "multigrid: max_levels must be >= 1, got {}", params.max_levels);
    CROSSWIND_REQUIRE(params.semicoarsening_ratio >= 1.0, "multigrid: semicoarsening_ratio must be >= 1, got {}",
                      params.semicoarsening_ratio);
    CROSSWIND_REQUIRE(params.line_coupling_ratio >= 1.0, "multigrid: line_coupling_ratio must be >= 1, got {}",
                      params.line_coupling_ratio);
    levels_.push_back(std::make_unique<Level>(grid, boundary, 0, false));
    while (static_cast<int>(levels_.size()) < params.max_levels) {
      Level& fine = *levels_.back();
      std::array<bool, 3> halve{};
      if (!choose_axes(fine.grid, halve)) break;
      std::array<grid::Axis, 3> axes{fine.grid.axis(0), fine.grid.axis(1), fine.grid.axis(2)};
      for (int d = 0; d < 3; ++d)
        if (halve[d]) {
          std::vector<double> nodes;
          const auto& fn = fine.grid.axis(d).nodes();
          for (std::size_t i = 0; i < fn.size(); i += 2) nodes.push_back(fn[i]);
          axes[d] = grid::Axis::from_nodes(std::move(nodes));
        }
      const grid_type coarse(axes, 1, {grid.periodic(0), grid.periodic(1), grid.periodic(2)});
      levels_.push_back(std::make_unique<Level>(coarse, boundary, static_cast<int>(levels_.size()), params.cycle_index > 1));
      build_transfer(fine, *levels_.back(), halve, boundary);
    }
    if (levels_.size() == 1) levels_[0]->b = grid::make_field<grid::Cell, Scalar>(grid, "poisson::mg_b_0");
    for (auto& level : levels_) {
      level->line = choose_line_axes(level->op);
      for (int d = 0; d < 3; ++d)
        if (level->line[d]) factor_lines(*level, d);
    }
    int n_max = 1;
    for (int d = 0; d < 3; ++d) n_max = std::max(n_max, levels_.back()->grid.cells(d));
    coarsest_sweeps_ = params.coarsest_sweeps > 0 ? params.coarsest_sweeps : std::clamp(2 * n_max * n_max, 20, 2000);
  }

  /// Number of levels, the given grid included.
  int levels() const { return static_cast<int>(levels_.size()); }
  /// Cell counts of level l.
  std::array<int, 3> level_cells(int l) const {
    const auto& g = levels_[static_cast<std::size_t>(l)]->grid;
    return {g.cells(0), g.cells(1), g.cells(2)};
  }
  /// The operator of level l (l = 0: the given grid's).
  const operator_type& level_operator(int l) const { return levels_[static_cast<std::size_t>(l)]->op; }
  int coarsest_sweeps() const { return coarsest_sweeps_; }
  /// The axes along which level l's smoother solves lines (none: red-black point Gauss-Seidel).
  std::array<bool, 3> level_line_axes(int l) const { return levels_[static_cast<std::size_t>(l)]->line; }

  /// z = V r: one V-cycle from z = 0 (z's interior and periodic ghosts are written).
  template <class Exec>
  void apply(const Exec& exec, const field_type& r, const field_type& z) const {
    cycle(exec, 0, r, z);
  }
  void apply(const field_type& r, const field_type& z) const { apply(Kokkos::DefaultExecutionSpace(), r, z); }

  /// `sweeps` Gauss-Seidel sweeps on L x = b of level l (x: warm start); `reverse` runs
  /// the colours and line directions in the reverse order (the adjoint sweep).
  template <class Exec>
  void smooth(const Exec& exec, int l, const field_type& b, const field_type& x, int sweeps, bool reverse) const {
    const Level& lv = *levels_[static_cast<std::size_t>(l)];
    if (sweeps > 0 && lv.grid.cell_count() <= serial_cells) {
      // A tiny level (the coarsest, with its many sweeps): all sweeps in one kernel of one
      // work item, the same updates in the same order; otherwise each half-sweep and its
      // halo exchange would be two kernel launches on a handful of cells.
      serial_smooth(exec, lv, b, x, sweeps, reverse);
      return;
    }
    for (int s = 0; s < sweeps; ++s) {
      if (!lv.line[0] && !lv.line[1] && !lv.line[2]) {
        if constexpr (crosswind::detail::is_host_exec_v<Exec>) {
          point_sweep_one_pass(exec, lv, b, x, reverse ? 1 : 0);
        } else {
          half_sweep(exec, lv, b, x, reverse ? 1 : 0);
          half_sweep(exec, lv, b, x, reverse ? 0 : 1);
        }
      } else {
        for (int a = 0; a < 3; ++a) {
          const int d = reverse ? 2 - a : a;
          if (!lv.line[d]) continue;
          line_sweep(exec, lv, b, x, d, reverse ? 1 : 0);
          line_sweep(exec, lv, b, x, d, reverse ? 0 : 1);
        }
      }
    }
  }

  // The level type and the members that launch kernels on it are public only because nvcc
  // (CUDA) generates a host stub for every kernel outside the class, which must be able to
  // name the types of the kernel's arguments and captures, and because CUDA's extended
  // lambdas may not sit in private member functions. Not part of the interface.
  using index_view = Kokkos::View<int*, MemorySpace>;
  using weight_view = Kokkos::View<Scalar*, MemorySpace>;

  struct Level {
    grid_type grid;
    operator_type op;
    field_type x, b, r;  // x, b not allocated on level 0 (the caller's z, r stand in)
    // The Thomas algorithm's reciprocal pivots 1/m of the lines along each line axis
    // (factor_lines): the level's matrix is fixed, so its elimination is done once, not
    // at every sweep; allocated for the line axes only.
    field_type inv_pivot[3];
    field_type e, s;     // a coarse level's repeated visits: the correction and its right-hand side
    // Transfer to the next coarser level, along each axis (sized by this level's cells):
    // prolongation reads coarse cells own[s], nb[s] with weights w_own[s], w_nb[s].
    index_view own[3], nb[3];
    weight_view w_own[3], w_nb[3];
    bool halved[3]{};
    std::array<bool, 3> line{};  // the smoother's line directions on this level

    Level(const grid_type& g, const PoissonBoundary& boundary, int index, bool repeat)
        : grid(g),
          op(g, boundary),
          // Level 0 solves for the caller's z with the caller's r: it needs no x, b of its own
          // (b is added in the constructor when level 0 is also the coarsest).
          x(index == 0 ? field_type() : grid::make_field<grid::Cell, Scalar>(g, "poisson::mg_x_" + std::to_string(index))),
          b(index == 0 ? field_type() : grid::make_field<grid::Cell, Scalar>(g, "poisson::mg_b_" + std::to_string(index))),
          r(grid::make_field<grid::Cell, Scalar>(g, "poisson::mg_r_" + std::to_string(index))),
          // Only a coarse level is visited repeatedly (allocated while cycle_index > 1).
          e(index == 0 || !repeat ? field_type() : grid::make_field<grid::Cell, Scalar>(g, "poisson::mg_e_" + std::to_string(index))),
          s(index == 0 || !repeat ? field_type() : grid::make_field<grid::Cell, Scalar>(g, "poisson::mg_s_" + std::to_string(index))) {}
  };

  std::array<bool, 3> choose_line_axes(const operator_type& op) const {
    if (params_.smoother == Smoother::point) return {false, false, false};
    if (params_.smoother == Smoother::line) return {true, true, true};
    // Couplings are >= 0: the maxima start from 0, the minima from infinity.
    std::array<double, 3> max_c{}, min_c{};
    min_c.fill(std::numeric_limits<double>::infinity());
    const auto& st = op.stencil();
    for (int d = 0; d < 3; ++d) {
      const auto lo = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), st.lo[d]);
      const auto hi = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), st.hi[d]);
      for (int s = st.g; s < st.g + st.n[d]; ++s) {
        const double c = std::max(static_cast<double>(lo(s)), static_cast<double>(hi(s)));
        max_c[d] = std::max(max_c[d], c);
        min_c[d] = std::min(min_c[d], c);
      }
    }
    return line_axes(max_c, min_c, params_.line_coupling_ratio);
  }

  bool choose_axes(const grid_type& g, std::array<bool, 3>& halve) const {
    double h[3], h_min = 0.0;
    bool any = false;
    const int n_max = std::max({g.cells(0), g.cells(1), g.cells(2)});
    for (int d = 0; d < 3; ++d) {
      const grid::Axis& a = g.axis(d);
      h[d] = a.width(0);
      for (int i = 1; i < a.cells(); ++i) h[d] = std::min(h[d], a.width(i));
      // 2 -> 1 cell only while another axis has 4 or more: a thin axis (one periodic layer
      // of a 2-D case) is collapsed with the others instead of staying fine, strongly
      // coupled and lagged by the smoother on every coarser level.
      const bool can = a.cells() % 2 == 0 && (a.cells() >= 4 || (a.cells() == 2 && n_max >= 4));
      halve[d] = can;
      if (can) h_min = any ? std::min(h_min, h[d]) : h[d];
      any = any || can;
    }
    if (!any) return false;
    for (int d = 0; d < 3; ++d) halve[d] = halve[d] && h[d] <= params_.semicoarsening_ratio * h_min;
    // Keep two axes of 2 or more cells: a line whose cross axes all have one cell is
    // coupled along itself alone, and with Neumann or periodic ends its tridiagonal
    // system is singular (the line smoother would divide by zero).
    int wide = 0;
    for (int d = 0; d < 3; ++d) wide += (halve[d] ? g.cells(d) / 2 : g.cells(d)) >= 2 ? 1 : 0;
    if (wide < 2)
      for (int d = 0; d < 3; ++d)
        if (halve[d] && g.cells(d) == 2) halve[d] = false;
    return halve[0] || halve[1] || halve[2];
  }

  static void build_transfer(Level& fine, const Level& coarse, const std::array<bool, 3>& halve,
                             const PoissonBoundary& boundary) {
    const int gf = fine.grid.ghosts(), gc = coarse.grid.ghosts();
    static const char* names[3] = {"x", "y", "z"};
    for (int d = 0; d < 3; ++d) {
      fine.halved[d] = halve[d];
      const grid::Axis& fa = fine.grid.axis(d);
      const grid::Axis& ca = coarse.grid.axis(d);
      const int nf = fa.cells(), nc = ca.cells();
      const std::string axis = names[d];
      index_view own("crosswind::poisson::mg_own_" + axis, nf + 2 * gf), nb("crosswind::poisson::mg_nb_" + axis, nf + 2 * gf);
      weight_view w_own("crosswind::poisson::mg_w_own_" + axis, nf + 2 * gf),
          w_nb("crosswind::poisson::mg_w_nb_" + axis, nf + 2 * gf);
      auto ho = Kokkos::create_mirror_view(own), hn = Kokkos::create_mirror_view(nb);
      auto hwo = Kokkos::create_mirror_view(w_own), hwn = Kokkos::create_mirror_view(w_nb);
      for (int s = 0; s < nf + 2 * gf; ++s) {
        ho(s) = hn(s) = gc;
        hwo(s) = hwn(s) = Scalar(0);
      }
      for (int i = 0; i < nf; ++i) {
        const int s = i + gf;
        if (!halve[d]) {
          ho(s) = hn(s) = i + gc;
          hwo(s) = Scalar(1);
          continue;
        }
        const int I = i / 2;
        const double xf = fa.centre(i), xC = ca.centre(I);
        const int J = xf < xC ? I - 1 : I + 1;  // the coarse neighbour on xf's side
        ho(s) = hn(s) = I + gc;
        if (J >= 0 && J < nc) {
          const double xJ = ca.centre(J);
          hn(s) = J + gc;
          const double wn = (xf - xC) / (xJ - xC);
          hwn(s) = static_cast<Scalar>(wn);
          hwo(s) = static_cast<Scalar>(1.0 - wn);
        } else {
          const BoundaryKind kind = J < 0 ? boundary.lo[d] : boundary.hi[d];
          if (kind == BoundaryKind::periodic) {
            const double xJ = J < 0 ? ca.centre(nc - 1) - ca.length() : ca.centre(0) + ca.length();
            hn(s) = J + gc;  // a periodic ghost of the coarse field
            const double wn = (xf - xC) / (xJ - xC);
            hwn(s) = static_cast<Scalar>(wn);
            hwo(s) = static_cast<Scalar>(1.0 - wn);
          } else if (kind == BoundaryKind::dirichlet) {
            const double xw = J < 0 ? ca.lo() : ca.hi();
            hwo(s) = static_cast<Scalar>((xf - xw) / (xC - xw));
          } else {
            hwo(s) = Scalar(1);
          }
        }
      }
      Kokkos::deep_copy(own, ho);
      Kokkos::deep_copy(nb, hn);
      Kokkos::deep_copy(w_own, hwo);
      Kokkos::deep_copy(w_nb, hwn);
      fine.own[d] = own;
      fine.nb[d] = nb;
      fine.w_own[d] = w_own;
      fine.w_nb[d] = w_nb;
    }
  }

  template <class Exec>
  static void half_sweep(const Exec& exec, const Level& lv, const field_type& b, const field_type& x, int colour) {
    lv.op.fill_ghosts(exec, x);
    const auto st = lv.op.stencil();
    // The colour's cells have i + j + k - 3g of the colour's parity.
    crosswind::detail::for_each_colour_cell(
        "crosswind::poisson::Multigrid::gauss_seidel", exec, lv.op.interior_box(), (colour + st.g) & 1,
        KOKKOS_LAMBDA(const int i, const int j, const int k) {
          x(i, j, k) = st.point_update(x, b, i, j, k);
        });
  }

  // The periodic wrap of level lv's field x, to be applied point by point (or line by
  // line) inside a kernel: what fill_ghosts does, for kernels that refresh ghosts between
  // their own updates.
  static typename grid::LocalHalo<MemorySpace>::template Wrap<field_type> local_wrap(const Level& lv,
                                                                                    const field_type& x) {
    typename grid::LocalHalo<MemorySpace>::template Wrap<field_type> halo;
    halo.f = x;
    halo.g = lv.op.ghosts();
    for (int d = 0; d < 3; ++d) {
      halo.n[d] = lv.op.cells(d);
      halo.e[d] = static_cast<int>(x.extent(d));
      halo.periodic[d] = lv.op.periodic(d) ? 1 : 0;
    }
    return halo;
  }

  // One red-black sweep (colour `first`, then the other) in one pass over memory, on the
  // host: the half-sweeps above read and write all of x and b twice. The interior planes
  // are split into one slab per thread; a thread updates, plane by plane, the first colour
  // of plane k and then the second colour of plane k - 1, whose neighbours on both sides
  // then hold their new first-colour values. The second colour of a slab's two end planes
  // needs the neighbouring slabs' (and, across a periodic z, the far end's) first colour:
  // it follows in a second, short launch after the halo exchange. Between the two colours
  // of a plane its periodic x and y ghosts are refreshed (LocalHalo's wrap, a plane at a
  // time; a decomposed domain would exchange there). Each cell is thus updated from the
  // same values as by the two half-sweeps, and the result is the same to the bit.
  template <class Exec>
  static void point_sweep_one_pass(const Exec& exec, const Level& lv, const field_type& b, const field_type& x,
                                   int first) {
    lv.op.fill_ghosts(exec, x);
    const auto halo = local_wrap(lv, x);
    const bool wrap_plane = lv.op.periodic(0) || lv.op.periodic(1);
    const auto st = lv.op.stencil();
    const int g = st.g, n2 = st.n[2];
    const int slabs = std::max(1, std::min(static_cast<int>(exec.concurrency()), n2));
    // The parities of half_sweep: colour c's cells have i + j + k + (c + g) even.
    const int p_first = (first + g) & 1, p_second = (1 - first + g) & 1;
    ColourPlane plane{st, b, x};
    Kokkos::parallel_for(
        "crosswind::poisson::Multigrid::gauss_seidel_one_pass", Kokkos::RangePolicy<Exec>(exec, 0, slabs),
        crosswind::detail::on_local_copy(KOKKOS_LAMBDA(const int slab) {
          const int ka = slab_begin(slab, slabs, g, n2), kb = slab_begin(slab + 1, slabs, g, n2);
          for (int k = ka; k < kb; ++k) {
            plane(k, p_first);
            if (wrap_plane)
              for (int j = 0; j < halo.e[1]; ++j) halo(j + k * halo.e[1]);
            if (k - 1 > ka && k - 1 < kb - 1) plane(k - 1, p_second);
          }
        }));
    lv.op.fill_ghosts(exec, x);
    Kokkos::parallel_for(
        "crosswind::poisson::Multigrid::gauss_seidel_one_pass_ends", Kokkos::RangePolicy<Exec>(exec, 0, slabs),
        crosswind::detail::on_local_copy(KOKKOS_LAMBDA(const int slab) {
          const int ka = slab_begin(slab, slabs, g, n2), kb = slab_begin(slab + 1, slabs, g, n2);
          plane(ka, p_second);
          if (kb - 1 > ka) plane(kb - 1, p_second);
        }));
  }

  // The first plane of slab s of the n planes from g (s = slabs: one past the last).
  KOKKOS_INLINE_FUNCTION static int slab_begin(int s, int slabs, int g, int n) { return g + n * s / slabs; }

  // The cells of one colour (parity as in half_sweep) of interior plane k, line by line.
  struct ColourPlane {
    stencil_type st;
    field_type b, x;
    KOKKOS_INLINE_FUNCTION void operator()(const int k, const int parity) const {
      const ColourPlane l = *this;  // View pointers hoisted out of the line loop (cell_loop.hpp)
      const int g = l.st.g, i1 = g + l.st.n[0];
      for (int j = g; j < g + l.st.n[1]; ++j) {
        const int a = g + ((g + j + k + parity) & 1);
        CROSSWIND_SIMD
        for (int i = a; i < i1; i += 2) l.x(i, j, k) = l.st.point_update(l.x, l.b, i, j, k);
      }
    }
  };

  // Zebra line Gauss-Seidel along axis d: the lines whose two other interior indices have
  // the sum parity `colour` are solved exactly (Thomas algorithm) with their neighbours
  // held; across a periodic end of the line the ghost's current value is held too.
  template <class Exec>
  static void line_sweep(const Exec& exec, const Level& lv, const field_type& b, const field_type& x, int d,
                         int colour) {
    lv.op.fill_ghosts(exec, x);
    if constexpr (crosswind::detail::is_host_exec_v<Exec>) {
      // On the host, the lines along y and z are solved a plane at a time, all the lines
      // of the colour in it together: the inner loop runs along x over every other line
      // (vectorised, neighbouring cache lines) instead of one line down a stride of a plane.
      if (d == 0) return line_sweep_planes_x(exec, lv, b, x, colour);
      if (d == 1) return line_sweep_planes<1>(exec, lv, b, x, colour);
      if (d == 2) return line_sweep_planes<2>(exec, lv, b, x, colour);
    }
    line_sweep_lines(exec, lv, b, x, d, colour);
  }

  // The pivots of the lines along d, once per level: for each line the forward
  // elimination's m_s = diag_s - sub_s cp_{s-1}, cp_s = sup_s / m_s, of which 1/m_s is
  // kept (cp_s = sup_s (1/m_s) is formed again where needed, the same product).
  static void factor_lines(Level& lv, int d) {
    const auto st = lv.op.stencil();
    const field_type inv = grid::make_field<grid::Cell, Scalar>(lv.grid, "poisson::mg_inv_pivot_" + std::to_string(d));
    lv.inv_pivot[d] = inv;
    const int e1 = d == 0 ? 1 : 0, e2 = d == 2 ? 1 : 2;  // the two other axes
    using Exec = typename MemorySpace::execution_space;
    Kokkos::parallel_for(
        "crosswind::poisson::Multigrid::factor_lines",
        Kokkos::MDRangePolicy<Exec, Kokkos::Rank<2, Kokkos::Iterate::Left, Kokkos::Iterate::Left>>({0, 0},
                                                                                                {st.n[e1], st.n[e2]}),
        KOKKOS_LAMBDA(const int p1, const int p2) {
          const int g = st.g, n = st.n[d];
          int c[3];
          c[e1] = p1 + g;
          c[e2] = p2 + g;
          const Scalar* lo = st.lo[d].data();
          const Scalar* hi = st.hi[d].data();
          Scalar cp_prev = Scalar(0);
          for (int s = g; s < g + n; ++s) {
            c[d] = s;
            const Scalar sub = s > g ? -lo[s] : Scalar(0), sup = s < g + n - 1 ? -hi[s] : Scalar(0);
            const Scalar m = st.diagonal(c[0], c[1], c[2]) - sub * cp_prev;
            const Scalar r = Scalar(1) / m;
            cp_prev = sup * r;
            inv(c[0], c[1], c[2]) = r;
          }
        });
    Kokkos::fence();
  }

  // Line (p1, 2 h2 + parity) of the colour along d: the Thomas algorithm with the level's
  // pivots, dp as work.
  KOKKOS_INLINE_FUNCTION static void solve_line(const stencil_type& st, const field_type& b,
                                                const field_type& x, const field_type& inv, const field_type& dp, int d,
                                                int colour, int p1, int h2) {
    const int g = st.g, n = st.n[d];
    const int e1 = d == 0 ? 1 : 0, e2 = d == 2 ? 1 : 2;  // the two other axes
      const int p2 = 2 * h2 + ((p1 + colour) & 1);
      if (p2 >= st.n[e2]) return;
      int c[3];
      c[e1] = p1 + g;
      c[e2] = p2 + g;
      const Scalar* lo = st.lo[d].data();
      const Scalar* hi = st.hi[d].data();
      // Forward elimination: dp = (rhs - sub dp_prev) / m.
      Scalar dp_prev = Scalar(0);
      for (int s = g; s < g + n; ++s) {
        c[d] = s;
        const int i = c[0], j = c[1], k = c[2];
        Scalar rhs = st.off_diagonal(x, i, j, k) - st.off_diagonal_along(x, i, j, k, d) - b(i, j, k);
        const Scalar sub = s > g ? -lo[s] : Scalar(0);
        if (s == g && lo[s] != Scalar(0)) rhs += lo[s] * (d == 0 ? x(i - 1, j, k) : (d == 1 ? x(i, j - 1, k) : x(i, j, k - 1)));
        if (s == g + n - 1 && hi[s] != Scalar(0))
          rhs += hi[s] * (d == 0 ? x(i + 1, j, k) : (d == 1 ? x(i, j + 1, k) : x(i, j, k + 1)));
        dp_prev = (rhs - sub * dp_prev) * inv(i, j, k);
        dp(i, j, k) = dp_prev;
      }
      // Back substitution, cp = sup / m.
      Scalar next = Scalar(0);
      for (int s = g + n - 1; s >= g; --s) {
        c[d] = s;
        const int i = c[0], j = c[1], k = c[2];
        const Scalar sup = s < g + n - 1 ? -hi[s] : Scalar(0);
        next = dp(i, j, k) - (sup * inv(i, j, k)) * next;
        x(i, j, k) = next;
      }
  }

  // Levels with at most this many cells are smoothed in one kernel (serial_smooth).
  static constexpr long serial_cells = 512;

  template <class Exec>
  void serial_smooth(const Exec& exec, const Level& lv, const field_type& b, const field_type& x, int sweeps,
                     bool reverse) const {
    const auto halo = local_wrap(lv, x);
    const auto st = lv.op.stencil();
    const auto inv0 = lv.inv_pivot[0], inv1 = lv.inv_pivot[1], inv2 = lv.inv_pivot[2], dp = lv.r;
    // A plain array, not lv.line itself: std::array's operator[] is no device function
    // unless nvcc is given --expt-relaxed-constexpr.
    const bool line[3] = {lv.line[0], lv.line[1], lv.line[2]};
    const bool point = !line[0] && !line[1] && !line[2];
    Kokkos::parallel_for(
        "crosswind::poisson::Multigrid::serial_smooth", Kokkos::RangePolicy<Exec>(exec, 0, 1), KOKKOS_LAMBDA(const int) {
          auto fill = [&]() {
            for (int k = 0; k < halo.e[2]; ++k)
              for (int j = 0; j < halo.e[1]; ++j)
                for (int i = 0; i < halo.e[0]; ++i) halo(i, j, k);
          };
          const int g = st.g;
          for (int sw = 0; sw < sweeps; ++sw) {
            if (point) {
              for (int h = 0; h < 2; ++h) {
                const int colour = reverse ? 1 - h : h;
                fill();
                for (int k = g; k < g + st.n[2]; ++k)
                  for (int j = g; j < g + st.n[1]; ++j)
                    for (int ih = 0; ih < (st.n[0] + 1) / 2; ++ih) {
                      const int i = g + 2 * ih + ((j + k + colour) & 1);
                      if (i >= g + st.n[0]) continue;
                      x(i, j, k) = st.point_update(x, b, i, j, k);
                    }
              }
            } else {
              for (int a = 0; a < 3; ++a) {
                const int d = reverse ? 2 - a : a;
                if (!line[d]) continue;
                const int e1 = d == 0 ? 1 : 0, e2 = d == 2 ? 1 : 2;
                for (int h = 0; h < 2; ++h) {
                  const int colour = reverse ? 1 - h : h;
                  fill();
                  for (int h2 = 0; h2 < (st.n[e2] + 1) / 2; ++h2)
                    for (int p1 = 0; p1 < st.n[e1]; ++p1)
                      solve_line(st, b, x, d == 0 ? inv0 : (d == 1 ? inv1 : inv2), dp, d, colour, p1, h2);
                }
              }
            }
          }
        });
  }

  // One work item per line (the device path, and the x lines on the host).
  template <class Exec>
  static void line_sweep_lines(const Exec& exec, const Level& lv, const field_type& b, const field_type& x, int d,
                               int colour) {
    const auto st = lv.op.stencil();
    const auto inv = lv.inv_pivot[d], dp = lv.r;
    const int e1 = d == 0 ? 1 : 0, e2 = d == 2 ? 1 : 2;  // the two other axes
    const int m1 = st.n[e1], m2 = (st.n[e2] + 1) / 2;
    auto body = KOKKOS_LAMBDA(const int p1, const int h2) { solve_line(st, b, x, inv, dp, d, colour, p1, h2); };
    if constexpr (crosswind::detail::is_host_exec_v<Exec>) {
      Kokkos::parallel_for("crosswind::poisson::Multigrid::line_gauss_seidel", Kokkos::RangePolicy<Exec>(exec, 0, m1 * m2),
                           KOKKOS_LAMBDA(const int line) { body(line % m1, line / m1); });
    } else {
      // p1 fastest: for lines along y and z it is i, so neighbouring threads read neighbouring cells.
      Kokkos::parallel_for(
          "crosswind::poisson::Multigrid::line_gauss_seidel",
          Kokkos::MDRangePolicy<Exec, Kokkos::Rank<2, Kokkos::Iterate::Left, Kokkos::Iterate::Left>>(exec, {0, 0},
                                                                                                     {m1, m2}),
          body);
    }
  }

  // Host: the lines along x of one colour, a z plane per work item. The Thomas recurrence
  // is sequential along a line (a multiply-add's latency per cell); the inner loop runs
  // across the plane's lines of the colour (every other y), independent recurrences that
  // the core overlaps. The same arithmetic as the line kernel, up to the order of the
  // additions of the right-hand side.
  template <class Exec>
  static void line_sweep_planes_x(const Exec& exec, const Level& lv, const field_type& b, const field_type& x,
                                  int colour) {
    const auto st = lv.op.stencil();
    const auto inv = lv.inv_pivot[0], dp = lv.r;
    const int g = st.g, n = st.n[0], ny = st.n[1];
    Kokkos::parallel_for(
        "crosswind::poisson::Multigrid::line_gauss_seidel_planes_x", Kokkos::RangePolicy<Exec>(exec, 0, st.n[2]),
        crosswind::detail::on_local_copy(KOKKOS_LAMBDA(const int pk) {
          const int k = pk + g;
          // Lines (j, k) of the colour: (j - g) + pk has the colour's parity.
          const int j0 = g + ((pk + colour) & 1);
          const Scalar* lo = st.lo[0].data();
          const Scalar* hi = st.hi[0].data();
          const Scalar* ly = st.lo[1].data();
          const Scalar* hy = st.hi[1].data();
          const Scalar lz = st.lo[2](k), hz = st.hi[2](k);
          for (int s = g; s < g + n; ++s) {
            const Scalar sub = s > g ? -lo[s] : Scalar(0);
            const Scalar lo_end = s == g ? lo[s] : Scalar(0), hi_end = s == g + n - 1 ? hi[s] : Scalar(0);
            for (int j = j0; j < g + ny; j += 2) {
              Scalar rhs = (ly[j] != Scalar(0) ? ly[j] * x(s, j - 1, k) : Scalar(0)) + (hy[j] != Scalar(0) ? hy[j] * x(s, j + 1, k) : Scalar(0)) +
                           (lz != Scalar(0) ? lz * x(s, j, k - 1) : Scalar(0)) + (hz != Scalar(0) ? hz * x(s, j, k + 1) : Scalar(0)) - b(s, j, k);
              rhs += lo_end != Scalar(0) ? lo_end * x(s - 1, j, k) : Scalar(0);
              rhs += hi_end != Scalar(0) ? hi_end * x(s + 1, j, k) : Scalar(0);
              const Scalar dp_prev = s > g ? dp(s - 1, j, k) : Scalar(0);
              dp(s, j, k) = (rhs - sub * dp_prev) * inv(s, j, k);
            }
          }
          for (int j = j0; j < g + ny; j += 2) {
            Scalar next = Scalar(0);
            for (int s = g + n - 1; s >= g; --s) {
              const Scalar sup = s < g + n - 1 ? -hi[s] : Scalar(0);
              next = dp(s, j, k) - (sup * inv(s, j, k)) * next;
              x(s, j, k) = next;
            }
          }
        }));
  }

  // Host: the lines along D (1: y, 2: z) of one colour, a plane (fixed index along the
  // third axis E) per work item, vectorised along x. The same arithmetic as the line
  // kernel, up to the order of the additions of the right-hand side.
  template <int D, class Exec>
  static void line_sweep_planes(const Exec& exec, const Level& lv, const field_type& b, const field_type& x,
                                int colour) {
    constexpr int E = D == 1 ? 2 : 1;
    const auto st = lv.op.stencil();
    const auto inv = lv.inv_pivot[D], dp = lv.r;
    const int g = st.g, n = st.n[D], nx = st.n[0];
    Kokkos::parallel_for(
        "crosswind::poisson::Multigrid::line_gauss_seidel_planes", Kokkos::RangePolicy<Exec>(exec, 0, st.n[E]),
        crosswind::detail::on_local_copy(KOKKOS_LAMBDA(const int pe) {
          const int e = pe + g;
          // Lines (i, e) of the colour: (i - g) + pe has the colour's parity.
          const int i0 = g + ((pe + colour) & 1);
          const Scalar* lo = st.lo[D].data();
          const Scalar* hi = st.hi[D].data();
          const Scalar* lx = st.lo[0].data();
          const Scalar* hx = st.hi[0].data();
          const Scalar le = st.lo[E](e), he = st.hi[E](e);
          auto at = [&](const field_type& f, int i, int s, int t) -> Scalar& {
            // s along D, t along E
            return D == 1 ? f(i, s, t) : f(i, t, s);
          };
          for (int s = g; s < g + n; ++s) {
            const Scalar sub = s > g ? -lo[s] : Scalar(0);
            const Scalar lo_end = s == g ? lo[s] : Scalar(0), hi_end = s == g + n - 1 ? hi[s] : Scalar(0);
            CROSSWIND_SIMD
            for (int i = i0; i < g + nx; i += 2) {
              const Scalar xm = at(x, i - 1, s, e), xp = at(x, i + 1, s, e);
              const Scalar em = at(x, i, s, e - 1), ep = at(x, i, s, e + 1);
              const Scalar dm = at(x, i, s - 1, e), dpl = at(x, i, s + 1, e);
              Scalar rhs = (lx[i] != Scalar(0) ? lx[i] * xm : Scalar(0)) + (hx[i] != Scalar(0) ? hx[i] * xp : Scalar(0)) +
                           (le != Scalar(0) ? le * em : Scalar(0)) + (he != Scalar(0) ? he * ep : Scalar(0)) - at(b, i, s, e);
              rhs += lo_end != Scalar(0) ? lo_end * dm : Scalar(0);
              rhs += hi_end != Scalar(0) ? hi_end * dpl : Scalar(0);
              const Scalar dp_prev = s > g ? at(dp, i, s - 1, e) : Scalar(0);
              at(dp, i, s, e) = (rhs - sub * dp_prev) * at(inv, i, s, e);
            }
          }
          for (int s = g + n - 1; s >= g; --s) {
            const Scalar sup = s < g + n - 1 ? -hi[s] : Scalar(0);
            CROSSWIND_SIMD
            for (int i = i0; i < g + nx; i += 2) {
              const Scalar next = s < g + n - 1 ? at(x, i, s + 1, e) : Scalar(0);
              at(x, i, s, e) = at(dp, i, s, e) - (sup * at(inv, i, s, e)) * next;
            }
          }
        }));
  }

  template <class Exec>
  void cycle(const Exec& exec, int l, const field_type& b, const field_type& x) const {
    const Level& lv = *levels_[static_cast<std::size_t>(l)];
    Kokkos::deep_copy(exec, x, Scalar(0));
    if (l + 1 == levels()) {
      if (lv.op.singular()) {
        // Round-off leaves a tiny mean in b; the sweeps would turn it into a drift of x.
        if (b.data() != lv.b.data()) Kokkos::deep_copy(exec, lv.b, b);  // level 0 alone: keep the caller's r
        lv.op.remove_mean(exec, lv.b);
        smooth(exec, l, lv.b, x, coarsest_sweeps_, false);
      } else {
        smooth(exec, l, b, x, coarsest_sweeps_, false);
      }
      return;
    }
    const Level& cv = *levels_[static_cast<std::size_t>(l + 1)];
    smooth(exec, l, b, x, params_.pre_sweeps, false);
    lv.op.residual(exec, b, x, lv.r);
    restrict_residual(exec, lv, cv);
    cycle(exec, l + 1, cv.b, cv.x);
    // W-cycle: the coarse level again on its own residual (not above the coarsest, which its
    // sweeps solve already).
    if (l + 2 < levels())
      for (int visit = 1; visit < params_.cycle_index; ++visit) {
        cv.op.residual(exec, cv.b, cv.x, cv.s);
        cycle(exec, l + 1, cv.s, cv.e);
        const auto xc = cv.x, ec = cv.e;
        crosswind::detail::for_each_cell(
            "crosswind::poisson::Multigrid::add_correction", exec, cv.op.interior_box(),
            KOKKOS_LAMBDA(const int i, const int j, const int k) { xc(i, j, k) += ec(i, j, k); });
      }
    prolong_add(exec, lv, cv, x);
    smooth(exec, l, b, x, params_.post_sweeps, true);
  }

  // b_c(I) = sum_{children f} V_f r_f / V_I.
  template <class Exec>
  static void restrict_residual(const Exec& exec, const Level& fine, const Level& coarse) {
    if (fine.halved[0])
      restrict_residual<2>(exec, fine, coarse);
    else
      restrict_residual<1>(exec, fine, coarse);
  }

  // HX: children along x (2: halved). No loop over the children inside the kernel, so the
  // loop over I vectorises: along y and z the second child is the first again, weighted 0,
  // when the axis is not halved (0 x a finite value adds nothing).
  template <int HX, class Exec>
  static void restrict_residual(const Exec& exec, const Level& fine, const Level& coarse) {
    const auto sf = fine.op.stencil();
    const auto sc = coarse.op.stencil();
    const auto r = fine.r;
    const auto b = coarse.b;
    const int gf = sf.g, gc = sc.g;
    const int hy = fine.halved[1] ? 2 : 1, hz = fine.halved[2] ? 2 : 1;
    const Scalar wy = fine.halved[1] ? Scalar(1) : Scalar(0), wz = fine.halved[2] ? Scalar(1) : Scalar(0);
    crosswind::detail::for_each_cell(
        "crosswind::poisson::Multigrid::restrict", exec, coarse.op.interior_box(),
        KOKKOS_LAMBDA(const int I, const int J, const int K) {
          const int i0 = (I - gc) * HX + gf, j0 = (J - gc) * hy + gf, k0 = (K - gc) * hz + gf;
          const int j1 = j0 + hy - 1, k1 = k0 + hz - 1;
          auto row = [&](int j, int k) {  // the children along x of (j, k), volume-weighted
            Scalar v = sf.volume(i0, j, k) * r(i0, j, k);
            if constexpr (HX == 2) v += sf.volume(i0 + 1, j, k) * r(i0 + 1, j, k);
            return v;
          };
          const Scalar s = (row(j0, k0) + wy * row(j1, k0)) + wz * (row(j0, k1) + wy * row(j1, k1));
          b(I, J, K) = s / sc.volume(I, J, K);
        });
  }

  // x_f += P x_c, the tensor product of the per-axis 1-D interpolations.
  template <class Exec>
  static void prolong_add(const Exec& exec, const Level& fine, const Level& coarse, const field_type& x) {
    coarse.op.fill_ghosts(exec, coarse.x);
    const auto xc = coarse.x;
    const auto ox = fine.own[0], oy = fine.own[1], oz = fine.own[2];
    const auto nx = fine.nb[0], ny = fine.nb[1], nz = fine.nb[2];
    const auto wox = fine.w_own[0], woy = fine.w_own[1], woz = fine.w_own[2];
    const auto wnx = fine.w_nb[0], wny = fine.w_nb[1], wnz = fine.w_nb[2];
    if (!fine.halved[0]) {
      crosswind::detail::for_each_cell(
          "crosswind::poisson::Multigrid::prolong", exec, fine.op.interior_box(),
          KOKKOS_LAMBDA(const int i, const int j, const int k) {
            const int ia = ox(i), ib = nx(i), ja = oy(j), jb = ny(j), ka = oz(k), kb = nz(k);
            const Scalar ua = wox(i), ub = wnx(i), va = woy(j), vb = wny(j), ta = woz(k), tb = wnz(k);
            const Scalar lo = va * (ua * xc(ia, ja, ka) + ub * xc(ib, ja, ka)) + vb * (ua * xc(ia, jb, ka) + ub * xc(ib, jb, ka));
            const Scalar hi = va * (ua * xc(ia, ja, kb) + ub * xc(ib, ja, kb)) + vb * (ua * xc(ia, jb, kb) + ub * xc(ib, jb, kb));
            x(i, j, k) += ta * lo + tb * hi;
          });
      return;
    }
    // x halved: one work item per coarse cell along x and its two children 2I, 2I + 1, whose
    // neighbours along x are the coarse cells I - 1 and I + 1 (the ghosts across a periodic
    // end); so the coarse values are read contiguously instead of through the index arrays
    // (gathers). A neighbour of weight zero (a non-periodic end) is selected away unread.
    const int gf = fine.op.ghosts(), gc = coarse.op.ghosts();
    const auto box = fine.op.interior_box();
    crosswind::detail::for_each_cell(
        "crosswind::poisson::Multigrid::prolong", exec,
        crosswind::detail::CellBox{{0, box.lo[1], box.lo[2]}, {(box.hi[0] - box.lo[0]) / 2, box.hi[1], box.hi[2]}},
        KOKKOS_LAMBDA(const int ih, const int j, const int k) {
          const int I = ih + gc, i = 2 * ih + gf;
          const int ja = oy(j), jb = ny(j), ka = oz(k), kb = nz(k);
          const Scalar va = woy(j), vb = wny(j), ta = woz(k), tb = wnz(k);
          const Scalar aa = va * ta, ab = va * tb, ba = vb * ta, bb = vb * tb;
          auto column = [&](int c) {
            return aa * xc(c, ja, ka) + ab * xc(c, ja, kb) + ba * xc(c, jb, ka) + bb * xc(c, jb, kb);
          };
          const Scalar own = column(I), below = column(I - 1), above = column(I + 1);
          const Scalar w_below = wnx(i), w_above = wnx(i + 1), zero(0);
          x(i, j, k) += wox(i) * own + (w_below != zero ? w_below * below : zero);
          x(i + 1, j, k) += wox(i + 1) * own + (w_above != zero ? w_above * above : zero);
        });
  }

private:
  MultigridParams params_;
  int coarsest_sweeps_ = 20;
  std::vector<std::unique_ptr<Level>> levels_;
};

} // namespace crosswind::poisson
