// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The pieces of the unwrap tool that its translation units share: the mesh type, the options
// of the command line, the progress line and the registry of methods. A method registers
// itself once, in the file of its family (methods_*.cpp), with its name, a one-line summary, a
// paragraph of details, the options it reads and the function that runs it; --help,
// --help NAME, --list-methods, the dispatch in main.cpp and the tool's tests all read the
// registry, so a new method needs no edit elsewhere.

#ifndef CGAL_MESH_PARAMETERIZATION_TOOLS_UNWRAP_H
#define CGAL_MESH_PARAMETERIZATION_TOOLS_UNWRAP_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Mesh_parameterization/border/border_shapes.h>
#include <CGAL/Mesh_parameterization/constraints/uv_constraints.h>
#include <CGAL/Mesh_parameterization/cutting/cut_graph.h>
#include <CGAL/Mesh_parameterization/result.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace unwrap {

namespace MP = CGAL::Mesh_parameterization;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_2 = Kernel::Point_2;
using Point_3 = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point_3>;
using Vertex = Mesh::Vertex_index;
using Vertex_uv_map = Mesh::Property_map<Vertex, Point_2>;

/// The per-method options of the command line. Each method lists the ones it reads (see
/// Method::options); the others must not be given.
struct Method_options
{
  std::string border = "circle";        // --border circle|square|rectangle|polygon|projected
  bool border_given = false;            // --border was given (bff: a free border without)
  std::vector<std::array<double, 2>> polygon; // --polygon x,y,x,y,... (for --border polygon)
  double aspect = 1;                    // --aspect A: width over height (for --border rectangle)
  std::string distribution = "chord";   // --distribution uniform|chord|centripetal
  std::vector<Vertex> corners;          // --corners i,j,k,...
  std::vector<std::pair<Vertex, Point_2>> pins; // --pin i:u,v (repeated)
  double lambda = 1;                    // --lambda: conformal weight of the intrinsic family
  std::optional<int> iterations;        // --iterations
  std::optional<double> tolerance;      // --tolerance
  bool convex_border = false;           // --convex-border
  std::string optimizer = "newton";     // --optimizer newton|relaxation
  bool multiresolution = false;         // --multiresolution
  std::optional<double> order;          // --order P: of the stretch and Sorkine energies
  std::optional<double> theta;          // --theta X: of the combined energy
  bool border_barrier = true;           // --no-border-barrier turns it off
  std::vector<MP::Uv_constraint<Mesh>> constraints; // --constraints FILE (read_constraints_file())
};

/// The border shapes of --border, chosen at run time.
using Border_shape = std::variant<MP::Circle_border, MP::Square_border, MP::Rectangle_border, MP::Convex_polygon_border,
                                  MP::Projected_border>;

/// The shape of --border (and --polygon, --aspect).
inline Border_shape border_shape_of(const Method_options& o)
{
  if(o.border == "square") return MP::Square_border{};
  if(o.border == "rectangle") return MP::Rectangle_border{o.aspect};
  if(o.border == "polygon") return MP::Convex_polygon_border(o.polygon);
  if(o.border == "projected") return MP::Projected_border{};
  return MP::Circle_border{}; // the option parser accepts only these five names
}

/// Reads the file of --constraints into `o.constraints` (constraints.cpp, which gives the
/// format); fails with exit_usage, naming the line, on a line that is not right or names a
/// vertex or face the mesh does not have.
void read_constraints_file(const std::string& path, const Mesh& mesh, Method_options& o);

struct Method_result;
/// Adds each constraint's residual (the uv distance from where it landed to its target) and
/// the largest hard and soft ones to the figures of `r`, when a map was written.
void add_constraint_figures(const Mesh& mesh, Vertex_uv_map uv, const Method_options& o, Method_result& r);

/// The progress line on stderr: shown only when stderr is a terminal and --quiet is not given,
/// so that logs and pipes stay clean.
class Progress
{
public:
  explicit Progress(bool enabled) : enabled_(enabled) {}
  bool enabled() const { return enabled_; }
  void phase(const std::string& what) const;
  void iteration(const std::string& what, std::size_t k, double energy) const;
  void done() const;

private:
  bool enabled_;
  mutable std::chrono::steady_clock::time_point last_update_{};
};

/// What a method needs of the mesh, said in --help and in error hints.
enum class Needs { disk, border, uv };

