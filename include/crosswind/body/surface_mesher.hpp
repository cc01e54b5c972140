#pragma once
/// \file surface_mesher.hpp
/// \brief A closed triangle surface of any signed-distance body, by marching tetrahedra on a
/// uniform lattice.
///
/// Why. The primitive bodies (Sphere, Box, Cylinder, RoundedBox, the combinators,
/// RigidTransform, Truck) exist only as distance functions; surface pressure has to be
/// interpolated onto, and written as .vtp (vtp_writer.hpp) over, actual triangles. This
/// turns any body (body_contract.hpp) into the checked `TriangleSurface`.
///
/// Method. The distance is evaluated on the host at the nodes of a uniform lattice
/// (`SurfaceMeshParams`). Each lattice cube is split into the 6 tetrahedra that share its
/// main diagonal (the Kuhn split: a tetrahedron per order in which the path from the low
/// corner to the high one takes its x, y and z steps). Every cube face is then cut along the
/// diagonal from its low corner, the same for both cubes that share it, so the tetrahedra
/// fit face to face and the surface is watertight. Within a tetrahedron the linear
/// interpolant of the distance vanishes on a plane; its piece is a triangle (one node on
/// one side) or a quad split into two triangles along its shorter diagonal (two and two).
/// Vertices lie at the linear zero crossing on lattice edges. A crossing depends only on
/// the edge's two nodes and is always interpolated from the lower node index to the higher,
/// so the same lattice edge gives bitwise the same vertex in every tetrahedron around it,
/// which `TriangleSurface`'s exact-coordinate vertex merge needs to close the surface.
/// Triangles are oriented so their normal points towards positive distance.
///
/// Degeneracies. A node value of exactly 0 (a box face on a lattice plane) would put a
/// vertex on a node and make zero-area triangles. Values with |d| < 1e-9·spacing are set
/// to +1e-9·spacing (on the surface counts as outside), and the crossing fraction is
/// clamped to [1e-6, 1 − 1e-6], so no vertex lies on a node and no two crossings coincide;
/// a triangle's area is then at least ~1e-6 of its longest edge squared, far above
/// `TriangleSurface`'s 1e-12.
///
/// Accuracy. For a smooth body with an exact signed distance the vertices lie within
/// spacing²·max|d''|/8 ≈ spacing²/(8R) of the true surface (linear interpolation error; R
/// the smallest radius of curvature) and the enclosed volume and area converge to second
/// order. Sharp edges and corners are cut: within the cells they cross, the surface is a
/// chamfer: an O(spacing²) volume but an O(spacing) area per unit edge length (first-order
/// area convergence on a box). Where two parts of a union touch
/// face to face and the contact plane falls on lattice nodes (distance 0 there, counted as
/// outside), a crack ~1e-6·spacing thick appears along the contact; the surface stays
/// closed, but the crack's triangles lie inside the body. The default Truck has such a
/// contact (chassis top = container floor): shift `lo` by an odd fraction of the spacing so
/// that no part's face lies on a lattice plane.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <Kokkos_Core.hpp>

#include <crosswind/body/body_contract.hpp>
#include <crosswind/body/triangle_surface.hpp>
#include <crosswind/body/vec3.hpp>
#include <crosswind/core/error.hpp>

namespace crosswind::body {

/// The lattice the surface is extracted on.
struct SurfaceMeshParams {
  double spacing = 0.0;  ///< lattice step [m], > 0
  Vec3 lo, hi;           ///< lattice box [m]; must contain the body with at least one spacing of margin
};

namespace detail {

/// The lattice: nodes lo + (i, j, k)·spacing, i < n[0], j < n[1], k < n[2], and the
/// distance at each (x fastest).
class SurfaceLattice {
public:
  static constexpr double max_nodes = 400.0 * 400.0 * 400.0;

