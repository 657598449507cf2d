// The lines of an OBJ file as they are written, read without building a mesh: for the OBJ files
// whose faces are not a manifold mesh (those of a repaired file keep the file's vertices, so two
// fans glued at one vertex meet there again).
#ifndef MP_TEST_OBJ_LINES_H
#define MP_TEST_OBJ_LINES_H

#include <array>
#include <cstddef>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace mp_test {

struct Obj_lines
{
  std::vector<std::array<double, 3>> v;  // the v lines, in order
  std::vector<std::array<double, 2>> vt; // the vt lines, in order
  std::vector<std::vector<std::size_t>> f_vertices; // the v number (from 1) of each corner of each f line
};

inline Obj_lines read_obj_lines(const std::string& path)
{
  Obj_lines obj;
  std::ifstream in(path);
  for(std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if(key == "v") {
      std::array<double, 3> p{};
      ls >> p[0] >> p[1] >> p[2];
      obj.v.push_back(p);
    } else if(key == "vt") {
      std::array<double, 2> q{-1, -1};
      ls >> q[0] >> q[1];
      obj.vt.push_back(q);
    } else if(key == "f") {
      obj.f_vertices.emplace_back();
      for(std::string corner; ls >> corner;) obj.f_vertices.back().push_back(std::stoul(corner.substr(0, corner.find('/'))));
    }
  }
  return obj;
}

} // namespace mp_test

#endif
