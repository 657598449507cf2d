// The PNG writers: write_png() read back with libpng, the checkerboard texture against its colour
// function, and the textured views of write_textured_views_png() on meshes whose picture is
// known: a planar square seen head-on, marked faces, back faces, corner and vertex uv maps, and
// meshes that must not crash the rasterizer (empty, a NaN point, a NaN uv).
#include "analytic_meshes.h"
#include "png_decode.h"
#include "test_utils.h"

#include <CGAL/Mesh_parameterization/IO/render_textured_mesh.h>
#include <CGAL/Mesh_parameterization/IO/write_checkerboard_png.h>
#include <CGAL/Mesh_parameterization/IO/write_png.h>

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace MP = CGAL::Mesh_parameterization;

namespace {

using namespace mp_test;
using Rgb = std::array<unsigned char, 3>;

// PNG files are read back with libpng (png_decode.h), independently of the writer under test.
using Image = Png_image;

std::string temp_png(const std::string& name)
{
  return (std::filesystem::temp_directory_path() / ("mp_test_png_" + name + ".png")).string();
}

const Rgb light{235, 235, 235}, dark{40, 60, 120};

bool is_background(const Rgb& c, const Rgb& background = MP::IO::Render_options{}.background)
{
  return c == background;
}

bool is_reddish(const Rgb& c) { return c[0] > c[1] + 60 && c[0] > c[2] + 60; }

// The planar n x n grid of test_utils.h with uv = (x, y) (keyed by vertex index).
struct Grid
{
  Mesh mesh;
  std::vector<Point_2> uv;
};

Grid planar_grid(int n, double scale = 1, double du = 0, double dv = 0)
{
  Grid g{make_planar_grid(n), {}};
  for(auto v : g.mesh.vertices())
    g.uv.push_back(Point_2(scale * g.mesh.point(v).x() + du, scale * g.mesh.point(v).y() + dv));
  return g;
}

// Renders and reads back.
template <typename UvMap, typename FaceRange = std::vector<Mesh::Face_index>>
Image render(const std::string& name, const Mesh& mesh, const UvMap& uv,
             const FaceRange& marked = {}, const MP::IO::Render_options& options = {})
{
  const std::string path = temp_png(name);
  BOOST_REQUIRE(MP::IO::write_textured_views_png(path, mesh, uv, mesh.points(), marked, options));
  Image image = decode_png(path);
  BOOST_REQUIRE(image.width > 0);
  std::filesystem::remove(path);
  return image;
}

// The bounding box of the pixels that are not background, in the columns [x_begin, x_end).
struct Box
{
  int x0 = std::numeric_limits<int>::max(), y0 = x0, x1 = -1, y1 = -1;
  bool empty() const { return x1 < 0; }
};

Box mesh_box(const Image& image, int x_begin, int x_end)
{
  Box b;
  for(int y = 0; y < image.height; ++y)
    for(int x = x_begin; x < x_end; ++x)
      if(!is_background(image.pixel(x, y))) {
        b.x0 = std::min(b.x0, x), b.x1 = std::max(b.x1, x);
        b.y0 = std::min(b.y0, y), b.y1 = std::max(b.y1, y);
      }
  return b;
}

} // namespace

BOOST_AUTO_TEST_SUITE(io_png)

BOOST_AUTO_TEST_CASE(write_png_round_trips_through_libpng)
{
  // big enough for several stored deflate blocks (65535 bytes each)
  const int w = 301, h = 230;
  std::vector<unsigned char> rgb;
  for(int y = 0; y < h; ++y)
    for(int x = 0; x < w; ++x)
      rgb.insert(rgb.end(), {(unsigned char)(x % 256), (unsigned char)(y % 256),
                             (unsigned char)((7 * x + 3 * y) % 256)});
  const std::string path = temp_png("round_trip");
  BOOST_REQUIRE(MP::IO::write_png(path, w, h, rgb));
  const Image image = decode_png(path);
  BOOST_REQUIRE(image.width > 0);
  BOOST_TEST(image.width == w);
  BOOST_TEST(image.height == h);
  BOOST_TEST((image.rgb == rgb)); // top row first, row-major
  std::filesystem::remove(path);

  BOOST_TEST(!MP::IO::write_png(path, w, h, std::vector<unsigned char>(10))); // size mismatch
  BOOST_TEST(!MP::IO::write_png(path, 0, h, {}));
  BOOST_TEST(!MP::IO::write_png("/nonexistent_mp_dir/x.png", w, h, rgb));
}

