// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// --constraints FILE: the positional constraints of lscm and dcp, read from a text file, and
// their residuals in the report. One constraint a line, in the map's own uv coordinates (those
// --raw-uv writes):
//   v INDEX U V [soft W]           vertex INDEX (0-based, file order) at (U, V)
//   p FACE B0 B1 B2 U V [soft W]   the point of face FACE (0-based) of barycentric coordinates
//                                  B0 B1 B2 (corners in the face's order in the file) at (U, V)
// hard unless `soft W` (W > 0) ends the line; `#` starts a comment, blank lines are skipped.

#include "tool.h"

#include <CGAL/Mesh_parameterization/constraints/uv_constraints.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace unwrap {
namespace {

std::vector<std::string> words_of(const std::string& line)
{
  std::istringstream in(line.substr(0, line.find('#')));
  std::vector<std::string> words;
  for(std::string w; in >> w;) words.push_back(w);
  return words;
}

} // namespace

void read_constraints_file(const std::string& path, const Mesh& mesh, Method_options& o)
{
  std::ifstream in(path);
  if(!in) fail(exit_usage, "--constraints: cannot read " + path);
  std::string line;
  for(std::size_t number = 1; std::getline(in, line); ++number) {
    const std::vector<std::string> w = words_of(line);
    if(w.empty()) continue;
    auto refuse = [&](const std::string& why) {
      fail(exit_usage, "--constraints: " + path + ":" + std::to_string(number) + ": " + why);
    };
    auto number_at = [&](std::size_t k) {
      char* end = nullptr;
      errno = 0;
      const double x = std::strtod(w[k].c_str(), &end);
      if(*end != '\0' || errno == ERANGE || !std::isfinite(x)) refuse("'" + w[k] + "' is not a finite number");
      return x;
    };
    auto index_at = [&](std::size_t k, std::size_t count, const std::string& what, const std::string& plural) {
      const std::string& t = w[k];
      if(t.empty() || t.find_first_not_of("0123456789") != std::string::npos)
        refuse(what + " index '" + t + "' is not a non-negative integer");
      if(t.size() > 18 || std::stoull(t) >= count)
        refuse(what + " " + t + " does not exist (the mesh has " + std::to_string(count) + " " + plural + ")");
      return Mesh::size_type(std::stoull(t));
    };
    const bool is_vertex = w[0] == "v", is_point = w[0] == "p";
    if(!is_vertex && !is_point) refuse("a line starts with v (a vertex) or p (a point in a face), not '" + w[0] + "'");
    const std::size_t fields = is_vertex ? 4 : 7;
    if(w.size() != fields && !(w.size() == fields + 2 && w[fields] == "soft"))
      refuse(is_vertex ? "expected 'v INDEX U V [soft W]'" : "expected 'p FACE B0 B1 B2 U V [soft W]'");
    MP::Uv_constraint<Mesh> c;
    if(is_vertex) {
      c = MP::Uv_constraint<Mesh>::at_vertex(Mesh::Vertex_index(index_at(1, mesh.number_of_vertices(), "vertex", "vertices")),
                                             {number_at(2), number_at(3)});
    } else {
      const std::array<double, 3> b{number_at(2), number_at(3), number_at(4)};
      if(std::min({b[0], b[1], b[2]}) < -1e-12) refuse("a barycentric coordinate is negative");
      if(std::abs(b[0] + b[1] + b[2] - 1) > 1e-12) refuse("the barycentric coordinates do not sum to 1 (within 1e-12)");
      c = MP::Uv_constraint<Mesh>::in_face(Mesh::Face_index(index_at(1, mesh.number_of_faces(), "face", "faces")), b,
                                           {number_at(5), number_at(6)});
    }
    if(w.size() == fields + 2) {
      const double weight = number_at(fields + 1);
      if(!(weight > 0)) refuse("the weight of a soft constraint must be positive");
      c = c.soft(weight);
    }
    o.constraints.push_back(c);
  }
  if(in.bad()) fail(exit_usage, "--constraints: cannot read " + path);
  if(o.constraints.empty()) fail(exit_usage, "--constraints: " + path + " has no constraint");
}

void add_constraint_figures(const Mesh& mesh, Vertex_uv_map uv, const Method_options& o, Method_result& r)
{
  if(o.constraints.empty()) return;
  if(r.result.status() != MP::Status::Success && r.result.status() != MP::Status::Invalid_map &&
     r.result.status() != MP::Status::Constraints_fold)
    return; // no map was written
  const std::vector<double> residuals = MP::constraint_residuals(mesh, uv, o.constraints);
  double hard = 0, soft = 0;
  for(std::size_t k = 0; k < residuals.size(); ++k) {
    r.figures.emplace_back("constraint_" + std::to_string(k) + "_residual", residuals[k]);
    double& largest = o.constraints[k].hard ? hard : soft;
    largest = std::max(largest, residuals[k]);
  }
  r.figures.emplace_back("largest_hard_constraint_residual", hard);
  r.figures.emplace_back("largest_soft_constraint_residual", soft);
}

} // namespace unwrap
