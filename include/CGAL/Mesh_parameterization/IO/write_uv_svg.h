// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_IO_WRITE_UV_SVG_H
#define CGAL_MESH_PARAMETERIZATION_IO_WRITE_UV_SVG_H

/// \file write_uv_svg.h
/// An SVG picture of a uv layout, made to be judged at a glance: faces coloured by a per-face
/// value (a distortion) on a scale with a legend, invalid faces in red, the border in black and
/// the seams in magenta.

#include <CGAL/Mesh_parameterization/concepts.h>
#include <CGAL/Mesh_parameterization/internal/corner_uv.h>
#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>

#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdio>
#include <fstream>
#include <limits>
#include <optional>
#include <ranges>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace IO {

/// \ingroup PkgMeshParameterizationIO
/// How the values of the faces are spread over the colour scale of `write_uv_svg()`.
enum class Uv_svg_scale {
  linear,      ///< evenly from the ideal value to the high end
  logarithmic, ///< evenly in the logarithm of the value; linear if the ideal value is not positive
  /// logarithmic if the ideal value is positive and the high end at least 10 times larger, as
  /// area distortions often are, else linear
  automatic
};

namespace internal {

template <typename Map, typename G>
concept Svg_face_value_map = requires(const Map& m, typename boost::graph_traits<G>::face_descriptor f) {
  { get(m, f) } -> std::convertible_to<double>;
};

template <typename Range, typename G>
concept Svg_face_range =
  std::ranges::input_range<const Range> &&
  std::convertible_to<std::ranges::range_reference_t<const Range>, typename boost::graph_traits<G>::face_descriptor>;

struct Svg_rgb { int r, g, b; };

// The colour scale, from the ideal value (light) to the high end (dark): cream, yellow-green,
// green, teal, blue, indigo. Its lightness decreases steadily, so that the order reads without
// the legend, and it has no red, which is kept for the marked faces.
inline Svg_rgb svg_scale_colour(double t)
{
  static constexpr std::array<Svg_rgb, 7> ramp{{{252, 246, 196}, {214, 236, 150}, {140, 206, 120},
                                                {62, 168, 138}, {32, 124, 160}, {40, 74, 148},
                                                {36, 26, 88}}};
  t = std::clamp(std::isnan(t) ? 0. : t, 0., 1.) * double(ramp.size() - 1);
  const std::size_t i = std::min(std::size_t(t), ramp.size() - 2);
  const double s = t - double(i);
  auto mix = [s](int a, int b) { return int(std::lround(a + s * (b - a))); };
  return {mix(ramp[i].r, ramp[i + 1].r), mix(ramp[i].g, ramp[i + 1].g), mix(ramp[i].b, ramp[i + 1].b)};
}

inline std::string svg_hex(const Svg_rgb& c)
{
  char s[8];
  std::snprintf(s, sizeof s, "#%02x%02x%02x", c.r, c.g, c.b);
  return s;
}

constexpr const char* svg_marked_colour = "#e41a1c";   // marked faces, and nothing else
constexpr const char* svg_border_colour = "#000000";
constexpr const char* svg_seam_colour = "#c000c0";     // magenta: apart from the scale and the red
constexpr const char* svg_constraint_colour = "#ff7f00"; // orange: the constraints' targets
constexpr const char* svg_interior_colour = "#8c8c8c";
constexpr const char* svg_plain_colour = "#d4e4f4";    // the faces when no value is given
constexpr const char* svg_no_value_colour = "#b0b0b0"; // faces whose value is NaN

// A coordinate in pixels with at most two decimals and no trailing zeros: a hundredth of a
// pixel is below what can be seen, and coordinates are most of the file. Never "nan" or "inf".
inline void svg_number(std::string& out, double x)
{
  if(!std::isfinite(x) || std::abs(x) > 1e9) x = 0;
  char s[32];
  char* end = std::to_chars(s, s + sizeof s, x, std::chars_format::fixed, 2).ptr;
  while(end[-1] == '0') --end; // fixed with 2 decimals always has a '.'
  if(end[-1] == '.') --end;
  if(end - s == 2 && s[0] == '-' && s[1] == '0') s[0] = '0', end = s + 1;
  out.append(s, end);
}

// A value of the scale, as a legend prints it.
inline std::string svg_label(double x)
{
  char s[32];
  std::snprintf(s, sizeof s, std::abs(x) >= 1e3 && std::abs(x) < 1e7 ? "%.0f" : "%.3g", x);
  return s;
}

// Text for an element or an attribute: the five XML specials escaped, and the control
// characters that XML 1.0 does not allow dropped.
inline std::string svg_escape(const std::string& text)
{
  std::string out;
  for(char c : text) {
    switch(c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        if(static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\n' || c == '\r') out += c;
    }
  }
  return out;
}

// A rough width of a line of text in a sans-serif font of size font: the legend is sized with it
// so that no label runs off the picture. UTF-8 continuation bytes are not characters.
inline double svg_text_width(const std::string& text, double font)
{
  const auto chars = std::count_if(text.begin(), text.end(),
                                   [](char c) { return (static_cast<unsigned char>(c) & 0xc0) != 0x80; });
  return 0.62 * font * double(chars);
}

// The nearest-rank quantile q of values (reordered).
inline double svg_quantile(std::vector<double>& values, double q)
{
  if(values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double rank = std::ceil(std::clamp(q, 0., 1.) * double(values.size()));
  const std::size_t k = std::min(values.size() - 1, std::size_t(std::max(1., rank)) - 1);
  std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(k), values.end());
  return values[k];
}

// The colour scale's map from values to [0, 1], linear or logarithmic, and its round ticks.
struct Svg_value_scale
{
  double low, high;
  bool logarithmic;

  // 0 at low and below, 1 at high and above (infinity included)
  double position(double v) const
  {
    if(!(v > low)) return 0;
    if(!(v < high)) return 1;
    return logarithmic ? std::log(v / low) / std::log(high / low) : (v - low) / (high - low);
  }

  // Values strictly inside (low, high) and not too close to the ends, which are labelled anyway:
  // multiples of 1, 2 or 5 times a power of ten on a linear scale, a few of 1, 2, 5 times the
  // powers of ten on a logarithmic one.
  std::vector<double> ticks() const
  {
    std::vector<double> all;
    if(logarithmic) {
      for(const std::vector<double>& mantissas : {std::vector<double>{1, 2, 5}, std::vector<double>{1}}) {
        all.clear();
        for(double p = std::pow(10., std::floor(std::log10(low))); p < high; p *= 10)
          for(double m : mantissas) all.push_back(m * p);
        if(all.size() <= 12) break; // then at most about 7 fall inside
      }
    } else {
      const double raw = (high - low) / 4;
      const double power = std::pow(10., std::floor(std::log10(raw)));
      double step = 10 * power;
      for(double m : {1., 2., 5.})
        if(m * power >= raw) {
          step = m * power;
          break;
        }
      for(double k = std::ceil(low / step); k * step < high; ++k) all.push_back(k * step);
    }
    std::vector<double> ticks;
    for(double v : all)
      if(position(v) > 0.07 && position(v) < 0.93) ticks.push_back(v);
    return ticks;
  }
};

// Buffers the text of the file and writes it in pieces, so that a large mesh is not held twice.
struct Svg_writer
{
  std::ofstream& file;
  std::string s;
  void flush_if_large()
  {
    if(s.size() > (1u << 16)) {
      file << s;
      s.clear();
    }
  }
  Svg_writer& operator<<(const std::string& t) { s += t; return *this; }
  Svg_writer& operator<<(const char* t) { s += t; return *this; }
  Svg_writer& operator<<(char c) { s += c; return *this; }
  Svg_writer& operator<<(double x) { svg_number(s, x); return *this; }
};


// What the named parameters of write_uv_svg() ask for, resolved once, with their defaults.
struct Svg_settings
{
  double size = 1024;
  std::string title;
  std::string value_name = "value";
  double ideal_value = 1;
  std::optional<double> high_value;
  double high_quantile = 0.98;
  Uv_svg_scale scale = Uv_svg_scale::automatic;
  std::string marked_name = "flipped, degenerate or overlapping";
  bool draw_interior_edges = true;
  std::size_t interior_edges_face_limit = 200000;
};

template <typename NP>
Svg_settings svg_settings(const NP& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  Svg_settings s;
  s.size = double(choose_parameter(get_parameter(np, internal_np::svg_size), s.size));
  if(!(s.size > 0) || !std::isfinite(s.size)) s.size = Svg_settings{}.size;
  s.title = choose_parameter(get_parameter(np, internal_np::svg_title), s.title);
  s.value_name = choose_parameter(get_parameter(np, internal_np::value_name), s.value_name);
  s.ideal_value = double(choose_parameter(get_parameter(np, internal_np::ideal_value), s.ideal_value));
  if constexpr(Mesh_parameterization::internal::has_parameter<NP, internal_np::high_value_t>())
    s.high_value = double(get_parameter(np, internal_np::high_value));
  s.high_quantile = double(choose_parameter(get_parameter(np, internal_np::high_quantile), s.high_quantile));
  s.scale = choose_parameter(get_parameter(np, internal_np::value_scale), s.scale);
  s.marked_name = choose_parameter(get_parameter(np, internal_np::marked_name), s.marked_name);
  s.draw_interior_edges = bool(choose_parameter(get_parameter(np, internal_np::draw_interior_edges), true));
  s.interior_edges_face_limit = std::size_t(
    choose_parameter(get_parameter(np, internal_np::interior_edges_face_limit), s.interior_edges_face_limit));
  return s;
}

using Svg_uv = std::array<double, 2>;

inline bool svg_finite(const Svg_uv& q) { return std::isfinite(q[0]) && std::isfinite(q[1]); }

// The faces as the picture sees them: those drawn (every corner finite) with their value, and
// the counts and extremes that the scale, the frame and the legend are made of.
template <typename Face>
struct Svg_faces
{
  struct Drawn { Face f; double value; bool marked; };
  std::vector<Drawn> drawn;
  std::vector<double> unmarked_values; // the finite values of the unmarked drawn faces
  std::vector<double> face_sizes;      // square roots of the uv areas of the drawn faces
  std::size_t not_drawn = 0, marked = 0, no_value = 0;
  bool below_ideal = false;            // an unmarked face has a value below the ideal one
  double xmin = std::numeric_limits<double>::infinity(), ymin = xmin, xmax = -xmin, ymax = -xmin;
};

// The first step: which faces are drawn, with which value, marked or not.
template <typename TM, typename UvMap, typename ValueOf, typename FaceRange>
auto svg_collect_faces(const TM& tm, const UvMap& uv, bool has_values, const ValueOf& value_of,
                       const FaceRange& marked, double ideal_value)
{
  namespace MPI = Mesh_parameterization::internal;
  using GTr = boost::graph_traits<TM>;
  using face_descriptor = typename GTr::face_descriptor;
  auto is_marked = MPI::face_map<bool>(tm, false);
  for(face_descriptor f : marked)
    if(f != GTr::null_face()) put(is_marked, f, true);

  Svg_faces<face_descriptor> out;
  out.drawn.reserve(std::size_t(num_faces(tm)));
  for(face_descriptor f : faces(tm)) {
    const bool m = get(is_marked, f);
    out.marked += m;
    double box[4] = {out.xmin, out.ymin, out.xmax, out.ymax};
    double area2 = 0; // twice the signed uv area, by the shoelace formula
    Svg_uv first{0, 0}, last{0, 0};
    bool ok = true, start = true;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
      const Svg_uv q = MPI::corner_uv(tm, uv, h);
      if(!svg_finite(q)) { ok = false; break; }
      box[0] = std::min(box[0], q[0]), box[1] = std::min(box[1], q[1]);
      box[2] = std::max(box[2], q[0]), box[3] = std::max(box[3], q[1]);
      if(start) first = q, start = false;
      else area2 += last[0] * q[1] - last[1] * q[0];
      last = q;
    }
    if(!ok) { ++out.not_drawn; continue; }
    area2 += last[0] * first[1] - last[1] * first[0];
    out.xmin = box[0], out.ymin = box[1], out.xmax = box[2], out.ymax = box[3];
    out.face_sizes.push_back(std::sqrt(std::abs(area2)));
    const double value = has_values ? double(value_of(f)) : 0.;
    out.drawn.push_back({f, value, m});
    if(!has_values || m) continue;
    if(std::isnan(value)) ++out.no_value;
    else if(std::isfinite(value)) out.unmarked_values.push_back(value);
    if(value < ideal_value) out.below_ideal = true;
  }
  return out;
}

// The colour scale: from the ideal value to the given or robust high end.
inline Svg_value_scale svg_choose_scale(const Svg_settings& s, std::vector<double>& unmarked_values)
{
  const double low = std::isfinite(s.ideal_value) ? s.ideal_value : 0.;
  double high = s.high_value ? *s.high_value : svg_quantile(unmarked_values, s.high_quantile);
  if(!(high > low) || !std::isfinite(high)) high = low + (low != 0 ? 0.1 * std::abs(low) : 1.);
  const bool logarithmic = low > 0 && (s.scale == Uv_svg_scale::logarithmic ||
                                       (s.scale == Uv_svg_scale::automatic && high >= 10 * low));
  return {low, high, logarithmic};
}

// Faces grouped by colour: a shared fill attribute keeps the file small, and the marked faces,
// drawn last, are never hidden under the faces that overlap them.
constexpr std::size_t svg_levels = 64;
constexpr std::size_t svg_no_value_group = svg_levels, svg_marked_group = svg_levels + 1;

template <typename Face>
std::vector<std::vector<Face>> svg_colour_groups(const Svg_faces<Face>& faces, bool has_values,
                                                 const Svg_value_scale& scale)
{
  std::vector<std::vector<Face>> groups(svg_levels + 2);
  for(const auto& d : faces.drawn) {
    std::size_t g = 0;
    if(d.marked) g = svg_marked_group;
    else if(has_values && std::isnan(d.value)) g = svg_no_value_group;
    else if(has_values) g = std::size_t(std::lround(scale.position(d.value) * double(svg_levels - 1)));
    groups[g].push_back(d.f);
  }
  return groups;
}

inline std::string svg_group_colour(std::size_t g, bool has_values)
{
  if(g == svg_marked_group) return svg_marked_colour;
  if(g == svg_no_value_group) return svg_no_value_colour;
  return has_values ? svg_hex(svg_scale_colour(double(g) / double(svg_levels - 1))) : svg_plain_colour;
}

// Where the layout goes in the picture: the title above, the uv scaled to pixels with the v
// axis up (SVG's y goes down), the legend to its right.
struct Svg_frame
{
  double font, margin, top;   // text size, margin, height of what is above the layout
  double xmin, ymax, scale;   // uv to pixels
  double layout_w, layout_h;  // size of the layout in pixels
  double thick;               // width of the border lines
  double x(const Svg_uv& q) const { return margin + (q[0] - xmin) * scale; }
  double y(const Svg_uv& q) const { return top + (ymax - q[1]) * scale; }
};

template <typename Face>
Svg_frame svg_frame(const Svg_settings& s, const Svg_faces<Face>& faces)
{
  double xmin = faces.xmin, ymin = faces.ymin, xmax = faces.xmax, ymax = faces.ymax;
  if(faces.drawn.empty()) xmin = ymin = 0, xmax = ymax = 1;
  const double font = std::max(10., s.size / 64);
  const double extent = std::max(xmax - xmin, ymax - ymin);
  const double scale = (extent > 0 && std::isfinite(extent)) ? s.size / extent : 1.;
  return {font, font, (s.title.empty() ? 0. : 2.5 * font) + font, xmin, ymax, scale,
          (xmax - xmin) * scale, (ymax - ymin) * scale, std::max(0.75, s.size / 600)};
}

// Interior edges are the strokes of the faces, as wide as a small part of a typical face so
// that a fine mesh does not turn grey.
template <typename Face>
double svg_interior_edge_width(Svg_faces<Face>& faces, const Svg_frame& frame)
{
  const double typical_face = faces.face_sizes.empty() ? 0. : svg_quantile(faces.face_sizes, 0.5) * frame.scale;
  return std::clamp(0.06 * typical_face, 0.1, 0.6);
}

using Svg_side = std::array<Svg_uv, 2>;
struct Svg_sides { std::vector<Svg_side> border, seams; };

// Each positional constraint as where its point landed and its target: a segment drawn from
// the one to the other, the target circled, so that a residual shows as a tail.
template <typename TM, typename UvMap, typename ConstraintRange>
std::vector<Svg_side> svg_constraint_marks(const TM& tm, const UvMap& uv, const ConstraintRange& constraints)
{
  using GTr = boost::graph_traits<TM>;
  namespace MPI = Mesh_parameterization::internal;
  std::vector<Svg_side> marks;
  for(const auto& c : constraints) {
    Svg_uv landing{0., 0.};
    if(c.on_vertex()) {
      if(c.vertex == GTr::null_vertex() || halfedge(c.vertex, tm) == GTr::null_halfedge()) continue;
      // the uv of a corner of the vertex (the same on every corner but across a seam)
      for(auto h : CGAL::halfedges_around_target(halfedge(c.vertex, tm), tm))
        if(face(h, tm) != GTr::null_face()) {
          landing = MPI::corner_uv(tm, uv, h);
          break;
        }
    } else {
      if(c.face == GTr::null_face()) continue;
      // face_uv() and Uv_constraint take the corners in the same order
      const auto q = MPI::face_uv(tm, uv, halfedge(c.face, tm));
      for(int k = 0; k < 3; ++k)
        for(int i = 0; i < 2; ++i) landing[std::size_t(i)] += c.barycentric[std::size_t(k)] * q[std::size_t(k)][std::size_t(i)];
    }
    const Svg_uv target{c.target[0], c.target[1]};
    if(svg_finite(landing) && svg_finite(target)) marks.push_back({landing, target});
  }
  return marks;
}

// The border sides (a face on one side only) and the seam sides (a face on each side, with
// different uv: only a corner map has them, and each side of a seam is drawn).
template <typename TM, typename UvMap>
Svg_sides svg_border_and_seams(const TM& tm, const UvMap& uv)
{
  using GTr = boost::graph_traits<TM>;
  auto corner = [&](auto h) { return Mesh_parameterization::internal::corner_uv(tm, uv, h); };
  Svg_sides sides;
  for(auto h : halfedges(tm)) {
    const auto o = opposite(h, tm);
    if(face(h, tm) == GTr::null_face()) { // drawn as the side of the face across
      if(face(o, tm) == GTr::null_face()) continue;
      const Svg_uv a = corner(prev(o, tm)), b = corner(o);
      if(svg_finite(a) && svg_finite(b)) sides.border.push_back({a, b});
    } else if constexpr(Corner_uv_map<UvMap, TM>) {
      if(face(o, tm) == GTr::null_face()) continue;
      const Svg_uv a = corner(prev(h, tm)), b = corner(h);
      if((a != corner(o) || b != corner(prev(o, tm))) && svg_finite(a) && svg_finite(b)) sides.seams.push_back({a, b});
    }
  }
  return sides;
}

// The legend's content (text not escaped yet) and its size, known before anything is written
// so that the picture is wide enough for it.
struct Svg_swatch { const char* colour; double edge_width; std::string label; }; // edge_width 0: faces

struct Svg_legend
{
  bool has_values, below_ideal;
  std::string value_name, high_label, low_label, scale_note;
  std::vector<Svg_swatch> swatches;
  std::vector<std::string> notes; // small grey lines under the swatches
  double x, bar_w, bar_h, width, height;
};

template <typename Face>
Svg_legend svg_legend(const Svg_settings& s, const Svg_faces<Face>& faces, const Svg_value_scale& scale,
                      const Svg_sides& sides, std::size_t constraints, bool has_values, bool interior_edges,
                      const Svg_frame& frame)
{
  const double font = frame.font;
  Svg_legend l{has_values, faces.below_ideal, s.value_name, svg_label(scale.high), svg_label(scale.low) + " (ideal)",
               std::string(scale.logarithmic ? "logarithmic" : "linear") + " scale, top " +
                 (s.high_value ? std::string("given") : svg_label(100 * s.high_quantile) + "th percentile"),
               {}, {}, frame.margin + frame.layout_w + 2 * frame.margin, 1.5 * font,
               has_values ? std::max(10 * font, 0.4 * s.size) : 0., 8 * font, 0.};
  l.swatches.push_back({svg_marked_colour, 0., s.marked_name + ": " + std::to_string(faces.marked)});
  if(faces.no_value > 0) l.swatches.push_back({svg_no_value_colour, 0., "no value: " + std::to_string(faces.no_value)});
  l.swatches.push_back({svg_border_colour, frame.thick, "border: " + std::to_string(sides.border.size()) + " edges"});
  // seams a little wider than the border, to tell them apart where the two sides of a seam touch
  if(!sides.seams.empty())
    l.swatches.push_back({svg_seam_colour, 1.5 * frame.thick, "seam: " + std::to_string(sides.seams.size() / 2) + " edges"});
  if(constraints > 0)
    l.swatches.push_back({svg_constraint_colour, frame.thick,
                          "constraints: " + std::to_string(constraints) + " (target circled, tail to where it landed)"});
  if(faces.not_drawn > 0) l.notes.push_back(std::to_string(faces.not_drawn) + " faces with non-finite uv not drawn");
  if(s.draw_interior_edges && !interior_edges)
    l.notes.push_back("interior edges omitted above " + std::to_string(s.interior_edges_face_limit) + " faces");
  if(has_values)
    l.width = std::max({l.width, 1.08 * svg_text_width(l.value_name, font),
                        l.bar_w + font + svg_text_width("> " + l.high_label, font),
                        l.bar_w + font + svg_text_width("< " + l.low_label, font),
                        0.85 * svg_text_width(l.scale_note, font)});
  for(const auto& w : l.swatches) l.width = std::max(l.width, l.bar_w + 0.6 * font + svg_text_width(w.label, font));
  for(const auto& n : l.notes) l.width = std::max(l.width, 0.85 * svg_text_width(n, font));
  l.height = (has_values ? 1.6 * font + l.bar_h + 2.2 * font : 0.) + 1.6 * font * double(l.swatches.size() + l.notes.size());
  return l;
}

inline void svg_write_header(Svg_writer& out, const Svg_settings& s, const Svg_legend& legend, const Svg_frame& frame)
{
  const double font = frame.font, margin = frame.margin;
  const double width = std::max(legend.x + legend.width, margin + 1.25 * svg_text_width(s.title, font)) + margin;
  const double height = frame.top + std::max(frame.layout_h, legend.height) + margin;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\""
      << width << "\" height=\"" << height << "\" viewBox=\"0 0 " << width << ' ' << height << "\">\n";
  if(!s.title.empty()) out << "<title>" << svg_escape(s.title) << "</title>\n";
  out << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  if(!s.title.empty())
    out << "<text x=\"" << margin << "\" y=\"" << margin + 1.2 * font << "\" font-family=\"sans-serif\" font-size=\""
        << 1.2 * font << "\" font-weight=\"bold\">" << svg_escape(s.title) << "</text>\n";
}

// The faces, group by group. Without interior edges each face is stroked in its own colour,
// to cover the hairlines that anti-aliasing leaves between adjacent faces.
template <typename TM, typename UvMap, typename Face>
void svg_write_faces(Svg_writer& out, const TM& tm, const UvMap& uv, const std::vector<std::vector<Face>>& groups,
                     bool has_values, const Svg_frame& frame, bool interior_edges, double interior_width)
{
  out << "<g id=\"faces\" stroke-linejoin=\"round\" stroke-width=\"" << (interior_edges ? interior_width : 0.5) << '"';
  if(interior_edges) out << " stroke=\"" << svg_interior_colour << '"';
  out << ">\n";
  for(std::size_t g = 0; g < groups.size(); ++g) {
    if(groups[g].empty()) continue;
    const std::string c = svg_group_colour(g, has_values);
    out << "<g fill=\"" << c << '"';
    if(!interior_edges) out << " stroke=\"" << c << '"';
    out << ">\n";
    for(Face f : groups[g]) {
      out << "<polygon points=\"";
      bool first = true;
      for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
        const Svg_uv q = Mesh_parameterization::internal::corner_uv(tm, uv, h);
        out << (first ? "" : " ") << frame.x(q) << ',' << frame.y(q);
        first = false;
      }
      out << "\"/>\n";
      out.flush_if_large();
    }
    out << "</g>\n";
  }
  out << "</g>\n";
}

