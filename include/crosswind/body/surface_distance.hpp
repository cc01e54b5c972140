#pragma once
/// \file surface_distance.hpp
/// \brief The signed distance of a closed triangle surface, evaluated inside kernels: the
/// query view of a `TriangleSurface` (triangle_surface.hpp) over its BVH.
///
/// Magnitude: the exact distance to the nearest triangle (closest point by Voronoi-region
/// classification, Ericson, *Real-Time Collision Detection*, §5.1.5). Sign: the sign of
/// (p − q)·n with q the closest point and n the angle-weighted pseudo-normal of the feature
/// q lies on — the face normal inside a face, the normalised sum of the two face normals on
/// an edge, the angle-weighted mean of the incident face normals at a vertex (Bærentzen &
/// Aanæs, IEEE TVCG 11(3), 2005, who prove this sign is right for every point of space on a
/// closed, consistently oriented 2-manifold). The nearest triangle is found by a
/// depth-first traversal of a bounding-volume hierarchy over the triangles' boxes,
/// nearer child first, pruning boxes farther than the best distance so far, with a fixed
/// stack of `stack_size` entries (the builder keeps the tree's depth below it).
///
/// Narrow band (optional, `band` > 0): the search starts with `band` as the best distance,
/// so only triangles within it are visited; a point farther away gets ±band, its sign from
/// `inside()` (crossing parity of three rays over the same BVH, the majority). Exact
/// queries far from a finely tessellated surface are expensive (docs/theory.md, "Bodies").
///
/// `SurfaceDistance` holds raw pointers into the Views of the `TriangleSurface` it came
/// from (a View is not trivially copyable, and the body contract asks for that): it is
/// valid while that surface lives and must be used in the surface's memory space.

#include <crosswind/body/vec3.hpp>
#include <crosswind/core/kokkos_compat.hpp>

namespace crosswind::body {

/// \brief The result of a query: signed distance, closest surface point, triangle.
struct SurfaceQuery {
  double distance = 0.0;  ///< signed distance [m], negative inside
  Vec3 closest;           ///< the nearest point of the surface [m]
  int triangle = -1;      ///< index of the triangle it lies on (in the surface's BVH order)
};

/// \brief Device-usable signed distance of a closed triangle surface (a body).
struct SurfaceDistance {
  /// Doubles stored per triangle: the corners a, b, c; the face normal; the edge
  /// pseudo-normals of ab, bc, ca; the vertex pseudo-normals of a, b, c.
  static constexpr int triangle_stride = 30;
  static constexpr int stack_size = 64;  ///< traversal stack (the BVH depth stays below it)

  const double* triangles = nullptr;  ///< triangle_stride doubles per triangle, in BVH order
  const double* boxes = nullptr;      ///< per node: lo x, y, z, hi x, y, z [m]
  const int* nodes = nullptr;         ///< per node: first, count (count 0: children first, first + 1)
  int triangle_count = 0;
  int node_count = 0;
  /// Narrow band [m]: 0 (the default) for the exact distance everywhere; > 0 to search only
  /// the triangles within `band` of the point and return ±band (a bound, sign from
  /// `inside`) beyond it. Far from a fine surface the exact search visits every triangle
  /// whose box is nearer than the surface (cost ∝ distance / triangle size); the band makes
  /// the far field cost a few ray traversals.
  double band = 0.0;

  KOKKOS_INLINE_FUNCTION double distance(double x, double y, double z) const { return query(x, y, z).distance; }

  /// The nearest point over the BVH; beyond `band` the clamped result (see `band`).
  KOKKOS_INLINE_FUNCTION SurfaceQuery query(double x, double y, double z) const {
    const Vec3 p{x, y, z};
    Nearest best;
    if (band > 0.0) best.d2 = band * band;
    int stack[stack_size];
    double stack_d2[stack_size];
    int top = 0;
    stack[top] = 0;
    stack_d2[top++] = box_distance2(0, p);
    while (top > 0) {
      --top;
      if (stack_d2[top] >= best.d2) continue;
      const int node = stack[top];
      const int first = nodes[2 * node], count = nodes[2 * node + 1];
      if (count > 0) {
        for (int t = first; t < first + count; ++t) consider(t, p, best);
      } else {
        const double dl = box_distance2(first, p), dr = box_distance2(first + 1, p);
        const bool left_nearer = dl <= dr;
        const double dnear = left_nearer ? dl : dr, dfar = left_nearer ? dr : dl;
        if (dfar < best.d2) stack[top] = left_nearer ? first + 1 : first, stack_d2[top++] = dfar;
        if (dnear < best.d2) stack[top] = left_nearer ? first : first + 1, stack_d2[top++] = dnear;
      }
    }
    if (best.triangle < 0) {  // nothing within the band
      SurfaceQuery r;
      r.distance = inside(p) ? -band : band;
      return r;
    }
    return finish(p, best);
  }

  /// True when p is inside: the majority of the crossing parities of three rays in fixed,
  /// unrelated directions (a ray that grazes an edge or a vertex can miscount; two of three
  /// cannot do so at once but at points of measure zero).
  KOKKOS_INLINE_FUNCTION bool inside(const Vec3& p) const {
    const Vec3 dirs[3] = {{0.8017837257372732, 0.5345224838248488, 0.2672612419124244},
                          {-0.3015113445777636, 0.9045340337332909, -0.3015113445777636},
                          {0.2357022603955158, -0.4714045207910317, -0.8498365855987975}};
    int votes = 0;
    for (const auto& d : dirs) votes += crossings(p, d) % 2;
    return votes >= 2;
  }

