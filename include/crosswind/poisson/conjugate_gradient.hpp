#pragma once
/// \file conjugate_gradient.hpp
/// \brief The pressure Poisson solve: conjugate gradients preconditioned by one multigrid
/// V-cycle per iteration.
///
/// Solves L phi = f (poisson_operator.hpp) in the volume-weighted inner product
/// <a, b> = sum V a b, in which -L is symmetric positive (semi-)definite. The iteration,
/// from the caller's phi (warm start):
///
///   r = f' - L phi,  z = V r,  p = z
///   repeat:  q = L p,  alpha = <r, z> / <p, q>,  phi += alpha p,  r -= alpha q
///            stop when ||r|| <= tol ||f'||
///            z = V r,  beta = -alpha <z, q> / <r, z>_old,  p = z + beta p
///
/// beta is the Polak-Ribière form <z_new, r_new - r_old> / <z_old, r_old> (with
/// r_new - r_old = -alpha q), which keeps the iteration robust although the V-cycle, with a
/// trilinear prolongation and a volume-weighted restriction, is not exactly symmetric
/// (flexible CG, Notay 2000). The signs are those of CG on -L; they carry over unchanged.
///
/// Singular problems (no Dirichlet face): f' is f less its volume-weighted mean (the
/// compatible part of f), every z is made mean-free, and the solution's mean is set to 0
/// on return. Otherwise f' = f.
///
/// Scalar type. The fields, work vectors and multigrid levels are Scalar; the inner products
/// and norms accumulate in double. The attainable relative residual is bounded below by the
/// round-off of L itself: at best a few epsilon(Scalar), ~1e-6 in float and ~1e-15 in double
/// (`residual_floor`), and more where ||f'|| is small next to the terms of L phi (round-off
/// of order epsilon ||L|| ||phi||, e.g. a nearly divergence-free predictor on a fine grid:
/// measured ~1e-5 relative in float on 32² cells). So the iteration also stops (1) once the
/// relative residual is at or below `residual_floor`, and (2) once it stagnates near
/// round-off: below 1e3 x residual_floor and not halved over the last `stagnation_window`
/// iterations. `converged` still means relative_residual <= the requested tolerance; a
/// float solve asked for more than it can give returns converged = false after a few
/// iterations instead of running to max_iterations. (In double both rules only act below
/// ~2e-12, where a multigrid-preconditioned CG gains an order per iteration or so.)

#include <algorithm>
#include <cmath>
#include <limits>

#include <Kokkos_Core.hpp>

#include <crosswind/core/detail/cell_loop.hpp>
#include <crosswind/core/error.hpp>
#include <crosswind/grid/rectilinear_grid.hpp>
#include <crosswind/grid/staggered_fields.hpp>
#include <crosswind/poisson/multigrid.hpp>
#include <crosswind/poisson/poisson_operator.hpp>

namespace crosswind::poisson {

/// Outcome of an iterative solve.
struct SolveStatus {
  int iterations = 0;              ///< preconditioned CG iterations done
  double relative_residual = 0.0;  ///< ||f' - L phi|| / ||f'|| at return (0 when f' = 0)
  bool converged = false;          ///< relative_residual <= the tolerance
};

/// Parameters of the solve (no units).
struct SolverParams {
  double relative_tolerance = 1.0e-8;  ///< on the volume-weighted residual 2-norm (> 0)
  int max_iterations = 200;            ///< (>= 1)
  MultigridParams multigrid{};         ///< of the V-cycle preconditioner
};

/// \brief Multigrid-preconditioned conjugate gradients for L phi = f on one grid.
///
/// The constructor builds the multigrid hierarchy and allocates every work array; `solve`
/// allocates nothing. `solve` launches its kernels on the given execution space and
/// blocks on each reduction (two or three per iteration, one scalar each to the host).
template <class MemorySpace = Kokkos::DefaultExecutionSpace::memory_space, class Scalar = double>
class ConjugateGradient {
public:
  using memory_space = MemorySpace;
  using scalar_type = Scalar;
  using field_type = grid::Field<Scalar, MemorySpace>;

  /// The attainable relative residual of Scalar (file comment): 8 epsilon, 9.5e-7 in float,
  /// 1.8e-15 in double.
  static constexpr double residual_floor = 8.0 * static_cast<double>(std::numeric_limits<Scalar>::epsilon());
  /// Iterations over which a residual below 1e3 x residual_floor must halve to go on.
  static constexpr int stagnation_window = 5;
  using grid_type = grid::RectilinearGrid<MemorySpace>;

  ConjugateGradient(const grid_type& grid, const PoissonBoundary& boundary, const SolverParams& params = {})
      : params_(params),
        op_(grid, boundary),
        mg_(grid, boundary, params.multigrid),
        r_(grid::make_field<grid::Cell, Scalar>(grid, "poisson::cg_r")),
        z_(grid::make_field<grid::Cell, Scalar>(grid, "poisson::cg_z")),
        p_(grid::make_field<grid::Cell, Scalar>(grid, "poisson::cg_p")),
        q_(grid::make_field<grid::Cell, Scalar>(grid, "poisson::cg_q")) {
    CROSSWIND_REQUIRE(params.relative_tolerance > 0.0, "poisson: relative_tolerance must be positive, got {}",
                      params.relative_tolerance);
    CROSSWIND_REQUIRE(params.max_iterations >= 1, "poisson: max_iterations must be >= 1, got {}", params.max_iterations);
  }

