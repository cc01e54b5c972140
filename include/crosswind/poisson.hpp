#pragma once
/// \file poisson.hpp
/// \brief The pressure Poisson room: the cell-centred operator and its boundary conditions,
/// the geometric multigrid V-cycle, the preconditioned conjugate-gradient solve, and the
/// divergence and gradient correction of the projection.

#include <crosswind/poisson/conjugate_gradient.hpp>
#include <crosswind/poisson/multigrid.hpp>
#include <crosswind/poisson/poisson_operator.hpp>
#include <crosswind/poisson/projection.hpp>
