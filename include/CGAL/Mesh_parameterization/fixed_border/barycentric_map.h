// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_FIXED_BORDER_BARYCENTRIC_MAP_H
#define CGAL_MESH_PARAMETERIZATION_FIXED_BORDER_BARYCENTRIC_MAP_H

/// \file barycentric_map.h
/// Fixed-border barycentric maps (course ch. 3): Tutte, chord, Wachspress, discrete harmonic,
/// mean value and shape-preserving weights, or a user's own weight policy.

#include <CGAL/Mesh_parameterization/border/border_loops.h>
#include <CGAL/Mesh_parameterization/border/border_map.h>
#include <CGAL/Mesh_parameterization/concepts.h>
#include <CGAL/Mesh_parameterization/fixed_border/weights/mean_value_weights.h>
#include <CGAL/Mesh_parameterization/internal/mollified_lengths.h>
#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>
#include <CGAL/Mesh_parameterization/metrics/quality_verdict.h>
#include <CGAL/Mesh_parameterization/parameters.h>
#include <CGAL/Mesh_parameterization/result.h>
#include <CGAL/Mesh_parameterization/solvers/default_solver.h>
#include <CGAL/Mesh_parameterization/validity/check_input_mesh.h>
#include <CGAL/Mesh_parameterization/validity/uv_validity.h>
#include <CGAL/Mesh_parameterization/internal/parallel_chunks.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Dynamic_property_map.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// Whether a weight policy takes the offset of intrinsic mollification (a fifth argument).
template <typename Weights, typename TM, typename VPM>
constexpr bool takes_length_offset()
{
  return requires(const Weights& w, const TM& tm, const VPM& vpm, typename boost::graph_traits<TM>::vertex_descriptor v,
                  std::vector<double>& out) { w.one_ring_weights(v, tm, vpm, out, 0.); };
}

// The interior rows of a barycentric map, A X = B: row i holds sum_j w_ij on the diagonal and
// -w_ij for each interior neighbour j; B(i) = sum over border neighbours of w_ij uv_j. The
// weights are those of the edge lengths lengthened by `length_offset` when the policy takes it.
template <typename TM, typename VPM, typename Weights, typename IndexMap>
Result assemble_barycentric_system(const TM& tm, const VPM& vpm, const Weights& weights,
                                   const std::vector<typename boost::graph_traits<TM>::vertex_descriptor>& interior,
                                   const IndexMap& index,
                                   const std::vector<std::array<double, 2>>& border_uv,
                                   Sparse_matrix& A, Dense_matrix& B, std::size_t& negative,
                                   double length_offset = 0)
{
  const Eigen::Index n = Eigen::Index(interior.size());
  B = Dense_matrix::Zero(n, 2);
  // Row i of A is written as column i of its transpose, straight into compressed storage.
  std::vector<int> outer(n + 1, 0), inner;
  std::vector<double> values;
  inner.reserve(std::size_t(7 * n));
  values.reserve(std::size_t(7 * n));
  std::vector<double> w;
  std::vector<std::pair<int, double>> row;
  negative = 0;
  for(Eigen::Index i = 0; i < n; ++i) {
    const auto v = interior[std::size_t(i)];
    if constexpr(takes_length_offset<Weights, TM, VPM>()) weights.one_ring_weights(v, tm, vpm, w, length_offset);
    else weights.one_ring_weights(v, tm, vpm, w);
    row.clear();
    double sum = 0, sum_abs = 0;
    std::size_t k = 0;
    for(auto h : CGAL::halfedges_around_target(halfedge(v, tm), tm)) {
      if(k >= w.size()) break;
      const double wk = w[k++];
      if(!std::isfinite(wk))
        return Result(Status::Degenerate_face,
                      "a weight is not finite: a face is too close to degenerate for these "
                      "weights (mollification_factor 0, or a weight policy without length_offset)");
      if(wk < 0) ++negative;
      sum += wk;
      sum_abs += std::abs(wk);
      const int j = get(index, source(h, tm));
      if(j >= 0) {
        row.emplace_back(j, -wk);
      } else {
        const auto& p = border_uv[std::size_t(-1 - j)];
        B(i, 0) += wk * p[0];
        B(i, 1) += wk * p[1];
      }
    }
    if(k != w.size())
      return Result(Status::Invalid_option,
                    "the weight policy returned a wrong number of weights for a vertex");
    // Course Fig. 3.4: with Wachspress weights the sum can vanish, and the row is undefined.
    if(!(std::abs(sum) > 1e-12 * sum_abs))
      return Result(Status::Vanishing_weight_sum,
                    "the weights of an interior vertex sum to zero (course Fig. 3.4): the "
                    "system is undefined; use mean value weights");
    row.emplace_back(int(i), sum);
    std::sort(row.begin(), row.end());
    for(const auto& e : row) {
      if(!inner.empty() && int(inner.size()) > outer[i] && inner.back() == e.first) {
        values.back() += e.second; // a neighbour met twice (never in a manifold disk)
        continue;
      }
      inner.push_back(e.first);
      values.push_back(e.second);
    }
    outer[i + 1] = int(inner.size());
  }
  const Eigen::Map<const Sparse_matrix> At(n, n, Eigen::Index(inner.size()), outer.data(),
                                           inner.data(), values.data());
  A = At.transpose();
  return Result();
}

} // namespace internal

