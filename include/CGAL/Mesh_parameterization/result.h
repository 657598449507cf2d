// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_RESULT_H
#define CGAL_MESH_PARAMETERIZATION_RESULT_H

/// \file result.h
/// What every function of the package returns: an `Outcome` (a status, a message and the time of
/// each phase), alone or as the `outcome` member of a result that holds what the function
/// computed (`Result` for a uv map, `Cut_result` for seams, ...).

#include <chrono>
#include <cstddef>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationResult
/// What happened. Every value is returned by some function of the package and has a test that
/// reaches it. Input problems are detected before any solve; the mesh is never modified.
enum class Status {
  Success = 0,            ///< the uv map was computed
  Empty_mesh,             ///< the mesh has no face
  Not_triangle_mesh,      ///< a face is not a triangle
  Non_manifold_vertex,    ///< a vertex has several fans of faces (a pinch)
  Non_manifold_edge,      ///< an edge has more than two faces (only found when reading a file)
  Not_oriented,           ///< faces are not consistently oriented (only found when reading a file)
  Non_finite_coordinates, ///< a point has a NaN or infinite coordinate
  Degenerate_face,        ///< a face has zero area (its corners are collinear, decided exactly)
  Several_components,     ///< the mesh is not connected
  No_border,              ///< the mesh is closed: a fixed-border map needs a border (cut it first)
  Several_borders,        ///< the mesh has several border loops: a fixed-border map needs a disk
  Not_a_disk,             ///< one border loop, but the genus is not zero: cut it first
  Too_few_border_vertices,///< the border has fewer vertices than the border shape needs
  Invalid_option,         ///< a named parameter is invalid (wrong corners, wrong border halfedge...)
  Non_convex_polygon,     ///< the user's border polygon is not strictly convex
  Border_not_simple,      ///< the border projected on its least-squares plane self-intersects
  Vanishing_weight_sum,   ///< the weights of an interior vertex sum to zero (course Fig. 3.4)
  Solver_not_applicable,  ///< a symmetric-only solver was given a non-symmetric system
  Solver_failure,         ///< the factorization or the solve failed, or the solution is not finite
  Unreadable_input,       ///< a file could not be read as a polygon mesh
  Not_converged,          ///< an iterative method stopped at its maximum number of iterations
                          ///< before reaching its tolerance; the uv of the last iterate are written
  Non_positive_angle,     ///< an angle-space method reached an angle outside (0, π): the faces
                          ///< would flip, so no uv are written
  Invalid_map,            ///< the uv map was computed and written, but the validity check that was
                          ///< asked for (named parameter `check_validity`) found it is not valid:
                          ///< flipped or degenerate faces, folds, or, with the full check, border
                          ///< self-intersections or overlapping faces; the message gives the counts
  Not_a_sphere,           ///< a spherical map needs a closed surface of genus 0, and the mesh has a
                          ///< border or handles (the message says which)
  Constraints_fold        ///< as `Invalid_map`, for a map computed under positional constraints
                          ///< (named parameter `constraints`): the connectivity cannot meet them
                          ///< without folding; the message names the constraints nearest the
                          ///< faces at fault, and the uv are written
};

/// \ingroup PkgMeshParameterizationResult
/// A short, stable name of a status (e.g. `"no-border"`), used in reports.
inline std::string_view to_string(Status s)
{
  switch(s) {
    case Status::Success: return "success";
    case Status::Empty_mesh: return "empty-mesh";
    case Status::Not_triangle_mesh: return "not-triangle-mesh";
    case Status::Non_manifold_vertex: return "non-manifold-vertex";
    case Status::Non_manifold_edge: return "non-manifold-edge";
    case Status::Not_oriented: return "not-oriented";
    case Status::Non_finite_coordinates: return "non-finite-coordinates";
    case Status::Degenerate_face: return "degenerate-face";
    case Status::Several_components: return "several-components";
    case Status::No_border: return "no-border";
    case Status::Several_borders: return "several-borders";
    case Status::Not_a_disk: return "not-a-disk";
    case Status::Too_few_border_vertices: return "too-few-border-vertices";
    case Status::Invalid_option: return "invalid-option";
    case Status::Non_convex_polygon: return "non-convex-polygon";
    case Status::Border_not_simple: return "border-not-simple";
    case Status::Vanishing_weight_sum: return "vanishing-weight-sum";
    case Status::Solver_not_applicable: return "solver-not-applicable";
    case Status::Solver_failure: return "solver-failure";
    case Status::Unreadable_input: return "unreadable-input";
    case Status::Not_converged: return "not-converged";
    case Status::Non_positive_angle: return "non-positive-angle";
    case Status::Invalid_map: return "invalid-map";
    case Status::Not_a_sphere: return "not-a-sphere";
    case Status::Constraints_fold: return "constraints-fold";
  }
  return "unknown";
}