  explicit SurfaceLattice(const SurfaceMeshParams& p) : lo_(p.lo), h_(p.spacing) {
    CROSSWIND_REQUIRE(std::isfinite(p.spacing) && p.spacing > 0.0,
                      "surface mesher: the lattice spacing must be finite and > 0 m, got {}", p.spacing);
    const double lo[3] = {p.lo.x, p.lo.y, p.lo.z}, hi[3] = {p.hi.x, p.hi.y, p.hi.z};
    double total = 1.0;
    for (int a = 0; a < 3; ++a) {
      CROSSWIND_REQUIRE(std::isfinite(lo[a]) && std::isfinite(hi[a]) && lo[a] < hi[a],
                        "surface mesher: the lattice box needs finite lo < hi on every axis, got lo = ({}, {}, {}) "
                        "m, hi = ({}, {}, {}) m",
                        p.lo.x, p.lo.y, p.lo.z, p.hi.x, p.hi.y, p.hi.z);
      // Enough cells to reach hi (the last node may lie a little beyond it).
      const double cells = std::ceil((hi[a] - lo[a]) / h_);
      total *= cells + 1.0;
      n_[a] = cells + 1.0 <= max_nodes ? static_cast<std::int64_t>(cells) + 1 : 0;
    }
    CROSSWIND_REQUIRE(total <= max_nodes,
                      "surface mesher: the lattice would have {:.3g} nodes, more than 400^3 = {:.3g}; use a larger "
                      "spacing than {} m or a smaller box",
                      total, max_nodes, h_);
  }

  std::int64_t n(int axis) const { return n_[axis]; }
  std::int64_t index(std::int64_t i, std::int64_t j, std::int64_t k) const { return i + n_[0] * (j + n_[1] * k); }
  double spacing() const { return h_; }

  /// Position of a node; always computed the same way, so bitwise reproducible.
  Vec3 node(std::int64_t m) const {
    const std::int64_t i = m % n_[0], j = (m / n_[0]) % n_[1], k = m / (n_[0] * n_[1]);
    return {lo_.x + static_cast<double>(i) * h_, lo_.y + static_cast<double>(j) * h_,
            lo_.z + static_cast<double>(k) * h_};
  }

  /// Evaluates the distance at every node (host loop), nudges near-zero values outside,
  /// and checks the body lies strictly inside the lattice and is seen by it.
  template <class Body>
  void sample(const Body& body) {
    d_.resize(static_cast<std::size_t>(n_[0] * n_[1] * n_[2]));
    const double eps = 1.0e-9 * h_;
    bool any_inside = false;
    for (std::int64_t k = 0; k < n_[2]; ++k)
      for (std::int64_t j = 0; j < n_[1]; ++j)
        for (std::int64_t i = 0; i < n_[0]; ++i) {
          const std::int64_t m = index(i, j, k);
          const Vec3 x = node(m);
          double d = body.distance(x.x, x.y, x.z);
          CROSSWIND_REQUIRE(std::isfinite(d), "surface mesher: the body's distance at ({}, {}, {}) m is {}", x.x, x.y,
                            x.z, d);
          if (std::abs(d) < eps) d = eps;  // on the surface counts as outside: no vertex on a node
          const bool boundary = i == 0 || j == 0 || k == 0 || i == n_[0] - 1 || j == n_[1] - 1 || k == n_[2] - 1;
          CROSSWIND_REQUIRE(!(boundary && d < 0.0),
                            "surface mesher: the body does not fit in the lattice box: the distance at the boundary "
                            "node ({}, {}, {}) m is {} m < 0; enlarge lo/hi by at least one spacing ({} m)",
                            x.x, x.y, x.z, d, h_);
          any_inside = any_inside || d < 0.0;
          d_[static_cast<std::size_t>(m)] = d;
        }
    CROSSWIND_REQUIRE(any_inside,
                      "surface mesher: no surface found: no lattice node has a negative distance (the body is "
                      "outside the box or thinner than the spacing {} m)",
                      h_);
  }

  double value(std::int64_t m) const { return d_[static_cast<std::size_t>(m)]; }

