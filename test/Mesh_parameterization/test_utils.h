// Helpers shared by the test files: mesh types, file paths, generated meshes.
#ifndef MP_TEST_UTILS_H
#define MP_TEST_UTILS_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Mesh_parameterization/result.h>
#include <CGAL/Mesh_parameterization/solvers/eigen_solvers.h>

#include <boost/test/unit_test.hpp>

#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace mp_test {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_2 = Kernel::Point_2;
using Point_3 = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point_3>;
using vertex_descriptor = Mesh::Vertex_index;

// An LDL^T with only what Sparse_solver_traits requires, and refactor(): no Hermitian form (the
// methods solve their real systems) and no count of negative pivots (abf_plus_plus() takes no
// Newton step).
struct Plain_ldlt
{
  using Matrix = CGAL::Mesh_parameterization::Sparse_matrix;
  using Dense_matrix = CGAL::Mesh_parameterization::Dense_matrix;
  static constexpr bool requires_symmetric = true;
  CGAL::Mesh_parameterization::Eigen_simplicial_ldlt ldlt;
  bool factor(const Matrix& A) { return ldlt.factor(A); }
  bool refactor(const Matrix& A) { return ldlt.refactor(A); }
  bool solve(const Dense_matrix& B, Dense_matrix& X) { return ldlt.solve(B, X); }
  std::string_view name() const { return "plain LDLT"; }
};

// A method ran to its end and wrote its uv: a success, or a map its validity check found not
// valid (Status::Invalid_map). Either way the status must agree with the verdict.
inline boost::test_tools::assertion_result uv_written(const CGAL::Mesh_parameterization::Result& r)
{
  using CGAL::Mesh_parameterization::Status;
  boost::test_tools::assertion_result ok(r.status() == Status::Success || r.status() == Status::Invalid_map);
  if(ok && r.validity && (r.status() == Status::Success) != r.validity->is_valid()) ok = false;
  if(!ok) ok.message() << r.status() << ": " << r.message();
  return ok;
}

// a mesh of the bundled data/ folder
inline std::string data_file(const std::string& name) { return std::string(MP_TEST_DATA_DIR) + "/" + name; }
// a mesh of shared/data/meshes
inline std::string shared_file(const std::string& name) { return std::string(MP_SHARED_MESH_DIR) + "/" + name; }
inline bool shared_meshes_available() { return std::filesystem::exists(shared_file("MANIFEST.md")); }

// The precondition of a case over the large shared mesh set: without it, the case is reported as
// skipped by name, `BOOST_AUTO_TEST_CASE(name, *boost::unit_test::precondition(shared_set_present{}))`.
// A lone clone of the repository runs every other case, on the meshes of data/.
struct shared_set_present
{
  boost::test_tools::assertion_result operator()(boost::unit_test::test_unit_id) const
  {
    boost::test_tools::assertion_result present(shared_meshes_available());
    if(!present) present.message() << "the shared mesh set is not at " << MP_SHARED_MESH_DIR;
    return present;
  }
};

// the precondition of the cases that write to /dev/full (Linux), skipped by name elsewhere
struct full_device_present
{
  boost::test_tools::assertion_result operator()(boost::unit_test::test_unit_id) const
  {
    boost::test_tools::assertion_result present(std::filesystem::exists("/dev/full"));
    if(!present) present.message() << "no /dev/full on this system";
    return present;
  }
};

using Uv = Mesh::Property_map<vertex_descriptor, Point_2>;

// A vertex uv map named `name`, every uv (0, 0), whether it existed or not.
inline Uv fresh_uv(Mesh& m, const std::string& name = "v:uv")
{
  auto uv = m.add_property_map<vertex_descriptor, Point_2>(name, Point_2(0, 0)).first;
  for(auto v : vertices(m)) put(uv, v, Point_2(0, 0));
  return uv;
}

