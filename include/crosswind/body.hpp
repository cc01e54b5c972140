#pragma once
/// \file body.hpp
/// \brief Bodies as signed-distance functions: primitives, combinators, rigid transforms,
/// the simplified truck, STL surfaces with their distance, and the distance-field builder.

#include <crosswind/body/body_contract.hpp>
#include <crosswind/body/box.hpp>
#include <crosswind/body/combinators.hpp>
#include <crosswind/body/cylinder.hpp>
#include <crosswind/body/distance_field.hpp>
#include <crosswind/body/rigid_transform.hpp>
#include <crosswind/body/sphere.hpp>
#include <crosswind/body/stl_reader.hpp>
#include <crosswind/body/surface_distance.hpp>
#include <crosswind/body/surface_mesher.hpp>
#include <crosswind/body/triangle_surface.hpp>
#include <crosswind/body/truck.hpp>
#include <crosswind/body/vtp_writer.hpp>
