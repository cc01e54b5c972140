#pragma once
/// \file truck.hpp
/// \brief The paper's simplified heavy truck (its Fig 1) as a signed-distance body: a
/// cab-over cab, a gap, a box container and a chassis block, optionally six wheels.
///
/// Frame (the truck's own): origin on the road, under the middle of the nose; x forward
/// along the truck's length (the nose at x = 0, the tail at x = −length), y to the left,
/// z up (the road is z = 0). The axes are those of the vehicle's body frame
/// (docs/theory.md, "Frames and sign conventions"); a `RigidTransform` puts the truck where
/// the flow wants it. The defaults and why they were chosen: docs/theory.md, "Bodies:
/// signed distance and the simplified truck".
///
///            x = −length                          x = −cab_length    x = 0
///   z=height  +-------------------------------------+
///             |            container                |  gap  +------+  z = cab_height
///             |                                     |       | cab  |
///   container_floor ---------------------------------+-------+      |
///             |  |        chassis block                          |  |
///   z=ground_clearance -------------------------------------------+--+

#include <crosswind/body/box.hpp>
#include <crosswind/body/cylinder.hpp>
#include <crosswind/body/vec3.hpp>
#include <crosswind/core/error.hpp>
#include <crosswind/core/kokkos_compat.hpp>

namespace crosswind::body {

/// \brief Every dimension of the simplified truck [m], with the defaults of
/// docs/theory.md. The container's length is what the overall length leaves:
/// length − cab_length − gap.
struct TruckGeometry {
  double length = 12.0;                ///< overall length, nose to tail [m] (paper)
  double width = 2.49;                 ///< overall width, cab and container [m] (paper)
  double height = 3.8;                 ///< overall height, road to the container roof [m] (paper)
  double ground_clearance = 0.5;       ///< road to the underside of the chassis and cab [m]
  double cab_length = 2.3;             ///< nose to the back of the cab [m]
  double cab_height = 3.1;             ///< road to the cab roof [m]
  double cab_edge_radius = 0.25;       ///< edge radius of the cab [m]
  double gap = 0.5;                    ///< back of the cab to the front of the container [m]
  double container_floor = 1.3;        ///< road to the underside of the container [m]
  double container_edge_radius = 0.05; ///< edge radius of the container [m]
  double chassis_width = 1.8;          ///< width of the chassis block (frame, tanks) [m]
  double chassis_front = 0.3;          ///< nose to the front of the chassis block (inside the cab) [m]
  double chassis_rear_overhang = 0.5;  ///< front of the tail to the end of the chassis block [m]
  bool wheels = false;                 ///< add the six wheels (off by default, docs/theory.md)
  double wheel_radius = 0.5;           ///< wheel radius; the wheels stand on the road [m]
  double front_wheel_width = 0.3;      ///< width of a front (single) wheel [m]
  double rear_wheel_width = 0.6;       ///< width of a rear twin-tire pair [m]
  double front_axle = 1.3;             ///< nose to the front axle (`body.front_overhang`) [m]
  double middle_axle = 7.2;            ///< nose to the middle axle [m]
  double rear_axle = 8.4;              ///< nose to the rear axle [m]
  double front_track = 2.05;           ///< front track (`vehicle.track_front`) [m]
  double rear_track = 1.85;            ///< middle and rear tracks [m]

  /// Length of the box container [m].
  double container_length() const { return length - cab_length - gap; }
  /// Lower corner of the truck's bounding box (wheels included when on) [m].
  Vec3 bounds_lo() const { return {-length, -0.5 * width, wheels ? 0.0 : ground_clearance}; }
  /// Upper corner of the truck's bounding box [m].
  Vec3 bounds_hi() const { return {0.0, 0.5 * width, height}; }
};

/// \brief The simplified truck: the union of its parts (exact outside, a bound inside,
/// combinators.hpp).
struct Truck {
  static constexpr int max_wheels = 6;
  RoundedBox cab;
  RoundedBox container;
  Box chassis;
  Cylinder wheel[max_wheels];
  int wheel_count = 0;