  const PoissonOperator<MemorySpace, Scalar>& op() const { return op_; }
  const MultigridPreconditioner<MemorySpace, Scalar>& preconditioner() const { return mg_; }
  const SolverParams& params() const { return params_; }

  /// \brief Solves L phi = rhs; phi holds the initial guess on entry.
  /// \param rhs interior values are read (not modified)
  /// \param phi interior and periodic ghosts are written
  template <class Exec>
  SolveStatus solve(const Exec& exec, const field_type& rhs, const field_type& phi) const {
    const bool singular = op_.singular();
    const auto r = r_, z = z_, p = p_, q = q_;
    const auto st = op_.stencil();
    // r = f', ||f'||, then r = f' - L phi.
    Kokkos::deep_copy(exec, r, rhs);
    if (singular) op_.remove_mean(exec, r);
    const double f_norm = op_.norm(exec, r);
    SolveStatus status;
    if (!(f_norm > 0.0)) {
      Kokkos::deep_copy(exec, phi, Scalar(0));
      status.converged = true;
      return status;
    }
    op_.apply(exec, phi, q);
    axpy(exec, r, -1.0, q);
    double r_norm = op_.norm(exec, r);
    status.relative_residual = r_norm / f_norm;
    const double tol = params_.relative_tolerance;
    const double stop = std::max(tol, residual_floor);  // below the floor the residual is round-off
    if (status.relative_residual > stop) {
      precondition(exec, singular);
      Kokkos::deep_copy(exec, p, z);
      double rz = op_.dot(exec, r, z);
      double history[stagnation_window] = {};  // the last relative residuals, a ring
      while (status.iterations < params_.max_iterations) {
        op_.apply(exec, p, q);
        const double alpha = rz / op_.dot(exec, p, q);
        const double rr = update(exec, phi, p, r, q, alpha);
        ++status.iterations;
        r_norm = rr > 0.0 ? std::sqrt(rr) : 0.0;
        status.relative_residual = r_norm / f_norm;
        if (status.relative_residual <= stop) break;
        double& earlier = history[status.iterations % stagnation_window];
        if (status.iterations > stagnation_window && status.relative_residual < 1e3 * residual_floor &&
            status.relative_residual > 0.5 * earlier)
          break;  // stagnated at round-off
        earlier = status.relative_residual;
        precondition(exec, singular);
        double rz_new = 0.0, zq = 0.0;
        crosswind::detail::sum2_cells(
            "crosswind::poisson::ConjugateGradient::dots", exec, op_.interior_box(),
            KOKKOS_LAMBDA(const int i, const int j, const int k, double& a, double& b) {
              const Scalar v = st.volume(i, j, k);
              a += static_cast<double>(v * r(i, j, k) * z(i, j, k));
              b += static_cast<double>(v * z(i, j, k) * q(i, j, k));
            },
            rz_new, zq);
        const Scalar beta = static_cast<Scalar>(-alpha * zq / rz);
        rz = rz_new;
        crosswind::detail::for_each_cell(
            "crosswind::poisson::ConjugateGradient::direction", exec, op_.interior_box(),
            KOKKOS_LAMBDA(const int i, const int j, const int k) { p(i, j, k) = z(i, j, k) + beta * p(i, j, k); });
      }
    }
    if (singular) op_.remove_mean(exec, phi);
    op_.fill_ghosts(exec, phi);
    status.converged = status.relative_residual <= tol;
    return status;
  }
  SolveStatus solve(const field_type& rhs, const field_type& phi) const {
    return solve(Kokkos::DefaultExecutionSpace(), rhs, phi);
  }


  // The members below launch kernels; they are public only because CUDA's extended lambdas
  // may not sit in private member functions. Not part of the interface.
  template <class Exec>
  void precondition(const Exec& exec, bool singular) const {
    mg_.apply(exec, r_, z_);
    if (singular) op_.remove_mean(exec, z_);
  }

  template <class Exec>
  void axpy(const Exec& exec, const field_type& y, double a_in, const field_type& x) const {
    const Scalar a = static_cast<Scalar>(a_in);
    crosswind::detail::for_each_cell(
        "crosswind::poisson::ConjugateGradient::axpy", exec, op_.interior_box(),
        KOKKOS_LAMBDA(const int i, const int j, const int k) { y(i, j, k) += a * x(i, j, k); });
  }

  // phi += alpha p, r -= alpha q, and returns <r, r> of the updated r (one pass; blocks).
  template <class Exec>
  double update(const Exec& exec, const field_type& phi, const field_type& p, const field_type& r,
                const field_type& q, double alpha_in) const {
    const auto st = op_.stencil();
    const Scalar alpha = static_cast<Scalar>(alpha_in);
    return crosswind::detail::sum_cells(
        "crosswind::poisson::ConjugateGradient::update", exec, op_.interior_box(),
        KOKKOS_LAMBDA(const int i, const int j, const int k, double& acc) {
          phi(i, j, k) += alpha * p(i, j, k);
          const Scalar rn = r(i, j, k) - alpha * q(i, j, k);
          r(i, j, k) = rn;
          acc += static_cast<double>(st.volume(i, j, k) * rn * rn);
        });
  }

private:
  SolverParams params_;
  PoissonOperator<MemorySpace, Scalar> op_;
  MultigridPreconditioner<MemorySpace, Scalar> mg_;
  field_type r_, z_, p_, q_;
};

} // namespace crosswind::poisson
