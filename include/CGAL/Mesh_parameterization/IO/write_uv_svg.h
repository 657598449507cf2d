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

/// \ingroup PkgMeshParameterizationIO
/// How `write_uv_svg()` draws a uv layout.
struct Uv_svg_options
{
  /// length in pixels of the longer side of the layout; the title and the legend add to it
  double size = 1024;
  /// a line written above the layout, for instance "mesh.off — lscm — 0 flipped, 0 overlapping
  /// pairs"; none if empty
  std::string title;
  /// the quantity the faces are coloured by, written above the colour bar
  std::string value_name = "value";
  /// the value of an undistorted face, the light low end of the scale: 1 for the conformal or
  /// the area distortion, 0 for the angle error. Smaller values get the colour of the low end.
  double ideal_value = 1;
  /// the value of the dark high end of the scale; larger values get its colour. By default the
  /// `high_quantile` of the finite values of the unmarked faces, which differs from map to map:
  /// to compare two maps, give both pictures the same high end
  std::optional<double> high_value;
  /// the fraction of the unmarked faces, counted (not weighted by area), whose value is at most
  /// the default `high_value`: below 1 so that a few slivers with huge values do not wash the
  /// picture out
  double high_quantile = 0.98;
  /// how the values are spread between the two ends of the scale
  Uv_svg_scale scale = Uv_svg_scale::automatic;
  /// what the marked faces are, written in the legend
  std::string marked_name = "flipped, degenerate or overlapping";
  /// whether to draw the interior edges, thin and grey
  bool draw_interior_edges = true;
  /// above this many drawn faces the interior edges are not drawn, whatever
  /// `draw_interior_edges` says: they would hide the colours (the file stays as large, the
  /// edges being the strokes of the faces)
  std::size_t interior_edges_face_limit = 200000;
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

} // namespace internal

namespace internal {

// write_uv_svg() with or without values: value_of(f) is the value of face f when has_values.
template <typename TM, typename UvMap, typename ValueOf, typename FaceRange>
bool write_uv_svg_impl(const std::string& filename, const TM& tm, const UvMap& uv, bool has_values,
                       const ValueOf& value_of, const FaceRange& marked, const Uv_svg_options& options)
{
  namespace MPI = Mesh_parameterization::internal;
  using GTr = boost::graph_traits<TM>;
  using face_descriptor = typename GTr::face_descriptor;
  using Uv = std::array<double, 2>;
  std::ofstream file(filename);
  if(!file) return false;

  auto is_marked = MPI::face_map<bool>(tm, false);
  for(face_descriptor f : marked)
    if(f != GTr::null_face()) put(is_marked, f, true);
  auto corner = [&](auto h) { return MPI::corner_uv(tm, uv, h); };
  auto finite = [](const Uv& q) { return std::isfinite(q[0]) && std::isfinite(q[1]); };

  // The faces whose corners are all finite are drawn; their box frames the layout.
  struct Drawn { face_descriptor f; double value; bool marked; };
  std::vector<Drawn> drawn;
  drawn.reserve(std::size_t(num_faces(tm)));
  std::vector<double> unmarked_values, face_sizes;
  std::size_t not_drawn = 0, marked_count = 0, no_value_count = 0;
  bool below_ideal = false;
  const double inf = std::numeric_limits<double>::infinity();
  double xmin = inf, ymin = inf, xmax = -inf, ymax = -inf;
  for(face_descriptor f : faces(tm)) {
    const bool m = get(is_marked, f);
    marked_count += m;
    std::array<double, 4> box{inf, inf, -inf, -inf};
    double area2 = 0; // twice the signed uv area, by the shoelace formula
    Uv first{0, 0}, last{0, 0};
    bool ok = true, start = true;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
      const Uv q = corner(h);
      if(!finite(q)) { ok = false; break; }
      box = {std::min(box[0], q[0]), std::min(box[1], q[1]), std::max(box[2], q[0]), std::max(box[3], q[1])};
      if(start) first = q, start = false;
      else area2 += last[0] * q[1] - last[1] * q[0];
      last = q;
    }
    if(!ok) { ++not_drawn; continue; }
    area2 += last[0] * first[1] - last[1] * first[0];
    xmin = std::min(xmin, box[0]), ymin = std::min(ymin, box[1]);
    xmax = std::max(xmax, box[2]), ymax = std::max(ymax, box[3]);
    face_sizes.push_back(std::sqrt(std::abs(area2)));
    const double value = has_values ? double(value_of(f)) : 0.;
    drawn.push_back({f, value, m});
    if(!has_values || m) continue;
    if(std::isnan(value)) ++no_value_count;
    else if(std::isfinite(value)) unmarked_values.push_back(value);
    if(value < options.ideal_value) below_ideal = true;
  }

