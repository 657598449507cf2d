// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_IO_RENDER_TEXTURED_MESH_H
#define CGAL_MESH_PARAMETERIZATION_IO_RENDER_TEXTURED_MESH_H

/// \file render_textured_mesh.h
/// A small software rasterizer: two views of a 3D mesh textured with the checkerboard through
/// its uv map, written as one PNG picture. Squares that become long, wide or slanted on the
/// surface show stretch and shear at a glance, with no GPU, display or image library.

#include <CGAL/Mesh_parameterization/concepts.h>
#include <CGAL/Mesh_parameterization/internal/corner_uv.h>
#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>
#include <CGAL/Mesh_parameterization/IO/write_checkerboard_png.h>
#include <CGAL/Mesh_parameterization/IO/write_png.h>

#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace IO {

/// \ingroup PkgMeshParameterizationIO
/// The options of `write_textured_views_png()`.
struct Render_options
{
  int view_size = 512;   ///< width and height of each of the two views, in pixels
  int squares = 16;      ///< checker squares across the unit square of texture coordinates
  int supersampling = 2; ///< samples per pixel along x and along y, averaged (1: none; at most 8)
  /// Map the bounding box of the uv to the unit square (uniform scale and translation) before
  /// sampling, so that the size of the squares does not depend on the uv scale of a method.
  /// With `false`, the uv are the texture coordinates as they are, as in a viewer of the OBJ file.
  bool fit_uv = true;
  double second_view_azimuth = 60;   ///< degrees the second view turns about the up axis
  double second_view_elevation = 20; ///< degrees the second view looks down from above
  double margin = 0.04;  ///< part of the view width left free on each side of the mesh
  /// Draw the silhouette one pixel wide in dark grey: a shaded light square may have just the
  /// grey of the background, and the outline of the mesh must not vanish there.
  bool outline = true;
  std::array<unsigned char, 3> background{205, 205, 205}; ///< light grey
};

namespace internal {

// One triangle to draw, in doubles; a face of more than three sides becomes a fan of them.
// `textured` is false when a corner has a non-finite uv.
struct Render_triangle
{
  std::array<Eigen::Vector3d, 3> p;
  std::array<std::array<double, 2>, 3> st;
  bool textured = true;
  bool marked = false;
  bool flat = false;                ///< drawn in `color` instead of the checkerboard
  std::array<double, 3> color{};
  bool valued = false;              ///< drawn in the colour of `value` (in [-1, 1]) at each sample
  std::array<double, 3> value{};
};

// The colour of a value in [-1, 1]: blue through white to red, with a dark line at every tenth of
// the range (the level sets of the function, to read its shape where the shading is flat).
inline std::array<double, 3> diverging_color(double t)
{
  t = std::clamp(t, -1., 1.);
  const double a = std::abs(t);
  std::array<double, 3> c = t < 0 ? std::array<double, 3>{255 * (1 - 0.8 * a), 255 * (1 - 0.6 * a), 255}
                                   : std::array<double, 3>{255, 255 * (1 - 0.75 * a), 255 * (1 - 0.8 * a)};
  const double band = (t + 1) * 10, f = band - std::floor(band);
  if(f < 0.03 || f > 0.97)
    for(double& x : c) x *= 0.45;
  return c;
}

// An orthonormal frame of an orthographic camera: `toward` points from the mesh to the viewer.
struct Camera
{
  Eigen::Vector3d right, up, toward;
};

// The default view looks along the direction of least spread of the vertices (eigenvector of the
// smallest eigenvalue of their covariance), where a disk-like mesh shows most of itself. Its sign
// puts the mean face normal (`area_vector`) towards the viewer, so that an open surface shows its
// front; when that is not meaningful (a closed or folded mesh) the largest coordinate of the
// direction is made positive, arbitrary but deterministic. Up is the world axis y (else z)
// projected on the screen, which keeps upright meshes upright. The second view turns about the
// up axis and looks slightly from above.
inline std::array<Camera, 2> view_cameras(const std::vector<Eigen::Vector3d>& points,
                                          const Eigen::Vector3d& area_vector, double total_area,
                                          const Render_options& options)
{
  Eigen::Vector3d toward(0, 0, 1);
  if(points.size() >= 3) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for(const auto& p : points) mean += p;
    mean /= double(points.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for(const auto& p : points) cov += (p - mean) * (p - mean).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov);
    if(solver.info() == Eigen::Success && solver.eigenvectors().col(0).allFinite())
      toward = solver.eigenvectors().col(0).normalized(); // eigenvalues are sorted increasingly
  }
  const double along = area_vector.dot(toward);
  Eigen::Index k;
  toward.cwiseAbs().maxCoeff(&k);
  if(std::abs(along) > 0.01 * total_area ? along < 0 : toward[k] < 0) toward = -toward;

