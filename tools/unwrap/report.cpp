// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The JSON report of the unwrap tool. Its keys are stable snake_case names, each documented in
// tools/unwrap/report_schema.md; a change of their meaning or a removal bumps schema_version.

#include "judged_map.h"

#include <CGAL/version.h>

#include <algorithm>
#include <cctype>
#include <set>

#ifndef MP_TOOL_VERSION
#define MP_TOOL_VERSION "unknown"
#endif

namespace unwrap {

namespace {

constexpr int schema_version = 1;

Json summary_json(const MP::Distortion_summary& s)
{
  Json h = Json::object();
  h.add("low", s.histogram.low).add("high", s.histogram.high);
  Json counts = Json::array(), fractions = Json::array();
  for(auto c : s.histogram.counts) counts.push(c);
  for(auto f : s.histogram.area_fractions) fractions.push(f);
  h.add("counts", counts).add("area_fractions", fractions).add("non_finite", s.histogram.non_finite);
  Json j = Json::object();
  j.add("mean", s.mean).add("rms", s.rms).add("min", s.min).add("max", s.max).add("histogram", h);
  return j;
}

Json validity_json(const MP::Uv_validity<Mesh>& v)
{
  Json j = Json::object();
  j.add("valid", v.is_bijective())
    .add("locally_injective", v.is_locally_injective())
    .add("bijective", v.is_bijective())
    .add("orientation", v.orientation == CGAL::CLOCKWISE ? "clockwise" : "counterclockwise")
    .add("counterclockwise_faces", v.counterclockwise_faces)
    .add("clockwise_faces", v.clockwise_faces)
    .add("flipped_faces", v.flipped_faces.size())
    .add("degenerate_uv_faces", v.degenerate_faces.size())
    .add("non_injective_vertices", v.non_injective_vertices.size())
    .add("global_checked", v.global_checked)
    .add("border_intersections", v.border_intersections.size())
    .add("overlapping_face_pairs", v.overlaps.size())
    .add("overlapping_faces", overlapping_faces(v))
    .add("overlaps_truncated", v.overlaps_truncated);
  return j;
}

Json metrics_json(const MP::Distortion_metrics& m)
{
  Json j = Json::object();
  j.add("faces", m.faces)
    .add("zero_area_faces", m.zero_area_faces)
    .add("surface_area", m.surface_area)
    .add("uv_area", m.uv_area)
    .add("uv_scale", m.uv_scale)
    .add("l2_stretch_unscaled", m.l2_stretch_unscaled)
    .add("linf_stretch_unscaled", m.linf_stretch_unscaled)
    .add("l2_stretch", summary_json(m.l2_stretch))
    .add("linf_stretch", summary_json(m.linf_stretch))
    .add("conformal_distortion", summary_json(m.conformal_distortion))
    .add("mips", summary_json(m.mips))
    .add("area_ratio", summary_json(m.area_ratio))
    .add("area_distortion", summary_json(m.area_distortion))
    .add("green_lagrange", summary_json(m.green_lagrange))
    .add("symmetric_dirichlet", summary_json(m.symmetric_dirichlet))
    .add("angle_error", summary_json(m.angle_error))
    .add("angle_error_degrees", summary_json(m.angle_error_degrees));
  return j;
}

Json optional_json(const auto& o) { return o ? Json(*o) : Json(); }

// The options the method read, under their report names (the option names in snake_case).
Json options_json(const Command_line& cl, const Method& m)
{
  const Method_options& o = cl.options;
  Json j = Json::object();
  if(!cl.global.empty()) return j; // --global reads no method option
  for(const auto& name : m.options) {
    if(name == "border") j.add("border", o.border_given || m.name != "bff" ? o.border : std::string("free"));
    else if(name == "polygon" && !o.polygon.empty()) {
      Json p = Json::array();
      for(const auto& c : o.polygon) p.push(Json(Json::Array{c[0], c[1]}));
      j.add("polygon", p);
    } else if(name == "aspect" && o.border == "rectangle") j.add("aspect", o.aspect);
    else if(name == "distribution") j.add("distribution", o.distribution);
    else if(name == "corners") {
      Json c = Json::array();
      for(auto v : o.corners) c.push(std::size_t(v));
      j.add("corners", c);
    } else if(name == "pin") {
      Json p = Json::array();
      for(const auto& pin : o.pins)
        p.push(Json(Json::Object{{"vertex", std::size_t(pin.first)},
                                 {"uv", Json(Json::Array{pin.second.x(), pin.second.y()})}}));
      j.add("pins", p); // empty: the default pins
    } else if(name == "lambda") j.add("lambda", o.lambda);
    else if(name == "iterations") j.add("iterations", optional_json(o.iterations));
    else if(name == "tolerance") j.add("tolerance", optional_json(o.tolerance));
    else if(name == "convex-border") j.add("convex_border", o.convex_border);
    else if(name == "optimizer") j.add("optimizer", o.optimizer);
    else if(name == "multiresolution") j.add("multiresolution", o.multiresolution);
    else if(name == "order") j.add("order", optional_json(o.order));
    else if(name == "theta") j.add("theta", optional_json(o.theta));
    else if(name == "no-border-barrier") j.add("border_barrier", o.border_barrier);
  }
  return j;
}

// The library's phases under snake_case keys; a phase that ran more than once is summed.
Json phases_json(const std::vector<std::pair<std::string, double>>& timings)
{
  std::vector<std::pair<std::string, double>> sums;
  for(const auto& [name, s] : timings) {
    const std::string key = snake_case(name);
    const auto it = std::find_if(sums.begin(), sums.end(), [&](const auto& p) { return p.first == key; });
    if(it == sums.end()) sums.emplace_back(key, s);
    else it->second += s;
  }
  Json j = Json::object();
  for(const auto& [key, s] : sums) j.add(key, s);
  return j;
}

Json method_json(const Judged_map& run, const Command_line& cl, const Method& method)
{
  const MP::Result& r = run.result;
  // --bounded-distortion cuts and maps at once: no method of the registry ran
  return Json(Json::Object{{"name", cl.bounded_distortion > 0 ? std::string("bounded-distortion")
                                                           : !cl.global.empty() ? "global-" + cl.global : method.name},
                           {"description", r.method},
                           {"status", std::string(MP::to_string(r.status()))},
                           {"message", r.message()},
                           {"options", options_json(cl, method)},
                           {"solver", r.solver},
                           {"unknowns", r.unknowns},
                           {"nonzeros", r.nonzeros},
                           {"iterations", r.iterations},
                           {"negative_weights", r.negative_weights},
                           {"seconds", phases_json(r.outcome.timings)},
                           {"figures", run.method_figures}});
}

Json input_json(const Judged_map& run, const Command_line& cl)
{
  const Input_stats& s = run.stats;
  Json repair = Json::object(); // empty without --repair
  if(run.repair) {
    const MP::IO::Mesh_repair_report& r = *run.repair;
    repair = Json(Json::Object{{"changed", r.changed()},
                               {"merged_points", r.merged_points},
                               {"unused_points", r.unused_points},
                               {"removed_faces", r.removed_faces},
                               {"reversed_faces", r.reversed_faces},
                               {"duplicated_vertices", r.duplicated_vertices},
                               {"file_vertices", r.file_points.size()}});
  }
  return Json(Json::Object{{"file", cl.input},
                           {"repair", repair},
                           {"vertices", s.vertices},
                           {"isolated_vertices", s.isolated_vertices},
                           {"faces", s.faces},
                           {"edges", s.edges},
                           {"border_loops", s.border_loops},
                           {"components", s.components},
                           {"euler_characteristic", s.euler_characteristic},
                           {"genus", s.genus}});
}

Json tool_json()
{
  return Json(Json::Object{{"name", "unwrap"},
                           {"version", MP_TOOL_VERSION},
                           {"library", "CGAL Mesh Parameterization"},
                           {"cgal", CGAL_VERSION_STR}});
}

// the tool's phases as "seconds", and their sum as "total_seconds"
void add_seconds(Json& j, const std::vector<std::pair<std::string, double>>& seconds)
{
  Json secs = Json::object();
  double total = 0;
  for(const auto& [phase, s] : seconds) secs.add(phase, s), total += s;
  j.add("seconds", secs).add("total_seconds", total);
}

} // namespace

std::string snake_case(std::string_view name)
{
  std::string key;
  bool gap = false;
  for(std::size_t i = 0; i < name.size(); ++i) {
    char c = name[i];
    // the accented letters of phase names ("Möbius normalization") as their plain letter
    if(static_cast<unsigned char>(c) == 0xC3 && i + 1 < name.size()) {
      static constexpr std::string_view accented = "\xA4\xB6\xBC\xA9\xA8", plain = "aouee";
      if(const auto k = accented.find(name[i + 1]); k != std::string_view::npos) c = plain[k], ++i;
    }
    const unsigned char u = static_cast<unsigned char>(c);
    if(u < 0x80 && std::isalnum(u)) {
      if(gap && !key.empty()) key += '_';
      key += char(std::tolower(u));
      gap = false;
    } else {
      gap = true;
    }
  }
  return key.empty() ? "unnamed" : key;
}

std::size_t overlapping_faces(const MP::Uv_validity<Mesh>& v)
{
  std::set<Mesh::Face_index> faces;
  for(const auto& p : v.overlaps) faces.insert(p.first), faces.insert(p.second);
  return faces.size();
}

Json report_json(const Judged_map& run, const Command_line& cl, const Method& method, const Verdict& verdict,
                 const Json& outputs)
{
  Json j = Json::object();
  j.add("schema_version", schema_version);
  j.add("tool", tool_json());
  j.add("status", std::string(MP::to_string(verdict.status)))
    .add("message", verdict.message)
    .add("exit_code", verdict.exit_code);
  j.add("input", input_json(run, cl));
  j.add("method", method_json(run, cl, method));
  j.add("cut", run.cut);
  j.add("atlas", run.atlas);
  j.add("sphere", run.sphere);
  j.add("global", run.global);
  j.add("cones", run.cones);
  add_seconds(j, run.seconds);
  j.add("validity", validity_json(run.validity));
  j.add("distortion", metrics_json(run.metrics));
  j.add("outputs", outputs);
  return j;
}

Json section_report_json(const Judged_map& run, const Command_line& cl, const MP::Outcome& outcome,
                         const std::string& key, Json section, const Json& outputs)
{
  Json j = Json::object();
  j.add("schema_version", schema_version);
  j.add("tool", tool_json());
  j.add("status", std::string(MP::to_string(outcome.status()))).add("message", outcome.message()).add("exit_code", 0);
  j.add("input", input_json(run, cl));
  j.add(key, std::move(section));
  add_seconds(j, run.seconds);
  j.add("outputs", outputs);
  return j;
}

Json charts_report_json(const Judged_map& run, const Command_line& cl, const MP::Segmentation_result& r,
                        const Json& outputs)
{
  Json j = Json::object();
  j.add("schema_version", schema_version);
  j.add("tool", tool_json());
  j.add("status", std::string(MP::to_string(r.status()))).add("message", r.message()).add("exit_code", 0);
  j.add("input", input_json(run, cl));
  Json library_seconds = Json::object();
  for(const auto& [phase, s] : r.outcome.timings) library_seconds.add(snake_case(phase), s);
  Json per_chart = Json::array();
  for(const MP::Chart_statistics& c : r.charts) {
    Json one = Json::object();
    one.add("faces", c.faces).add("area", c.area).add("border_length", c.border_length);
    if(c.fitting_error) one.add("fitting_error", *c.fitting_error);
    per_chart.push(one);
  }
  j.add("charts", Json::object()
                    .add("strategy", cl.charts)
                    .add("library_strategy", r.strategy)
                    .add("number_of_charts", r.number_of_charts)
                    .add("raw_charts", r.raw_charts)
                    .add("disconnected_parts", r.disconnected_parts)
                    .add("disk_splits", r.disk_splits)
                    .add("merged_charts", r.merged_charts)
                    .add("seconds", library_seconds)
                    .add("per_chart", per_chart));
  add_seconds(j, run.seconds);
  j.add("outputs", outputs);
  return j;
}

} // namespace unwrap