  // The scale: from the ideal value to the given or robust high end.
  const double low = std::isfinite(options.ideal_value) ? options.ideal_value : 0.;
  const bool high_given = options.high_value.has_value();
  double high = high_given ? *options.high_value : svg_quantile(unmarked_values, options.high_quantile);
  if(!(high > low) || !std::isfinite(high)) high = low + (low != 0 ? 0.1 * std::abs(low) : 1.);
  const bool logarithmic = low > 0 && (options.scale == Uv_svg_scale::logarithmic ||
                                       (options.scale == Uv_svg_scale::automatic && high >= 10 * low));
  const Svg_value_scale value_scale{low, high, logarithmic};

  // Faces grouped by colour: a shared fill attribute keeps the file small, and the marked faces,
  // drawn last, are never hidden under the faces that overlap them.
  constexpr std::size_t levels = 64;
  const std::size_t no_value_group = levels, marked_group = levels + 1;
  std::vector<std::vector<face_descriptor>> groups(levels + 2);
  for(const Drawn& d : drawn) {
    std::size_t g = 0;
    if(d.marked) g = marked_group;
    else if(has_values && std::isnan(d.value)) g = no_value_group;
    else if(has_values) {
      g = std::size_t(std::lround(value_scale.position(d.value) * double(levels - 1)));
    }
    groups[g].push_back(d.f);
  }
  auto group_colour = [&](std::size_t g) -> std::string {
    if(g == marked_group) return svg_marked_colour;
    if(g == no_value_group) return svg_no_value_colour;
    return has_values ? svg_hex(svg_scale_colour(double(g) / double(levels - 1))) : svg_plain_colour;
  };

  // Geometry of the picture: title, layout (y up in uv, down in SVG), legend to its right.
  const double size = (options.size > 0 && std::isfinite(options.size)) ? options.size : 1024.;
  const double font = std::max(10., size / 64), margin = font;
  const double top = (options.title.empty() ? 0. : 2.5 * font) + margin;
  if(drawn.empty()) xmin = ymin = 0, xmax = ymax = 1;
  const double extent = std::max(xmax - xmin, ymax - ymin);
  const double scale = (extent > 0 && std::isfinite(extent)) ? size / extent : 1.;
  const double layout_w = (xmax - xmin) * scale, layout_h = (ymax - ymin) * scale;
  auto X = [&](const Uv& q) { return margin + (q[0] - xmin) * scale; };
  auto Y = [&](const Uv& q) { return top + (ymax - q[1]) * scale; };
  const double legend_x = margin + layout_w + 2 * margin, bar_w = 1.5 * font;
  const double bar_h = has_values ? std::max(10 * font, 0.4 * size) : 0.;

  // Interior edges are the strokes of the faces, as wide as a small part of a typical face so
  // that a fine mesh does not turn grey. Without them, each face is stroked in its own colour
  // instead, to cover the hairlines that anti-aliasing leaves between adjacent faces.
  const bool interior_edges = options.draw_interior_edges && drawn.size() <= options.interior_edges_face_limit;
  const double typical_face = face_sizes.empty() ? 0. : svg_quantile(face_sizes, 0.5) * scale;
  const double thin = std::clamp(0.06 * typical_face, 0.1, 0.6), thick = std::max(0.75, size / 600);

