// The bytes of OFF, OBJ, PLY and STL files of a polygon soup, written independently of the
// readers under test (and of CGAL's writers, which know one PLY layout only), for the reader tests,
// the fuzzer's seeds and the I/O benchmark; and a validity check that allows isolated vertices.
#ifndef MP_TEST_MESH_FILES_H
#define MP_TEST_MESH_FILES_H

#include <CGAL/boost/graph/helpers.h>

#include <array>
#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace mp_test {

struct Soup
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<std::size_t>> faces;
};

// A disk of (n - 1)^2 quads split into triangles, with coordinates that floats hold exactly.
inline Soup grid_disk(int n)
{
  Soup s;
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) s.points.push_back({i / 4.0, j / 8.0, ((i * j) % 5) / 16.0});
  for(int j = 0; j + 1 < n; ++j)
    for(int i = 0; i + 1 < n; ++i) {
      const std::size_t a = std::size_t(j * n + i), b = a + 1, c = a + std::size_t(n), d = c + 1;
      s.faces.push_back({a, b, d});
      s.faces.push_back({a, d, c});
    }
  return s;
}

inline Soup tetrahedron()
{
  return Soup{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}};
}

inline Soup quad_cube()
{
  Soup s;
  for(int k = 0; k < 8; ++k) s.points.push_back({double(k & 1), double((k >> 1) & 1), double((k >> 2) & 1)});
  s.faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  return s;
}

// the shortest text that reads back as x
inline std::string number_text(double x)
{
  char digits[32];
  return std::string(digits, std::to_chars(digits, digits + sizeof digits, x).ptr);
}

inline std::string off_text(const Soup& s, const std::string& header = "OFF")
{
  std::string t = header + "\n# a comment\n" + std::to_string(s.points.size()) + " " + std::to_string(s.faces.size()) + " 0\n";
  // what the header announces after the coordinates: normals, a colour, texture coordinates
  const std::string extra = std::string(header.find('N') != std::string::npos ? " 0 0 1" : "") +
                            (header.find('C') != std::string::npos ? " 255 0 0" : "") +
                            (header.find("ST") != std::string::npos ? " 0.5 0.5" : "");
  for(const auto& p : s.points) t += number_text(p[0]) + " " + number_text(p[1]) + " " + number_text(p[2]) + extra + "\n";
  for(const auto& f : s.faces) {
    t += std::to_string(f.size());
    for(std::size_t v : f) t += " " + std::to_string(v);
    t += "\n";
  }
  return t;
}

// corner styles: 0 "v", 1 "v/vt", 2 "v//vn", 3 "v/vt/vn", 4 negative "v/vt"; the vt of a vertex
// is its x and y
inline std::string obj_text(const Soup& s, int style)
{
  std::string t = "# test\no mesh\n";
  for(const auto& p : s.points) t += "v " + number_text(p[0]) + " " + number_text(p[1]) + " " + number_text(p[2]) + "\n";
  for(const auto& p : s.points) t += "vt " + number_text(p[0]) + " " + number_text(p[1]) + "\n";
  t += "vn 0 0 1\ns off\n";
  const long long n = (long long)(s.points.size());
  for(const auto& f : s.faces) {
    t += "f";
    for(std::size_t v : f) {
      const std::string i = std::to_string(v + 1), neg = std::to_string((long long)(v) - n);
      t += " " + (style == 0 ? i : style == 1 ? i + "/" + i : style == 2 ? i + "//1" : style == 3 ? i + "/" + i + "/1"
                                                                                     : neg + "/" + neg);
    }
    t += "\n";
  }
  return t;
}

inline std::string ply_ascii(const Soup& s)
{
  std::string t = "ply\nformat ascii 1.0\ncomment test\nelement vertex " + std::to_string(s.points.size()) +
                  "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\n"
                  "element face " + std::to_string(s.faces.size()) +
                  "\nproperty list uchar int vertex_indices\nproperty float quality\nend_header\n";
  for(const auto& p : s.points) t += number_text(p[0]) + " " + number_text(p[1]) + " " + number_text(p[2]) + " 255\n";
  for(const auto& f : s.faces) {
    t += std::to_string(f.size());
    for(std::size_t v : f) t += " " + std::to_string(v);
    t += " 0.5\n";
  }
  return t;
}

// The layouts of binary PLY files that the readers must take.
struct Ply_layout
{
  bool big_endian = false;
  bool double_coordinates = false; // float otherwise
  int count_bytes = 1;             // uchar, ushort or uint
  int index_bytes = 4;             // int (4) or ushort (2)
  bool extra_element = false;      // an "edge" element between the vertices and the faces
};