inline void svg_write_sides(Svg_writer& out, const char* id, const char* colour, double stroke_width,
                            const std::vector<Svg_side>& sides, const Svg_frame& frame)
{
  if(sides.empty()) return;
  out << "<g id=\"" << id << "\" stroke=\"" << colour << "\" stroke-width=\"" << stroke_width
      << "\" stroke-linecap=\"round\">\n";
  for(const Svg_side& s : sides) {
    out << "<line x1=\"" << frame.x(s[0]) << "\" y1=\"" << frame.y(s[0]) << "\" x2=\"" << frame.x(s[1])
        << "\" y2=\"" << frame.y(s[1]) << "\"/>\n";
    out.flush_if_large();
  }
  out << "</g>\n";
}

inline void svg_write_constraint_marks(Svg_writer& out, const std::vector<Svg_side>& marks, const Svg_frame& frame)
{
  if(marks.empty()) return;
  out << "<g id=\"constraints\" stroke=\"" << svg_constraint_colour << "\" stroke-width=\"" << frame.thick
      << "\" fill=\"none\" stroke-linecap=\"round\">\n";
  for(const Svg_side& m : marks) {
    out << "<line x1=\"" << frame.x(m[0]) << "\" y1=\"" << frame.y(m[0]) << "\" x2=\"" << frame.x(m[1]) << "\" y2=\""
        << frame.y(m[1]) << "\"/>\n<circle cx=\"" << frame.x(m[1]) << "\" cy=\"" << frame.y(m[1]) << "\" r=\""
        << 3 * frame.thick << "\"/>\n";
  }
  out << "</g>\n";
}