  // The border and seam sides, before writing, to size the legend.
  std::vector<std::array<Uv, 2>> border, seams;
  for(auto h : halfedges(tm)) {
    const auto o = opposite(h, tm);
    if(face(h, tm) == GTr::null_face()) { // drawn as the side of the face across
      if(face(o, tm) == GTr::null_face()) continue;
      const Uv a = corner(prev(o, tm)), b = corner(o);
      if(finite(a) && finite(b)) border.push_back({a, b});
    } else if constexpr(Corner_uv_map<UvMap, TM>) { // a seam is drawn once on each side
      if(face(o, tm) == GTr::null_face()) continue;
      const Uv a = corner(prev(h, tm)), b = corner(h);
      if((a != corner(o) || b != corner(prev(o, tm))) && finite(a) && finite(b)) seams.push_back({a, b});
    }
  }
  // The legend's lines of text (not escaped yet), to size it before writing it.
  const std::string high_label = svg_label(high), low_label = svg_label(low) + " (ideal)";
  const std::string scale_note = std::string(logarithmic ? "logarithmic" : "linear") + " scale, top " +
                                 (high_given ? std::string("given") : svg_label(100 * options.high_quantile) + "th percentile");
  // seams a little wider than the border, to tell them apart where the two sides of a seam touch
  const double seam_width = 1.5 * thick;
  struct Swatch { const char* colour; double edge_width; std::string label; }; // edge_width 0: faces
  std::vector<Swatch> swatches{{svg_marked_colour, 0., options.marked_name + ": " + std::to_string(marked_count)}};
  if(no_value_count > 0) swatches.push_back({svg_no_value_colour, 0., "no value: " + std::to_string(no_value_count)});
  swatches.push_back({svg_border_colour, thick, "border: " + std::to_string(border.size()) + " edges"});
  if(!seams.empty()) swatches.push_back({svg_seam_colour, seam_width, "seam: " + std::to_string(seams.size() / 2) + " edges"});
  std::vector<std::string> notes; // small grey lines under the swatches
  if(not_drawn > 0) notes.push_back(std::to_string(not_drawn) + " faces with non-finite uv not drawn");
  if(options.draw_interior_edges && !interior_edges)
    notes.push_back("interior edges omitted above " + std::to_string(options.interior_edges_face_limit) + " faces");
  double legend_w = 8 * font;
  if(has_values) {
    legend_w = std::max({legend_w, 1.08 * svg_text_width(options.value_name, font),
                         bar_w + font + svg_text_width("> " + high_label, font),
                         bar_w + font + svg_text_width("< " + low_label, font),
                         0.85 * svg_text_width(scale_note, font)});
  }
  for(const auto& w : swatches) legend_w = std::max(legend_w, bar_w + 0.6 * font + svg_text_width(w.label, font));
  for(const auto& n : notes) legend_w = std::max(legend_w, 0.85 * svg_text_width(n, font));
  const double legend_h = (has_values ? 1.6 * font + bar_h + 2.2 * font : 0.) +
                          1.6 * font * double(swatches.size() + notes.size());
  const double width = std::max(legend_x + legend_w, margin + 1.25 * svg_text_width(options.title, font)) + margin;
  const double height = top + std::max(layout_h, legend_h) + margin;

  Svg_writer out{file, {}};
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\""
      << width << "\" height=\"" << height << "\" viewBox=\"0 0 " << width << ' ' << height << "\">\n";
  if(!options.title.empty()) out << "<title>" << svg_escape(options.title) << "</title>\n";
  out << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  if(!options.title.empty())
    out << "<text x=\"" << margin << "\" y=\"" << margin + 1.2 * font << "\" font-family=\"sans-serif\" font-size=\""
        << 1.2 * font << "\" font-weight=\"bold\">" << svg_escape(options.title) << "</text>\n";