  // |y . toward| < 0.9 or |z . toward| < 0.9 since toward is a unit vector
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  if(std::abs(toward.y()) < 0.9) up = Eigen::Vector3d::UnitY();
  up = (up - up.dot(toward) * toward).normalized();
  const Camera first{up.cross(toward), up, toward};

  const double degree = 3.14159265358979323846 / 180;
  const double az = options.second_view_azimuth * degree;
  const double el = options.second_view_elevation * degree;
  const Eigen::Vector3d level = std::cos(az) * toward + std::sin(az) * first.right;
  const Eigen::Vector3d toward2 = std::cos(el) * level + std::sin(el) * up;
  Eigen::Vector3d up2 = up - up.dot(toward2) * toward2;
  up2 = up2.norm() > 1e-6 ? up2.normalized() : Eigen::Vector3d(-level); // looking straight down
  return {first, Camera{up2.cross(toward2), up2, toward2}};
}

// A square RGB image with a z-buffer, drawn at `supersampling` × the resolution of a view.
struct Sample_buffer
{
  int size;
  std::vector<unsigned char> rgb;
  std::vector<double> depth; // towards the viewer; -infinity where nothing is drawn

  Sample_buffer(int n, const std::array<unsigned char, 3>& background)
    : size(n), depth(std::size_t(n) * std::size_t(n), -std::numeric_limits<double>::infinity())
  {
    rgb.reserve(3 * depth.size());
    for(std::size_t i = 0; i < depth.size(); ++i)
      rgb.insert(rgb.end(), background.begin(), background.end());
  }
  std::size_t index(int x, int y) const
  {
    return std::size_t(y) * std::size_t(size) + std::size_t(x);
  }
  bool covered(int x, int y) const
  {
    return x >= 0 && y >= 0 && x < size && y < size &&
           depth[index(x, y)] > -std::numeric_limits<double>::infinity();
  }
};