inline void svg_write_text(Svg_writer& out, double x, double y, const std::string& t, const char* extra = "")
{
  out << "<text x=\"" << x << "\" y=\"" << y << '"' << extra << '>' << t << "</text>\n";
}

// The colour bar of the legend, with its ticks; returns the height it takes.
inline double svg_write_colour_bar(Svg_writer& out, const Svg_legend& l, const Svg_value_scale& scale, double y,
                                   double font)
{
  const double x = l.x;
  svg_write_text(out, x, y + font, svg_escape(l.value_name), " font-weight=\"bold\"");
  const double bar_y = y + 1.6 * font;
  out << "<defs><linearGradient id=\"value-scale\" x1=\"0\" y1=\"1\" x2=\"0\" y2=\"0\">\n";
  for(std::size_t g = 0; g < svg_levels; ++g)
    out << "<stop offset=\"" << double(g) / double(svg_levels - 1) << "\" stop-color=\"" << svg_group_colour(g, true)
        << "\"/>\n";
  out << "</linearGradient></defs>\n<rect x=\"" << x << "\" y=\"" << bar_y << "\" width=\"" << l.bar_w
      << "\" height=\"" << l.bar_h << "\" fill=\"url(#value-scale)\" stroke=\"#000000\" stroke-width=\"0.5\"/>\n";
  auto tick = [&](double v, const std::string& label) {
    const double ty = bar_y + l.bar_h * (1 - scale.position(v));
    out << "<line x1=\"" << x + l.bar_w << "\" y1=\"" << ty << "\" x2=\"" << x + l.bar_w + 0.4 * font << "\" y2=\""
        << ty << "\" stroke=\"#000000\" stroke-width=\"0.5\"/>\n";
    svg_write_text(out, x + l.bar_w + 0.6 * font, ty + 0.35 * font, label);
  };
  tick(scale.high, "&#8805; " + l.high_label);
  for(double v : scale.ticks()) tick(v, svg_label(v));
  tick(scale.low, (l.below_ideal ? "&#8804; " : "") + l.low_label);
  svg_write_text(out, x, bar_y + l.bar_h + 1.4 * font, l.scale_note, " font-size=\"0.85em\" fill=\"#555555\"");
  return 1.6 * font + l.bar_h + 2.2 * font;
}