/// \ingroup PkgMeshParameterizationResult
/// Writes the name of a status.
inline std::ostream& operator<<(std::ostream& os, Status s) { return os << to_string(s); }

/// \ingroup PkgMeshParameterizationResult
/// The part of every result that says how the call went: a status, a message and the wall-clock
/// time of each phase. Converts to `true` exactly when the status is `Status::Success`. Functions
/// that compute nothing but a verdict (input checks, file readers) return it alone; the others
/// return a result with an `outcome` member.
class Outcome
{
public:
  /// a success
  Outcome() = default;
  /// an outcome with status `s` and message `m`
  Outcome(Status s, std::string m) : status_(s), message_(std::move(m)) {}

  /// the status
  Status status() const { return status_; }
  /// what happened, in one line, with what to try when it failed
  const std::string& message() const { return message_; }
  /// `true` if and only if `status() == Status::Success`
  explicit operator bool() const { return status_ == Status::Success; }
  /// sets the status and message, keeping the timings gathered so far
  Outcome& fail(Status s, std::string m)
  {
    status_ = s;
    message_ = std::move(m);
    return *this;
  }

  /// wall-clock time of each phase, in seconds, in the order they ran
  std::vector<std::pair<std::string, double>> timings;
  /// total time of all phases, in seconds
  double total_time() const
  {
    double t = 0;
    for(const auto& p : timings) t += p.second;
    return t;
  }

private:
  Status status_ = Status::Success;
  std::string message_ = "success";
};

/// \ingroup PkgMeshParameterizationResult
/// Writes the status and message of an outcome.
inline std::ostream& operator<<(std::ostream& os, const Outcome& o)
{
  return os << o.status() << ": " << o.message();
}

/// \ingroup PkgMeshParameterizationResult
/// The accessors that every result class with an `Outcome outcome` member offers, so that
/// `if(!r) std::cerr << r.message();` reads the same for all of them.
template <typename Derived>
class Outcome_accessors
{
public:
  /// the status of the outcome
  Status status() const { return self().outcome.status(); }
  /// the message of the outcome
  const std::string& message() const { return self().outcome.message(); }
  /// `true` if and only if `status() == Status::Success`
  explicit operator bool() const { return bool(self().outcome); }
  /// total time of all phases, in seconds
  double total_time() const { return self().outcome.total_time(); }

private:
  const Derived& self() const { return static_cast<const Derived&>(*this); }
};

/// \ingroup PkgMeshParameterizationResult
/// The counts found by the validity check of a method's result (named parameter
/// `check_validity`, see `check_uv_validity()`). The last two are only known after the full check.
struct Validity_counts
{
  /// number of faces whose uv orientation is opposite to the majority's
  std::size_t flipped_faces = 0;
  /// number of faces whose uv corners are collinear
  std::size_t degenerate_uv_faces = 0;
  /// number of vertices around which the well oriented faces wind more than once
  std::size_t non_injective_vertices = 0;
  /// number of pairs of uv border segments that cross, touch or overlap (full check only)
  std::optional<std::size_t> border_intersections;
  /// number of pairs of faces whose uv triangles overlap (full check only; a lower bound if the
  /// search stopped at `maximum_overlaps`)
  std::optional<std::size_t> overlapping_face_pairs;

  /// `true` if no face is flipped or degenerate in uv and no vertex has a fan that winds more
  /// than once
  bool is_locally_injective() const
  {
    return flipped_faces == 0 && degenerate_uv_faces == 0 && non_injective_vertices == 0;
  }
  /// `true` if the full check ran, the map is locally injective and no faces overlap (as
  /// `Uv_validity::is_bijective()`)
  bool is_bijective() const
  {
    return is_locally_injective() && overlapping_face_pairs && *overlapping_face_pairs == 0;
  }
  /// `true` if the map passed the check that ran: bijective after the full check, locally
  /// injective after the local one
  bool is_valid() const { return overlapping_face_pairs ? is_bijective() : is_locally_injective(); }
};

