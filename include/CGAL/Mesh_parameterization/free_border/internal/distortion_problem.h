// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_DISTORTION_PROBLEM_H
#define CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_DISTORTION_PROBLEM_H

// What the optimizers of minimize_distortion() work on: a triangle mesh as index triples with
// the frame of each face, its border loops, and the uv of all vertices in one vector
// x = (u_0, v_0, u_1, v_1, ...). Independent of the FaceGraph, so that the Newton iteration,
// the vertex relaxation and the levels of the multiresolution hierarchy share it.

#include <CGAL/Mesh_parameterization/free_border/internal/face_energy.h>
#include <CGAL/Mesh_parameterization/internal/mollified_lengths.h>
#include <CGAL/Mesh_parameterization/internal/parallel_chunks.h>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <algorithm>
#include <cstdint>
#include <utility>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

struct Distortion_problem
{
  std::size_t vertices = 0;
  std::vector<std::array<int, 3>> triangles; // counterclockwise in uv when the map is not flipped
  std::vector<Face_frame> frames;            // of each triangle
  std::vector<std::vector<int>> border_loops; // each with the mesh on its left
  double area = 0;                            // total 3D area
  std::vector<int> vertex_face_offsets, vertex_faces; // the faces of vertex i (CSR)
};

// The rest of a problem whose vertex count, triangles and frames are set: the area, the faces
// of each vertex and the border loops; false when the border is not made of loops.
inline bool finish_distortion_problem(Distortion_problem& P)
{
  const auto& triangles = P.triangles;
  P.area = 0;
  for(const Face_frame& F : P.frames) P.area += F.area;
  P.vertex_face_offsets.assign(P.vertices + 1, 0);
  for(const auto& t : triangles)
    for(int c : t) ++P.vertex_face_offsets[std::size_t(c) + 1];
  for(std::size_t i = 0; i < P.vertices; ++i) P.vertex_face_offsets[i + 1] += P.vertex_face_offsets[i];
  P.vertex_faces.resize(std::size_t(P.vertex_face_offsets.back()));
  std::vector<int> fill(P.vertex_face_offsets.begin(), P.vertex_face_offsets.end() - 1);
  for(std::size_t f = 0; f < triangles.size(); ++f)
    for(int c : triangles[f]) P.vertex_faces[std::size_t(fill[std::size_t(c)]++)] = int(f);
  // border edges: the directed edges (a, b) of the triangles whose reverse is no triangle's
  const std::uint64_t N = P.vertices;
  std::vector<std::uint64_t> edges;
  edges.reserve(3 * triangles.size());
  for(const auto& t : triangles)
    for(int k = 0; k < 3; ++k) edges.push_back(std::uint64_t(t[std::size_t(k)]) * N + std::uint64_t(t[std::size_t((k + 1) % 3)]));
  std::sort(edges.begin(), edges.end());
  std::vector<int> next(P.vertices, -1); // border vertex -> the next one along its loop
  for(const std::uint64_t e : edges) {
    const std::uint64_t a = e / N, b = e % N;
    if(std::binary_search(edges.begin(), edges.end(), b * N + a)) continue;
    if(next[a] >= 0) return false; // two border edges leave a vertex: a pinch
    next[a] = int(b);
  }
  std::vector<char> done(P.vertices, 0);
  for(std::size_t start = 0; start < P.vertices; ++start) {
    if(next[start] < 0 || done[start]) continue;
    std::vector<int> loop;
    int v = int(start);
    while(!done[std::size_t(v)]) {
      done[std::size_t(v)] = 1;
      loop.push_back(v);
      v = next[std::size_t(v)];
      if(v < 0) return false;
    }
    if(v != int(start)) return false;
    P.border_loops.push_back(std::move(loop));
  }
  return true;
}

