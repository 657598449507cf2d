// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_BORDER_BORDER_MAP_H
#define CGAL_MESH_PARAMETERIZATION_BORDER_BORDER_MAP_H

/// \file border_map.h
/// Maps one border loop of a mesh onto a border shape (course §3.4).

#include <CGAL/Mesh_parameterization/border/border_loops.h>
#include <CGAL/Mesh_parameterization/border/border_shapes.h>
#include <CGAL/Mesh_parameterization/concepts.h>
#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>
#include <CGAL/Mesh_parameterization/parameters.h>
#include <CGAL/Mesh_parameterization/result.h>

#include <CGAL/Polygon_2_algorithms.h>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <variant>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

template <typename T>
struct is_variant : std::false_type {};
template <typename... T>
struct is_variant<std::variant<T...>> : std::true_type {};

// A border distribution of the edge lengths lengthened by the offset of intrinsic mollification,
// so that a border edge of zero length does not put two border vertices at the same uv.
template <typename Distribution>
struct Lengthened_distribution
{
  Distribution distribution;
  double offset = 0;
  double step(double length) const
  {
    if constexpr(is_variant<Distribution>::value)
      return std::visit([&](const auto& d) { return double(d.step(length + offset)); }, distribution);
    else
      return distribution.step(length + offset);
  }
};

// Cumulative distribution parameter of each loop vertex, t[0] = 0, and the total in t.back()
// (the closing edge included, so t has loop.size() + 1 entries).
template <typename TM, typename VPM, typename Distribution>
std::vector<double> border_parameters(const std::vector<typename boost::graph_traits<TM>::vertex_descriptor>& loop,
                                      const VPM& vpm, const Distribution& distribution)
{
  std::vector<double> t(loop.size() + 1, 0.);
  for(std::size_t i = 0; i < loop.size(); ++i) {
    const auto p = to_array(get(vpm, loop[i]));
    const auto q = to_array(get(vpm, loop[(i + 1) % loop.size()]));
    const double len = std::sqrt((q[0] - p[0]) * (q[0] - p[0]) + (q[1] - p[1]) * (q[1] - p[1]) +
                                 (q[2] - p[2]) * (q[2] - p[2]));
    t[i + 1] = t[i] + distribution.step(len);
  }
  return t;
}

// Strictly convex, counterclockwise: every corner is strictly left of every edge it is not on.
template <typename GT>
bool make_strictly_convex_ccw(std::vector<std::array<double, 2>>& c, const GT& gt)
{
  using P = typename GT::Point_2;
  const std::size_t k = c.size();
  if(k < 3) return false;
  auto orientation = gt.orientation_2_object();
  auto is_convex = [&](const std::vector<std::array<double, 2>>& poly) {
    for(std::size_t i = 0; i < k; ++i) {
      const P a(poly[i][0], poly[i][1]), b(poly[(i + 1) % k][0], poly[(i + 1) % k][1]);
      for(std::size_t j = 0; j < k; ++j) {
        if(j == i || j == (i + 1) % k) continue;
        if(orientation(a, b, P(poly[j][0], poly[j][1])) != CGAL::LEFT_TURN) return false;
      }
    }
    return true;
  };
  if(is_convex(c)) return true;
  std::reverse(c.begin(), c.end());
  return is_convex(c);
}

// Positions of `loop` along the polygon `poly` (counterclockwise), with the loop vertices of
// indices `corner_index` (strictly increasing) at the polygon corners.
inline void place_on_polygon(const std::vector<std::array<double, 2>>& poly,
                             const std::vector<std::size_t>& corner_index,
                             const std::vector<double>& t, std::vector<std::array<double, 2>>& uv)
{
  const std::size_t n = t.size() - 1, k = poly.size();
  for(std::size_t j = 0; j < k; ++j) {
    const std::size_t first = corner_index[j];
    const std::size_t last = (j + 1 < k) ? corner_index[j + 1] : corner_index[0] + n;
    const double t0 = t[first];
    const double t1 = (j + 1 < k) ? t[last] : t[n] + t[corner_index[0]];
    const auto& a = poly[j];
    const auto& b = poly[(j + 1) % k];
    for(std::size_t i = first; i < last; ++i) {
      const double ti = (i < n) ? t[i] : t[n] + t[i - n];
      const double s = (t1 > t0) ? (ti - t0) / (t1 - t0) : 0.;
      uv[i % n] = {a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])};
    }
  }
}