/// What a method returns: the library's Result, and the figures of its own that the report
/// gives under method.figures (e.g. the gradient norm and residuals of the angle-space methods),
/// numbers or words (e.g. why an optimization stopped).
struct Method_result
{
  Method_result(MP::Result r, std::vector<std::pair<std::string, double>> f = {},
                std::vector<std::pair<std::string, std::string>> w = {})
    : result(std::move(r)), figures(std::move(f)), words(std::move(w))
  {
    // the figures every method gives: its quality verdict, the mollification of the lengths
    if(result.quality) {
      figures.emplace_back("faces_above_stretch_bound", double(result.quality->faces_above_stretch_bound));
      figures.emplace_back("stretch_bound", result.quality->stretch_bound);
    }
    figures.emplace_back("mollification_offset", result.mollification_offset);
    if(result.repaired_faces > 0) figures.emplace_back("repaired_faces", double(result.repaired_faces));
  }
  MP::Result result;
  std::vector<std::pair<std::string, double>> figures;
  std::vector<std::pair<std::string, std::string>> words;
};

/// One method of the tool.
struct Method
{
  std::string name;    // short and stable: the value of --method
  std::string summary; // what it is, after whom, in at most 78 characters: its line in --help
  std::string details; // a paragraph for --help NAME: what it computes, what to expect of it
  Needs needs = Needs::disk;
  std::vector<std::string> options; // the Method_options it reads, as option names ("border", ...)
  int order = 0;                    // position in --help (families stay together)
  std::function<Method_result(const Mesh&, Vertex_uv_map, const Method_options&, const Progress&)> run;
};

inline std::vector<Method>& method_registry()
{
  static std::vector<Method> methods;
  return methods;
}

/// Adds a method to the registry at static initialization: `static Register_method r{{...}};`
struct Register_method
{
  explicit Register_method(Method m)
  {
    auto& all = method_registry();
    all.push_back(std::move(m));
    std::stable_sort(all.begin(), all.end(), [](const Method& a, const Method& b) { return a.order < b.order; });
  }
};

inline const Method* find_method(const std::string& name)
{
  for(const Method& m : method_registry())
    if(m.name == name) return &m;
  return nullptr;
}

/// The mesh split along the seams of `cut_graph()` (--cut tree): a disk, and for each of its
/// halfedges the halfedge of the input mesh it comes from.
struct Cut_mesh
{
  Mesh mesh;
  std::vector<Mesh::Halfedge_index> original;
  MP::Cut_result cut;
  std::vector<double> worst_stretch; // --cut gu: the largest Linf stretch after each kept step
                                     // (with several components, their lists one after the other)
};

/// Cuts `mesh` into a disk (cut.cpp), `how` being "tree" (cut_graph()), "gu" (then
/// distortion_driven_cut()) or "seamster" (then seamster_cut()); on failure the status of the cut.
MP::Outcome cut_into_disk(const Mesh& mesh, const std::string& how, Cut_mesh& out);

/// Unwraps a mesh of several connected components (components.cpp): each component is copied
/// into a mesh of its own, cut with `how` unless it is "none" (cut_into_disk()) and unwrapped by
/// `method`; the charts are scaled so that their uv area is their 3D area, turned
/// counterclockwise and placed side by side with a gap. Writes the uv of every corner of `mesh`
/// to `corner_uv`, and the sums of the cuts' figures to `cuts.cut` (`cuts.mesh` stays empty).
/// Returns the first failure of a cut or a method (its message names the component), or the
/// figures of all the runs (summed; the method's own figures prefixed by the component).
Method_result unwrap_components(const Mesh& mesh, const std::string& how, const Method& method,
                                const Method_options& options, const Progress& progress,
                                Mesh::Property_map<Mesh::Halfedge_index, Point_2> corner_uv, Cut_mesh& cuts);
/// Unwraps a mesh of one connected component (main.cpp): cut into a disk with `how` unless it is
/// "none" (cut_into_disk(), into `cut`; its time is the phase "cut" of the result), then
/// `method`; writes the uv of every corner of `mesh` to `corner_uv`. Returns the failure of the
/// cut (`cut.cut` says so) or the method's result. `mesh` gets a property map for the time of
/// the call. The tool's compute step calls it, or the function of the same signature for
/// meshes of several components.
Method_result unwrap_connected_mesh(Mesh& mesh, const std::string& how, const Method& method,
                                    const Method_options& options, const Progress& progress,
                                    Mesh::Property_map<Mesh::Halfedge_index, Point_2> corner_uv, Cut_mesh& cut);

} // namespace unwrap

#endif