  out << "<g id=\"faces\" stroke-linejoin=\"round\" stroke-width=\"" << (interior_edges ? thin : 0.5) << '"';
  if(interior_edges) out << " stroke=\"" << svg_interior_colour << '"';
  out << ">\n";
  for(std::size_t g = 0; g < groups.size(); ++g) {
    if(groups[g].empty()) continue;
    const std::string c = group_colour(g);
    out << "<g fill=\"" << c << '"';
    if(!interior_edges) out << " stroke=\"" << c << '"';
    out << ">\n";
    for(face_descriptor f : groups[g]) {
      out << "<polygon points=\"";
      bool first = true;
      for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
        const Uv q = corner(h);
        out << (first ? "" : " ") << X(q) << ',' << Y(q);
        first = false;
      }
      out << "\"/>\n";
      out.flush_if_large();
    }
    out << "</g>\n";
  }
  out << "</g>\n";

  auto write_sides = [&](const char* id, const char* colour, double stroke_width,
                         const std::vector<std::array<Uv, 2>>& sides) {
    if(sides.empty()) return;
    out << "<g id=\"" << id << "\" stroke=\"" << colour << "\" stroke-width=\"" << stroke_width
        << "\" stroke-linecap=\"round\">\n";
    for(const auto& s : sides) {
      out << "<line x1=\"" << X(s[0]) << "\" y1=\"" << Y(s[0]) << "\" x2=\"" << X(s[1]) << "\" y2=\"" << Y(s[1]) << "\"/>\n";
      out.flush_if_large();
    }
    out << "</g>\n";
  };
  write_sides("seam-edges", svg_seam_colour, seam_width, seams);
  write_sides("border-edges", svg_border_colour, thick, border);

  // The legend: the colour bar with its ticks, then one swatch per kind of face and edge.
  out << "<g id=\"legend\" font-family=\"sans-serif\" font-size=\"" << font << "\">\n";
  double y = top;
  const double bar_x = legend_x;
  auto text = [&](double x, double ty, const std::string& t, const char* extra = "") {
    out << "<text x=\"" << x << "\" y=\"" << ty << '"' << extra << '>' << t << "</text>\n";
  };
  if(has_values) {
    text(bar_x, y + font, svg_escape(options.value_name), " font-weight=\"bold\"");
    y += 1.6 * font;
    out << "<defs><linearGradient id=\"value-scale\" x1=\"0\" y1=\"1\" x2=\"0\" y2=\"0\">\n";
    for(std::size_t g = 0; g < levels; ++g)
      out << "<stop offset=\"" << double(g) / double(levels - 1) << "\" stop-color=\"" << group_colour(g) << "\"/>\n";
    out << "</linearGradient></defs>\n<rect x=\"" << bar_x << "\" y=\"" << y << "\" width=\"" << bar_w
        << "\" height=\"" << bar_h << "\" fill=\"url(#value-scale)\" stroke=\"#000000\" stroke-width=\"0.5\"/>\n";
    auto tick = [&](double v, const std::string& label) {
      const double ty = y + bar_h * (1 - value_scale.position(v));
      out << "<line x1=\"" << bar_x + bar_w << "\" y1=\"" << ty << "\" x2=\"" << bar_x + bar_w + 0.4 * font
          << "\" y2=\"" << ty << "\" stroke=\"#000000\" stroke-width=\"0.5\"/>\n";
      text(bar_x + bar_w + 0.6 * font, ty + 0.35 * font, label);
    };
    tick(high, "&#8805; " + high_label);
    for(double v : value_scale.ticks()) tick(v, svg_label(v));
    tick(low, (below_ideal ? "&#8804; " : "") + low_label);
    y += bar_h;
    text(bar_x, y + 1.4 * font, scale_note, " font-size=\"0.85em\" fill=\"#555555\"");
    y += 2.2 * font;
  }
  for(const auto& [colour, edge_width, label] : swatches) { // faces get a square, edges a line
    if(edge_width > 0)
      out << "<line x1=\"" << bar_x << "\" y1=\"" << y + 0.5 * font << "\" x2=\"" << bar_x + bar_w << "\" y2=\""
          << y + 0.5 * font << "\" stroke=\"" << colour << "\" stroke-width=\"" << edge_width << "\"/>\n";
    else
      out << "<rect x=\"" << bar_x << "\" y=\"" << y << "\" width=\"" << bar_w << "\" height=\"" << font
          << "\" fill=\"" << colour << "\"/>\n";
    text(bar_x + bar_w + 0.6 * font, y + 0.85 * font, svg_escape(label));
    y += 1.6 * font;
  }
  for(const std::string& n : notes) {
    text(bar_x, y + 0.85 * font, n, " font-size=\"0.85em\" fill=\"#555555\"");
    y += 1.6 * font;
  }
  out << "</g>\n</svg>\n";
  file << out.s;
  return bool(file);
}

} // namespace internal

