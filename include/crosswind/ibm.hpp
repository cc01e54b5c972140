#pragma once
/// \file ibm.hpp
/// \brief Immersed bodies in the flow: direct forcing of a rigid body that translates and
/// rotates, with its loads from the momentum balance, and the surface integration of
/// pressure and shear over its triangles.

#include <crosswind/ibm/direct_forcing.hpp>
#include <crosswind/ibm/rigid_motion.hpp>
#include <crosswind/ibm/surface_loads.hpp>
