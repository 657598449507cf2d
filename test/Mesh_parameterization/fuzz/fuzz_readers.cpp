// The mesh readers over malformed files, built with AddressSanitizer and UndefinedBehaviorSanitizer
// (a report ends the process with a non-zero status, which fails the ctest case).
//
//   fuzz_readers DIR [MUTANTS_PER_SEED]
//
// From valid seeds (small meshes written in memory as OFF, OBJ, PLY ascii and binary in both byte
// orders, STL ascii and binary), it generates, with a fixed seed, malformed files: truncations,
// bit flips, inserted and deleted bytes, numbers replaced by huge counts, negative and bad
// indices, NaN and infinities, huge faces, binary counts overwritten, bytes of another format.
// Each one is written to DIR and read with read_mesh() (and read_obj_with_uv() for OBJ), which
// must return a status, never throw, and leave an empty mesh when it fails or a valid one when it
// succeeds. A file that takes more than a second to read is a failure (a hang guard, not a speed
// target: these files have a few kilobytes); an alarm ends a read that hangs outright.
#include "mesh_files.h"

#include <CGAL/Mesh_parameterization/IO/read_mesh.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

namespace MP = CGAL::Mesh_parameterization;
using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

namespace {

struct Seed
{
  std::string extension, bytes;
  std::size_t vertices, faces;
  bool text;
};

std::vector<Seed> make_seeds()
{
  using namespace mp_test;
  std::vector<Seed> seeds;
  for(const Soup& s : {grid_disk(4), tetrahedron(), quad_cube()}) {
    const std::size_t V = s.points.size(), F = s.faces.size();
    seeds.push_back({"off", off_text(s), V, F, true});
    seeds.push_back({"off", off_text(s, "CNOFF"), V, F, true});
    for(int style : {0, 1, 3, 4}) seeds.push_back({"obj", obj_text(s, style), V, F, true});
    seeds.push_back({"ply", ply_ascii(s), V, F, true});
    seeds.push_back({"ply", ply_binary(s, Ply_layout{false, false, 1, 4, false}), V, F, false});
    seeds.push_back({"ply", ply_binary(s, Ply_layout{true, true, 4, 4, true}), V, F, false});
    seeds.push_back({"ply", ply_binary(s, Ply_layout{false, true, 2, 2, true}), V, F, false});
    if(s.faces.front().size() == 3) {
      seeds.push_back({"stl", stl_ascii(s), V, F, true});
      seeds.push_back({"stl", stl_binary(s), V, F, false});
    }
  }
  return seeds;
}

// A deterministic generator: std::mt19937_64's sequence is fixed by the standard (its
// distributions are not, so none is used).
struct Random
{
  std::mt19937_64 engine{29};
  std::size_t below(std::size_t n) { return n == 0 ? 0 : std::size_t(engine() % n); }
  bool one_in(std::size_t n) { return below(n) == 0; }
};

const std::vector<std::string> nasty_numbers = {
  "0", "-1", "-2", "1", "3", "2147483647", "-2147483648", "2147483648", "4294967295", "4294967296",
  "1073741824", "500000000", "18446744073709551615", "18446744073709551616", "99999999999999999999999999",
  "9223372036854775807", "-9223372036854775808", "1e308", "1e999", "-1e999", "1e-400", "nan", "NaN", "inf",
  "-inf", "infinity", "0x10", "+", "-", ".", "1.5", "-0", "+-1", "1e", "", "60000"};

// the spans of the numbers of a text, to replace one of them
std::vector<std::pair<std::size_t, std::size_t>> number_spans(const std::string& t)
{
  std::vector<std::pair<std::size_t, std::size_t>> spans;
  for(std::size_t i = 0; i < t.size();) {
    const char c = t[i];
    if((c >= '0' && c <= '9') || c == '-') {
      std::size_t j = i + 1;
      while(j < t.size() && ((t[j] >= '0' && t[j] <= '9') || t[j] == '.' || t[j] == 'e' || t[j] == '-')) ++j;
      spans.emplace_back(i, j - i);
      i = j;
    } else ++i;
  }
  return spans;
}

std::string mutate(const Seed& seed, const std::vector<Seed>& seeds, Random& rng, int& kind)
{
  std::string t = seed.bytes;
  kind = int(rng.below(9));
  switch(kind) {
    case 0: // truncation
      t.resize(rng.below(t.size()));
      break;
    case 1: { // bit flips
      const std::size_t n = 1 + rng.below(8);
      for(std::size_t i = 0; i < n && !t.empty(); ++i) t[rng.below(t.size())] ^= char(1u << rng.below(8));
      break;
    }
    case 2: { // inserted bytes
      static const std::string alphabet = "0123456789 \n\t\r-+.e/#";
      std::string insert;
      for(std::size_t n = 1 + rng.below(8); n > 0; --n)
        insert += rng.one_in(4) ? char(rng.below(256)) : alphabet[rng.below(alphabet.size())];
      t.insert(rng.below(t.size() + 1), insert);
      break;
    }
    case 3: { // deleted bytes
      const std::size_t at = rng.below(t.size());
      t.erase(at, 1 + rng.below(16));
      break;
    }
    case 4: { // a number replaced (in a binary file, in its header)
      std::string text = t;
      if(!seed.text) text = t.substr(0, std::min(t.size(), t.find("end_header") == std::string::npos ? 80 : t.find("end_header")));
      const auto spans = number_spans(text);
      if(spans.empty()) break;
      const auto [at, length] = spans[rng.below(spans.size())];
      t.replace(at, length, nasty_numbers[rng.below(nasty_numbers.size())]);
      break;
    }
    case 5: { // four bytes overwritten by a huge, negative or non-finite value; in STL, the count
      static const std::uint32_t values[] = {0xffffffffu, 0x7fffffffu, 0x80000000u, 0u, 0x7fc00000u, 0x7f800000u,
                                             0xff800000u, 0x0000ffffu, 0xffff0000u};
      if(t.size() < 4) break;
      std::size_t at = rng.below(t.size() - 3);
      if(seed.extension == "stl" && !seed.text && rng.one_in(3)) at = 80;
      const std::uint32_t v = values[rng.below(std::size(values))];
      for(int b = 0; b < 4; ++b) t[at + std::size_t(b)] = char((v >> (rng.one_in(2) ? 8 * b : 24 - 8 * b)) & 0xff);
      break;
    }
    case 6: { // a huge face appended, with a repeated or a bad vertex
      const std::size_t n = 1000 + rng.below(9000);
      std::string face = seed.extension == "obj" ? "f" : std::to_string(n);
      for(std::size_t i = 0; i < n; ++i)
        face += " " + std::to_string((seed.extension == "obj" ? 1 : 0) + (i % (seed.vertices + rng.below(2))));
      t += face + "\n";
      break;
    }
    case 7: { // a line repeated, or lines swapped
      const std::size_t a = t.find('\n', rng.below(t.size()));
      if(a == std::string::npos) break;
      const std::size_t b = t.find('\n', a + 1);
      const std::string line = t.substr(a + 1, b == std::string::npos ? std::string::npos : b - a);
      for(std::size_t n = 1 + rng.below(3); n > 0; --n) t.insert(a + 1, line);
      break;
    }
    case 8: { // the bytes of another file, or a header with another body
      const Seed& other = seeds[rng.below(seeds.size())];
      if(rng.one_in(2)) t = other.bytes;
      else t = t.substr(0, rng.below(t.size())) + other.bytes.substr(rng.below(other.bytes.size()));
      break;
    }
  }
  return t;
}

int failures = 0;

void fail(const std::string& path, const std::string& why)
{
  ++failures;
  std::cerr << "FAILED " << path << ": " << why << "\n";
}

// Reads one file both ways; returns the status of read_mesh().
MP::Status read_and_check(const std::string& path, bool obj)
{
  MP::Status status = MP::Status::Unreadable_input;
  const auto start = std::chrono::steady_clock::now();
  alarm(20); // the default action of SIGALRM ends the process: a hang fails the test
  try {
    Mesh m;
    const MP::Outcome r = MP::IO::read_mesh(path, m);
    status = r.status();
    if(r && !mp_test::is_valid_but_for_isolated_vertices(m)) fail(path, "read_mesh() made an invalid mesh");
    if(!r && !m.is_empty()) fail(path, "read_mesh() failed but left a mesh");
    if(!r && r.message().empty()) fail(path, "a failure without a message");
    if(obj) {
      Mesh u;
      auto uv = u.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
      const MP::Outcome ru = MP::IO::read_obj_with_uv(path, u, uv);
      if(ru && !mp_test::is_valid_but_for_isolated_vertices(u)) fail(path, "read_obj_with_uv() made an invalid mesh");
      if(!ru && !u.is_empty()) fail(path, "read_obj_with_uv() failed but left a mesh");
    }
  } catch(const std::exception& e) {
    fail(path, std::string("an exception escaped: ") + e.what());
  } catch(...) {
    fail(path, "an exception escaped");
  }
  alarm(0);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if(seconds > 1) fail(path, "took " + std::to_string(seconds) + " s");
  return status;
}

} // namespace