BOOST_AUTO_TEST_CASE(checkerboard_file_agrees_with_its_color_function)
{
  using MP::IO::internal::checkerboard_color;
  const std::array<std::array<int, 2>, 3> sizes{{{512, 16}, {96, 6}, {60, 5}}};
  for(const auto& [size, squares] : sizes) {
    const std::string path = temp_png("checkerboard");
    BOOST_REQUIRE(MP::IO::write_checkerboard_png(path, size, squares));
    const Image image = decode_png(path);
    std::filesystem::remove(path);
    BOOST_REQUIRE(image.width > 0);
    BOOST_TEST(image.width == size);
    BOOST_TEST(image.height == size);
    const int side = size / squares;
    for(int y = 0; y < size; y += 7)
      for(int x = 0; x < size; x += 5) {
        const Rgb c = image.pixel(x, y);
        // the layout of the texture file, counted from its top-left square, which is light
        const bool is_dark = (x / side + y / side) % 2 == 1;
        BOOST_TEST((c == (is_dark ? dark : light)));
        // the renderer's texel: t = 0 at the bottom row of the image
        BOOST_TEST((c == checkerboard_color((x + 0.5) / size, 1 - (y + 0.5) / size, squares)));
      }
  }
  // one square per [i / n, (i + 1) / n), wrapping with period 1, t measured upwards
  BOOST_TEST((checkerboard_color(0.01, 0.99, 16) == light)); // the top-left square
  BOOST_TEST((checkerboard_color(0.01, 0.01, 16) == dark));  // bottom-left, 15 rows below
  BOOST_TEST((checkerboard_color(1 / 16. - 1e-9, 0.5, 16) !=
              checkerboard_color(1 / 16. + 1e-9, 0.5, 16)));
  BOOST_TEST((checkerboard_color(0.3, 0.7, 16) == checkerboard_color(2.3, -1.3, 16)));
  BOOST_TEST((checkerboard_color(0.3, 0.7, 16) != checkerboard_color(0.3 + 1 / 16., 0.7, 16)));
  BOOST_TEST((checkerboard_color(std::nan(""), 0.5, 16) == light)); // no crash, a defined colour
  const Rgb huge = checkerboard_color(1e300, -1e300, 16);
  BOOST_TEST((huge == light || huge == dark));
}

BOOST_AUTO_TEST_CASE(default_picture_is_two_square_views)
{
  const Grid g = planar_grid(4);
  const Image image = render("default_size", g.mesh, CGAL::make_property_map(g.uv));
  BOOST_TEST(image.width == 1024);
  BOOST_TEST(image.height == 512);
  MP::IO::Render_options small;
  small.view_size = 100;
  small.supersampling = 1;
  const Image image2 = render("small_size", g.mesh, CGAL::make_property_map(g.uv), {}, small);
  BOOST_TEST(image2.width == 200);
  BOOST_TEST(image2.height == 100);
  small.view_size = 0;
  BOOST_TEST(!MP::IO::write_textured_views_png(temp_png("no_size"), g.mesh,
                                               CGAL::make_property_map(g.uv), g.mesh.points(),
                                               std::vector<Mesh::Face_index>{}, small));
  BOOST_TEST(!MP::IO::write_textured_views_png("/nonexistent_mp_dir/x.png", g.mesh,
                                               CGAL::make_property_map(g.uv), g.mesh.points()));
}