// Draws `tri` as `cam` sees it, `scale` samples per unit of length, the origin in the middle.
// In an orthographic view the screen position is an affine function of the point of a triangle,
// so interpolating uv and depth linearly in screen space is exact.
inline void draw_triangle(Sample_buffer& buf, const Render_triangle& tri, const Camera& cam,
                          double scale, const Render_options& options)
{
  std::array<Eigen::Vector3d, 3> q; // x right and y down, in samples; z towards the viewer
  for(int k = 0; k < 3; ++k) {
    const Eigen::Vector3d& d = tri.p[k];
    q[k] = {buf.size / 2. + d.dot(cam.right) * scale, buf.size / 2. - d.dot(cam.up) * scale,
            d.dot(cam.toward)};
    if(!q[k].allFinite()) return;
  }
  auto edge = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b, double x, double y) {
    return (b.x() - a.x()) * (y - a.y()) - (b.y() - a.y()) * (x - a.x());
  };
  const double area = edge(q[0], q[1], q[2].x(), q[2].y());
  if(!(std::abs(area) > 1e-12)) return; // seen edge-on, or degenerate

  // Lambert shading with a headlight, plus ambient so that the checker stays readable on faces
  // seen at a grazing angle; back faces darker, to tell the inside of a surface from its outside.
  const Eigen::Vector3d normal = (tri.p[1] - tri.p[0]).cross(tri.p[2] - tri.p[0]).normalized();
  const double cosine = normal.dot(cam.toward), ambient = 0.3;
  if(!std::isfinite(cosine)) return;
  const double shade = (ambient + (1 - ambient) * std::abs(cosine)) * (cosine >= 0 ? 1. : 0.7);

  auto range = [&](int axis) { // the samples of the bounding box, clipped to the buffer
    const double lo = std::min({q[0][axis], q[1][axis], q[2][axis]});
    const double hi = std::max({q[0][axis], q[1][axis], q[2][axis]});
    return std::array<int, 2>{int(std::clamp(std::floor(lo), 0., double(buf.size))),
                              int(std::clamp(std::ceil(hi), -1., buf.size - 1.))};
  };
  const auto [x0, x1] = range(0);
  const auto [y0, y1] = range(1);
  const double eps = -1e-9; // a sample on a shared edge goes to both faces: no cracks
  for(int y = y0; y <= y1; ++y)
    for(int x = x0; x <= x1; ++x) {
      const double px = x + 0.5, py = y + 0.5;
      const double w0 = edge(q[1], q[2], px, py) / area, w1 = edge(q[2], q[0], px, py) / area;
      const double w2 = 1 - w0 - w1;
      const std::size_t i = buf.index(x, y);
      const double z = w0 * q[0].z() + w1 * q[1].z() + w2 * q[2].z();
      if(w0 < eps || w1 < eps || w2 < eps || !(z > buf.depth[i])) continue;
      buf.depth[i] = z;
      std::array<double, 3> c{150, 150, 150}; // untextured grey
      if(tri.flat)
        c = tri.color;
      else if(tri.valued)
        c = diverging_color(w0 * tri.value[0] + w1 * tri.value[1] + w2 * tri.value[2]);
      else if(tri.textured) {
        const double s = w0 * tri.st[0][0] + w1 * tri.st[1][0] + w2 * tri.st[2][0];
        const double t = w0 * tri.st[0][1] + w1 * tri.st[1][1] + w2 * tri.st[2][1];
        const auto texel = checkerboard_color(s, t, options.squares);
        c = {double(texel[0]), double(texel[1]), double(texel[2])};
      }
      if(tri.marked) // tinted, not painted over: the checker still shows how a flipped face maps
        c = {0.4 * c[0] + 0.6 * 230, 0.4 * c[1] + 0.6 * 20, 0.4 * c[2] + 0.6 * 20};
      for(std::size_t k = 0; k < 3; ++k)
        buf.rgb[3 * i + k] = static_cast<unsigned char>(std::lround(std::min(c[k] * shade, 255.)));
    }
}

// Dark grey on the drawn samples that are within `width` samples of an undrawn one.
inline void draw_silhouette(Sample_buffer& buf, int width)
{
  std::vector<std::size_t> rim;
  for(int y = 0; y < buf.size; ++y)
    for(int x = 0; x < buf.size; ++x)
      if(buf.covered(x, y) && !(buf.covered(x - width, y) && buf.covered(x + width, y) &&
                                buf.covered(x, y - width) && buf.covered(x, y + width)))
        rim.push_back(buf.index(x, y));
  for(std::size_t i : rim) std::fill_n(buf.rgb.begin() + std::ptrdiff_t(3 * i), 3, 60);
}

