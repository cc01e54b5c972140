#pragma once
/// \file grid.hpp
/// \brief The grid room: axes, the rectilinear grid, the staggered field set, halo exchange.

#include <crosswind/grid/axis.hpp>
#include <crosswind/grid/halo_exchange.hpp>
#include <crosswind/grid/location.hpp>
#include <crosswind/grid/point_interpolation.hpp>
#include <crosswind/grid/rectilinear_grid.hpp>
#include <crosswind/grid/staggered_fields.hpp>