BOOST_AUTO_TEST_CASE(planar_square_seen_head_on_shows_the_texture_file)
{
  // uv = (x, y) on [0, 8]^2: fitted to the unit square, so one period of the texture. Seen along
  // z (least spread) from +z (the normal of the counterclockwise faces), with y up.
  const Grid g = planar_grid(8);
  const Image image = render("head_on", g.mesh, CGAL::make_property_map(g.uv));
  const Box b = mesh_box(image, 0, 512);
  BOOST_REQUIRE(!b.empty());
  // a square, centred, the bounding sphere fitted with a margin: side 512 * 0.92 / sqrt(2)
  BOOST_TEST(std::abs((b.x1 - b.x0) - (b.y1 - b.y0)) <= 2);
  BOOST_TEST(std::abs((b.x0 + b.x1) / 2. - 255.5) <= 2);
  BOOST_TEST(std::abs((b.y0 + b.y1) / 2. - 255.5) <= 2);
  BOOST_TEST(b.x1 - b.x0 > 300);
  BOOST_TEST(b.x1 - b.x0 < 360);
  const std::array<std::array<int, 2>, 5> outside{
    {{0, 0}, {511, 0}, {0, 511}, {511, 511}, {2, 256}}};
  for(const auto& [x, y] : outside)
    BOOST_TEST(is_background(image.pixel(x, y)));

  // the centre of square (i, j) of the texture, at s = (i + 1/2) / 16 from the left and
  // t = (j + 1/2) / 16 from the bottom, has the texture's colour: not mirrored, not turned
  const double w = b.x1 - b.x0 + 1, h = b.y1 - b.y0 + 1;
  for(int i = 0; i < 16; ++i)
    for(int j = 0; j < 16; ++j) {
      const double s = (i + 0.5) / 16, t = (j + 0.5) / 16;
      const Rgb c = image.pixel(b.x0 + int(s * w), b.y1 - int(t * h));
      BOOST_TEST((c == MP::IO::internal::checkerboard_color(s, t, 16)));
    }

  // both colours, in about equal parts
  int n_light = 0, n_dark = 0, n_other = 0;
  for(int y = b.y0; y <= b.y1; ++y)
    for(int x = b.x0; x <= b.x1; ++x) {
      const Rgb c = image.pixel(x, y);
      if(c == light) ++n_light;
      else if(c == dark) ++n_dark;
      else ++n_other; // the edges of squares, averaged by supersampling
    }
  const double total = (b.x1 - b.x0 + 1.) * (b.y1 - b.y0 + 1.);
  BOOST_TEST(n_light > 0.4 * total);
  BOOST_TEST(n_dark > 0.4 * total);
  BOOST_TEST(std::abs(n_light - n_dark) < 0.05 * total);
  BOOST_TEST(n_other < 0.15 * total);

  // the second view sees the square at an angle: foreshortened, but there
  const Box b2 = mesh_box(image, 512, 1024);
  BOOST_REQUIRE(!b2.empty());
  BOOST_TEST(b2.x1 - b2.x0 < 0.8 * (b.x1 - b.x0));
}

BOOST_AUTO_TEST_CASE(silhouette_is_outlined)
{
  // along the left border of the square, in a light square (i = 0, j = 1): a dark outline, which
  // is absent when turned off (the border pixels then mix the light square with the background)
  const Grid g = planar_grid(8);
  auto darkest_at_left_border = [&](bool outline) {
    MP::IO::Render_options options;
    options.outline = outline;
    const Image image = render("outline", g.mesh, CGAL::make_property_map(g.uv), {}, options);
    const Box b = mesh_box(image, 0, 512);
    const int y = b.y1 - int(1.5 / 16 * (b.y1 - b.y0 + 1));
    BOOST_TEST((image.pixel(b.x0 + 5, y) == light));
    int darkest = 255;
    for(int x = b.x0; x <= b.x0 + 2; ++x) darkest = std::min(darkest, int(image.pixel(x, y)[0]));
    return darkest;
  };
  BOOST_TEST(darkest_at_left_border(true) < 160);
  BOOST_TEST(darkest_at_left_border(false) > 200);
}