// Default corners: loop vertex 0 at the first corner, then the vertices whose parameter is
// nearest to each corner's fraction of the perimeter, kept strictly increasing.
inline std::vector<std::size_t> default_corners(const std::vector<std::array<double, 2>>& poly,
                                                const std::vector<double>& t)
{
  const std::size_t n = t.size() - 1, k = poly.size();
  std::vector<double> perimeter(k + 1, 0.);
  for(std::size_t j = 0; j < k; ++j) {
    const auto& a = poly[j];
    const auto& b = poly[(j + 1) % k];
    perimeter[j + 1] = perimeter[j] + std::hypot(b[0] - a[0], b[1] - a[1]);
  }
  std::vector<std::size_t> c(k, 0);
  for(std::size_t j = 1; j < k; ++j) {
    const double target = perimeter[j] / perimeter[k] * t[n];
    const std::size_t i = std::lower_bound(t.begin(), t.begin() + n, target) - t.begin();
    std::size_t best = (i < n) ? i : n - 1;
    if(i > 0 && (i >= n || target - t[i - 1] < t[i] - target)) best = i - 1;
    best = std::max(best, c[j - 1] + 1);
    best = std::min(best, n - (k - j));
    c[j] = best;
  }
  return c;
}

// The polygon of a polygonal border shape (`Square_border`, `Rectangle_border` or
// `Convex_polygon_border`), counterclockwise, and the indices in `loop` of the vertices at its
// corners (strictly increasing; poly[j] is the place of loop[corner_index[j]]): those of the
// `corners` named parameter, or the default ones for the border parameters `t`
// (border_parameters()). A failed Result on a polygon that is not strictly convex or corners
// that do not fit.
template <typename TM, typename GT, typename Shape, typename NP>
Result polygon_and_corners(const std::vector<typename boost::graph_traits<TM>::vertex_descriptor>& loop,
                           const GT& gt, const Shape& shape, const std::vector<double>& t, const NP& np,
                           std::vector<std::array<double, 2>>& poly, std::vector<std::size_t>& corner_index)
{
  const std::size_t n = loop.size();
  poly.clear();
  corner_index.clear();
  if constexpr(std::is_same_v<Shape, Square_border>) {
    poly = {{{0., 0.}}, {{1., 0.}}, {{1., 1.}}, {{0., 1.}}};
  } else if constexpr(std::is_same_v<Shape, Rectangle_border>) {
    if(!(shape.aspect > 0) || !std::isfinite(shape.aspect))
      return Result(Status::Invalid_option, "the aspect ratio of a rectangle border must be positive and finite, not " +
                                              std::to_string(shape.aspect));
    poly = {{{0., 0.}}, {{shape.aspect, 0.}}, {{shape.aspect, 1.}}, {{0., 1.}}};
  } else {
    static_assert(std::is_same_v<Shape, Convex_polygon_border>,
                  "border_shape must be Circle_border, Square_border, Rectangle_border, Convex_polygon_border or "
                  "Projected_border");
    poly = shape.corners;
    for(const auto& c : poly)
      if(!std::isfinite(c[0]) || !std::isfinite(c[1]))
        return Result(Status::Non_convex_polygon, "the border polygon has a non-finite corner");
    if(!make_strictly_convex_ccw(poly, gt))
      return Result(Status::Non_convex_polygon,
                    "the border polygon (" + std::to_string(poly.size()) +
                      " corners) is not strictly convex");
  }
  const std::size_t k = poly.size();
  if(n < k)
    return Result(Status::Too_few_border_vertices,
                  "the border has " + std::to_string(n) + " vertices, fewer than the " +
                    std::to_string(k) + " corners of the border shape");
  if constexpr(has_parameter<NP, internal_np::corners_t>()) {
    const auto& corners = CGAL::parameters::get_parameter_reference(np, internal_np::corners);
    for(const auto& c : corners) {
      const auto it = std::find(loop.begin(), loop.end(), c);
      if(it == loop.end())
        return Result(Status::Invalid_option, "a corner vertex is not on the mapped border loop");
      corner_index.push_back(std::size_t(it - loop.begin()));
    }
    if(!corner_index.empty()) { // an empty range means the default corners
      if(corner_index.size() != k)
        return Result(Status::Invalid_option,
                      "the border shape has " + std::to_string(k) + " corners but " +
                        std::to_string(corner_index.size()) + " corner vertices were given");
      // corners must follow the border order; rotate so that the first is the smallest
      const auto first = std::min_element(corner_index.begin(), corner_index.end());
      const std::size_t shift = std::size_t(first - corner_index.begin());
      std::rotate(corner_index.begin(), first, corner_index.end());
      std::rotate(poly.begin(), poly.begin() + shift, poly.end());
      for(std::size_t j = 1; j < k; ++j)
        if(corner_index[j] <= corner_index[j - 1])
          return Result(Status::Invalid_option,
                        "the corner vertices are repeated or not in the order of the border "
                        "(counterclockwise, faces on the left)");
    }
  }
  if(corner_index.empty()) corner_index = default_corners(poly, t); // none given, or an empty range
  return Result();
}

