// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The pictures and the textured mesh of the unwrap tool: the OBJ with its MTL and checkerboard
// texture, the SVG of the layout coloured by --color-by, the PNG of two textured views. Each is
// written to the name its Output_files gives, and checked once closed.

#include "judged_map.h"

#include <CGAL/Mesh_parameterization/IO/render_textured_mesh.h>
#include <CGAL/Mesh_parameterization/IO/write_checkerboard_png.h>
#include <CGAL/Mesh_parameterization/IO/write_uv.h>
#include <CGAL/Mesh_parameterization/IO/write_uv_svg.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>

namespace unwrap {

namespace {

// A quantity of --color-by: the field of Face_distortion it shows, and how the SVG scales it.
struct Color_quantity
{
  std::string name, label;
  double ideal;
  double MP::Face_distortion::*member;
  double factor;
};

const std::vector<Color_quantity>& color_quantities()
{
  static const std::vector<Color_quantity> q{
    {"stretch", "L2 stretch (Sander)", 1, &MP::Face_distortion::l2_stretch, 1},
    {"linf", "Linf stretch (Sander)", 1, &MP::Face_distortion::linf_stretch, 1},
    {"conformal", "shear sigma1/sigma2", 1, &MP::Face_distortion::conformal_distortion, 1},
    {"area", "area distortion max(s, 1/s)", 1, &MP::Face_distortion::area_distortion, 1},
    {"angle", "angle error (degrees)", 0, &MP::Face_distortion::angle_error, 180 / 3.14159265358979323846},
    {"mips", "MIPS energy", 2, &MP::Face_distortion::mips, 1},
    {"symmetric-dirichlet", "symmetric Dirichlet energy", 4, &MP::Face_distortion::symmetric_dirichlet, 1}};
  return q;
}

// The uv that a texture expects: the layout fitted into the unit square, keeping its shape
// (unless --raw-uv, or if the layout has no finite extent).
Corner_uv_map fitted_uv(Judged_map& run, bool raw_uv)
{
  Mesh& mesh = run.mesh;
  double xmin = std::numeric_limits<double>::infinity(), ymin = xmin, xmax = -xmin, ymax = -xmin;
  for(auto h : halfedges(mesh))
    if(!mesh.is_border(h)) {
      const Point_2& q = get(run.corner_uv, h);
      if(!std::isfinite(q.x()) || !std::isfinite(q.y())) continue;
      xmin = std::min(xmin, q.x()), xmax = std::max(xmax, q.x());
      ymin = std::min(ymin, q.y()), ymax = std::max(ymax, q.y());
    }
  const double extent = std::max(xmax - xmin, ymax - ymin);
  const bool fit = !raw_uv && extent > 0 && std::isfinite(extent);
  Corner_uv_map fitted = mesh.add_property_map<Mesh::Halfedge_index, Point_2>("h:uv_fitted").first;
  for(auto h : halfedges(mesh))
    if(!mesh.is_border(h)) {
      const Point_2& q = get(run.corner_uv, h);
      put(fitted, h, fit ? Point_2((q.x() - xmin) / extent, (q.y() - ymin) / extent) : q);
    }
  return fitted;
}

void write_textured_obj(Judged_map& run, bool raw_uv, const Output_paths& paths, Output_files& files)
{
  Corner_uv_map fitted = fitted_uv(run, raw_uv);
  const std::string mtl_name = std::filesystem::path(paths.mtl).filename().string();
  // with --repair, the file's own vertices in the file's order
  write_or_fail(run.repair ? MP::IO::write_obj_with_uv(files.stage(paths.obj), run.mesh, fitted, *run.repair, mtl_name)
                           : MP::IO::write_obj_with_uv(files.stage(paths.obj), run.mesh, fitted, run.mesh.points(), mtl_name),
                paths.obj);
  run.mesh.remove_property_map(fitted);
  std::ofstream mtl(files.stage(paths.mtl));
  mtl << "# written by unwrap (CGAL Mesh Parameterization)\nnewmtl checkerboard\nKa 1 1 1\nKd 1 1 1\n"
         "map_Kd checkerboard.png\n";
  mtl.close(); // a full disk shows when the buffer is written
  write_or_fail(!mtl.fail(), paths.mtl);
  write_or_fail(MP::IO::write_checkerboard_png(files.stage(paths.texture)), paths.texture);
}

std::string plural(std::size_t n, const std::string& one)
{
  return std::to_string(n) + " " + one + (n == 1 ? "" : "s");
}

// --cones: a dot on each copy of each cone (the distinct uv of its corners) in the SVG of the
// layout, in the frame write_uv_svg() drew the layout in (that of its default size and of
// `title`), as the group "cones" before the legend; each dot's tooltip names the cone. False if
// the file cannot be read back or written.
bool add_cone_marks(const std::string& svg, const Judged_map& run, const std::string& title)
{
  namespace SVG = MP::IO::internal;
  const Mesh& mesh = run.mesh;
  SVG::Svg_settings settings;
  settings.title = title;
  auto faces = SVG::svg_collect_faces(mesh, run.corner_uv, false, [](Mesh::Face_index) { return 0.; },
                                      std::vector<Mesh::Face_index>{}, settings.ideal_value);
  const SVG::Svg_frame frame = SVG::svg_frame(settings, faces);
  std::string marks = "<g id=\"cones\" fill=\"#00a651\" stroke=\"#000000\" stroke-width=\"" +
                      std::to_string(0.5 * frame.thick) + "\">\n";
  std::size_t k = 0;
  for(Vertex v : run.cone_vertices) {
    const std::string name = "cone " + std::to_string(k++) + ": vertex " + std::to_string(std::size_t(v));
    std::vector<Point_2> copies;
    for(auto h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh)) {
      if(mesh.is_border(h)) continue;
      const Point_2& q = get(run.corner_uv, h);
      if(!std::isfinite(q.x()) || !std::isfinite(q.y())) continue;
      if(std::find(copies.begin(), copies.end(), q) == copies.end()) copies.push_back(q);
    }
    for(const Point_2& q : copies) {
      std::string circle = "<circle cx=\"";
      SVG::svg_number(circle, frame.x({q.x(), q.y()}));
      circle += "\" cy=\"";
      SVG::svg_number(circle, frame.y({q.x(), q.y()}));
      circle += "\" r=\"";
      SVG::svg_number(circle, 4 * frame.thick);
      marks += circle + "\"><title>" + name + "</title></circle>\n";
    }
  }
  marks += "</g>\n";
  std::string text;
  {
    std::ifstream in(svg);
    if(!in) return false;
    std::ostringstream all;
    all << in.rdbuf();
    text = all.str();
  }
  std::size_t at = text.find("<g id=\"legend\"");
  if(at == std::string::npos) at = text.rfind("</svg>");
  if(at == std::string::npos) return false;
  text.insert(at, marks);
  std::ofstream out(svg);
  out << text;
  out.close();
  return !out.fail();
}

void write_layout_svg(Judged_map& run, const Command_line& cl, const Method& method, const std::string& path,
                      Output_files& files)
{
  const std::string title = std::filesystem::path(cl.input).stem().string() + " - " +
                            (cl.atlas ? "atlas, charts by " + method.name : method.name) + " - " +
                            (run.valid() ? std::string("valid")
                                         : plural(run.validity.flipped_faces.size(), "flipped face") + ", " +
                                             plural(run.validity.overlaps.size(), "overlapping pair"));
  // the constraints of --constraints (none with a cut or an atlas, which refuse them)
  const auto common =
    MP::parameters::marked_faces(std::cref(run.marked)).svg_title(title).constraints(std::cref(cl.options.constraints));
  const std::string staged = files.stage(path);
  if(cl.color_by == "none") {
    write_or_fail(MP::IO::write_uv_svg(staged, run.mesh, run.corner_uv, common), path);
    if(!run.cone_vertices.empty()) write_or_fail(add_cone_marks(staged, run, title), path);
    return;
  }
  const Color_quantity& q = *std::find_if(color_quantities().begin(), color_quantities().end(),
                                          [&](const Color_quantity& c) { return c.name == cl.color_by; });
  auto value = run.mesh.add_property_map<Mesh::Face_index, double>("f:color_value").first;
  for(auto f : faces(run.mesh)) put(value, f, get(run.face_distortion, f).*q.member * q.factor);
  const bool ok = MP::IO::write_uv_svg(staged, run.mesh, run.corner_uv,
                                       common.face_value_map(value).value_name(q.label).ideal_value(q.ideal));
  run.mesh.remove_property_map(value);
  write_or_fail(ok, path);
  if(!run.cone_vertices.empty()) write_or_fail(add_cone_marks(staged, run, title), path);
}

} // namespace