  /// The zero crossing on the lattice edge a–b, interpolated from the lower node index to
  /// the higher so every tetrahedron sharing the edge gets bitwise the same point.
  Vec3 crossing(std::int64_t a, std::int64_t b) const {
    if (a > b) std::swap(a, b);
    const double da = value(a), db = value(b);
    const double t = std::clamp(da / (da - db), 1.0e-6, 1.0 - 1.0e-6);
    const Vec3 pa = node(a), pb = node(b);
    return {pa.x + t * (pb.x - pa.x), pa.y + t * (pb.y - pa.y), pa.z + t * (pb.z - pa.z)};
  }

private:
  Vec3 lo_;
  double h_;
  std::int64_t n_[3] = {0, 0, 0};
  std::vector<double> d_;
};

/// Appends the triangle p, q, r, turned so its normal points along `outward`.
inline void add_triangle(std::vector<Triangle>& out, const Vec3& p, const Vec3& q, const Vec3& r,
                         const Vec3& outward) {
  if (dot(cross(q - p, r - p), outward) >= 0.0)
    out.push_back({p, q, r});
  else
    out.push_back({p, r, q});
}

/// The surface piece of one tetrahedron (node indices `v`).
inline void march_tetrahedron(const SurfaceLattice& lat, const std::int64_t v[4], std::vector<Triangle>& out) {
  int in[4], nin = 0, outn[4], nout = 0;
  for (int c = 0; c < 4; ++c) (lat.value(v[c]) < 0.0 ? in[nin++] : outn[nout++]) = c;
  if (nin == 0 || nout == 0) return;
  // From the inside nodes towards the outside ones: on the positive side of the piece's
  // plane, so it fixes the orientation.
  Vec3 ci, co;
  for (int c = 0; c < nin; ++c) ci = ci + lat.node(v[in[c]]);
  for (int c = 0; c < nout; ++c) co = co + lat.node(v[outn[c]]);
  const Vec3 outward = (1.0 / nout) * co - (1.0 / nin) * ci;
  if (nin == 1 || nout == 1) {
    const int s = nin == 1 ? in[0] : outn[0];  // the lone node
    const int* others = nin == 1 ? outn : in;
    add_triangle(out, lat.crossing(v[s], v[others[0]]), lat.crossing(v[s], v[others[1]]),
                 lat.crossing(v[s], v[others[2]]), outward);
    return;
  }
  // Two and two: the quad (a c)(a d)(b d)(b c), cut along its shorter diagonal (better shaped
  // triangles; the diagonal is inside the tetrahedron, so either choice keeps it watertight).
  const std::int64_t a = v[in[0]], b = v[in[1]], c = v[outn[0]], d = v[outn[1]];
  const Vec3 ac = lat.crossing(a, c), ad = lat.crossing(a, d), bd = lat.crossing(b, d), bc = lat.crossing(b, c);
  if (dot(bd - ac, bd - ac) <= dot(bc - ad, bc - ad)) {
    add_triangle(out, ac, ad, bd, outward);
    add_triangle(out, ac, bd, bc, outward);
  } else {
    add_triangle(out, ad, bd, bc, outward);
    add_triangle(out, ad, bc, ac, outward);
  }
}

} // namespace detail

/// \brief The triangles of the zero level set of `body`'s distance on the lattice `params`
/// (marching tetrahedra, see the file comment), oriented with normals towards positive
/// distance; closed and free of degenerate triangles.
/// Throws crosswind::Error for a bad spacing or box, more than 400^3 lattice nodes, a body
/// that does not fit in the box (a negative distance on its boundary) and no surface (no
/// negative node).
template <class Body>
std::vector<Triangle> mesh_surface(const Body& body, const SurfaceMeshParams& params) {
  static_assert(check_valid_body<Body>());
  detail::SurfaceLattice lat(params);
  lat.sample(body);
  // The 6 tetrahedra of a cube, as corner numbers (bit 0: +x, bit 1: +y, bit 2: +z): one per
  // order of the x, y, z steps from corner 0 to corner 7.
  static constexpr int tets[6][4] = {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7},
                                     {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}};
  std::vector<Triangle> out;
  for (std::int64_t k = 0; k + 1 < lat.n(2); ++k)
    for (std::int64_t j = 0; j + 1 < lat.n(1); ++j)
      for (std::int64_t i = 0; i + 1 < lat.n(0); ++i) {
        std::int64_t corner[8];
        int negative = 0;
        for (int c = 0; c < 8; ++c) {
          corner[c] = lat.index(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
          negative += lat.value(corner[c]) < 0.0;
        }
        if (negative == 0 || negative == 8) continue;  // the surface does not cross this cube
        for (const auto& t : tets) {
          const std::int64_t v[4] = {corner[t[0]], corner[t[1]], corner[t[2]], corner[t[3]]};
          detail::march_tetrahedron(lat, v, out);
        }
      }
  return out;
}

/// \brief `mesh_surface` wrapped into the checked `TriangleSurface` (closed, oriented
/// outward, with its BVH); `name` stands for the source in its error messages.
template <class Body, class MemorySpace = Kokkos::DefaultExecutionSpace::memory_space>
TriangleSurface<MemorySpace> make_surface(const Body& body, const SurfaceMeshParams& params, const std::string& name) {
  return TriangleSurface<MemorySpace>(mesh_surface(body, params), name);
}

} // namespace crosswind::body
