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

using Shape = std::variant<MP::Circle_border, MP::Square_border, MP::Convex_polygon_border, MP::Projected_border>;
using Distribution = std::variant<MP::Uniform_distribution, MP::Chord_length_distribution, MP::Centripetal_distribution>;

Shape shape_of(const Method_options& o)
{
  if(o.border == "square") return MP::Square_border{};
  if(o.border == "polygon") return MP::Convex_polygon_border(o.polygon);
  if(o.border == "projected") return MP::Projected_border{};
  return MP::Circle_border{}; // the option parser accepts only these four names
}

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
                               .border_shape(shape_of(o))
                               .border_distribution(distribution_of(o))
                               .corners(o.corners)
                               .check_validity(MP::Validity_check::none));
}

const std::vector<std::string> border_options{"border", "polygon", "distribution", "corners"};

// A barycentric map with the weights Weights{} (default-constructible weight families).
template <typename Weights>
MP::Result run_with(const Mesh& mesh, Vertex_uv_map uv, const Method_options& o, const Progress& p)
{
  return run_barycentric(mesh, uv, o, p, Weights{});
}

const Register_method tutte{{.name = "tutte",
                             .summary = "Tutte's barycentric map, uniform weights (course 3.2)",
                             .options = border_options,
                             .order = 10,
                             .run = run_with<MP::Uniform_weights>}};
const Register_method chord{{.name = "chord",
                             .summary = "barycentric map, chord (spring) weights, inverse edge lengths (course 3.2)",
                             .options = border_options,
                             .order = 11,
                             .run = run_with<MP::Chord_weights>}};
const Register_method wachspress{{.name = "wachspress",
                                  .summary = "barycentric map, Wachspress weights (course 3.3)",
                                  .options = border_options,
                                  .order = 12,
                                  .run = run_with<MP::Wachspress_weights>}};
const Register_method harmonic{{.name = "harmonic",
                                .summary = "discrete harmonic map, cotangent weights (course 3.3)",
                                .options = border_options,
                                .order = 13,
                                .run = run_with<MP::Discrete_harmonic_weights>}};
const Register_method mvc{{.name = "mvc",
                           .summary = "mean value coordinates, Floater 2003: positive weights, always a "
                                      "bijection (course 3.3)",
                           .options = border_options,
                           .order = 14,
                           .run = run_with<MP::Mean_value_weights>}};
const Register_method shape_preserving{{.name = "shape-preserving",
                                        .summary = "shape-preserving weights, Floater 1997 (course 3.2)",
                                        .options = border_options,
                                        .order = 15,
                                        .run = run_with<MP::Shape_preserving_weights>}};
const Register_method intrinsic{
  {.name = "intrinsic",
   .summary = "Desbrun et al.'s intrinsic map on a fixed border: --lambda 1 conformal (harmonic), 0 authalic "
              "(course 3.3, 4.3)",
   .options = [] {
     auto o = border_options;
     o.push_back("lambda");
     return o;
   }(),
   .order = 16,
   .run = [](const Mesh& mesh, Vertex_uv_map uv, const Method_options& o, const Progress& p) {
     return run_barycentric(mesh, uv, o, p, MP::Intrinsic_weights{o.lambda});
   }}};

} // namespace
} // namespace unwrap