/// \ingroup PkgMeshParameterizationResult
/// The quality verdict of a uv map, next to the exact validity verdict: how many faces are
/// stretched beyond a bound. The stretch of a face is Sander's \f$L^\infty\f$ stretch
/// \f$1/\sigma_2\f$ (the largest singular value of its plane → surface map, see
/// `Face_jacobian`) once the layout is scaled to the area of the surface, as
/// `Distortion_metrics::linf_stretch`: a face collapsed towards a segment in uv has a huge one.
/// It does not change the status: a valid map with stretched faces is valid.
struct Quality_verdict
{
  /// the bound (named parameter `stretch_bound`)
  double stretch_bound = 100;
  /// number of faces whose stretch exceeds `stretch_bound` (degenerate uv faces included)
  std::size_t faces_above_stretch_bound = 0;
  /// the largest stretch of a face (infinite when a uv face is degenerate)
  double largest_stretch = 0;
  /// number of faces of zero 3D area, which have no stretch and are left out
  std::size_t unmeasured_faces = 0;
};

/// \ingroup PkgMeshParameterizationResult
/// The result of a method that computes a uv map: its `outcome` and the figures of the run
/// (solver, size of the system, iterations) and, when it was checked, the validity verdict.
/// Converts to `true` exactly when the status is `Status::Success`; a map that was checked and
/// found not valid has `Status::Invalid_map`, and its uv are written.
class Result : public Outcome_accessors<Result>
{
public:
  /// a successful result with no figures
  Result() = default;
  /// a result with status `s` and message `m`
  Result(Status s, std::string m) : outcome(s, std::move(m)) {}
  /// a result with this outcome and no figures
  Result(Outcome o) : outcome(std::move(o)) {}

  /// the status, the message and the timings
  Outcome outcome;

  /// \name Figures
  /// @{

  /// name of the sparse solver that was used (empty if none ran)
  std::string solver;
  /// name of the method (e.g. `"barycentric map, mean value weights"`)
  std::string method;
  /// number of free (unknown) vertices of the linear system
  std::size_t unknowns = 0;
  /// number of non-zero entries of the matrix that was factored
  std::size_t nonzeros = 0;
  /// number of iterations of an iterative method (0 for a direct one)
  std::size_t iterations = 0;
  /// number of negative weights (interior vertex, neighbour) pairs; negative weights are allowed
  /// by the discrete harmonic and Wachspress coordinates and may fold the map (course §3.3)
  std::size_t negative_weights = 0;
  /// the offset that intrinsic mollification added to every edge length (named parameter
  /// `mollification_factor`, see `check_input_mesh()`): 0 when every face already met its
  /// triangle inequalities with the margin, positive on a mesh with zero-area or nearly
  /// degenerate faces
  double mollification_offset = 0;
  /// number of faces that were flipped or degenerate in uv before the map was repaired (named
  /// parameter `repair_flips`); 0 when no repair ran
  std::size_t repaired_faces = 0;
  /// @}

  /// the verdict of the validity check, empty when the check was not asked for
  /// (`check_validity(Validity_check::none)`)
  std::optional<Validity_counts> validity;
  /// the quality verdict of the map, given with every map written
  std::optional<Quality_verdict> quality;

  /// `true` if validity was checked and the map is locally injective
  bool is_locally_injective() const { return validity && validity->is_locally_injective(); }
  /// `true` if the full validity check ran and the map is bijective
  bool is_bijective() const { return validity && validity->is_bijective(); }

  /// sets the status and message, keeping the figures gathered so far
  Result& fail(Status s, std::string m)
  {
    outcome.fail(s, std::move(m));
    return *this;
  }
};

namespace internal {

// Measures the phases of a run into the timings of an outcome.
class Phase_timer
{
public:
  explicit Phase_timer(Outcome& o) : o_(o), start_(std::chrono::steady_clock::now()) {}
  void lap(std::string name)
  {
    const auto now = std::chrono::steady_clock::now();
    o_.timings.emplace_back(std::move(name), std::chrono::duration<double>(now - start_).count());
    start_ = now;
  }

private:
  Outcome& o_;
  std::chrono::steady_clock::time_point start_;
};

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_RESULT_H