  /// The same result by testing every triangle (for tests; O(triangles) per point).
  KOKKOS_INLINE_FUNCTION SurfaceQuery query_exhaustive(double x, double y, double z) const {
    const Vec3 p{x, y, z};
    Nearest best;
    for (int t = 0; t < triangle_count; ++t) consider(t, p, best);
    return finish(p, best);
  }

private:
  struct Nearest {
    double d2 = 1.0e300;
    Vec3 q;
    Vec3 n;
    int triangle = -1;
  };

  KOKKOS_INLINE_FUNCTION Vec3 at(int t, int slot) const {
    const double* v = triangles + static_cast<long>(t) * triangle_stride + 3 * slot;
    return Vec3{v[0], v[1], v[2]};
  }

  /// Triangles the ray p + t·d (t > 0) crosses (Möller–Trumbore), over the BVH.
  KOKKOS_INLINE_FUNCTION int crossings(const Vec3& p, const Vec3& d) const {
    const Vec3 inv{1.0 / d.x, 1.0 / d.y, 1.0 / d.z};
    int hits = 0;
    int stack[stack_size];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const int node = stack[--top];
      if (!ray_hits_box(node, p, inv)) continue;
      const int first = nodes[2 * node], count = nodes[2 * node + 1];
      if (count == 0) {
        stack[top++] = first;
        stack[top++] = first + 1;
        continue;
      }
      for (int t = first; t < first + count; ++t) {
        const Vec3 a = at(t, 0), e1 = at(t, 1) - a, e2 = at(t, 2) - a;
        const Vec3 h = cross(d, e2);
        const double det = dot(e1, h);
        if (det == 0.0) continue;  // parallel to the triangle
        const double f = 1.0 / det;
        const Vec3 s = p - a;
        const double u = f * dot(s, h);
        if (u < 0.0 || u >= 1.0) continue;
        const Vec3 q = cross(s, e1);
        const double v = f * dot(d, q);
        if (v < 0.0 || u + v >= 1.0) continue;
        if (f * dot(e2, q) > 0.0) ++hits;
      }
    }
    return hits;
  }

  KOKKOS_INLINE_FUNCTION bool ray_hits_box(int node, const Vec3& p, const Vec3& inv) const {
    const double* b = boxes + 6 * static_cast<long>(node);
    const double tx0 = (b[0] - p.x) * inv.x, tx1 = (b[3] - p.x) * inv.x;
    const double ty0 = (b[1] - p.y) * inv.y, ty1 = (b[4] - p.y) * inv.y;
    const double tz0 = (b[2] - p.z) * inv.z, tz1 = (b[5] - p.z) * inv.z;
    const double enter = math::max(math::max(math::min(tx0, tx1), math::min(ty0, ty1)), math::min(tz0, tz1));
    const double leave = math::min(math::min(math::max(tx0, tx1), math::max(ty0, ty1)), math::max(tz0, tz1));
    return leave >= math::max(enter, 0.0);
  }

  KOKKOS_INLINE_FUNCTION double box_distance2(int node, const Vec3& p) const {
    const double* b = boxes + 6 * static_cast<long>(node);
    const double dx = math::max(math::max(b[0] - p.x, p.x - b[3]), 0.0);
    const double dy = math::max(math::max(b[1] - p.y, p.y - b[4]), 0.0);
    const double dz = math::max(math::max(b[2] - p.z, p.z - b[5]), 0.0);
    return dx * dx + dy * dy + dz * dz;
  }

  /// Closest point of triangle t to p (Ericson §5.1.5) and the pseudo-normal of the feature
  /// it lies on (slots: 3 face, 4–6 edges ab, bc, ca, 7–9 vertices a, b, c).
  KOKKOS_INLINE_FUNCTION void consider(int t, const Vec3& p, Nearest& best) const {
    const Vec3 a = at(t, 0), b = at(t, 1), c = at(t, 2);
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    Vec3 q;
    int slot;
    const double d1 = dot(ab, ap), d2 = dot(ac, ap);
    const Vec3 bp = p - b;
    const double d3 = dot(ab, bp), d4 = dot(ac, bp);
    const Vec3 cp = p - c;
    const double d5 = dot(ab, cp), d6 = dot(ac, cp);
    const double vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
    if (d1 <= 0.0 && d2 <= 0.0) {
      q = a, slot = 7;
    } else if (d3 >= 0.0 && d4 <= d3) {
      q = b, slot = 8;
    } else if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
      q = a + (d1 / (d1 - d3)) * ab, slot = 4;
    } else if (d6 >= 0.0 && d5 <= d6) {
      q = c, slot = 9;
    } else if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
      q = a + (d2 / (d2 - d6)) * ac, slot = 6;
    } else if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
      q = b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b), slot = 5;
    } else {
      const double s = 1.0 / (va + vb + vc);
      q = a + (vb * s) * ab + (vc * s) * ac, slot = 3;
    }
    const Vec3 d = p - q;
    const double dist2 = dot(d, d);
    if (dist2 < best.d2) {
      best.d2 = dist2;
      best.q = q;
      best.n = at(t, slot);
      best.triangle = t;
    }
  }

  KOKKOS_INLINE_FUNCTION static SurfaceQuery finish(const Vec3& p, const Nearest& best) {
    SurfaceQuery r;
    const double s = dot(p - best.q, best.n) < 0.0 ? -1.0 : 1.0;
    r.distance = s * math::sqrt(best.d2);
    r.closest = best.q;
    r.triangle = best.triangle;
    return r;
  }
};

} // namespace crosswind::body