template <typename T>
void put_binary(std::string& t, T x, bool big_endian)
{
  char b[sizeof(T)];
  std::memcpy(b, &x, sizeof(T));
  if(big_endian != (std::endian::native == std::endian::big))
    for(std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  t.append(b, sizeof(T));
}

inline std::string ply_binary(const Soup& s, const Ply_layout& l)
{
  const char* count_type = l.count_bytes == 1 ? "uchar" : l.count_bytes == 2 ? "ushort" : "uint";
  std::string t = std::string("ply\nformat ") + (l.big_endian ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\nelement vertex " + std::to_string(s.points.size()) + "\nproperty " +
                  (l.double_coordinates ? "double" : "float") + " x\nproperty " +
                  (l.double_coordinates ? "double" : "float") + " y\nproperty short flags\nproperty " +
                  (l.double_coordinates ? "double" : "float") + " z\n";
  if(l.extra_element) t += "element edge 1\nproperty int vertex1\nproperty int vertex2\n";
  t += "element face " + std::to_string(s.faces.size()) + "\nproperty list " + count_type + " " +
       (l.index_bytes == 4 ? "int" : "ushort") + " vertex_indices\nproperty list uchar float texcoord\nend_header\n";
  for(const auto& p : s.points)
    for(int c = 0; c < 3; ++c) {
      if(l.double_coordinates) put_binary(t, p[c], l.big_endian);
      else put_binary(t, float(p[c]), l.big_endian);
      if(c == 1) put_binary(t, std::int16_t(-3), l.big_endian);
    }
  if(l.extra_element) {
    put_binary(t, std::int32_t(0), l.big_endian);
    put_binary(t, std::int32_t(1), l.big_endian);
  }
  for(const auto& f : s.faces) {
    if(l.count_bytes == 1) put_binary(t, std::uint8_t(f.size()), l.big_endian);
    else if(l.count_bytes == 2) put_binary(t, std::uint16_t(f.size()), l.big_endian);
    else put_binary(t, std::uint32_t(f.size()), l.big_endian);
    for(std::size_t v : f) {
      if(l.index_bytes == 4) put_binary(t, std::int32_t(v), l.big_endian);
      else put_binary(t, std::uint16_t(v), l.big_endian);
    }
    put_binary(t, std::uint8_t(2), l.big_endian);
    put_binary(t, 0.25f, l.big_endian);
    put_binary(t, 0.75f, l.big_endian);
  }
  return t;
}

// An OFF file of one face of n vertices whose last is its first (a repeated vertex).
inline std::string huge_face_off(std::size_t n)
{
  std::string off = "OFF\n" + std::to_string(n) + " 1 0\n";
  for(std::size_t i = 0; i < n; ++i) off += std::to_string(i) + " " + std::to_string(i % 7) + " 0\n";
  off += std::to_string(n);
  for(std::size_t i = 0; i + 1 < n; ++i) off += " " + std::to_string(i);
  return off + " 0\n";
}

// STL of a triangle soup: every corner written with its coordinates
inline std::string stl_ascii(const Soup& s)
{
  std::string t = "solid test\n";
  for(const auto& f : s.faces) {
    t += "  facet normal 0 0 1\n    outer loop\n";
    for(std::size_t v : f)
      t += "      vertex " + number_text(s.points[v][0]) + " " + number_text(s.points[v][1]) + " " +
           number_text(s.points[v][2]) + "\n";
    t += "    endloop\n  endfacet\n";
  }
  return t + "endsolid test\n";
}

inline std::string stl_binary(const Soup& s, const std::string& header_text = "binary STL")
{
  std::string t = header_text;
  t.resize(80, ' ');
  put_binary(t, std::uint32_t(s.faces.size()), false);
  for(const auto& f : s.faces) {
    for(int c = 0; c < 3; ++c) put_binary(t, 0.0f, false);
    for(std::size_t v : f)
      for(int c = 0; c < 3; ++c) put_binary(t, float(s.points[v][c]), false);
    put_binary(t, std::uint16_t(0), false);
  }
  return t;
}

inline void write_file(const std::string& path, const std::string& bytes)
{
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), std::streamsize(bytes.size()));
}

// CGAL's validity check refuses isolated vertices, which a file may have (CGAL's readers keep
// them too): it runs on a copy without them.
template <typename SurfaceMesh>
bool is_valid_but_for_isolated_vertices(const SurfaceMesh& m)
{
  SurfaceMesh copy = m;
  for(auto v : copy.vertices())
    if(copy.is_isolated(v)) copy.remove_vertex(v);
  copy.collect_garbage();
  return CGAL::is_valid_polygon_mesh(copy);
}

} // namespace mp_test

#endif