const std::vector<std::string>& color_by_names()
{
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for(const auto& q : color_quantities()) n.push_back(q.name);
    return n;
  }();
  return names;
}

Json write_outputs(Judged_map& run, const Command_line& cl, const Method& method, const Output_paths& paths,
                   Output_files& files)
{
  Json outputs = Json::object();
  if(!paths.obj.empty()) {
    write_textured_obj(run, cl.raw_uv, paths, files);
    outputs.add("obj", paths.obj).add("mtl", paths.mtl).add("texture", paths.texture);
  }
  if(!paths.svg.empty()) {
    write_layout_svg(run, cl, method, paths.svg, files);
    outputs.add("svg", paths.svg);
  }
  if(!paths.png.empty()) {
    // --domain sphere: the sphere is shown, textured by its unfolding
    const std::string staged = files.stage(paths.png);
    write_or_fail(run.sphere_points
                    ? MP::IO::write_textured_views_png(staged, run.mesh, run.corner_uv, *run.sphere_points, run.marked)
                    : MP::IO::write_textured_views_png(staged, run.mesh, run.corner_uv, run.mesh.points(), run.marked),
                  paths.png);
    outputs.add("png", paths.png);
  }
  if(!paths.sphere.empty()) {
    write_or_fail(write_sphere_obj(files.stage(paths.sphere), run), paths.sphere);
    outputs.add("sphere", paths.sphere);
  }
  return outputs;
}

} // namespace unwrap