// Maps the vertices of `loop` to `uv` (same order). Returns a failed Result on bad options.
template <typename TM, typename VPM, typename GT, typename Shape, typename Distribution,
          typename NP>
Result map_border_loop(const TM& tm, const VPM& vpm, const GT& gt,
                       const std::vector<typename boost::graph_traits<TM>::vertex_descriptor>& loop,
                       const Shape& shape, const Distribution& distribution, const NP& np,
                       std::vector<std::array<double, 2>>& uv)
{
  // a shape or a distribution chosen at run time (a command-line tool): one instantiation of
  // the caller, one branch per alternative here
  if constexpr(is_variant<Shape>::value) {
    return std::visit([&](const auto& s) { return map_border_loop(tm, vpm, gt, loop, s, distribution, np, uv); },
                      shape);
  } else if constexpr(is_variant<Distribution>::value) {
    return std::visit([&](const auto& d) { return map_border_loop(tm, vpm, gt, loop, shape, d, np, uv); },
                      distribution);
  } else {
  const std::size_t n = loop.size();
  uv.assign(n, {0., 0.});
  if(n < 3)
    return Result(Status::Too_few_border_vertices, "the border has fewer than 3 vertices");
  const std::vector<double> t = border_parameters<TM>(loop, vpm, distribution);
  if(!(t[n] > 0) || !std::isfinite(t[n]))
    return Result(Status::Invalid_option,
                  "the border distribution gives a zero or non-finite total parameter");

  if constexpr(std::is_same_v<Shape, Circle_border>) {
    for(std::size_t i = 0; i < n; ++i) {
      const double a = 2 * std::numbers::pi * t[i] / t[n];
      uv[i] = {std::cos(a), std::sin(a)};
    }
    return Result();
  } else if constexpr(std::is_same_v<Shape, Projected_border>) {
    // least-squares plane of the border vertices: the two main axes of their covariance
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    std::vector<Eigen::Vector3d> pts;
    pts.reserve(n);
    for(auto v : loop) {
      const auto p = to_array(get(vpm, v));
      pts.emplace_back(p[0], p[1], p[2]);
      centroid += pts.back();
    }
    centroid /= double(n);
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for(const auto& p : pts) cov += (p - centroid) * (p - centroid).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    const Eigen::Vector3d e1 = eig.eigenvectors().col(2), e2 = eig.eigenvectors().col(1);
    double area2 = 0;
    for(std::size_t i = 0; i < n; ++i) {
      uv[i] = {(pts[i] - centroid).dot(e1), (pts[i] - centroid).dot(e2)};
    }
    for(std::size_t i = 0; i < n; ++i) {
      const auto& a = uv[i];
      const auto& b = uv[(i + 1) % n];
      area2 += a[0] * b[1] - a[1] * b[0];
    }
    if(area2 < 0)
      for(auto& p : uv) p[1] = -p[1];
    std::vector<typename GT::Point_2> poly;
    poly.reserve(n);
    for(const auto& p : uv) poly.emplace_back(p[0], p[1]);
    if(!CGAL::is_simple_2(poly.begin(), poly.end(), gt))
      return Result(Status::Border_not_simple,
                    "the border projected on its least-squares plane is not a simple polygon; "
                    "use a circle or square border");
    return Result();
  } else {
    std::vector<std::array<double, 2>> poly;
    std::vector<std::size_t> corner_index;
    if(Result p = polygon_and_corners<TM>(loop, gt, shape, t, np, poly, corner_index); !p) return p;
    place_on_polygon(poly, corner_index, t, uv);
    return Result();
  }
  }
}