// The legend: the colour bar, then one swatch per kind of face and edge, then the notes.
inline void svg_write_legend(Svg_writer& out, const Svg_legend& l, const Svg_value_scale& scale, const Svg_frame& frame)
{
  const double font = frame.font;
  out << "<g id=\"legend\" font-family=\"sans-serif\" font-size=\"" << font << "\">\n";
  double y = frame.top;
  if(l.has_values) y += svg_write_colour_bar(out, l, scale, y, font);
  for(const auto& [colour, edge_width, label] : l.swatches) { // faces get a square, edges a line
    if(edge_width > 0)
      out << "<line x1=\"" << l.x << "\" y1=\"" << y + 0.5 * font << "\" x2=\"" << l.x + l.bar_w << "\" y2=\""
          << y + 0.5 * font << "\" stroke=\"" << colour << "\" stroke-width=\"" << edge_width << "\"/>\n";
    else
      out << "<rect x=\"" << l.x << "\" y=\"" << y << "\" width=\"" << l.bar_w << "\" height=\"" << font << "\" fill=\""
          << colour << "\"/>\n";
    svg_write_text(out, l.x + l.bar_w + 0.6 * font, y + 0.85 * font, svg_escape(label));
    y += 1.6 * font;
  }
  for(const std::string& n : l.notes) {
    svg_write_text(out, l.x, y + 0.85 * font, n, " font-size=\"0.85em\" fill=\"#555555\"");
    y += 1.6 * font;
  }
  out << "</g>\n";
}