BOOST_AUTO_TEST_CASE(uv_is_fitted_to_the_unit_square)
{
  // the same map at another scale and place gives the same picture...
  const Grid g = planar_grid(8), g2 = planar_grid(8, 1000, 5, -7);
  const Image a = render("fit_a", g.mesh, CGAL::make_property_map(g.uv));
  const Image b = render("fit_b", g2.mesh, CGAL::make_property_map(g2.uv));
  BOOST_TEST((a.rgb == b.rgb));
  // ... unless fitting is turned off: eight periods of the texture across the square
  MP::IO::Render_options raw;
  raw.fit_uv = false;
  const Image c = render("fit_c", g.mesh, CGAL::make_property_map(g.uv), {}, raw);
  BOOST_TEST((a.rgb != c.rgb));
  const Grid unit = planar_grid(8, 1. / 8);
  const Image d = render("fit_d", unit.mesh, CGAL::make_property_map(unit.uv), {}, raw);
  BOOST_TEST((a.rgb == d.rgb));
}

BOOST_AUTO_TEST_CASE(marked_faces_are_tinted_red)
{
  const Grid g = planar_grid(8);
  std::vector<Mesh::Face_index> left; // the faces of the left half, x < 4
  for(auto f : g.mesh.faces()) {
    double x = 0;
    for(auto v : vertices_around_face(halfedge(f, g.mesh), g.mesh)) x += g.mesh.point(v).x() / 3;
    if(x < 4) left.push_back(f);
  }
  const Image image = render("marked", g.mesh, CGAL::make_property_map(g.uv), left);
  const Box b = mesh_box(image, 0, 512);
  BOOST_REQUIRE(!b.empty());
  const int mid = (b.x0 + b.x1) / 2;
  int red_left = 0, red_right = 0, n_left = 0, n_right = 0;
  for(int y = b.y0; y <= b.y1; ++y)
    for(int x = b.x0; x <= b.x1; ++x) {
      if(std::abs(x - mid) < 3) continue;
      (x < mid ? n_left : n_right) += 1;
      if(is_reddish(image.pixel(x, y))) (x < mid ? red_left : red_right) += 1;
    }
  BOOST_TEST(red_left > 0.95 * n_left);
  BOOST_TEST(red_right == 0);
  // tinted, not painted over: the checker still shows in the red half
  BOOST_TEST((image.pixel(b.x0 + 5, b.y1 - 5) != image.pixel(b.x0 + 5 + (b.x1 - b.x0) / 16, b.y1 - 5)));
  BOOST_TEST(is_reddish(image.pixel(b.x0 + 5, b.y1 - 5)));
}

BOOST_AUTO_TEST_CASE(back_faces_are_darker)
{
  // two separate squares side by side in z = 0: a large one facing +z, which sets the view, and a
  // small one facing -z, of which the viewer sees the back
  Mesh mesh;
  std::vector<Point_2> uv;
  auto add = [&](double x, double y) {
    uv.push_back(Point_2(x, y));
    return mesh.add_vertex(Point_3(x, y, 0));
  };
  const auto a0 = add(0, 0), a1 = add(4, 0), a2 = add(4, 4), a3 = add(0, 4);
  mesh.add_face(a0, a1, a2);
  mesh.add_face(a0, a2, a3);
  const auto b0 = add(5, 1), b1 = add(7, 1), b2 = add(7, 3), b3 = add(5, 3);
  mesh.add_face(b0, b2, b1);
  mesh.add_face(b0, b3, b2);
  MP::IO::Render_options options;
  options.squares = 2; // large squares, easy to sample
  const Image image = render("back_faces", mesh, CGAL::make_property_map(uv), {}, options);
  const Box box = mesh_box(image, 0, 512);
  BOOST_REQUIRE(!box.empty());
  // brightest pixel over the front square (x < 4) and over the back one (x > 5)
  const double px_per_unit = (box.x1 - box.x0 + 1) / 7.;
  int front = 0, back = 0;
  for(int y = box.y0; y <= box.y1; ++y)
    for(int x = box.x0; x <= box.x1; ++x) {
      const double X = (x - box.x0 + 0.5) / px_per_unit;
      const Rgb c = image.pixel(x, y);
      if(is_background(c)) continue;
      if(X < 3.9) front = std::max(front, int(c[0]));
      if(X > 5.1) back = std::max(back, int(c[0]));
    }
  BOOST_TEST(front == 235);
  BOOST_TEST(back > 100);
  BOOST_TEST(back < 200);
}