// The faces of `tm` as triangles with their corner uv, and the bounding box of the finite uv.
template <typename TriangleMesh, typename UvMap, typename VertexPointMap, typename FaceRange>
std::vector<Render_triangle> render_triangles(const TriangleMesh& tm, const UvMap& uv,
                                              const VertexPointMap& vpm, const FaceRange& marked,
                                              std::array<double, 4>& uv_box)
{
  namespace MPi = Mesh_parameterization::internal;
  auto is_marked = MPi::face_map<bool>(tm, false);
  for(auto f : marked) put(is_marked, f, true);
  const double inf = std::numeric_limits<double>::infinity();
  uv_box = {inf, inf, -inf, -inf}; // umin, vmin, umax, vmax
  std::vector<Render_triangle> tris;
  for(auto f : faces(tm)) {
    std::vector<Eigen::Vector3d> p;
    std::vector<std::array<double, 2>> st;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
      const auto x = MPi::to_array(get(vpm, target(h, tm)));
      p.emplace_back(x[0], x[1], x[2]);
      st.push_back(MPi::corner_uv(tm, uv, h));
    }
    if(std::any_of(p.begin(), p.end(), [](const auto& x) { return !x.allFinite(); })) continue;
    for(std::size_t k = 1; k + 1 < p.size(); ++k) {
      Render_triangle t{{p[0], p[k], p[k + 1]}, {st[0], st[k], st[k + 1]}, true, get(is_marked, f)};
      for(const auto& c : t.st)
        t.textured = t.textured && std::isfinite(c[0]) && std::isfinite(c[1]);
      if(t.textured)
        for(const auto& c : t.st)
          uv_box = {std::min(uv_box[0], c[0]), std::min(uv_box[1], c[1]),
                    std::max(uv_box[2], c[0]), std::max(uv_box[3], c[1])};
      tris.push_back(t);
    }
  }
  return tris;
}