/// \ingroup PkgMeshParameterizationIO
/// Writes to `filename` an SVG picture of the uv layout of `tm`, to judge it at a glance:
/// - every face filled by its value `get(values, f)` (for instance a distortion of
///   `Face_distortion`) on a colour scale that goes from light, at `options.ideal_value`, to
///   dark, at `options.high_value` (by default a high quantile of the values, not their
///   maximum, so that a few slivers do not wash the picture out); a legend beside the layout
///   shows the scale with its ticks and `options.value_name`. Faces whose value is NaN are grey;
/// - the faces of `marked` (for instance `invalid_uv_faces()` of a `check_uv_validity()`) filled in red, drawn after the
///   others so that the faces they overlap do not hide them; the scale has no red;
/// - the border edges (with no face on one side) in black, the seam edges (with a face on each
///   side but different uv on the two sides, which only a `Corner_uv_map` can give; the uv are
///   compared as doubles) in magenta on each side, and the interior edges thin and grey, unless
///   `options.draw_interior_edges` is `false` or more than `options.interior_edges_face_limit`
///   faces are drawn;
/// - `options.title` above the layout.
///
/// The v axis points up. Faces with a non-finite uv corner are not drawn (the legend counts
/// them). Coordinates are written with two decimals, in pixels. To colour the faces by one value
/// of `Face_distortion`, wrap the map filled by `distortion_metrics()`
/// (`<boost/property_map/transform_value_property_map.hpp>`):
/// \code
/// auto sigma = boost::make_transform_value_property_map(
///   [](const MP::Face_distortion& d) { return d.conformal_distortion; }, distortion_map);
/// \endcode
///
/// \tparam UvMap a model of `Readable_uv_map`: keyed by vertex or by face corner
/// \tparam FaceValueMap a readable property map from the faces of `tm` to a type convertible to `double`
/// \tparam FaceRange a range of faces of `tm`
/// \return `false` if the file cannot be written
template <Triangle_face_graph TriangleMesh, typename UvMap, typename FaceValueMap, typename FaceRange>
  requires Readable_uv_map<UvMap, TriangleMesh> &&
           internal::Svg_face_value_map<FaceValueMap, TriangleMesh> &&
           internal::Svg_face_range<FaceRange, TriangleMesh>
bool write_uv_svg(const std::string& filename, const TriangleMesh& tm, const UvMap& uv,
                  const FaceValueMap& values, const FaceRange& marked, const Uv_svg_options& options = {})
{
  return internal::write_uv_svg_impl(filename, tm, uv, true, [&](auto f) { return double(get(values, f)); },
                                     marked, options);
}

/// \ingroup PkgMeshParameterizationIO
/// Writes the SVG picture of `write_uv_svg()` with no values: every face filled in one light
/// colour, the faces of `marked` in red.
template <Triangle_face_graph TriangleMesh, typename UvMap, typename FaceRange>
  requires Readable_uv_map<UvMap, TriangleMesh> && internal::Svg_face_range<FaceRange, TriangleMesh>
bool write_uv_svg(const std::string& filename, const TriangleMesh& tm, const UvMap& uv,
                  const FaceRange& marked, const Uv_svg_options& options = {})
{
  return internal::write_uv_svg_impl(filename, tm, uv, false, [](auto) { return 0.; }, marked, options);
}

/// \ingroup PkgMeshParameterizationIO
/// The same, with the longer side of the layout `size` pixels long.
template <Triangle_face_graph TriangleMesh, typename UvMap, typename FaceRange>
  requires Readable_uv_map<UvMap, TriangleMesh> && internal::Svg_face_range<FaceRange, TriangleMesh>
bool write_uv_svg(const std::string& filename, const TriangleMesh& tm, const UvMap& uv,
                  const FaceRange& marked, double size)
{
  Uv_svg_options options;
  options.size = size;
  return write_uv_svg(filename, tm, uv, marked, options);
}

} // namespace IO
} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_IO_WRITE_UV_SVG_H
