// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_IO_INTERNAL_READ_OBJ_H
#define CGAL_MESH_PARAMETERIZATION_IO_INTERNAL_READ_OBJ_H

// The OBJ reader: `v x y z` (what follows, w or a colour, is ignored), `vt u v` when the texture
// coordinates are asked for, `f` with corners `v`, `v/vt`, `v//vn` or `v/vt/vn` (1-based, negative
// counts back from the last one read), '#' comments; every other line (vn, g, o, s, usemtl,
// mtllib, l, ...) is ignored. Polygons of any degree are kept.

#include <CGAL/Mesh_parameterization/IO/internal/polygon_soup.h>
#include <CGAL/Mesh_parameterization/IO/internal/scan_text.h>

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace IO {
namespace internal {

// The texture coordinates of an OBJ file: the `vt` lines, and the `vt` of every corner of the soup.
struct Obj_texture
{
  std::vector<std::array<double, 2>> uv;
  std::vector<std::size_t> corner_uv;
};

// One index of a face corner at `p`: 1-based, negative from the end of the `count` read so far;
// false if malformed, 0, or before the first one. A positive index may name a later vertex (CGAL
// reads such files); the soup check tells when it names none.
inline bool parse_obj_index(const char*& p, const char* end, std::size_t count, std::size_t& index)
{
  std::int64_t i = 0;
  if(!parse_signed(p, end, i) || i == 0) return false;
  if(i > 0) {
    index = std::size_t(i - 1);
    return true;
  }
  const std::uint64_t back = std::uint64_t(-(i + 1)); // no overflow for the smallest i
  if(back >= count) return false;
  index = std::size_t(count - back - 1);
  return true;
}

// Reads the OBJ text; with `texture`, also the `vt` lines and the `vt` of every corner, which
// every corner must then have.
inline Read_result read_obj(const std::string& filename, std::string_view text, Polygon_soup& soup,
                            Obj_texture* texture = nullptr)
{
  Text_scanner in(text, '#');
  auto bad = [&](const std::string& why) {
    return soup_error(Status::Unreadable_input, filename, "line " + std::to_string(in.line()), why);
  };
  // the coordinates of a v or vt line; on failure `error` says why (no result is made per line)
  Read_result error;
  auto coordinates = [&](double* x, int n, const char* what) {
    for(int c = 0; c < n; ++c) {
      if(in.at_line_end()) {
        error = bad(std::string(what) + " needs " + std::to_string(n) + " coordinates, this line has " + std::to_string(c));
        return false;
      }
      std::string_view token;
      const Number r = in.real(x[c], token);
      if(r == Number::malformed) error = bad(quote_token(token) + " is not a number");
      if(r == Number::non_finite)
        error = soup_error(Status::Non_finite_coordinates, filename, "line " + std::to_string(in.line()),
                           "a coordinate is not finite (NaN, infinite, or too large for a double)");
      if(r != Number::ok) return false;
    }
    return true;
  };
  for(; !in.at_end(); in.next_line()) {
    const std::string_view key = in.token();
    if(key == "v") {
      double x[3];
      if(!coordinates(x, 3, "a vertex")) return error;
      soup.points.push_back({x[0], x[1], x[2]});
    } else if(key == "vt" && texture != nullptr) {
      double x[2];
      if(!coordinates(x, 2, "a texture coordinate")) return error;
      texture->uv.push_back({x[0], x[1]});
    } else if(key == "f") {
      while(!in.at_line_end()) {
        const char*& p = in.cursor();
        const char* corner = p;
        std::size_t v = 0, t = 0, unused = 0;
        bool has_texture = false;
        bool ok = parse_obj_index(p, in.end(), soup.points.size(), v);
        if(ok && p != in.end() && *p == '/') {
          ++p;
          if(p != in.end() && *p != '/') {
            ok = parse_obj_index(p, in.end(), texture ? texture->uv.size() : std::size_t(-1), t);
            has_texture = true;
          }
          if(ok && p != in.end() && *p == '/') {
            ++p;
            ok = parse_obj_index(p, in.end(), std::size_t(-1), unused); // the normal, unused
          }
        }
        if(!ok || !in.ends_token()) {
          p = corner;
          return bad("bad face corner " + quote_token(in.token()) + " (v, v/vt, v//vn or v/vt/vn expected, indices from 1)");
        }
        if(texture != nullptr) {
          if(!has_texture) {
            p = corner;
            return bad("the face corner " + quote_token(in.token()) + " has no texture coordinate ('f v/vt' expected)");
          }
          texture->corner_uv.push_back(t);
        }
        soup.corners.push_back(v);
      }
      soup.end_face(in.line());
    }
  }
  // texture indices are checked at the end, as vertex indices are (a face may name a later one)
  if(texture != nullptr)
    for(std::size_t f = 0; f < soup.number_of_faces(); ++f)
      for(std::size_t k = soup.face_start[f]; k < soup.face_start[f + 1]; ++k)
        if(texture->corner_uv[k] >= texture->uv.size())
          return soup_error(Status::Unreadable_input, filename, soup.where(f),
                            "texture coordinate index " + std::to_string(texture->corner_uv[k] + 1) +
                              " is out of range (" + std::to_string(texture->uv.size()) + " vt lines)");
  return Read_result();
}

} // namespace internal
} // namespace IO
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
