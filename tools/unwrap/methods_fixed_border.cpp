// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The fixed-border methods of the unwrap tool (course ch. 3): a barycentric map for each weight
// family, onto the border shape and distribution given on the command line. The shape and the
// distribution are run-time choices (std::variant), so each weight family is compiled once.

#include "unwrap.h"

#include <CGAL/Mesh_parameterization/fixed_border.h>

#include <variant>

namespace unwrap {
namespace {

using Distribution = std::variant<MP::Uniform_distribution, MP::Chord_length_distribution, MP::Centripetal_distribution>;

Distribution distribution_of(const Method_options& o)
{
  if(o.distribution == "uniform") return MP::Uniform_distribution{};
  if(o.distribution == "centripetal") return MP::Centripetal_distribution{};
  return MP::Chord_length_distribution{};
}

template <typename Weights>
MP::Result run_barycentric(const Mesh& mesh, Vertex_uv_map uv, const Method_options& o, const Progress& progress,
                           Weights weights)
{
  progress.phase("solving the barycentric system");
  // the tool judges the result itself (on the corner map it writes), so the method does not
  return MP::barycentric_map<CGAL::Parallel_if_available_tag>(mesh, uv,
                             MP::parameters::weights(weights)
                               .border_shape(border_shape_of(o))
                               .border_distribution(distribution_of(o))
                               .corners(o.corners)
                               .check_validity(MP::Validity_check::none));
}

const std::vector<std::string> border_options{"border", "polygon", "aspect", "distribution", "corners"};

// A barycentric map with the weights Weights{} (default-constructible weight families).
template <typename Weights>
MP::Result run_with(const Mesh& mesh, Vertex_uv_map uv, const Method_options& o, const Progress& p)
{
  return run_barycentric(mesh, uv, o, p, Weights{});
}

// The registration of a weight family, run on the border of the command line.
Method fixed_border_method(std::string name, std::string summary, std::string details, int order,
                           decltype(Method::run) run)
{
  return {.name = std::move(name),
          .summary = std::move(summary),
          .details = std::move(details) + " The border goes onto --border, spaced by --distribution.",
          .options = border_options,
          .order = order,
          .run = std::move(run)};
}

const Register_method tutte{fixed_border_method(
  "tutte", "Tutte's barycentric map, uniform weights (course 3.3)",
  "Every neighbour has weight 1 (Tutte 1963): positive, so the map is a bijection onto a convex border, but "
  "the weights ignore the geometry and do not reproduce a flat mesh.",
  10, run_with<MP::Uniform_weights>)};
const Register_method chord{fixed_border_method(
  "chord", "barycentric map, chord (spring) weights: the edge lengths (course 3.3)",
  "The spring constant of an edge is its 3D length (Greiner & Hormann 1997; exponent 1, the course's "
  "choice). Positive, so the map is a bijection onto a convex border; no linear reproduction.",
  11, run_with<MP::Chord_weights>)};
const Register_method wachspress{fixed_border_method(
  "wachspress", "barycentric map, Wachspress weights (course 3.3)",
  "Wachspress coordinates (Wachspress 1975, Desbrun et al. 2002): linear reproduction, but weights may be "
  "negative (the map may fold; the report counts them) and the weights of a vertex may sum to zero "
  "(course Fig. 3.4), which is refused.",
  12, run_with<MP::Wachspress_weights>)};
const Register_method harmonic{fixed_border_method(
  "harmonic", "discrete harmonic map, cotangent weights (course 3.3)",
  "Cotangent weights (Pinkall & Polthier 1993, Eck et al. 1995): the map minimizes the Dirichlet energy. "
  "Linear reproduction; a weight is negative where the two angles opposite its edge sum to more than pi, "
  "so the map may fold (the report counts negative weights).",
  13, run_with<MP::Discrete_harmonic_weights>)};
const Register_method mvc{fixed_border_method(
  "mvc", "mean value coordinates, Floater 2003: always a bijection (course 3.3)",
  "Mean value weights: always positive, so the map onto a convex border is a bijection, with linear "
  "reproduction; the default method.",
  14, run_with<MP::Mean_value_weights>)};
const Register_method shape_preserving{fixed_border_method(
  "shape-preserving", "shape-preserving weights, Floater 1997 (course 3.3)",
  "Each one-ring flattened by a geodesic polar map, and the barycentric coordinates of the vertex in the "
  "triangles of its neighbours averaged: positive (a bijection onto a convex border) with linear "
  "reproduction.",
  15, run_with<MP::Shape_preserving_weights>)};
const Register_method intrinsic{[] {
  Method m = fixed_border_method(
    "intrinsic", "Desbrun et al.'s intrinsic map on a fixed border, --lambda (course 3.3, 4.3)",
    "The gradient of lambda E_A + (1 - lambda) E_chi (Desbrun, Meyer & Alliez 2002): --lambda 1 is the "
    "discrete conformal (harmonic) map, 0 the discrete authalic one.",
    16, [](const Mesh& mesh, Vertex_uv_map uv, const Method_options& o, const Progress& p) {
      return run_barycentric(mesh, uv, o, p, MP::Intrinsic_weights{o.lambda});
    });
  m.options.push_back("lambda");
  return m;
}()};

} // namespace
} // namespace unwrap