// The border halfedge named by `border_halfedge` (either halfedge of a border edge), or one of
// the longest border loop. Fails with No_border or Invalid_option.
template <typename TM, typename VPM, typename NP>
Result choose_border_halfedge(const TM& tm, const VPM& vpm, const NP& np,
                              typename boost::graph_traits<TM>::halfedge_descriptor& hb)
{
  using GTr = boost::graph_traits<TM>;
  hb = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::border_halfedge),
                                          GTr::null_halfedge());
  if(hb == GTr::null_halfedge()) {
    hb = longest_border_halfedge(tm, vpm);
    if(hb == GTr::null_halfedge())
      return Result(Status::No_border, "the mesh has no border; cut it into a disk first");
    return Result();
  }
  if(face(hb, tm) != GTr::null_face()) hb = opposite(hb, tm);
  if(face(hb, tm) != GTr::null_face())
    return Result(Status::Invalid_option, "border_halfedge is not on a border");
  return Result();
}

} // namespace internal

/// \ingroup PkgMeshParameterizationBorder
/// Maps one border loop of `tm` onto a border shape and writes the uv of its vertices; the other
/// vertices are left untouched. This is the first step of every fixed-border method; it is
/// public so that a user can fix the border once and run an own interior method.
///
/// \param tm a mesh with at least one border loop
/// \param uv the output uv map
/// \param np optional named parameters among those listed below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{border_halfedge}
///     \cgalParamDescription{a border halfedge of the loop to map}
///     \cgalParamDefault{a border halfedge of the longest loop (3D length)}
///   \cgalParamNEnd
///   \cgalParamNBegin{border_shape}
///     \cgalParamDescription{`Circle_border`, `Square_border`, `Rectangle_border`,
///       `Convex_polygon_border` or `Projected_border`, or a `std::variant` of some of them, to
///       choose at run time}
///     \cgalParamDefault{`Circle_border`}
///   \cgalParamNEnd
///   \cgalParamNBegin{border_distribution}
///     \cgalParamDescription{`Uniform_distribution`, `Chord_length_distribution`, `Centripetal_distribution`, or a class with `double step(double length) const`, or a `std::variant` of such classes}
///     \cgalParamDefault{`Chord_length_distribution`}
///   \cgalParamNEnd
///   \cgalParamNBegin{corners}
///     \cgalParamDescription{a range of vertices put at the corners of a polygonal shape, in
///       border order; an empty range means the default}
///     \cgalParamDefault{the vertices nearest to the corners' fractions of the perimeter}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
///   \cgalParamNBegin{geom_traits} \cgalParamDefault{the kernel of the vertex points} \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return `Status::No_border`, `Status::Invalid_option` (a halfedge that is not on a border),
///   `Status::Too_few_border_vertices`, `Status::Non_convex_polygon`, `Status::Border_not_simple`,
///   or success.
template <Triangle_face_graph TriangleMesh, typename UvMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
  requires Uv_map<UvMap, TriangleMesh>
Result map_border(const TriangleMesh& tm, UvMap uv,
                  const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using GT = typename boost::graph_traits<TriangleMesh>;
  using Kernel = typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type;
  using Uv_point = typename boost::property_traits<UvMap>::value_type;

  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  const Kernel gt = choose_parameter<Kernel>(get_parameter(np, CGAL::internal_np::geom_traits));
  typename GT::halfedge_descriptor hb;
  if(Result b = internal::choose_border_halfedge(tm, vpm, np, hb); !b) return b;
  const auto loop = border_loop_vertices(hb, tm);
  std::vector<std::array<double, 2>> loop_uv;
  Result r = internal::map_border_loop(
    tm, vpm, gt, loop, choose_parameter(get_parameter(np, internal_np::border_shape), Circle_border{}),
    choose_parameter(get_parameter(np, internal_np::border_distribution), Chord_length_distribution{}),
    np, loop_uv);
  if(!r) return r;
  for(std::size_t i = 0; i < loop.size(); ++i) put(uv, loop[i], Uv_point(loop_uv[i][0], loop_uv[i][1]));
  return r;
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_BORDER_BORDER_MAP_H