// The problem of the mesh (points, triangles), each face's frame that of its edge lengths
// lengthened by `length_offset` (intrinsic mollification; with 0, of the points); false when a
// triangle has zero area or the border is not made of loops.
inline bool make_distortion_problem(const std::vector<std::array<double, 3>>& points,
                                    const std::vector<std::array<int, 3>>& triangles, Distortion_problem& P,
                                    double length_offset = 0)
{
  P = Distortion_problem();
  P.vertices = points.size();
  P.triangles = triangles;
  P.frames.resize(triangles.size());
  for(std::size_t f = 0; f < triangles.size(); ++f) {
    const auto& t = triangles[f];
    double x1, x2, y2;
    if(!local_frame(points[std::size_t(t[0])], points[std::size_t(t[1])], points[std::size_t(t[2])], length_offset,
                    x1, x2, y2))
      return false;
    set_face_frame(x1, x2, y2, P.frames[f]);
  }
  return finish_distortion_problem(P);
}

inline Face_uv face_uv(const Eigen::VectorXd& x, const std::array<int, 3>& t)
{
  return {Eigen::Vector2d(x[2 * t[0]], x[2 * t[0] + 1]), Eigen::Vector2d(x[2 * t[1]], x[2 * t[1] + 1]),
          Eigen::Vector2d(x[2 * t[2]], x[2 * t[2] + 1])};
}

// sum_T |T| f_T / sum_T |T|: +infinity when a face is flipped or degenerate
template <typename Energy>
double mean_energy(const Energy& energy, const Distortion_problem& P, const Eigen::VectorXd& x)
{
  double e = 0;
  for(std::size_t f = 0; f < P.triangles.size(); ++f) e += face_energy(energy, P.frames[f], face_uv(x, P.triangles[f]));
  return std::isfinite(e) ? e / P.area : std::numeric_limits<double>::infinity();
}

// The largest t in (0, upper] for which no face of x + s d degenerates for s in [0, t); the faces
// looped over in `chunks` chunks (parallel_chunks.h)
inline double first_degenerate_step(const Distortion_problem& P, const Eigen::VectorXd& x,
                                    const Eigen::VectorXd& d, double upper, std::size_t chunks = 1)
{
  std::vector<double> t(std::max<std::size_t>(chunks, 1), upper);
  for_each_chunk(P.triangles.size(), t.size(), [&](std::size_t c, std::size_t f0, std::size_t f1) {
    for(std::size_t f = f0; f < f1; ++f)
      t[c] = first_degenerate_step(face_uv(x, P.triangles[f]), face_uv(d, P.triangles[f]), t[c]);
  });
  return *std::min_element(t.begin(), t.end());
}

struct Constraint_terms; // constraint_terms.h

// The options and the outcome of an optimizer; the energies are mean energies (above).
struct Minimization_options
{
  std::size_t maximum_iterations = 200;
  double energy_tolerance = 1e-6;   // stop when (E_prev - E) / E_prev falls below it
  double gradient_tolerance = 0;    // stop when |grad E| sqrt(area) falls below it (0: never)
  bool border_barrier = true;       // keep the uv border from overlapping itself
  bool parallel = false;            // Newton: loop over the faces in concurrent chunks (parallel_chunks.h)
  std::function<void(std::size_t, double)> callback; // after each iteration: (iteration, energy)
  // positional constraints: their soft terms added to the energy, their hard ones kept by every
  // step (the start meets them); null or empty: none
  const Constraint_terms* constraints = nullptr;
};

// stalled: the energy hardly decreases, but only because the steps are cut short (by faces about
// to degenerate or border contacts) even with a strong damping: not a minimum
enum class Minimization_stop { energy_decrease, gradient_norm, iterations, no_descent, stalled };

struct Minimization_outcome
{
  double initial_energy = 0, energy = 0;
  double relative_decrease = 0; // of the last iteration
  double gradient_norm = 0;     // |grad E| sqrt(area), E the mean energy, at the last iterate
  std::size_t iterations = 0;
  std::size_t factorizations = 0;        // Newton: numeric factorizations
  std::size_t reused_factorizations = 0; // Newton: steps solved by the conjugate gradient on an earlier one
  Minimization_stop stop = Minimization_stop::iterations;
  std::string solver; // Newton: the name of the solver that factored last
};

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_DISTORTION_PROBLEM_H