// A corner (halfedge) uv map named `name`, every uv (0, 0), whether it existed or not.
inline Mesh::Property_map<Mesh::Halfedge_index, Point_2> fresh_corner_uv(Mesh& m, const std::string& name = "h:uv")
{
  auto uv = m.add_property_map<Mesh::Halfedge_index, Point_2>(name, Point_2(0, 0)).first;
  for(auto h : halfedges(m)) put(uv, h, Point_2(0, 0));
  return uv;
}

// The mesh in the file `path` (OFF, OBJ, PLY, STL), empty if it cannot be read. Defined once, in
// test_main.cpp: CGAL's readers are long to compile.
Mesh read_mesh(const std::string& path);

// The open-disk meshes of shared/data/meshes (MANIFEST.md, category "open disk").
inline std::vector<std::string> shared_open_disks()
{
  return {"cat_head.obj", "blob.off", "nefertiti.off", "three_peaks.off", "hemisphere.obj",
          "mushroom.off", "nefertiti_9k.off", "maze.obj", "camelhead.off",
          "mannequin-devil.off", "face.obj"};
}

// a mesh of data/ if the repository ships it, else of the shared set
inline std::string mesh_file(const std::string& name)
{
  const std::string bundled = data_file(name);
  return std::filesystem::exists(bundled) ? bundled : shared_file(name);
}

// The paths of the open disks to test on: those data/ ships (a lone clone has them), and the
// others of the shared set when it is there. In the order of shared_open_disks().
inline std::vector<std::string> open_disks()
{
  std::vector<std::string> files;
  for(const auto& name : shared_open_disks()) {
    const std::string f = mesh_file(name);
    if(std::filesystem::exists(f)) files.push_back(f);
  }
  return files;
}

// the shared open disks that data/ does not ship
inline std::vector<std::string> shared_only_open_disks()
{
  std::vector<std::string> files;
  for(const auto& name : shared_open_disks())
    if(!std::filesystem::exists(data_file(name))) files.push_back(shared_file(name));
  return files;
}

// A triangulated disk: `rings` concentric rings around a center vertex, ring k with 6k vertices,
// z = height(x, y). Planar when height is zero.
template <typename Height>
Mesh make_disk(int rings, Height height, double jitter = 0.)
{
  Mesh m;
  std::vector<std::vector<vertex_descriptor>> ring(rings + 1);
  ring[0].push_back(m.add_vertex(Point_3(0, 0, height(0., 0.))));
  for(int k = 1; k <= rings; ++k) {
    for(int i = 0; i < 6 * k; ++i) {
      // jitter moves interior vertices by a fraction of the local spacing
      const double da = 2 * M_PI / (6 * k);
      const double a = da * i + (k < rings ? 0.3 * jitter * da * std::sin(7.0 * i + k) : 0.);
      const double r = (k + (k < rings ? 0.3 * jitter * std::cos(5.0 * i + 3.0 * k) : 0.)) / rings;
      const double x = r * std::cos(a), y = r * std::sin(a);
      ring[k].push_back(m.add_vertex(Point_3(x, y, height(x, y))));
    }
  }
  for(int k = 1; k <= rings; ++k) {
    const auto& in = ring[k - 1];
    const auto& out = ring[k];
    const int n_in = int(in.size()), n_out = int(out.size());
    // walk both rings together by angle
    int i = 0, j = 0;
    while(i < n_in || j < n_out) {
      const double a_in = (i + 1.0) / std::max(n_in, 1), a_out = (j + 1.0) / n_out;
      if(k == 1) {
        m.add_face(in[0], out[j], out[(j + 1) % n_out]);
        ++j;
        if(j == n_out) break;
        continue;
      }
      if(j < n_out && (i >= n_in || a_out <= a_in)) {
        m.add_face(in[i % n_in], out[j], out[(j + 1) % n_out]);
        ++j;
      } else {
        m.add_face(in[i % n_in], out[j % n_out], in[(i + 1) % n_in]);
        ++i;
      }
    }
  }
  return m;
}

inline Mesh make_planar_disk(int rings, double jitter = 0.)
{
  return make_disk(rings, [](double, double) { return 0.; }, jitter);
}