// write_uv_svg() with or without values (value_of(f) is the value of face f when has_values):
// the steps above, then the file closed and checked, so that a full disk is not a success.
template <typename TM, typename UvMap, typename ValueOf, typename FaceRange>
bool write_uv_svg_impl(const std::string& filename, const TM& tm, const UvMap& uv, bool has_values,
                       const ValueOf& value_of, const FaceRange& marked, const std::vector<Svg_side>& constraint_marks,
                       const Svg_settings& s)
{
  std::ofstream file(filename);
  if(!file) return false;
  auto faces = svg_collect_faces(tm, uv, has_values, value_of, marked, s.ideal_value);
  // the frame holds the constraints' targets too, wherever they are
  if(!faces.drawn.empty())
    for(const Svg_side& m : constraint_marks)
      for(const Svg_uv& q : m) {
        faces.xmin = std::min(faces.xmin, q[0]), faces.ymin = std::min(faces.ymin, q[1]);
        faces.xmax = std::max(faces.xmax, q[0]), faces.ymax = std::max(faces.ymax, q[1]);
      }
  const Svg_value_scale scale = svg_choose_scale(s, faces.unmarked_values);
  const auto groups = svg_colour_groups(faces, has_values, scale);
  const Svg_frame frame = svg_frame(s, faces);
  const bool interior_edges = s.draw_interior_edges && faces.drawn.size() <= s.interior_edges_face_limit;
  const Svg_sides sides = svg_border_and_seams(tm, uv);
  const Svg_legend legend =
    svg_legend(s, faces, scale, sides, constraint_marks.size(), has_values, interior_edges, frame);

  Svg_writer out{file, {}};
  svg_write_header(out, s, legend, frame);
  svg_write_faces(out, tm, uv, groups, has_values, frame, interior_edges, svg_interior_edge_width(faces, frame));
  svg_write_sides(out, "seam-edges", svg_seam_colour, 1.5 * frame.thick, sides.seams, frame);
  svg_write_sides(out, "border-edges", svg_border_colour, frame.thick, sides.border, frame);
  svg_write_constraint_marks(out, constraint_marks, frame);
  svg_write_legend(out, legend, scale, frame);
  out << "</svg>\n";
  file << out.s;
  file.close();
  return !file.fail();
}

} // namespace internal

