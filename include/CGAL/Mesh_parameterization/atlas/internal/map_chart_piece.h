// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_ATLAS_INTERNAL_MAP_CHART_PIECE_H
#define CGAL_MESH_PARAMETERIZATION_ATLAS_INTERNAL_MAP_CHART_PIECE_H

// One chart of an atlas, mapped and judged: ABF++ (or LSCM) first, LSCM when ABF++'s map is
// not bijective; a chart whose map is still not bijective, or whose stretch is above the bound,
// is split in two by the planar-proxy segmentation (VSA with two charts: the split follows the
// chart's largest change of normal, where a flat map must stretch) and both halves are mapped
// again; a chart too small to be split whose map is not bijective is relaxed into a bijective
// one (repair_flips). Everything here works on pieces (Piece_mesh), whatever the input's type.

#include <CGAL/Mesh_parameterization/angle_space/abf_plus_plus.h>
#include <CGAL/Mesh_parameterization/atlas/atlas_result.h>
#include <CGAL/Mesh_parameterization/atlas/internal/chart_pieces.h>
#include <CGAL/Mesh_parameterization/free_border/lscm.h>
#include <CGAL/Mesh_parameterization/metrics/distortion_metrics.h>
#include <CGAL/Mesh_parameterization/segmentation/segment_into_charts.h>

#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// when to split a chart, and when to stop splitting
struct Chart_split_rules
{
  double maximum_stretch = 1.1;
  // a chart above the stretch bound is split only while it has this many faces, and only this
  // many times: a small chart on a sharp tip would otherwise be cut down to single triangles
  std::size_t minimum_faces_for_stretch = 64;
  std::size_t maximum_stretch_splits = 6;
  // a chart whose map is not bijective is split while it can be, then repaired
  std::size_t maximum_splits = 16;
};

struct Piece_outcome
{
  bool split = false;
  bool split_for_stretch = false;
  std::vector<Chart_piece> parts;     // the halves, when split
  std::vector<Piece_kernel::Point_2> uv; // by vertex index of the piece, when not split
  Atlas_chart figures;
  bool fallback = false, repaired = false, above_bound = false;
};

inline bool split_piece(Chart_piece& piece, Piece_outcome& out)
{
  Piece_mesh& m = piece.mesh;
  auto label = m.add_property_map<Piece_mesh::Face_index, std::size_t>("f:atlas_half", 0).first;
  // by VSA only: segment_into_charts() would instantiate every strategy for the piece's mesh
  const auto two = CGAL::parameters::number_of_charts(2);
  const Segmentation_result s = segment_into_charts_by(m, label, two, Segmentation_strategy::vsa,
                                                       [&](auto& raw) { return vsa_charts(m, raw, two); });
  bool copied = false;
  if(s && s.number_of_charts >= 2) {
    copied = copy_into_pieces(
      m, m.points(), s.number_of_charts, [&](Piece_mesh::Face_index f) { return label[f]; },
      [&](Piece_mesh::Halfedge_index h) { return piece.corner[std::size_t(h)]; }, out.parts);
    for(Chart_piece& part : out.parts) {
      part.segmentation_chart = piece.segmentation_chart;
      part.splits = piece.splits + 1;
      part.importance = piece.importance;
    }
  }
  m.remove_property_map(label);
  if(!copied) out.parts.clear();
  return out.split = copied;
}

using Piece_uv_map = Piece_mesh::Property_map<Piece_mesh::Vertex_index, Piece_kernel::Point_2>;

// How a piece's first map came out
struct Piece_map
{
  bool bijective = false;
  bool fallback = false; // ABF++'s map was not bijective, LSCM's was taken
  bool repaired = false; // relaxed by repair_flips
  const char* method = "lscm";
};

// The chart method's map of a piece: ABF++, and LSCM when ABF++'s map is not bijective (or
// when the method is LSCM); LSCM's map is relaxed into a bijective one when `repair` (the
// repair runs only on a map that is not valid, so that no LSCM system is solved twice).
inline Piece_map map_piece(Piece_mesh& m, Piece_uv_map uv, Chart_method method, bool repair)
{
  Piece_map out;
  if(method == Chart_method::abf_plus_plus) {
    const Angle_space_result r = abf_plus_plus(m, uv, CGAL::parameters::check_validity(Validity_check::full));
    out.bijective = r.is_bijective();
    out.method = "abf++";
    out.fallback = !out.bijective;
    if(out.bijective) return out;
  }
  const Result r = lscm(m, uv, CGAL::parameters::check_validity(Validity_check::full).repair_flips(repair));
  out.bijective = r.is_bijective();
  out.repaired = r.repaired_faces > 0;
  out.method = out.repaired ? "lscm, repaired" : "lscm";
  return out;
}

// The figures of a mapped piece
inline Atlas_chart measure_piece(const Chart_piece& piece, Piece_uv_map uv, const Piece_map& map)
{
  const Distortion_metrics dm = distortion_metrics(piece.mesh, uv, CGAL::parameters::histogram_bins(0));
  Atlas_chart figures;
  figures.l2_stretch = dm.l2_stretch.rms;
  figures.area = dm.surface_area;
  figures.faces = piece.mesh.number_of_faces();
  figures.method = map.method;
  figures.bijective = map.bijective;
  figures.segmentation_chart = piece.segmentation_chart;
  figures.splits = piece.splits;
  figures.importance = piece.importance;
  return figures;
}

inline std::vector<Piece_kernel::Point_2> to_vector(const Piece_mesh& m, Piece_uv_map uv)
{
  std::vector<Piece_kernel::Point_2> out(m.number_of_vertices());
  for(auto v : m.vertices()) out[std::size_t(v)] = uv[v];
  return out;
}

inline Piece_outcome map_chart_piece(Chart_piece& piece, Chart_method method, const Chart_split_rules& rules)
{
  Piece_outcome out;
  Piece_mesh& m = piece.mesh;
  auto uv = m.add_property_map<Piece_mesh::Vertex_index, Piece_kernel::Point_2>("v:atlas_uv", Piece_kernel::Point_2(0, 0)).first;
  const std::size_t faces = m.number_of_faces();
  const bool may_split = faces >= 2 && piece.splits < rules.maximum_splits;
  // a chart that cannot be split is repaired at once
  Piece_map map = map_piece(m, uv, method, !may_split);
  const auto finish = [&] {
    m.remove_property_map(uv);
    return std::move(out);
  };
  if(!map.bijective && may_split) {
    if(split_piece(piece, out)) return finish();
    // no split was found (rare): repair after all
    const Result r = lscm(m, uv, CGAL::parameters::check_validity(Validity_check::full).repair_flips(true));
    map.bijective = r.is_bijective();
    map.repaired = r.repaired_faces > 0;
    if(map.repaired) map.method = "lscm, repaired";
  }
  out.fallback = map.fallback;
  out.repaired = map.repaired;
  out.figures = measure_piece(piece, uv, map);
  out.above_bound = !(out.figures.l2_stretch <= rules.maximum_stretch);
  if(map.bijective && out.above_bound && faces >= rules.minimum_faces_for_stretch &&
     piece.splits < rules.maximum_stretch_splits && split_piece(piece, out)) {
    out.split_for_stretch = true;
    return finish();
  }
  out.uv = to_vector(m, uv);
  return finish();
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