int main(int argc, char** argv)
{
  if(argc < 2) {
    std::cerr << "usage: fuzz_readers DIR [MUTANTS_PER_SEED]\n";
    return 1;
  }
  const std::filesystem::path dir = argv[1];
  const std::size_t per_seed = argc > 2 ? std::stoul(argv[2]) : 100;
  std::filesystem::create_directories(dir);
  const std::vector<Seed> seeds = make_seeds();

  // the seeds read, with their counts
  for(std::size_t i = 0; i < seeds.size(); ++i) {
    const std::string path = (dir / ("seed" + std::to_string(i) + "." + seeds[i].extension)).string();
    mp_test::write_file(path, seeds[i].bytes);
    Mesh m;
    const MP::Outcome r = MP::IO::read_mesh(path, m);
    if(!r || m.number_of_vertices() != seeds[i].vertices || m.number_of_faces() != seeds[i].faces)
      fail(path, "a valid seed does not read: " + r.message());
    if(seeds[i].extension == "obj" && seeds[i].bytes.find("/") != std::string::npos &&
       seeds[i].bytes.find("//") == std::string::npos) {
      Mesh u;
      auto uv = u.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
      if(!MP::IO::read_obj_with_uv(path, u, uv)) fail(path, "a valid seed does not read with its uv");
    }
  }

  Random rng;
  std::map<std::string, std::size_t> by_status;
  std::size_t files = 0;
  for(std::size_t i = 0; i < seeds.size(); ++i)
    for(std::size_t k = 0; k < per_seed; ++k) {
      int kind = 0;
      const std::string bytes = mutate(seeds[i], seeds, rng, kind);
      const std::string path =
        (dir / ("mutant" + std::to_string(i) + "_" + std::to_string(k) + "_kind" + std::to_string(kind) + "." +
                seeds[i].extension)).string();
      mp_test::write_file(path, bytes);
      const int before = failures;
      ++by_status[std::string(MP::to_string(read_and_check(path, seeds[i].extension == "obj")))];
      ++files;
      if(failures == before) std::filesystem::remove(path); // a failing file is kept to reproduce
    }
  std::cout << files << " malformed files from " << seeds.size() << " seeds:";
  for(const auto& [status, n] : by_status) std::cout << " " << status << " " << n;
  std::cout << "\n" << (failures == 0 ? "no failure" : std::to_string(failures) + " FAILURES") << "\n";
  return failures == 0 ? 0 : 1;
}