// The two views of the triangles `tris` of `tm` side by side (see write_textured_views_png()),
// RGB, 2 view_size pixels wide and view_size high.
template <typename TriangleMesh, typename VertexPointMap>
std::vector<unsigned char> render_views(const TriangleMesh& tm, const VertexPointMap& vpm,
                                        std::vector<Render_triangle>& tris, const Render_options& options)
{
  const int n = options.view_size, ss = std::clamp(options.supersampling, 1, 8);
  // The bounding sphere, around the centre of the bounding box. Everything is moved into the
  // unit ball, so that products of coordinates (covariance, normals) cannot overflow.
  std::vector<Eigen::Vector3d> points;
  for(auto v : vertices(tm)) {
    const auto x = Mesh_parameterization::internal::to_array(get(vpm, v));
    if(const Eigen::Vector3d p(x[0], x[1], x[2]); p.allFinite()) points.push_back(p);
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
  if(!points.empty()) lo = hi = points.front();
  for(const auto& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const Eigen::Vector3d centre = lo / 2 + hi / 2;
  double radius = 0;
  for(const auto& p : points) radius = std::max(radius, (p - centre).stableNorm());
  if(!(radius > 0) || !std::isfinite(radius)) radius = 1;
  for(auto& p : points) p = (p - centre) / radius;
  for(auto& t : tris)
    for(auto& p : t.p) p = (p - centre) / radius;

  // the mean face normal and the cameras
  Eigen::Vector3d area_vector = Eigen::Vector3d::Zero();
  double total_area = 0;
  for(const auto& t : tris)
    if(const Eigen::Vector3d a = (t.p[1] - t.p[0]).cross(t.p[2] - t.p[0]); a.allFinite())
      area_vector += a, total_area += a.norm();
  const auto cameras = view_cameras(points, area_vector, total_area, options);

  // each view drawn at ss × the resolution, then each block of ss × ss samples averaged
  const double margin = std::clamp(options.margin, 0., 0.45);
  std::vector<unsigned char> image(3 * std::size_t(2 * n) * std::size_t(n));
  for(int view = 0; view < 2; ++view) {
    Sample_buffer buf(n * ss, options.background);
    const double scale = buf.size * (1 - 2 * margin) / 2;
    for(const auto& t : tris) draw_triangle(buf, t, cameras[view], scale, options);
    if(options.outline) draw_silhouette(buf, ss);
    for(int y = 0; y < n; ++y)
      for(int x = 0; x < n; ++x)
        for(std::size_t k = 0; k < 3; ++k) {
          int sum = 0;
          for(int dy = 0; dy < ss; ++dy)
            for(int dx = 0; dx < ss; ++dx)
              sum += buf.rgb[3 * buf.index(x * ss + dx, y * ss + dy) + k];
          const std::size_t pixel = std::size_t(y) * std::size_t(2 * n) + std::size_t(view * n + x);
          image[3 * pixel + k] = static_cast<unsigned char>((sum + ss * ss / 2) / (ss * ss));
        }
  }
  return image;
}

// The two views of the triangles `tris` of `tm`, written to `filename`.
template <typename TriangleMesh, typename VertexPointMap>
bool write_views_png(const std::string& filename, const TriangleMesh& tm, const VertexPointMap& vpm,
                     std::vector<Render_triangle>& tris, const Render_options& options)
{
  return write_png(filename, 2 * options.view_size, options.view_size, render_views(tm, vpm, tris, options));
}

} // namespace internal

/// \ingroup PkgMeshParameterizationIO
/// Writes to the PNG file `filename` a picture of `tm` textured with the checkerboard of
/// `write_checkerboard_png()` through the uv map `uv`: two views side by side, each
/// `options.view_size` pixels square (1024 × 512 by default). The left view looks at the mesh
/// along its direction of least spread, from the side its mean face normal points to, with the
/// y axis (or else z) up; the right one is turned by `options.second_view_azimuth` degrees about
/// the up axis and looks down by `options.second_view_elevation` degrees. Both are orthographic
/// and show the bounding sphere of the mesh at the same scale, shaded with a headlight; back
/// faces are darker. The faces of `marked` (for instance the flipped or overlapping ones) are
/// tinted red.
///
/// `uv` may be keyed by vertices or by corners (a `Corner_uv_map`), so that a map with seams is
/// drawn with its seams. Faces with a non-finite point are left out, faces with a non-finite uv
/// are drawn untextured in grey, faces of more than three sides as triangle fans. An empty mesh
/// gives a picture of the background. Returns `false` if `options.view_size` is not positive or
/// if the file cannot be written.
template <Triangle_face_graph TriangleMesh, typename UvMap, typename VertexPointMap,
          typename FaceRange =
            std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor>>
  requires Readable_uv_map<UvMap, TriangleMesh> && Vertex_point_map<VertexPointMap, TriangleMesh>
bool write_textured_views_png(const std::string& filename, const TriangleMesh& tm, const UvMap& uv,
                              const VertexPointMap& vpm, const FaceRange& marked = {},
                              const Render_options& options = {})
{
  if(options.view_size <= 0) return false;

  std::array<double, 4> box;
  std::vector<internal::Render_triangle> tris =
    internal::render_triangles(tm, uv, vpm, marked, box);
  if(options.fit_uv && box[0] <= box[2]) {
    const double extent = std::max(box[2] - box[0], box[3] - box[1]);
    const double s = extent > 0 && std::isfinite(extent) ? 1 / extent : 1.;
    for(auto& t : tris)
      for(auto& c : t.st) c = {(c[0] - box[0]) * s, (c[1] - box[1]) * s};
  }

  return internal::write_views_png(filename, tm, vpm, tris, options);
}

/// \ingroup PkgMeshParameterizationIO
/// Writes to the PNG file `filename` the two views of `write_textured_views_png()` of `tm` with
/// each face in the colour of its chart (`face_chart_map`, a readable face property map of chart
/// ids, such as the output of `segment_into_charts()`) instead of a texture: hues spread by the
/// golden angle, so that charts with nearby ids differ. Returns `false` if `options.view_size`
/// is not positive or if the file cannot be written.
template <Triangle_face_graph TriangleMesh, typename FaceChartMap, typename VertexPointMap>
  requires Vertex_point_map<VertexPointMap, TriangleMesh>
bool write_chart_views_png(const std::string& filename, const TriangleMesh& tm, const FaceChartMap& face_chart_map,
                           const VertexPointMap& vpm, const Render_options& options = {})
{
  if(options.view_size <= 0) return false;
  std::vector<internal::Render_triangle> tris;
  for(auto f : faces(tm)) {
    std::vector<Eigen::Vector3d> p;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
      const auto x = Mesh_parameterization::internal::to_array(get(vpm, target(h, tm)));
      p.emplace_back(x[0], x[1], x[2]);
    }
    if(std::any_of(p.begin(), p.end(), [](const auto& x) { return !x.allFinite(); })) continue;
    // hue by the golden angle, fairly saturated and light: shading must still show the shape
    const double hue = std::fmod(double(get(face_chart_map, f)) * 0.618033988749895, 1.) * 6;
    const double x = 1 - std::abs(std::fmod(hue, 2.) - 1);
    std::array<double, 3> rgb;
    switch(int(hue)) {
      case 0: rgb = {1, x, 0}; break;
      case 1: rgb = {x, 1, 0}; break;
      case 2: rgb = {0, 1, x}; break;
      case 3: rgb = {0, x, 1}; break;
      case 4: rgb = {x, 0, 1}; break;
      default: rgb = {1, 0, x}; break;
    }
    internal::Render_triangle t;
    t.flat = true;
    for(int k = 0; k < 3; ++k) t.color[k] = 255 * (0.35 + 0.65 * rgb[k]);
    for(std::size_t k = 1; k + 1 < p.size(); ++k) {
      t.p = {p[0], p[k], p[k + 1]};
      tris.push_back(t);
    }
  }
  return internal::write_views_png(filename, tm, vpm, tris, options);
}

