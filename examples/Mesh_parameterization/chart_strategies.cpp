// Three chart strategies of the segmentation into charts (course §6.1.1) on a closed mesh:
// d_charts() (Julius et al. 2005) cuts it into nearly developable charts, with a bound on how far
// each face's normal is from its chart's cone of constant slope; feature_charts() (Lévy et al.
// 2002) cuts it along its sharp features; iso_charts() (Zhou et al. 2004) splits it until the LSCM
// map of every chart has an L2 stretch within a bound. Each writes a chart id per face and
// returns the count.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Mesh_parameterization/segmentation/d_charts.h>
#include <CGAL/Mesh_parameterization/segmentation/feature_charts.h>
#include <CGAL/Mesh_parameterization/segmentation/iso_charts.h>

#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

namespace MP = CGAL::Mesh_parameterization;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

// the number of faces of the largest and of the smallest chart
void print_sizes(const Mesh& mesh, const Mesh::Property_map<Mesh::Face_index, std::size_t>& chart, std::size_t n)
{
  std::vector<std::size_t> size(n, 0);
  for(auto f : faces(mesh)) ++size[chart[f]];
  std::cout << " (largest " << *std::max_element(size.begin(), size.end()) << " faces, smallest "
            << *std::min_element(size.begin(), size.end()) << ")\n";
}

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : std::string(MP_DATA_DIR) + "/cow.off";
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(file, mesh) || faces(mesh).empty()) {
    std::cerr << "cannot read " << file << '\n';
    return 1;
  }
  auto chart = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:chart", 0).first;
  std::cout << file << ": " << num_faces(mesh) << " faces\n";

  std::size_t n = MP::d_charts(mesh, chart);
  std::cout << "D-charts, fitting error at most 0.2: " << n << " charts";
  print_sizes(mesh, chart, n);
  n = MP::d_charts(mesh, chart, MP::parameters::maximum_fitting_error(0.05).minimum_chart_size(50));
  std::cout << "D-charts, at most 0.05, at least 50 faces a chart: " << n << " charts";
  print_sizes(mesh, chart, n);
  n = MP::d_charts(mesh, chart, MP::parameters::number_of_charts(12));
  std::cout << "D-charts, 12 asked: " << n << " charts";
  print_sizes(mesh, chart, n);

  n = MP::feature_charts(mesh, chart, MP::parameters::feature_angle(0.6).minimum_chart_size(100));
  std::cout << "feature charts, edges sharper than 0.6 rad, at least 100 faces a chart: " << n << " charts";
  print_sizes(mesh, chart, n);

  for(const double bound : {1.1, 1.3}) {
    n = MP::iso_charts(mesh, chart, MP::parameters::stretch_bound(bound));
    std::cout << "iso-charts, L2 stretch of each chart's LSCM map at most " << bound << ": " << n << " charts";
    print_sizes(mesh, chart, n);
  }
  return n > 0 ? 0 : 1;
}