BOOST_AUTO_TEST_CASE(corner_and_vertex_uv_maps_give_the_same_picture)
{
  Mesh_with_uv hemi = make_hemisphere_orthographic(6);
  auto corner = hemi.mesh.add_property_map<Mesh::Halfedge_index, Point_2>("h:uv").first;
  for(auto h : hemi.mesh.halfedges())
    if(!hemi.mesh.is_border(h)) corner[h] = hemi.uv[target(h, hemi.mesh).idx()];
  const Image by_vertex = render("by_vertex", hemi.mesh, CGAL::make_property_map(hemi.uv));
  const Image by_corner = render("by_corner", hemi.mesh, corner);
  BOOST_TEST((by_vertex.rgb == by_corner.rgb));
  // the corner map is really read per corner: moving one corner changes the picture
  const auto h = halfedge(*hemi.mesh.faces().begin(), hemi.mesh);
  corner[h] = Point_2(corner[h].x() + 0.05, corner[h].y() - 0.05);
  const Image moved = render("moved_corner", hemi.mesh, corner);
  BOOST_TEST((moved.rgb != by_corner.rgb));
}

BOOST_AUTO_TEST_CASE(empty_mesh_and_non_finite_input_do_not_crash)
{
  Mesh empty; // (CGAL::make_property_map of an empty vector would take the address of v[0])
  const auto no_uv = empty.add_property_map<vertex_descriptor, Point_2>("v:uv").first;
  const Image image = render("empty", empty, no_uv);
  BOOST_TEST(image.width == 1024);
  bool all_background = true;
  for(int y = 0; y < image.height; ++y)
    for(int x = 0; x < image.width; ++x)
      all_background = all_background && is_background(image.pixel(x, y));
  BOOST_TEST(all_background);

  // a NaN point: its faces are left out, the others drawn
  Grid g = planar_grid(8);
  g.mesh.point(vertex_descriptor(40)) = Point_3(std::nan(""), 0, 0); // the centre (4, 4)
  const Image nan_point = render("nan_point", g.mesh, CGAL::make_property_map(g.uv));
  const Box b = mesh_box(nan_point, 0, 512);
  BOOST_REQUIRE(!b.empty());
  BOOST_TEST(is_background(nan_point.pixel((b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2))); // the hole
  BOOST_TEST((nan_point.pixel(b.x0 + 3, b.y1 - 3) == dark)); // the rest is textured

  // a NaN uv: its faces are drawn untextured in grey, the others as before
  Grid h = planar_grid(8);
  h.uv[40] = Point_2(std::nan(""), 1);
  const Image nan_uv = render("nan_uv", h.mesh, CGAL::make_property_map(h.uv));
  const Box c = mesh_box(nan_uv, 0, 512);
  BOOST_TEST((nan_uv.pixel((c.x0 + c.x1) / 2, (c.y0 + c.y1) / 2) == Rgb{150, 150, 150}));
  BOOST_TEST((nan_uv.pixel(c.x0 + 3, c.y1 - 3) == dark));

  // coordinates whose squares overflow: the covariance is infinite, the picture still drawn
  Grid big = planar_grid(8);
  for(auto v : big.mesh.vertices())
    big.mesh.point(v) = Point_3(1e300 * big.mesh.point(v).x(), 1e300 * big.mesh.point(v).y(), 0);
  BOOST_TEST(!mesh_box(render("huge", big.mesh, CGAL::make_property_map(big.uv)), 0, 512).empty());

  // every uv equal: a degenerate map, drawn in one colour
  Grid k = planar_grid(4);
  for(auto& q : k.uv) q = Point_2(0.5, 0.5);
  const Image flat = render("flat_uv", k.mesh, CGAL::make_property_map(k.uv));
  const Box d = mesh_box(flat, 0, 512);
  BOOST_REQUIRE(!d.empty());
  BOOST_TEST((flat.pixel((d.x0 + d.x1) / 2, (d.y0 + d.y1) / 2) == flat.pixel(d.x0 + 3, d.y1 - 3)));
  BOOST_TEST((flat.pixel(d.x1 - 3, d.y0 + 3) == flat.pixel(d.x0 + 3, d.y1 - 3)));
}

BOOST_AUTO_TEST_SUITE_END()