/// \ingroup PkgMeshParameterizationIO
/// Writes to `filename` an SVG picture of the uv layout of `tm`, to judge it at a glance:
/// - every face filled by its value (named parameter `face_value_map`, for instance a
///   distortion of `Face_distortion`) on a colour scale that goes from light, at `ideal_value`,
///   to dark, at `high_value` (by default a high quantile of the values, not their maximum, so
///   that a few slivers do not wash the picture out); a legend beside the layout shows the
///   scale with its ticks and `value_name`. Faces whose value is NaN are grey. Without values,
///   every face is filled in one light colour;
/// - the faces of `marked_faces` (for instance `invalid_uv_faces()` of a `check_uv_validity()`)
///   filled in red, drawn after the others so that the faces they overlap do not hide them; the
///   scale has no red;
/// - the border edges (with no face on one side) in black, the seam edges (with a face on each
///   side but different uv on the two sides, which only a `Corner_uv_map` can give; the uv are
///   compared as doubles) in magenta on each side, and the interior edges thin and grey;
/// - the positional constraints of `constraints` (constraints/uv_constraints.h), if given: each
///   target circled in orange, with a tail to where its point landed in `uv`, so that a
///   residual shows at a glance; the frame holds the targets;
/// - `svg_title` above the layout.
///
/// The v axis points up. Faces with a non-finite uv corner are not drawn (the legend counts
/// them). Coordinates are written with two decimals, in pixels. To colour the faces by one value
/// of `Face_distortion`, wrap the map filled by `distortion_metrics()`
/// (`<boost/property_map/transform_value_property_map.hpp>`):
/// \code
/// auto sigma = boost::make_transform_value_property_map(
///   [](const MP::Face_distortion& d) { return d.conformal_distortion; }, distortion_map);
/// MP::IO::write_uv_svg("layout.svg", mesh, uv, MP::parameters::face_value_map(sigma)
///                                                .value_name("shear").marked_faces(invalid));
/// \endcode
///
/// \tparam TriangleMesh a model of `Triangle_face_graph`
/// \tparam UvMap a model of `Readable_uv_map`: keyed by vertex or by face corner
/// \param filename the file to write
/// \param tm the mesh
/// \param uv its uv map
/// \param np optional named parameters among those listed below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{face_value_map}
///     \cgalParamDescription{the value of each face, which gives its colour}
///     \cgalParamType{a readable property map from the faces of `tm` to a type convertible to `double`}
///     \cgalParamDefault{none: no colour scale, every face in one light colour}
///   \cgalParamNEnd
///   \cgalParamNBegin{marked_faces}
///     \cgalParamDescription{the faces to fill in red; a face listed twice is drawn once}
///     \cgalParamType{a range of faces of `tm` (`std::cref(range)` to avoid a copy)}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{constraints}
///     \cgalParamDescription{positional constraints to mark, as given to `lscm()`}
///     \cgalParamType{a range of `Uv_constraint<TriangleMesh>` (`std::cref(range)` to avoid a copy)}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{svg_size}
///     \cgalParamDescription{length in pixels of the longer side of the layout; the title and
///       the legend add to it}
///     \cgalParamType{`double`} \cgalParamDefault{1024}
///   \cgalParamNEnd
///   \cgalParamNBegin{svg_title}
///     \cgalParamDescription{a line written above the layout and as the SVG title, for instance
///       "mesh.off — lscm — 0 flipped, 0 overlapping pairs"}
///     \cgalParamType{`std::string`} \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{value_name}
///     \cgalParamDescription{the quantity the faces are coloured by, written above the colour bar}
///     \cgalParamType{`std::string`} \cgalParamDefault{"value"}
///   \cgalParamNEnd
///   \cgalParamNBegin{ideal_value}
///     \cgalParamDescription{the value of an undistorted face, the light low end of the scale:
///       1 for the conformal or the area distortion, 0 for the angle error; smaller values get
///       the colour of the low end}
///     \cgalParamType{`double`} \cgalParamDefault{1}
///   \cgalParamNEnd
///   \cgalParamNBegin{high_value}
///     \cgalParamDescription{the value of the dark high end of the scale; larger values get its
///       colour. The default differs from map to map: to compare two maps, give both pictures
///       the same high end}
///     \cgalParamType{`double`}
///     \cgalParamDefault{the `high_quantile` of the finite values of the unmarked faces}
///   \cgalParamNEnd
///   \cgalParamNBegin{high_quantile}
///     \cgalParamDescription{the fraction of the unmarked faces, counted (not weighted by area),
///       whose value is at most the default `high_value`}
///     \cgalParamType{`double`} \cgalParamDefault{0.98}
///   \cgalParamNEnd
///   \cgalParamNBegin{value_scale}
///     \cgalParamDescription{how the values are spread between the two ends of the scale}
///     \cgalParamType{`Uv_svg_scale`} \cgalParamDefault{`Uv_svg_scale::automatic`}
///   \cgalParamNEnd
///   \cgalParamNBegin{marked_name}
///     \cgalParamDescription{what the marked faces are, written in the legend}
///     \cgalParamType{`std::string`} \cgalParamDefault{"flipped, degenerate or overlapping"}
///   \cgalParamNEnd
///   \cgalParamNBegin{draw_interior_edges}
///     \cgalParamDescription{whether to draw the interior edges, thin and grey}
///     \cgalParamType{`bool`} \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{interior_edges_face_limit}
///     \cgalParamDescription{above this many drawn faces the interior edges are not drawn,
///       whatever `draw_interior_edges` says: they would hide the colours}
///     \cgalParamType{`std::size_t`} \cgalParamDefault{200000}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return `false` if the file cannot be written, including when closing it fails (a full disk)
template <Triangle_face_graph TriangleMesh, typename UvMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
  requires Readable_uv_map<UvMap, TriangleMesh>
