// The SVG picture of a uv layout (write_uv_svg.h), read back with an XML parser that throws on
// malformed XML: faces and their colours, the legend, border and seam edges, the marks of the
// positional constraints, the escaped title, non-finite uv and values, the named parameters,
// and a write that fails when the file is closed.
#include "test_utils.h"

#include <CGAL/Mesh_parameterization/IO/write_uv_svg.h>
#include <CGAL/Mesh_parameterization/constraints/uv_constraints.h>
#include <CGAL/Mesh_parameterization/validity/uv_validity.h>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace MP = CGAL::Mesh_parameterization;

namespace {

using namespace mp_test;
using ptree = boost::property_tree::ptree;
using face_descriptor = Mesh::Face_index;
using halfedge_descriptor = Mesh::Halfedge_index;

std::string output_path(const std::string& name)
{
#ifdef MP_TEST_OUTPUT_DIR
  const std::filesystem::path dir(MP_TEST_OUTPUT_DIR);
#else
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mp_test_outputs";
#endif
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

std::string file_text(const std::string& path)
{
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Polygon
{
  std::string fill;
  std::vector<std::array<double, 2>> points;
  double centroid_y() const
  {
    double y = 0;
    for(const auto& p : points) y += p[1] / double(points.size());
    return y;
  }
};

// What the tests look at in a written picture, with the fill, stroke and id inherited from the
// enclosing groups.
struct Picture
{
  std::string text;                                   // the file as written
  std::vector<Polygon> polygons;                      // in the group "faces"
  std::map<std::string, std::vector<std::string>> line_strokes; // stroke of each line, by group id
  std::map<std::string, std::vector<std::string>> texts;        // text elements, by group id
  std::vector<std::string> stops;                     // colours of the legend's gradient, low to high
  std::string face_group_stroke;                      // stroke attribute of the group "faces"
};

std::vector<std::array<double, 2>> parse_points(const std::string& s)
{
  std::vector<std::array<double, 2>> out;
  std::istringstream in(s);
  std::string pair;
  while(in >> pair) {
    const auto comma = pair.find(',');
    BOOST_REQUIRE(comma != std::string::npos);
    out.push_back({std::stod(pair.substr(0, comma)), std::stod(pair.substr(comma + 1))});
  }
  return out;
}

void walk(const ptree& node, const std::string& name, std::string fill, std::string stroke, std::string id,
          Picture& out)
{
  if(const auto attr = node.get_child_optional("<xmlattr>")) {
    fill = attr->get<std::string>("fill", fill);
    stroke = attr->get<std::string>("stroke", stroke);
    id = attr->get<std::string>("id", id);
    if(name == "g" && attr->get<std::string>("id", "") == "faces") out.face_group_stroke = attr->get<std::string>("stroke", "");
    if(name == "polygon" && id == "faces") out.polygons.push_back({fill, parse_points(attr->get<std::string>("points"))});
    if(name == "line") out.line_strokes[id].push_back(stroke);
    if(name == "stop") out.stops.push_back(attr->get<std::string>("stop-color"));
  }
  if(name == "text" || name == "title") out.texts[name == "title" ? "title" : id].push_back(node.data());
  for(const auto& [child_name, child] : node)
    if(child_name != "<xmlattr>") walk(child, child_name, fill, stroke, id, out);
}

// Reads the file back; read_xml throws on malformed XML, which fails the test case.
Picture read_picture(const std::string& path)
{
  Picture p;
  p.text = file_text(path);
  ptree tree;
  boost::property_tree::read_xml(path, tree);
  BOOST_REQUIRE(tree.get_child_optional("svg"));
  walk(tree.get_child("svg"), "svg", "", "", "", p);
  return p;
}

std::size_t count_fill(const Picture& p, const std::string& fill)
{
  return std::size_t(std::count_if(p.polygons.begin(), p.polygons.end(), [&](const Polygon& q) { return q.fill == fill; }));
}

bool has_text_containing(const Picture& p, const std::string& group, const std::string& needle)
{
  const auto it = p.texts.find(group);
  if(it == p.texts.end()) return false;
  return std::any_of(it->second.begin(), it->second.end(), [&](const std::string& t) { return t.find(needle) != std::string::npos; });
}

std::vector<std::string> lines(const Picture& p, const std::string& group)
{
  const auto it = p.line_strokes.find(group);
  return it == p.line_strokes.end() ? std::vector<std::string>{} : it->second;
}

bool has_text_equal(const Picture& p, const std::string& group, const std::string& text)
{
  const auto it = p.texts.find(group);
  return it != p.texts.end() && std::find(it->second.begin(), it->second.end(), text) != it->second.end();
}

std::vector<Point_2> planar_uv(const Mesh& m)
{
  std::vector<Point_2> uv;
  for(auto v : vertices(m)) uv.emplace_back(m.point(v).x(), m.point(v).y());
  return uv;
}

double centroid_y(const Mesh& m, face_descriptor f)
{
  double y = 0;
  for(auto v : vertices_around_face(halfedge(f, m), m)) y += m.point(v).y() / 3;
  return y;
}

std::size_t border_halfedges(const Mesh& m)
{
  return std::size_t(std::count_if(halfedges(m).begin(), halfedges(m).end(), [&](auto h) { return is_border(h, m); }));
}

const std::string red = MP::IO::internal::svg_marked_colour;
const std::string seam_colour = MP::IO::internal::svg_seam_colour;
const std::string border_colour = MP::IO::internal::svg_border_colour;

} // namespace

BOOST_AUTO_TEST_SUITE(io_svg)

// Faces, marked faces, the colours of the two ends of the scale, the legend and the border.
BOOST_AUTO_TEST_CASE(faces_colours_legend_and_border)
{
  const Mesh m = make_planar_grid(4); // 32 faces, 16 border edges
  const std::vector<Point_2> uv = planar_uv(m);
  std::vector<double> values(num_faces(m), 1.); // ideal everywhere...
  // ...but on the face highest in uv, which must be drawn at the top: the v axis points up
  face_descriptor top = *faces(m).begin();
  for(auto f : faces(m))
    if(centroid_y(m, f) > centroid_y(m, top)) top = f;
  values[top.idx()] = 100.;
  std::vector<face_descriptor> marked;
  for(auto f : faces(m))
    if(f != top && marked.size() < 3) marked.push_back(f);
  marked.push_back(marked.front()); // listed twice, drawn and counted once

  const std::string path = output_path("svg_faces.svg");
  BOOST_REQUIRE(MP::IO::write_uv_svg(path, m, CGAL::make_property_map(uv),
                                     MP::parameters::face_value_map(CGAL::make_property_map(values))
                                       .marked_faces(marked)
                                       .value_name("conformal distortion")
                                       .value_scale(MP::IO::Uv_svg_scale::linear)));
  const Picture p = read_picture(path);

  BOOST_TEST(p.polygons.size() == num_faces(m));
  BOOST_TEST(count_fill(p, red) == 3u);
  BOOST_REQUIRE(p.stops.size() >= 2u);
  const std::string low = p.stops.front(), high = p.stops.back();
  BOOST_TEST(low != high);
  BOOST_TEST(low != red);
  BOOST_TEST(std::count(p.stops.begin(), p.stops.end(), red) == 0);
  BOOST_TEST(count_fill(p, high) == 1u);                 // the face of value 100
  BOOST_TEST(count_fill(p, low) == num_faces(m) - 4);    // the ideal faces that are not marked
  // the face of value 100 is the highest in uv, so the lowest y in the picture
  const auto high_face = std::find_if(p.polygons.begin(), p.polygons.end(), [&](const Polygon& q) { return q.fill == high; });
  BOOST_REQUIRE(high_face != p.polygons.end());
  for(const Polygon& q : p.polygons) BOOST_TEST(high_face->centroid_y() <= q.centroid_y());

  BOOST_TEST(has_text_containing(p, "legend", "conformal distortion"));
  BOOST_TEST(has_text_containing(p, "legend", "\xe2\x89\xa5 100")); // "≥ 100", the automatic top
  BOOST_TEST(has_text_containing(p, "legend", "1 (ideal)"));
  BOOST_TEST(has_text_containing(p, "legend", ": 3"));              // three marked faces
  BOOST_TEST(has_text_containing(p, "legend", "border: 16 edges"));
  BOOST_TEST(lines(p, "border-edges").size() == border_halfedges(m));
  for(const std::string& s : lines(p, "border-edges")) BOOST_TEST(s == border_colour);
  BOOST_TEST(p.line_strokes.count("seam-edges") == 0u); // a vertex map has no seam
  BOOST_TEST(p.face_group_stroke != "");                // interior edges drawn
  // compact: no coordinate with more than two decimals
  BOOST_TEST(!std::regex_search(p.text, std::regex("[0-9]\\.[0-9]{3}")));
}

// Positional constraints: each target circled, with a tail from where its point landed; the
// frame holds a target outside the layout; the legend counts them.
BOOST_AUTO_TEST_CASE(constraint_targets_and_landings)
{
  const Mesh m = make_planar_grid(4);
  const std::vector<Point_2> uv = planar_uv(m);
  const auto v0 = *vertices(m).begin();
  const face_descriptor f = *faces(m).begin();
  const std::array<double, 2> far{10., 10.}; // outside the layout
  std::vector<MP::Uv_constraint<Mesh>> constraints{
    MP::Uv_constraint<Mesh>::at_vertex(v0, {uv[v0.idx()].x() + 0.1, uv[v0.idx()].y()}),
    MP::Uv_constraint<Mesh>::in_face(f, {0.2, 0.3, 0.5}, far).soft(2.)};
  const std::string path = output_path("svg_constraints.svg");
  BOOST_REQUIRE(MP::IO::write_uv_svg(path, m, CGAL::make_property_map(uv), MP::parameters::constraints(std::cref(constraints))));
  const Picture p = read_picture(path);
  BOOST_TEST(has_text_containing(p, "legend", "constraints: 2"));
  BOOST_TEST(lines(p, "constraints").size() == 2u);
  std::smatch group;
  BOOST_REQUIRE(std::regex_search(p.text, group, std::regex("<g id=\"constraints\"[^>]*>([^]*?)</g>")));
  const std::string marks = group[1].str();
  std::vector<std::array<double, 4>> segments; // x1 y1 x2 y2
  const std::regex line("<line x1=\"([-0-9.]+)\" y1=\"([-0-9.]+)\" x2=\"([-0-9.]+)\" y2=\"([-0-9.]+)\"/>");
  for(auto it = std::sregex_iterator(marks.begin(), marks.end(), line); it != std::sregex_iterator(); ++it)
    segments.push_back({std::stod((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3]), std::stod((*it)[4])});
  BOOST_REQUIRE(segments.size() == 2u);
  const std::regex circle("<circle ");
  BOOST_TEST(std::distance(std::sregex_iterator(marks.begin(), marks.end(), circle), std::sregex_iterator()) == 2);
  // the picture's scale from the layout's polygons: the grid spans [xmin, xmax] in uv
  double uv_min = 1e300, uv_max = -1e300, px_min = 1e300, px_max = -1e300;
  for(auto v : vertices(m)) uv_min = std::min(uv_min, uv[v.idx()].x()), uv_max = std::max(uv_max, uv[v.idx()].x());
  for(const Polygon& q : p.polygons)
    for(const auto& pt : q.points) px_min = std::min(px_min, pt[0]), px_max = std::max(px_max, pt[0]);
  // the frame now reaches the far target, so the layout is smaller than the picture's side
  const double scale = (px_max - px_min) / (uv_max - uv_min);
  BOOST_TEST(scale < 1024. / (uv_max - uv_min) * 0.9);
  // the vertex constraint: its tail starts at the vertex and its target is 0.1 to the right
  BOOST_TEST(segments[0][2] - segments[0][0] == 0.1 * scale, boost::test_tools::tolerance(0.02));
  BOOST_TEST(segments[0][1] == segments[0][3], boost::test_tools::tolerance(1e-9));
  BOOST_TEST(segments[0][0] == px_min + (uv[v0.idx()].x() - uv_min) * scale, boost::test_tools::tolerance(0.01));
  // the point in the face lands at its barycentric combination, and its target is the far corner
  const auto h = halfedge(f, m);
  const double landing_x =
    0.2 * uv[source(h, m).idx()].x() + 0.3 * uv[target(h, m).idx()].x() + 0.5 * uv[target(next(h, m), m).idx()].x();
  BOOST_TEST(segments[1][0] == px_min + (landing_x - uv_min) * scale, boost::test_tools::tolerance(0.01));
  BOOST_TEST(segments[1][2] == px_min + (far[0] - uv_min) * scale, boost::test_tools::tolerance(0.01));
  // no constraint, no mark
  const std::string plain = output_path("svg_no_constraints.svg");
  BOOST_REQUIRE(MP::IO::write_uv_svg(plain, m, CGAL::make_property_map(uv)));
  BOOST_TEST(lines(read_picture(plain), "constraints").empty());
}

// A given high end, values above it and below the ideal, NaN and infinite values.
BOOST_AUTO_TEST_CASE(given_range_and_non_finite_values)
{
  const Mesh m = make_planar_grid(3); // 18 faces
  const std::vector<Point_2> uv = planar_uv(m);
  std::vector<double> values(num_faces(m), 1.5);
  values[0] = 7.;                                         // above the given top
  values[1] = std::numeric_limits<double>::infinity();    // a degenerate face
  values[2] = std::numeric_limits<double>::quiet_NaN();   // no value
  values[3] = 0.25;                                       // below the ideal
  values[4] = 1.;                                         // ideal
  const std::string path = output_path("svg_range.svg");
  BOOST_REQUIRE(MP::IO::write_uv_svg(path, m, CGAL::make_property_map(uv),
                                     MP::parameters::face_value_map(CGAL::make_property_map(values))
                                       .high_value(2.)
                                       .value_scale(MP::IO::Uv_svg_scale::linear)));
  const Picture p = read_picture(path);
  BOOST_REQUIRE(p.stops.size() >= 3u);
  BOOST_TEST(count_fill(p, p.stops.back()) == 2u);                // 7 and infinity
  BOOST_TEST(count_fill(p, p.stops.front()) == 2u);               // 0.25 and 1
  BOOST_TEST(count_fill(p, MP::IO::internal::svg_no_value_colour) == 1u);
  BOOST_TEST(count_fill(p, p.stops[p.stops.size() / 2]) == 13u);  // 1.5, halfway from 1 to 2
  BOOST_TEST(count_fill(p, red) == 0u);
  BOOST_TEST(has_text_containing(p, "legend", "\xe2\x89\xa5 2"));
  BOOST_TEST(has_text_containing(p, "legend", "\xe2\x89\xa4 1 (ideal)")); // some values are below
  BOOST_TEST(has_text_containing(p, "legend", "no value: 1"));
  BOOST_TEST(has_text_containing(p, "legend", "top given"));
  BOOST_TEST(p.text.find("nan") == std::string::npos);
  BOOST_TEST(p.text.find("inf") == std::string::npos);
}

// The automatic top is a high quantile, not the maximum: one huge value does not wash out the
// others; and values spanning decades get a logarithmic scale.
BOOST_AUTO_TEST_CASE(automatic_top_and_logarithmic_scale)
{
  const Mesh m = make_planar_grid(10); // 200 faces
  const std::vector<Point_2> uv = planar_uv(m);
  std::vector<double> values(num_faces(m));
  for(std::size_t i = 0; i < values.size(); ++i) values[i] = 1. + double(i % 100) / 99.; // 1 to 2
  values[7] = 1e6; // one sliver
  const std::string path = output_path("svg_quantile.svg");
  BOOST_REQUIRE(MP::IO::write_uv_svg(path, m, CGAL::make_property_map(uv),
                                     MP::parameters::face_value_map(CGAL::make_property_map(values))));
  const Picture p = read_picture(path);
  BOOST_REQUIRE(p.stops.size() >= 2u);
  // the 98th percentile of the 200 values is the 196th smallest, 1 + 98/99 (one 1 + 7/99 was
  // replaced by the sliver), not the sliver's value: the faces from 1 to 2 spread over the scale
  BOOST_TEST(!has_text_containing(p, "legend", "1e+06"));
  BOOST_TEST(has_text_equal(p, "legend", "\xe2\x89\xa5 1.99"));
  BOOST_TEST(has_text_containing(p, "legend", "linear scale, top 98th percentile"));
  BOOST_TEST(count_fill(p, p.stops.back()) == 5u); // 1 + 98/99 and 2 twice each, and the sliver

  // 1 to 1000 over three decades: logarithmic, so that 10^1.5 sits in the middle
  std::vector<double> decades(num_faces(m), 1.);
  decades[0] = 1000.;
  decades[1] = std::pow(1000., 32. / 63.); // the middle of the 64 levels
  const std::string log_path = output_path("svg_log.svg");
  BOOST_REQUIRE(MP::IO::write_uv_svg(log_path, m, CGAL::make_property_map(uv),
                                     MP::parameters::face_value_map(CGAL::make_property_map(decades)).high_value(1000.)));
  const Picture q = read_picture(log_path);
  BOOST_REQUIRE_EQUAL(q.stops.size(), 64u);
  BOOST_TEST(has_text_containing(q, "legend", "logarithmic scale"));
  BOOST_TEST(count_fill(q, q.stops[32]) == 1u);
  BOOST_TEST(has_text_equal(q, "legend", "200")); // ticks of the log scale
  BOOST_TEST(has_text_equal(q, "legend", "10"));
}

// A per-corner map with a seam: the corners of the faces right of the column x = 2 are moved
// right, so the four edges of that column are drawn on both sides in the seam colour.
BOOST_AUTO_TEST_CASE(corner_map_with_a_seam)
{
  Mesh m = make_planar_grid(4);
  auto huv = m.add_property_map<halfedge_descriptor, Point_2>("h:uv").first;
  static_assert(MP::Corner_uv_map<decltype(huv), Mesh>);
  for(auto h : halfedges(m)) {
    if(is_border(h, m)) continue;
    double cx = 0;
    for(auto v : vertices_around_face(halfedge(face(h, m), m), m)) cx += m.point(v).x() / 3;
    const Point_3& p = m.point(target(h, m));
    put(huv, h, Point_2(p.x() + (cx > 2 ? 1. : 0.), p.y()));
  }
  std::vector<face_descriptor> marked{*faces(m).begin()};
  const std::string path = output_path("svg_seam.svg");
  BOOST_REQUIRE(MP::IO::write_uv_svg(path, m, huv, MP::parameters::marked_faces(marked)));
  const Picture p = read_picture(path);
  BOOST_TEST(p.polygons.size() == num_faces(m));
  BOOST_TEST(count_fill(p, red) == 1u);
  BOOST_TEST(count_fill(p, MP::IO::internal::svg_plain_colour) == num_faces(m) - 1);
  BOOST_TEST(p.stops.empty()); // no values, no colour bar
  BOOST_TEST(lines(p, "seam-edges").size() == 8u);
  for(const std::string& s : lines(p, "seam-edges")) BOOST_TEST(s == seam_colour);
  BOOST_TEST(seam_colour != border_colour);
  BOOST_TEST(seam_colour != red);
  BOOST_TEST(lines(p, "border-edges").size() == border_halfedges(m));
  BOOST_TEST(has_text_containing(p, "legend", "seam: 4 edges"));

  // the same map with every corner of a vertex equal: no seam
  for(auto h : halfedges(m))
    if(!is_border(h, m)) put(huv, h, Point_2(m.point(target(h, m)).x(), m.point(target(h, m)).y()));
  const std::string no_seam_path = output_path("svg_no_seam.svg");
  BOOST_REQUIRE(MP::IO::write_uv_svg(no_seam_path, m, huv, MP::parameters::marked_faces(marked)));
  BOOST_TEST(read_picture(no_seam_path).line_strokes.count("seam-edges") == 0u);
}

// A title with the XML specials, a NaN uv, a smaller picture, and the interior edges omitted
// above the face limit.
BOOST_AUTO_TEST_CASE(title_non_finite_uv_and_options)
{
  const Mesh m = make_planar_grid(4);
  std::vector<Point_2> uv = planar_uv(m);
  const std::string title = "mesh.off \xe2\x80\x94 a & b < c > d \"quoted\" 'single'";
  const std::string path = output_path("svg_title.svg");
  BOOST_REQUIRE(MP::IO::write_uv_svg(path, m, CGAL::make_property_map(uv), MP::parameters::svg_title(title)));
  const Picture p = read_picture(path);
  BOOST_TEST(has_text_containing(p, "", title)); // the title line, outside every group
  BOOST_TEST(has_text_containing(p, "title", title));
  // the parser lets a bare '&' through: every '&' in the file must start a reference
  BOOST_TEST(!std::regex_search(p.text, std::regex("&(?!(amp|lt|gt|quot|apos|#[0-9]+);)")));

  // a NaN uv: its faces are not drawn, and no "nan" is written
  const double nan = std::numeric_limits<double>::quiet_NaN();
  uv[6] = Point_2(nan, 0.5); // an interior vertex of the grid: 6 faces around it
  std::size_t faces_around = 0;
  for(auto f : faces_around_target(halfedge(vertex_descriptor(6), m), m)) faces_around += (f != Mesh::null_face());
  BOOST_REQUIRE_EQUAL(faces_around, 6u);
  std::vector<double> values(num_faces(m), 1.2);
  const std::string nan_path = output_path("svg_nan.svg");
  BOOST_REQUIRE(MP::IO::write_uv_svg(nan_path, m, CGAL::make_property_map(uv),
                                     MP::parameters::face_value_map(CGAL::make_property_map(values)).svg_title(title)));
  const Picture q = read_picture(nan_path);
  BOOST_TEST(q.polygons.size() == num_faces(m) - 6);
  BOOST_TEST(q.text.find("nan") == std::string::npos);
  BOOST_TEST(q.text.find("NaN") == std::string::npos);
  BOOST_TEST(has_text_containing(q, "legend", "6 faces with non-finite uv not drawn"));
  // every uv NaN: nothing drawn, still a valid file
  std::vector<Point_2> all_nan(uv.size(), Point_2(nan, nan));
  const std::string all_nan_path = output_path("svg_all_nan.svg");
  BOOST_REQUIRE(MP::IO::write_uv_svg(all_nan_path, m, CGAL::make_property_map(all_nan)));
  const Picture r = read_picture(all_nan_path);
  BOOST_TEST(r.polygons.empty());
  BOOST_TEST(r.text.find("nan") == std::string::npos);

  // marked faces held by reference, and a smaller picture
  uv = planar_uv(m);
  std::vector<face_descriptor> flipped{*faces(m).begin()};
  const std::string small_path = output_path("svg_small.svg");
  BOOST_REQUIRE(MP::IO::write_uv_svg(small_path, m, CGAL::make_property_map(uv),
                                     MP::parameters::marked_faces(std::cref(flipped)).svg_size(256.)));
  const Picture s = read_picture(small_path);
  BOOST_TEST(count_fill(s, red) == 1u);
  double xmax = 0;
  for(const Polygon& poly : s.polygons)
    for(const auto& c : poly.points) xmax = std::max(xmax, c[0]);
  BOOST_TEST(xmax <= 256. + 20.); // the layout is 256 pixels wide, after a small margin

  // above the face limit the interior edges are not drawn: faces are stroked in their own colour
  const std::string limit_path = output_path("svg_no_edges.svg");
  BOOST_REQUIRE(MP::IO::write_uv_svg(limit_path, m, CGAL::make_property_map(uv),
                                     MP::parameters::marked_faces(flipped).interior_edges_face_limit(10)));
  const Picture t = read_picture(limit_path);
  BOOST_TEST(t.face_group_stroke == "");
  BOOST_TEST(has_text_containing(t, "legend", "interior edges omitted"));
  BOOST_TEST(t.polygons.size() == num_faces(m));
}

// The faces that check_uv_validity() finds at fault, each once.
BOOST_AUTO_TEST_CASE(invalid_faces_of_a_validity_verdict)
{
  const Mesh m = make_planar_grid(3);
  std::vector<Point_2> uv = planar_uv(m);
  uv[5] = Point_2(3.5, 2.5); // an interior vertex pulled out of its ring: its faces fold over
  const auto validity = MP::check_uv_validity(m, CGAL::make_property_map(uv));
  BOOST_REQUIRE(!validity.is_bijective());
  const auto bad = MP::invalid_uv_faces(m, validity);
  BOOST_TEST(!bad.empty());
  std::vector<face_descriptor> sorted = bad;
  std::sort(sorted.begin(), sorted.end());
  BOOST_TEST((std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end()));
  for(auto f : validity.flipped_faces) BOOST_TEST(std::count(bad.begin(), bad.end(), f) == 1);
  for(const auto& o : validity.overlaps) {
    BOOST_TEST(std::count(bad.begin(), bad.end(), o.first) == 1);
    BOOST_TEST(std::count(bad.begin(), bad.end(), o.second) == 1);
  }
  const std::string path = output_path("svg_invalid.svg");
  BOOST_REQUIRE(MP::IO::write_uv_svg(path, m, CGAL::make_property_map(uv), MP::parameters::marked_faces(bad)));
  BOOST_TEST(count_fill(read_picture(path), red) == bad.size());
}

// The options that the other cases leave at their defaults reach the picture.
BOOST_AUTO_TEST_CASE(named_parameters_reach_the_picture)
{
  const Mesh m = make_planar_grid(4);
  const std::vector<Point_2> uv = planar_uv(m);
  std::vector<double> values(num_faces(m));
  for(std::size_t i = 0; i < values.size(); ++i) values[i] = double(i); // 0 to 31
  const std::vector<face_descriptor> marked{*faces(m).begin()};
  const std::string path = output_path("svg_named_parameters.svg");
  BOOST_REQUIRE(MP::IO::write_uv_svg(path, m, CGAL::make_property_map(uv),
                                     MP::parameters::face_value_map(CGAL::make_property_map(values))
                                       .marked_faces(marked)
                                       .marked_name("at fault")
                                       .ideal_value(0.)
                                       .high_quantile(0.5)
                                       .draw_interior_edges(false)));
  const Picture p = read_picture(path);
  BOOST_TEST(has_text_containing(p, "legend", "at fault: 1"));
  BOOST_TEST(has_text_containing(p, "legend", "0 (ideal)"));
  // the median of the 31 unmarked values 1..31 is 16: the top of the scale, and a linear one
  // (the ideal value 0 cannot start a logarithmic scale)
  BOOST_TEST(has_text_equal(p, "legend", "\xe2\x89\xa5 16"));
  BOOST_TEST(has_text_containing(p, "legend", "linear scale, top 50th percentile"));
  BOOST_TEST(p.face_group_stroke == "");                 // no interior edges
  BOOST_TEST(!has_text_containing(p, "legend", "omitted")); // asked for, not a limit
  BOOST_REQUIRE(p.stops.size() >= 2u);
  BOOST_TEST(count_fill(p, p.stops.back()) == 16u);       // 16 to 31

  // value_scale(logarithmic) with a positive ideal value, even over less than a decade
  std::vector<double> ones(num_faces(m), 1.5);
  const std::string log_path = output_path("svg_forced_log.svg");
  BOOST_REQUIRE(MP::IO::write_uv_svg(log_path, m, CGAL::make_property_map(uv),
                                     MP::parameters::face_value_map(CGAL::make_property_map(ones))
                                       .high_value(2.)
                                       .value_scale(MP::IO::Uv_svg_scale::logarithmic)));
  BOOST_TEST(has_text_containing(read_picture(log_path), "legend", "logarithmic scale, top given"));
}

// A device that takes no byte (/dev/full) is a failure, though opening it succeeds: the small
// file is only written when it is closed, which the writer checks.
BOOST_AUTO_TEST_CASE(write_to_a_full_device_fails, *boost::unit_test::precondition(full_device_present{}))
{
  const Mesh m = make_planar_grid(2);
  BOOST_TEST(!MP::IO::write_uv_svg("/dev/full", m, CGAL::make_property_map(planar_uv(m))));
  BOOST_TEST(!MP::IO::write_uv_svg(output_path("no_such_folder/x.svg"), m, CGAL::make_property_map(planar_uv(m))));
}

BOOST_AUTO_TEST_SUITE_END()
