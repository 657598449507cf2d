// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_IO_INTERNAL_READ_OFF_H
#define CGAL_MESH_PARAMETERIZATION_IO_INTERNAL_READ_OFF_H

// The OFF reader: the header [ST][C][N][4]OFF, the numbers of vertices, faces and (ignored) edges,
// one vertex per line (x y z, or x y z w for 4OFF; what follows, normals, colours or texture
// coordinates, is ignored), one face per line (its degree, its vertex indices from 0, then an
// ignored colour), and '#' comments, as CGAL's reader takes them. Binary OFF, nOFF and SKEL are
// refused.

#include <CGAL/Mesh_parameterization/IO/internal/polygon_soup.h>
#include <CGAL/Mesh_parameterization/IO/internal/scan_text.h>

#include <cstdint>
#include <string>
#include <string_view>

namespace CGAL {
namespace Mesh_parameterization {
namespace IO {
namespace internal {

inline Read_result read_off(const std::string& filename, std::string_view text, Polygon_soup& soup)
{
  Text_scanner in(text, '#');
  auto bad = [&](const std::string& why) {
    return soup_error(Status::Unreadable_input, filename, "line " + std::to_string(in.line()), why);
  };
  in.skip_space();
  const std::string_view keyword = in.token();
  std::size_t j = 0;
  if(keyword.substr(0, 2) == "ST") j += 2;
  if(keyword.substr(j, 1) == "C") ++j;
  if(keyword.substr(j, 1) == "N") ++j;
  const bool homogeneous = keyword.substr(j, 1) == "4";
  if(homogeneous) ++j;
  const std::string_view kind = keyword.substr(j);
  if(kind == "nOFF" || kind == "SKEL" || kind == "4SKEL")
    return bad(quote_token(keyword) + " files (n-dimensional OFF, skeletons) are not read");
  if(kind != "OFF")
    return bad("not an OFF file: the first word is " + quote_token(keyword) + " (OFF, COFF, NOFF, 4OFF, ... expected)");
  in.skip_space();
  if(in.peek_token() == "BINARY") return bad("binary OFF files are not read (write binary PLY instead)");

  std::uint64_t n_vertices = 0, n_faces = 0, n_edges = 0;
  if(!in.unsigned_integer(n_vertices))
    return bad("the header needs the numbers of vertices, faces and edges, not " + quote_token(in.peek_token()));
  in.skip_space();
  if(!in.unsigned_integer(n_faces))
    return bad("the header needs the numbers of vertices, faces and edges, not " + quote_token(in.peek_token()));
  if(!in.at_line_end() && !in.unsigned_integer(n_edges)) // the edges, ignored, may be left out
    return bad("the number of edges is not a number: " + quote_token(in.peek_token()));
  if(!in.at_line_end()) return bad("unexpected " + quote_token(in.peek_token()) + " after the numbers of the header");
  in.next_line();
  // a vertex line holds at least "0 0 0\n", a face line "3 0 1 2\n" (the last one may end the
  // file): only counts that the rest of the file can hold are reserved; larger ones cannot be
  // read, and the parse stops where the file ends
  const std::uint64_t room = in.remaining() + 1;
  if(n_vertices <= room / 6 && n_faces <= room / 8 && 6 * n_vertices + 8 * n_faces <= room) {
    soup.points.reserve(std::size_t(n_vertices));
    soup.face_start.reserve(std::size_t(n_faces) + 1);
    soup.face_where.reserve(std::size_t(n_faces));
    soup.corners.reserve(3 * std::size_t(n_faces));
  }

  const int dimension = homogeneous ? 4 : 3;
  for(std::uint64_t i = 0; i < n_vertices; ++i) {
    in.skip_space();
    if(in.at_end())
      return bad("the file ends after " + std::to_string(i) + " of its " + std::to_string(n_vertices) + " vertices");
    double x[4] = {0, 0, 0, 1};
    for(int c = 0; c < dimension; ++c) {
      if(in.at_line_end())
        return bad("a vertex needs " + std::to_string(dimension) + " coordinates, this line has " + std::to_string(c));
      std::string_view token;
      const Number n = in.real(x[c], token);
      if(n == Number::malformed) return bad(quote_token(token) + " is not a number");
      if(n == Number::non_finite)
        return soup_error(Status::Non_finite_coordinates, filename, "line " + std::to_string(in.line()),
                          "a coordinate is not finite (NaN, infinite, or too large for a double)");
    }
    if(homogeneous) {
      for(int c = 0; c < 3; ++c) x[c] /= x[3];
      if(!(x[0] - x[0] == 0 && x[1] - x[1] == 0 && x[2] - x[2] == 0))
        return soup_error(Status::Non_finite_coordinates, filename, "line " + std::to_string(in.line()),
                          "the homogeneous coordinates do not give a finite point");
    }
    soup.points.push_back({x[0], x[1], x[2]});
    in.next_line(); // normals, colours, texture coordinates
  }
  for(std::uint64_t i = 0; i < n_faces; ++i) {
    in.skip_space();
    if(in.at_end())
      return bad("the file ends after " + std::to_string(i) + " of its " + std::to_string(n_faces) + " faces");
    std::uint64_t degree = 0;
    if(!in.unsigned_integer(degree))
      return bad("a face line starts with the number of its vertices, not " + quote_token(in.peek_token()));
    for(std::uint64_t k = 0; k < degree; ++k) {
      if(in.at_line_end())
        return bad("the face announces " + std::to_string(degree) + " vertices, the line has " + std::to_string(k));
      std::uint64_t index = 0;
      if(!in.unsigned_integer(index)) return bad(quote_token(in.peek_token()) + " is not a vertex index");
      soup.corners.push_back(std::size_t(index));
    }
    soup.end_face(in.line());
    in.next_line(); // a colour
  }
  return Read_result();
}

} // namespace internal
} // namespace IO
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