/// \ingroup PkgMeshParameterizationIO
/// Writes to the PNG file `filename` the two views of `write_textured_views_png()` of `tm` once
/// for each function of `functions`, one pair of views under the other (`2 view_size` pixels wide
/// and `functions.size() view_size` high), each face coloured by the values of the function at its
/// vertices, interpolated: blue for negative values, white for zero, red for positive ones, scaled
/// by the largest absolute finite value of that function, with dark level lines at every tenth of
/// its range. It shows the eigenfunctions of `laplace_beltrami_eigenfunctions()`, or any scalar
/// field on the vertices (a distance, a curvature). Faces with a non-finite point are left out,
/// faces with a non-finite value drawn in grey. Returns `false` if `options.view_size` is not
/// positive, `functions` is empty, or the file cannot be written.
///
/// \tparam TriangleMesh a model of `Triangle_face_graph`
/// \tparam VertexValueMap a readable vertex property map whose values convert to `double`
/// \tparam VertexPointMap a model of `Vertex_point_map`
template <Triangle_face_graph TriangleMesh, typename VertexValueMap, typename VertexPointMap>
  requires Vertex_point_map<VertexPointMap, TriangleMesh>
bool write_vertex_function_views_png(const std::string& filename, const TriangleMesh& tm,
                                     const std::vector<VertexValueMap>& functions, const VertexPointMap& vpm,
                                     const Render_options& options = {})
{
  if(options.view_size <= 0 || functions.empty()) return false;
  std::vector<unsigned char> image;
  for(const VertexValueMap& values : functions) {
    double largest = 0;
    for(auto v : vertices(tm))
      if(const double x = double(get(values, v)); std::isfinite(x)) largest = std::max(largest, std::abs(x));
    const double scale = largest > 0 ? 1 / largest : 1.;
    std::vector<internal::Render_triangle> tris;
    for(auto f : faces(tm)) {
      std::vector<Eigen::Vector3d> p;
      std::vector<double> value;
      for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
        const auto x = Mesh_parameterization::internal::to_array(get(vpm, target(h, tm)));
        p.emplace_back(x[0], x[1], x[2]);
        value.push_back(double(get(values, target(h, tm))) * scale);
      }
      if(std::any_of(p.begin(), p.end(), [](const auto& x) { return !x.allFinite(); })) continue;
      const bool finite = std::all_of(value.begin(), value.end(), [](double x) { return std::isfinite(x); });
      for(std::size_t k = 1; k + 1 < p.size(); ++k) {
        internal::Render_triangle t;
        t.p = {p[0], p[k], p[k + 1]};
        t.textured = false;
        t.valued = finite;
        t.value = {finite ? value[0] : 0., finite ? value[k] : 0., finite ? value[k + 1] : 0.};
        tris.push_back(t);
      }
    }
    const std::vector<unsigned char> views = internal::render_views(tm, vpm, tris, options);
    image.insert(image.end(), views.begin(), views.end());
  }
  return write_png(filename, 2 * options.view_size, int(functions.size()) * options.view_size, image);
}

} // namespace IO
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
