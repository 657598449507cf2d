// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_IO_INTERNAL_READ_PLY_H
#define CGAL_MESH_PARAMETERIZATION_IO_INTERNAL_READ_PLY_H

// The PLY reader: ascii, binary_little_endian and binary_big_endian; the x, y and z of the
// `vertex` element, of any numeric type; the `vertex_indices` (or `vertex_index`) list of the
// `face` element, of any integer types; every other element and property skipped. The counts of
// the header are checked against the size of the file before anything is allocated.

#include <CGAL/Mesh_parameterization/IO/internal/polygon_soup.h>
#include <CGAL/Mesh_parameterization/IO/internal/scan_text.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace IO {
namespace internal {

enum class Ply_type : unsigned char { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

inline bool ply_type(std::string_view name, Ply_type& t)
{
  static constexpr std::pair<std::string_view, Ply_type> names[] = {
    {"char", Ply_type::int8},      {"int8", Ply_type::int8},       {"uchar", Ply_type::uint8},
    {"uint8", Ply_type::uint8},    {"short", Ply_type::int16},     {"int16", Ply_type::int16},
    {"ushort", Ply_type::uint16},  {"uint16", Ply_type::uint16},   {"int", Ply_type::int32},
    {"int32", Ply_type::int32},    {"uint", Ply_type::uint32},     {"uint32", Ply_type::uint32},
    {"float", Ply_type::float32},  {"float32", Ply_type::float32}, {"double", Ply_type::float64},
    {"float64", Ply_type::float64}};
  for(const auto& [n, type] : names)
    if(n == name) { t = type; return true; }
  return false;
}
inline std::size_t ply_size(Ply_type t)
{
  switch(t) {
    case Ply_type::int8: case Ply_type::uint8: return 1;
    case Ply_type::int16: case Ply_type::uint16: return 2;
    case Ply_type::int32: case Ply_type::uint32: case Ply_type::float32: return 4;
    case Ply_type::float64: return 8;
  }
  return 1;
}
inline bool ply_is_integer(Ply_type t) { return t != Ply_type::float32 && t != Ply_type::float64; }

struct Ply_property
{
  std::string name;
  bool list = false;
  Ply_type count_type = Ply_type::uint8, type = Ply_type::float32;
};

struct Ply_element
{
  std::string name;
  std::uint64_t count = 0;
  std::size_t line = 0;
  std::vector<Ply_property> properties;
  // what the reader takes from it: the properties of x, y and z, or of the vertex index list
  int coordinate[3] = {-1, -1, -1};
  int indices = -1;
};

// A binary number of type T at `p`, its bytes reversed when the file's byte order is not the
// machine's.
template <typename T>
T ply_load(const unsigned char* p, bool swap)
{
  if constexpr(sizeof(T) == 1) {
    T v;
    std::memcpy(&v, p, 1);
    return v;
  } else {
    using Bits = std::conditional_t<sizeof(T) == 2, std::uint16_t, std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>>;
    Bits b;
    std::memcpy(&b, p, sizeof b);
    if(swap) { // shifts that compilers turn into one byte-swap instruction
      Bits r = 0;
      for(std::size_t i = 0; i < sizeof(Bits); ++i) r = Bits((r << 8) | ((b >> (8 * i)) & 0xff));
      b = r;
    }
    T v;
    std::memcpy(&v, &b, sizeof v);
    return v;
  }
}

// A binary value of type `t` at `p` (which has room for it), as a double and, for integer types,
// as an integer.
inline void ply_binary_value(const unsigned char* p, Ply_type t, bool swap, double& real, std::int64_t& integer)
{
  switch(t) {
    case Ply_type::int8: integer = ply_load<std::int8_t>(p, swap); break;
    case Ply_type::uint8: integer = ply_load<std::uint8_t>(p, swap); break;
    case Ply_type::int16: integer = ply_load<std::int16_t>(p, swap); break;
    case Ply_type::uint16: integer = ply_load<std::uint16_t>(p, swap); break;
    case Ply_type::int32: integer = ply_load<std::int32_t>(p, swap); break;
    case Ply_type::uint32: integer = ply_load<std::uint32_t>(p, swap); break;
    case Ply_type::float32: real = ply_load<float>(p, swap); return;
    case Ply_type::float64: real = ply_load<double>(p, swap); return;
  }
  real = double(integer);
}

inline Read_result read_ply(const std::string& filename, std::string_view text, Polygon_soup& soup)
{
  Text_scanner in(text, '\0');
  auto bad = [&](const std::string& why) {
    return soup_error(Status::Unreadable_input, filename, "line " + std::to_string(in.line()), why);
  };
  if(in.token() != "ply" || !in.at_line_end()) return bad("not a PLY file (its first line is not 'ply')");
  in.next_line();
  enum class Format { none, ascii, little_endian, big_endian } format = Format::none;
  std::vector<Ply_element> elements;
  for(;; in.next_line()) {
    if(in.at_end()) return bad("the header has no end_header line");
    const std::string_view key = in.token();
    if(key.empty() || key == "comment" || key == "obj_info") continue;
    if(key == "end_header") break;
    if(key == "format") {
      const std::string_view f = in.token();
      if(format != Format::none) return bad("a second format line");
      format = f == "ascii" ? Format::ascii : f == "binary_little_endian" ? Format::little_endian
             : f == "binary_big_endian" ? Format::big_endian : Format::none;
      if(format == Format::none)
        return bad("unknown format " + quote_token(f) + " (ascii, binary_little_endian or binary_big_endian expected)");
      in.token(); // the version
    } else if(key == "element") {
      Ply_element e;
      e.name = std::string(in.token());
      e.line = in.line();
      if(e.name.empty() || !in.unsigned_integer(e.count)) return bad("an element line needs a name and a count");
      elements.push_back(std::move(e));
    } else if(key == "property") {
      if(elements.empty()) return bad("a property line before any element line");
      Ply_property p;
      std::string_view type = in.token();
      if(type == "list") {
        p.list = true;
        const std::string_view count_type = in.token();
        if(!ply_type(count_type, p.count_type)) return bad("unknown type " + quote_token(count_type));
        if(!ply_is_integer(p.count_type)) return bad("the count of a list must have an integer type");
        type = in.token();
      }
      if(!ply_type(type, p.type)) return bad("unknown type " + quote_token(type));
      p.name = std::string(in.token());
      if(p.name.empty()) return bad("a property line needs a name");
      elements.back().properties.push_back(std::move(p));
    } else
      return bad("unexpected header line starting with " + quote_token(key));
    if(!in.at_line_end()) return bad("unexpected " + quote_token(in.peek_token()) + " at the end of the header line");
  }
  if(format == Format::none) return bad("the header has no format line");
  in.next_line();

  // what is read from which element; the counts against the size of the rest of the file, an
  // item taking at least one byte per property in binary, two (a digit and a space) in ascii
  const std::uint64_t room = in.remaining() + 1;
  std::uint64_t needed = 0;
  bool fits = true;
  for(Ply_element& e : elements) {
    const bool is_vertex = e.name == "vertex" || e.name == "vertices", is_face = e.name == "face" || e.name == "faces";
    std::uint64_t item_bytes = 0;
    for(std::size_t k = 0; k < e.properties.size(); ++k) {
      const Ply_property& p = e.properties[k];
      item_bytes += format == Format::ascii ? 2 : ply_size(p.list ? p.count_type : p.type);
      if(is_vertex && !p.list)
        for(int c = 0; c < 3; ++c)
          if(p.name == std::string_view("xyz" + c, 1)) e.coordinate[c] = int(k);
      if(is_face && p.list && (p.name == "vertex_indices" || p.name == "vertex_index")) {
        if(!ply_is_integer(p.type))
          return soup_error(Status::Unreadable_input, filename, "line " + std::to_string(e.line),
                            "the vertex indices of the faces must have an integer type");
        e.indices = int(k);
      }
    }
    if(is_vertex && e.count > 0 && (e.coordinate[0] < 0 || e.coordinate[1] < 0 || e.coordinate[2] < 0))
      return soup_error(Status::Unreadable_input, filename, "line " + std::to_string(e.line),
                        "the vertex element has no x, y and z properties");
    if(is_face && e.count > 0 && e.indices < 0)
      return soup_error(Status::Unreadable_input, filename, "line " + std::to_string(e.line),
                        "the face element has no vertex_indices list");
    // only counts that the rest of the file can hold are reserved; larger ones cannot be read, and
    // the parse stops where the file ends
    if(item_bytes > 0 && (e.count > room / item_bytes || (needed += e.count * item_bytes) > room)) fits = false;
    if(!fits) continue;
    if(is_vertex) soup.points.reserve(soup.points.size() + std::size_t(e.count));
    if(is_face) {
      soup.face_start.reserve(soup.face_start.size() + std::size_t(e.count));
      soup.face_where.reserve(soup.face_where.size() + std::size_t(e.count));
    }
  }

  if(format == Format::ascii) {
    for(const Ply_element& e : elements) {
      if(e.properties.empty()) continue;
      for(std::uint64_t i = 0; i < e.count; ++i) {
        double x[3] = {0, 0, 0};
        for(std::size_t k = 0; k < e.properties.size(); ++k) {
          const Ply_property& p = e.properties[k];
          in.skip_space();
          if(in.at_end())
            return bad("the file ends in " + quote_token(e.name) + " element " + std::to_string(i) + " of " +
                       std::to_string(e.count));
          if(p.list) {
            std::uint64_t n = 0;
            if(!in.unsigned_integer(n)) return bad("the length of a list is not a count: " + quote_token(in.peek_token()));
            const bool indices = int(k) == e.indices;
            for(std::uint64_t j = 0; j < n; ++j) {
              in.skip_space();
              std::int64_t index = 0;
              const char*& c = in.cursor();
              if(in.at_end()) return bad("the file ends in a list");
              if(!indices) { in.token(); continue; }
              if(!parse_signed(c, in.end(), index) || !in.ends_token() || index < 0)
                return bad(quote_token(in.peek_token()) + " is not a vertex index");
              soup.corners.push_back(std::size_t(index));
            }
            if(indices) soup.end_face(in.line());
          } else {
            int c = 0;
            while(c < 3 && e.coordinate[c] != int(k)) ++c;
            if(c == 3) { in.token(); continue; } // a property that is not read
            std::string_view token;
            const Number r = in.real(x[c], token);
            if(r == Number::malformed) return bad(quote_token(token) + " is not a number");
            if(r == Number::non_finite)
              return soup_error(Status::Non_finite_coordinates, filename, "line " + std::to_string(in.line()),
                                "a coordinate is not finite (NaN, infinite, or too large for a double)");
          }
        }
        if(e.coordinate[0] >= 0) soup.points.push_back({x[0], x[1], x[2]});
      }
    }
    return Read_result();
  }

  soup.binary = true;
  const bool swap = (format == Format::big_endian) != (std::endian::native == std::endian::big);
  const unsigned char* const begin = reinterpret_cast<const unsigned char*>(text.data());
  const unsigned char* const end = begin + text.size();
  const unsigned char* p = reinterpret_cast<const unsigned char*>(in.position());
  auto where = [&](const Ply_element& e, std::uint64_t i) {
    return "byte " + std::to_string(p - begin) + " (" + quote_token(e.name) + " element " + std::to_string(i) + ")";
  };
  for(const Ply_element& e : elements) {
    if(e.properties.empty()) continue;
    for(std::uint64_t i = 0; i < e.count; ++i) {
      double x[3] = {0, 0, 0};
      const std::size_t item_offset = std::size_t(p - begin);
      for(std::size_t k = 0; k < e.properties.size(); ++k) {
        const Ply_property& pr = e.properties[k];
        double real = 0;
        std::int64_t integer = 0;
        if(pr.list) {
          if(std::size_t(end - p) < ply_size(pr.count_type))
            return soup_error(Status::Unreadable_input, filename, where(e, i), "the file ends in the element");
          ply_binary_value(p, pr.count_type, swap, real, integer);
          p += ply_size(pr.count_type);
          if(integer < 0)
            return soup_error(Status::Unreadable_input, filename, where(e, i), "a list has a negative length");
          const std::size_t item = ply_size(pr.type);
          if(std::uint64_t(integer) > std::uint64_t(end - p) / item)
            return soup_error(Status::Unreadable_input, filename, where(e, i),
                              "a list of " + std::to_string(integer) + " values runs past the end of the file");
          if(int(k) != e.indices) {
            p += std::size_t(integer) * item;
            continue;
          }
          for(std::int64_t j = 0; j < integer; ++j, p += item) {
            std::int64_t index = 0;
            ply_binary_value(p, pr.type, swap, real, index);
            if(index < 0)
              return soup_error(Status::Unreadable_input, filename, where(e, i),
                                "negative vertex index " + std::to_string(index));
            soup.corners.push_back(std::size_t(index));
          }
          soup.end_face(item_offset);
        } else {
          if(std::size_t(end - p) < ply_size(pr.type))
            return soup_error(Status::Unreadable_input, filename, where(e, i), "the file ends in the element");
          int c = 0;
          while(c < 3 && e.coordinate[c] != int(k)) ++c;
          if(c < 3) {
            ply_binary_value(p, pr.type, swap, x[c], integer);
            if(!(x[c] - x[c] == 0))
              return soup_error(Status::Non_finite_coordinates, filename, where(e, i),
                                "a coordinate is not finite (NaN or infinite)");
          }
          p += ply_size(pr.type);
        }
      }
      if(e.coordinate[0] >= 0) soup.points.push_back({x[0], x[1], x[2]});
    }
  }
  return Read_result();
}

} // namespace internal
} // namespace IO
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