// An nx by ny grid of squares in the plane z = 0, each split into two triangles; squares for
// which skip(i, j) is true are left out. With wrap = true the grid is glued into a torus.
template <typename Skip>
Mesh make_grid(int nx, int ny, Skip skip, bool wrap = false)
{
  Mesh m;
  const int vx = wrap ? nx : nx + 1, vy = wrap ? ny : ny + 1;
  std::vector<vertex_descriptor> v(std::size_t(vx * vy));
  for(int j = 0; j < vy; ++j)
    for(int i = 0; i < vx; ++i) {
      if(wrap) {
        const double a = 2 * M_PI * i / nx, b = 2 * M_PI * j / ny;
        v[std::size_t(j * vx + i)] = m.add_vertex(
          Point_3((2 + std::cos(b)) * std::cos(a), (2 + std::cos(b)) * std::sin(a), std::sin(b)));
      } else {
        v[std::size_t(j * vx + i)] = m.add_vertex(Point_3(i, j, 0));
      }
    }
  auto at = [&](int i, int j) { return v[std::size_t((j % vy) * vx + (i % vx))]; };
  for(int j = 0; j < ny; ++j)
    for(int i = 0; i < nx; ++i) {
      if(skip(i, j)) continue;
      m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return m;
}

inline Mesh make_planar_grid(int n)
{
  return make_grid(n, n, [](int, int) { return false; });
}

// A closed surface of genus `holes`: the boundary of a plate of 4 * holes + 1 by 5 unit cubes,
// one cube thick, with a square hole through the middle row every four cubes. Each side of a
// cube on the boundary is split into `s` by `s` squares of two triangles, so that the flat parts
// have interior vertices; the sides meet at right angles, as a CAD part's do.
inline Mesh make_plate_with_holes(int holes, int s = 2)
{
  const int nx = 4 * holes + 1, ny = 5;
  auto solid = [&](int i, int j) {
    if(i < 0 || j < 0 || i >= nx || j >= ny) return false;
    return !(j == 2 && i % 4 == 2);
  };
  Mesh m;
  std::map<std::array<int, 3>, vertex_descriptor> at; // by coordinates in units of 1/s
  auto vertex = [&](std::array<int, 3> p) {
    auto [it, added] = at.try_emplace(p);
    if(added) it->second = m.add_vertex(Point_3(double(p[0]) / s, double(p[1]) / s, double(p[2]) / s));
    return it->second;
  };
  // the unit square at corner c spanned by u and v (u x v the outward normal), split s by s
  auto square = [&](std::array<int, 3> c, std::array<int, 3> u, std::array<int, 3> v) {
    for(int a = 0; a < s; ++a)
      for(int b = 0; b < s; ++b) {
        auto p = [&](int da, int db) {
          std::array<int, 3> q;
          for(int k = 0; k < 3; ++k) q[std::size_t(k)] = s * c[std::size_t(k)] + (a + da) * u[std::size_t(k)] + (b + db) * v[std::size_t(k)];
          return vertex(q);
        };
        m.add_face(p(0, 0), p(1, 0), p(1, 1));
        m.add_face(p(0, 0), p(1, 1), p(0, 1));
      }
  };
  for(int i = 0; i < nx; ++i)
    for(int j = 0; j < ny; ++j) {
      if(!solid(i, j)) continue;
      square({i, j, 1}, {1, 0, 0}, {0, 1, 0});     // top, normal +z
      square({i, j + 1, 0}, {1, 0, 0}, {0, -1, 0}); // bottom, normal -z
      if(!solid(i + 1, j)) square({i + 1, j, 0}, {0, 1, 0}, {0, 0, 1});     // +x
      if(!solid(i - 1, j)) square({i, j + 1, 0}, {0, -1, 0}, {0, 0, 1});    // -x
      if(!solid(i, j + 1)) square({i + 1, j + 1, 0}, {-1, 0, 0}, {0, 0, 1}); // +y
      if(!solid(i, j - 1)) square({i, j, 0}, {1, 0, 0}, {0, 0, 1});         // -y
    }
  return m;
}

} // namespace mp_test

#endif
