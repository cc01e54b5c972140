#pragma once
/// \file location.hpp
/// \brief Where a staggered (MAC) variable lives: cell centres or the faces normal to one
/// axis. Tag types, so a kernel's placement is checked at compile time.

namespace crosswind::grid {

struct Cell {
  static constexpr int normal = -1;  ///< no face normal: at cell centres
};
struct FaceX {
  static constexpr int normal = 0;  ///< u: on the faces normal to x
};
struct FaceY {
  static constexpr int normal = 1;  ///< v
};
struct FaceZ {
  static constexpr int normal = 2;  ///< w
};

/// Points of a location along `axis` for n cells: n + 1 where the faces are normal to it.
template <class Location>
constexpr int points_along(int axis, int cells) {
  return cells + (Location::normal == axis ? 1 : 0);
}

} // namespace crosswind::grid