/// \ingroup PkgMeshParameterizationFixedBorder
/// Computes a barycentric map of the disk `tm` (course ch. 3): the border loop is fixed on a
/// border shape, and every interior vertex is placed at the affine combination of its neighbours
/// given by a weight policy, \f$ \sum_j w_{ij} (u_i - u_j) = 0 \f$, one sparse linear system
/// for u and v that is factored once. Symmetric weights (uniform, chord, cotangent) give a
/// symmetric positive definite system; the others are solved as general systems.
///
/// With positive weights (uniform, chord, mean value, shape-preserving) and a convex border
/// (circle, square, convex polygon) the map is a bijection (Tutte 1963, Floater 1997); weights
/// with linear reproduction (Wachspress, discrete harmonic, mean value, shape-preserving) map a
/// planar mesh with a `Projected_border` onto itself (course §3.3, Table 1).
///
/// Faces of zero or nearly zero area (collinear corners, repeated positions, needles, caps) are
/// handled by intrinsic mollification (Sharp & Crane 2020, §4.5): the weights are those of the
/// edge lengths all lengthened by the smallest offset that gives every triangle its triangle
/// inequalities with a margin (`mollification_factor`; `Result::mollification_offset` is the
/// offset, 0 on most meshes), and so are the steps of the border distribution. Mean value
/// weights then stay positive and finite, and the map onto a convex border stays a bijection
/// whatever the 3D triangles. A weight policy that takes no `length_offset` (see
/// `Weight_policy`) gets the lengths as they are, and a zero-area face is refused.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (the default) or `CGAL::Parallel_tag`: with the
///   second, the default solver may share a large symmetric factorization among TBB's threads
///   (`Default_symmetric_solver::set_concurrent_subtrees()`); with the first, everything runs on the
///   calling thread
/// \tparam TriangleMesh a model of `Triangle_face_graph`
/// \tparam UvMap a model of `Uv_map`: a vertex (or, for a `Seam_mesh`, a halfedge) property map
///   with a 2D point value type
/// \param tm the input mesh, a topological disk; it is not modified
/// \param uv receives the uv coordinates of every vertex that has a face
/// \param np optional named parameters among those listed below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{weights}
///     \cgalParamDescription{the weight policy, a model of `Weight_policy`: `Uniform_weights`,
///       `Chord_weights`, `Wachspress_weights`, `Discrete_harmonic_weights`,
///       `Mean_value_weights`, `Shape_preserving_weights` or a user's own}
///     \cgalParamDefault{`Mean_value_weights`}
///   \cgalParamNEnd
///   \cgalParamNBegin{border_halfedge, border_shape, border_distribution, corners}
///     \cgalParamDescription{the border map, as for `map_border()`}
///     \cgalParamDefault{longest loop, `Circle_border`, `Chord_length_distribution`}
///   \cgalParamNEnd
///   \cgalParamNBegin{solver}
///     \cgalParamDescription{a model of `Sparse_solver_traits`; a solver with
///       `requires_symmetric` is refused for non-symmetric weights}
///     \cgalParamDefault{`Default_solver`: its symmetric or non-symmetric part, as the weights are}
///   \cgalParamNEnd
///   \cgalParamNBegin{check_validity}
///     \cgalParamDescription{a `Validity_check` (or a `bool`): how much of the validity of the
///       result to check with exact predicates, see `check_uv_validity()`; the counts are in
///       the `Result`}
///     \cgalParamDefault{`Validity_check::full`}
///   \cgalParamNEnd
///   \cgalParamNBegin{mollification_factor}
///     \cgalParamDescription{the margin of the triangle inequalities of the mollified edge
///       lengths, relative to the mean edge length; 0 uses the lengths as they are and refuses
///       zero-area faces}
///     \cgalParamDefault{1e-4}
///   \cgalParamNEnd
///   \cgalParamNBegin{stretch_bound}
///     \cgalParamDescription{the bound of the quality verdict, `Result::quality`}
///     \cgalParamDefault{100}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
///   \cgalParamNBegin{geom_traits} \cgalParamDefault{the kernel of the vertex points} \cgalParamNEnd
///   \cgalParamNBegin{constraints} \cgalParamDescription{not taken: a fixed-border map refuses
///     positional constraints with `Status::Invalid_option` (`lscm()` and
///     `discrete_conformal_map()` take them)} \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return a `Result`: on failure its status says why (the input checks of `check_input_mesh()`
///   for a disk, the statuses of `map_border()`, `Status::Vanishing_weight_sum`,
///   `Status::Solver_not_applicable`, `Status::Solver_failure`) and `uv` is not written;
///   `Status::Invalid_map` when the validity check found flipped faces, folds or overlaps, with
///   `uv` written.
template <typename ConcurrencyTag = CGAL::Sequential_tag, Triangle_face_graph TriangleMesh, typename UvMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
  requires Uv_map<UvMap, TriangleMesh>