  Truck() : Truck(TruckGeometry{}) {}
  /// Builds the parts; throws crosswind::Error naming the dimension that does not fit.
  explicit Truck(const TruckGeometry& g) {
    CROSSWIND_REQUIRE(g.length > 0.0 && g.width > 0.0 && g.height > 0.0,
                      "truck: length, width and height must be positive, got {}, {}, {} m", g.length, g.width,
                      g.height);
    CROSSWIND_REQUIRE(g.ground_clearance > 0.0 && g.ground_clearance < g.container_floor,
                      "truck: ground_clearance {} m must lie between 0 and container_floor {} m", g.ground_clearance,
                      g.container_floor);
    CROSSWIND_REQUIRE(g.container_floor < g.height && g.cab_height > g.container_floor && g.cab_height <= g.height,
                      "truck: need container_floor {} m < cab_height {} m <= height {} m", g.container_floor,
                      g.cab_height, g.height);
    CROSSWIND_REQUIRE(g.cab_length > 0.0 && g.gap >= 0.0 && g.container_length() > 0.0,
                      "truck: cab_length {} m + gap {} m leave no container within length {} m", g.cab_length, g.gap,
                      g.length);
    CROSSWIND_REQUIRE(g.chassis_width > 0.0 && g.chassis_width <= g.width,
                      "truck: chassis_width {} m must lie in (0, width {} m]", g.chassis_width, g.width);
    CROSSWIND_REQUIRE(g.chassis_front >= 0.0 && g.chassis_front < g.cab_length && g.chassis_rear_overhang >= 0.0 &&
                          g.chassis_rear_overhang < g.container_length(),
                      "truck: the chassis block must start inside the cab (chassis_front {} m < cab_length {} m) and "
                      "end under the container (chassis_rear_overhang {} m < container length {} m)",
                      g.chassis_front, g.cab_length, g.chassis_rear_overhang, g.container_length());
    const double w = 0.5 * g.width;
    cab = RoundedBox::from_corners({-g.cab_length, -w, g.ground_clearance}, {0.0, w, g.cab_height}, g.cab_edge_radius);
    container = RoundedBox::from_corners({-g.length, -w, g.container_floor},
                                         {-g.cab_length - g.gap, w, g.height}, g.container_edge_radius);
    const double cw = 0.5 * g.chassis_width;
    chassis = Box::from_corners({-g.length + g.chassis_rear_overhang, -cw, g.ground_clearance},
                                {-g.chassis_front, cw, g.container_floor});
    if (g.wheels) {
      CROSSWIND_REQUIRE(g.wheel_radius >= g.ground_clearance && g.wheel_radius < g.container_floor,
                        "truck: wheel_radius {} m must lie in [ground_clearance, container_floor)",
                        g.wheel_radius);
      const double axle[3] = {g.front_axle, g.middle_axle, g.rear_axle};
      for (int a = 0; a < 3; ++a) {
        const double track = a == 0 ? g.front_track : g.rear_track;
        const double half_width = 0.5 * (a == 0 ? g.front_wheel_width : g.rear_wheel_width);
        CROSSWIND_REQUIRE(axle[a] > g.wheel_radius && axle[a] < g.length - g.wheel_radius,
                          "truck: axle {} at {} m from the nose puts its wheels beyond the body", a, axle[a]);
        CROSSWIND_REQUIRE(0.5 * track + half_width <= w && 0.5 * track - half_width > 0.0,
                          "truck: track {} m and wheel width {} m put the wheels outside the body's width", track,
                          2.0 * half_width);
        for (int side = 0; side < 2; ++side) {
          const double y = (side == 0 ? 0.5 : -0.5) * track;
          wheel[wheel_count++] = Cylinder({-axle[a], y, g.wheel_radius}, {0.0, 1.0, 0.0}, g.wheel_radius, half_width);
        }
      }
    }
  }

  KOKKOS_INLINE_FUNCTION double distance(double x, double y, double z) const {
    double d = math::min(cab.distance(x, y, z), math::min(container.distance(x, y, z), chassis.distance(x, y, z)));
    for (int n = 0; n < wheel_count; ++n) d = math::min(d, wheel[n].distance(x, y, z));
    return d;
  }
};

} // namespace crosswind::body