bool write_uv_svg(const std::string& filename, const TriangleMesh& tm, const UvMap& uv,
                  const NamedParameters& np = CGAL::parameters::default_values())
{
  namespace MPI = Mesh_parameterization::internal;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  const internal::Svg_settings settings = internal::svg_settings(np);
  std::vector<internal::Svg_side> constraint_marks;
  if constexpr(MPI::has_parameter<NamedParameters, internal_np::constraints_t>())
    constraint_marks =
      internal::svg_constraint_marks(tm, uv, CGAL::parameters::get_parameter_reference(np, internal_np::constraints));
  auto draw = [&](const auto& marked) {
    static_assert(internal::Svg_face_range<std::remove_cvref_t<decltype(marked)>, TriangleMesh>,
                  "marked_faces must be a range of faces of the mesh");
    if constexpr(MPI::has_parameter<NamedParameters, internal_np::face_value_map_t>()) {
      const auto values = CGAL::parameters::get_parameter(np, internal_np::face_value_map);
      static_assert(internal::Svg_face_value_map<decltype(values), TriangleMesh>,
                    "face_value_map must map the faces of the mesh to numbers");
      return internal::write_uv_svg_impl(filename, tm, uv, true, [&](face_descriptor f) { return double(get(values, f)); },
                                         marked, constraint_marks, settings);
    } else {
      return internal::write_uv_svg_impl(filename, tm, uv, false, [](face_descriptor) { return 0.; }, marked,
                                         constraint_marks, settings);
    }
  };
  if constexpr(MPI::has_parameter<NamedParameters, internal_np::marked_faces_t>())
    return draw(CGAL::parameters::get_parameter_reference(np, internal_np::marked_faces));
  else
    return draw(std::vector<face_descriptor>{});
}

} // namespace IO
} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_IO_WRITE_UV_SVG_H