Result barycentric_map(const TriangleMesh& tm, UvMap uv,
                       const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using GTr = boost::graph_traits<TriangleMesh>;
  using Kernel = typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type;
  using Uv_point = typename boost::property_traits<UvMap>::value_type;

  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  using VPM = std::remove_cv_t<decltype(vpm)>;
  const Kernel gt = choose_parameter<Kernel>(get_parameter(np, CGAL::internal_np::geom_traits));
  const auto weights = choose_parameter(get_parameter(np, internal_np::weights), Mean_value_weights{});
  using Weights = std::remove_cv_t<decltype(weights)>;
  static_assert(Weight_policy<Weights, TriangleMesh, VPM>,
                "the `weights` named parameter must be a model of Weight_policy");
  // by default, the part of Default_solver for this symmetry only: the other one is not compiled
  auto solver =
    choose_parameter(get_parameter(np, internal_np::solver), internal::Default_solver_for<Weights::is_symmetric>{});
  using Solver = std::remove_cv_t<decltype(solver)>;
  static_assert(Sparse_solver_traits<Solver>,
                "the `solver` named parameter must be a model of Sparse_solver_traits");

  Result r;
  r.method = std::string("barycentric map, ") + std::string(weights.name()) + " weights";
  if(std::string m; internal::refuses_constraints<NamedParameters>(r.method, m)) return r.fail(Status::Invalid_option, m);
  internal::Phase_timer timer(r.outcome);
  // a weight policy that cannot take mollified lengths gets the faces as they are: zero-area
  // ones are refused
  constexpr bool mollifies = internal::takes_length_offset<Weights, TriangleMesh, VPM>();
  Outcome c;
  if constexpr(mollifies)
    c = check_input_mesh(tm, Topology_requirement::Disk, np);
  else
    c = check_input_mesh(tm, Topology_requirement::Disk,
                         internal::with_parameter<internal_np::mollification_factor_t>(np, 0.));
  if(!c) return r.fail(c.status(), c.message());
  r.mollification_offset = mollifies ? internal::mollification_offset(tm, vpm, internal::mollification_factor(np)) : 0.;
  timer.lap("input checks");

  if constexpr(Solver::requires_symmetric && !Weights::is_symmetric)
    return r.fail(Status::Solver_not_applicable,
                  std::string(solver.name()) + " needs a symmetric matrix, but " +
                    std::string(weights.name()) + " weights are not symmetric; use an LU or "
                    "BiCGSTAB solver");
  if constexpr(requires { solver.set_symmetric(true); })
    solver.set_symmetric(Weights::is_symmetric);
  if constexpr(requires { solver.set_concurrent_subtrees(true); })
    solver.set_concurrent_subtrees(internal::runs_in_parallel<ConcurrencyTag>());

  // the border
  typename GTr::halfedge_descriptor hb;
  if(Result b = internal::choose_border_halfedge(tm, vpm, np, hb); !b)
    return r.fail(b.status(), b.message());
  const auto loop = border_loop_vertices(hb, tm);
  std::vector<std::array<double, 2>> border_uv;
  using Distribution = std::remove_cvref_t<decltype(choose_parameter(
    get_parameter(np, internal_np::border_distribution), Chord_length_distribution{}))>;
  const internal::Lengthened_distribution<Distribution> distribution{
    choose_parameter(get_parameter(np, internal_np::border_distribution), Chord_length_distribution{}),
    r.mollification_offset};
  if(Result b = internal::map_border_loop(
       tm, vpm, gt, loop, choose_parameter(get_parameter(np, internal_np::border_shape), Circle_border{}),
       distribution, np, border_uv);
     !b)
    return r.fail(b.status(), b.message());
  timer.lap("border");

  // unknowns: interior vertices get 0..n-1, border vertex k of the loop gets -1-k
  auto index = internal::vertex_map<int>(tm, 0);
  for(std::size_t k = 0; k < loop.size(); ++k) put(index, loop[k], -1 - int(k));
  std::vector<typename GTr::vertex_descriptor> interior;
  for(auto v : vertices(tm)) {
    // border, or isolated (no halfedge: in a valid face graph every other vertex has a face)
    if(get(index, v) < 0 || halfedge(v, tm) == GTr::null_halfedge()) continue;
    put(index, v, int(interior.size()));
    interior.push_back(v);
  }
  r.unknowns = interior.size();

  Dense_matrix X(0, 2);
  if(!interior.empty()) {
    Sparse_matrix A;
    Dense_matrix B;
    if(Result a = internal::assemble_barycentric_system(tm, vpm, weights, interior, index, border_uv, A, B,
                                                         r.negative_weights, r.mollification_offset);
       !a)
      return r.fail(a.status(), a.message());
    r.nonzeros = std::size_t(A.nonZeros());
    timer.lap("assembly");
    const bool factored = solver.factor(A);
    r.solver = std::string(solver.name()); // after factor(): the default solver chooses there
    if(!factored)
      return r.fail(Status::Solver_failure, "the factorization failed (" + r.solver + ")");
    timer.lap("factorization");
    if(!solver.solve(B, X))
      return r.fail(Status::Solver_failure,
                    "the solve failed or gave non-finite values (" + r.solver + ")");
    timer.lap("solve");
  }

  for(std::size_t k = 0; k < loop.size(); ++k)
    put(uv, loop[k], Uv_point(border_uv[k][0], border_uv[k][1]));
  for(std::size_t i = 0; i < interior.size(); ++i)
    put(uv, interior[i], Uv_point(X(Eigen::Index(i), 0), X(Eigen::Index(i), 1)));

  internal::record_quality(r, tm, uv, np);
  internal::record_validity(r, tm, uv, np);
  if(r.validity) timer.lap("validity");
  return internal::conclude_validity(r);
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
