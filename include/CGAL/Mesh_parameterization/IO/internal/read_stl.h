// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_IO_INTERNAL_READ_STL_H
#define CGAL_MESH_PARAMETERIZATION_IO_INTERNAL_READ_STL_H

// The STL reader, ASCII (`solid`, `facet ... vertex x y z ... endfacet`, `endsolid`) and binary
// (80 bytes of header, a count, 50 bytes per triangle). STL repeats the corners of every
// triangle: as CGAL's reader does, corners with the same coordinates are one vertex, numbered in
// the order they first appear (0 and -0 are the same coordinate; NaN never gets here).

#include <CGAL/Mesh_parameterization/IO/internal/polygon_soup.h>
#include <CGAL/Mesh_parameterization/IO/internal/scan_text.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace IO {
namespace internal {

// The triangles of `corner_points` (three corners each) as faces of `soup`, with their corners
// merged by coordinates: an open-addressing hash table of the points met so far, O(n).
inline void merge_stl_corners(const std::vector<std::array<double, 3>>& corner_points, Polygon_soup& soup)
{
  const std::size_t n = corner_points.size();
  auto bits = [](double x) {
    std::uint64_t b;
    x += 0.0; // -0 + 0 is +0: equal coordinates hash equally
    std::memcpy(&b, &x, sizeof b);
    return b;
  };
  std::size_t size = 16;
  while(size < 2 * n) size *= 2;
  const std::size_t none = std::size_t(-1);
  std::vector<std::size_t> table(size, none); // the vertex of each occupied slot
  soup.points.reserve(n / 4);
  soup.corners.resize(n);
  for(std::size_t k = 0; k < n; ++k) {
    const auto& p = corner_points[k];
    std::uint64_t h = bits(p[0]) * 0x9e3779b97f4a7c15ull;
    h = (h ^ (h >> 29) ^ bits(p[1])) * 0xbf58476d1ce4e5b9ull;
    h = (h ^ (h >> 31) ^ bits(p[2])) * 0x94d049bb133111ebull;
    std::size_t slot = std::size_t(h ^ (h >> 32)) & (size - 1);
    while(table[slot] != none && soup.points[table[slot]] != p) slot = (slot + 1) & (size - 1);
    if(table[slot] == none) {
      table[slot] = soup.points.size();
      soup.points.push_back(p);
    }
    soup.corners[k] = table[slot];
  }
  soup.face_start.reserve(n / 3 + 1);
  for(std::size_t f = 1; f <= n / 3; ++f) soup.face_start.push_back(3 * f);
}

inline Read_result read_ascii_stl(const std::string& filename, std::string_view text, Polygon_soup& soup)
{
  Text_scanner in(text, '\0');
  auto bad = [&](const std::string& why) {
    return soup_error(Status::Unreadable_input, filename, "line " + std::to_string(in.line()), why);
  };
  std::vector<std::array<double, 3>> corner_points;
  bool in_solid = false;
  for(;;) {
    in.skip_space();
    if(in.at_end()) {
      if(in_solid) return bad("the file ends before endsolid");
      break;
    }
    const std::string_view key = in.token();
    if(key == "solid" && !in_solid) {
      in_solid = true;
      in.next_line(); // the name
    } else if(key == "endsolid" && in_solid) {
      in_solid = false;
      in.next_line();
    } else if(key == "facet" && in_solid) {
      const std::size_t line = in.line();
      int count = 0;
      for(;;) {
        in.skip_space();
        if(in.at_end()) return bad("the file ends in a facet");
        const std::string_view word = in.token();
        if(word == "endfacet") break;
        if(word != "vertex") continue; // normal, outer loop, endloop
        if(count == 3) return bad("a facet with more than 3 vertices");
        std::array<double, 3> x;
        for(int c = 0; c < 3; ++c) {
          std::string_view token;
          in.skip_space();
          const Number r = in.at_end() ? Number::malformed : in.real(x[c], token);
          if(r == Number::malformed) return bad("a vertex needs 3 coordinates");
          if(r == Number::non_finite)
            return soup_error(Status::Non_finite_coordinates, filename, "line " + std::to_string(in.line()),
                              "a coordinate is not finite (NaN, infinite, or too large for a double)");
        }
        corner_points.push_back(x);
        ++count;
      }
      if(count != 3) return bad("a facet with " + std::to_string(count) + " vertices (3 expected)");
      soup.face_where.push_back(line);
    } else
      return bad("unexpected " + quote_token(key) + (in_solid ? " (facet or endsolid expected)" : " (solid expected)"));
  }
  merge_stl_corners(corner_points, soup);
  return Read_result();
}

inline float stl_float(const unsigned char* p)
{
  unsigned char b[4] = {p[0], p[1], p[2], p[3]};
  if constexpr(std::endian::native == std::endian::big) std::reverse(b, b + 4);
  float x;
  std::memcpy(&x, b, 4);
  return x;
}

inline Read_result read_binary_stl(const std::string& filename, std::string_view text, Polygon_soup& soup)
{
  soup.binary = true;
  if(text.size() < 84)
    return Read_result(Status::Unreadable_input, "'" + filename + "' is too short for a binary STL file (" +
                                                   std::to_string(text.size()) + " bytes, 84 at least)");
  const unsigned char* bytes = reinterpret_cast<const unsigned char*>(text.data());
  const std::uint32_t n = std::uint32_t(bytes[80]) | std::uint32_t(bytes[81]) << 8 | std::uint32_t(bytes[82]) << 16 |
                          std::uint32_t(bytes[83]) << 24;
  if(n > (text.size() - 84) / 50)
    return Read_result(Status::Unreadable_input,
                       "'" + filename + "' byte 80: the binary STL header announces " + std::to_string(n) +
                         " triangles, more than the " + std::to_string(text.size() - 84) + " bytes after it can hold");
  std::vector<std::array<double, 3>> corner_points(3 * std::size_t(n));
  soup.face_where.reserve(n);
  for(std::size_t t = 0; t < n; ++t) {
    const unsigned char* p = bytes + 84 + 50 * t + 12; // after the normal
    for(std::size_t c = 0; c < 9; ++c) {
      const double x = stl_float(p + 4 * c);
      if(!(x - x == 0))
        return Read_result(Status::Non_finite_coordinates, "'" + filename + "' face " + std::to_string(t) + " (byte " +
                                                             std::to_string(84 + 50 * t) + "): a coordinate is not finite (NaN or infinite)");
      corner_points[3 * t + c / 3][c % 3] = x;
    }
    soup.face_where.push_back(84 + 50 * t);
  }
  merge_stl_corners(corner_points, soup);
  return Read_result();
}

// An ASCII file starts with "solid"; binary files may too (some writers put it in their header),
// so one that starts with it but does not parse as ASCII is read as binary when its size is that
// of a binary file.
inline Read_result read_stl(const std::string& filename, std::string_view text, Polygon_soup& soup)
{
  std::size_t first = 0;
  while(first < text.size() && is_space(text[first])) ++first;
  if(first == text.size()) return Read_result(); // nothing: no face
  const bool solid = text.substr(first, 5) == "solid" && (first + 5 == text.size() || is_space(text[first + 5]));
  if(!solid) return read_binary_stl(filename, text, soup);
  Read_result r = read_ascii_stl(filename, text, soup);
  if(!r && text.size() >= 84) {
    const unsigned char* b = reinterpret_cast<const unsigned char*>(text.data());
    const std::uint64_t n = std::uint64_t(b[80]) | std::uint64_t(b[81]) << 8 | std::uint64_t(b[82]) << 16 |
                            std::uint64_t(b[83]) << 24;
    if(84 + 50 * n == text.size()) {
      soup = Polygon_soup();
      return read_binary_stl(filename, text, soup);
    }
  }
  return r;
}

} // namespace internal
} // namespace IO
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
