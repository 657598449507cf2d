// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A small JSON value for the report of the unwrap tool: objects keep the order in which keys
// are added, numbers are written with the shortest text that reads back the same double, and a
// non-finite number is written as null (JSON has no infinity) so that the file always parses.

#ifndef CGAL_MESH_PARAMETERIZATION_TOOLS_JSON_H
#define CGAL_MESH_PARAMETERIZATION_TOOLS_JSON_H

#include <charconv>
#include <cmath>
#include <cstdio>
#include <memory>
#include <ostream>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace unwrap {

class Json
{
public:
  using Object = std::vector<std::pair<std::string, Json>>;
  using Array = std::vector<Json>;

  Json() : value_(nullptr) {}
  Json(std::nullptr_t) : value_(nullptr) {}
  Json(bool b) : value_(b) {}
  Json(double d) : value_(d) {}
  Json(int i) : value_(double(i)) {}
  Json(long i) : value_(double(i)) {}
  Json(unsigned long i) : value_(double(i)) {}
  Json(unsigned long long i) : value_(double(i)) {}
  Json(long long i) : value_(double(i)) {}
  Json(const char* s) : value_(std::string(s)) {}
  Json(std::string s) : value_(std::move(s)) {}
  Json(std::string_view s) : value_(std::string(s)) {}
  Json(Array a) : value_(std::move(a)) {}
  Json(Object o) : value_(std::move(o)) {}

  static Json object() { return Json(Object{}); }
  static Json array() { return Json(Array{}); }

  /// adds a key to an object (keys are not checked for repeats: the writer does not repeat them)
  Json& add(std::string key, Json value)
  {
    std::get<Object>(value_).emplace_back(std::move(key), std::move(value));
    return *this;
  }
  /// appends to an array
  Json& push(Json value)
  {
    std::get<Array>(value_).push_back(std::move(value));
    return *this;
  }

  /// writes with two-space indentation; arrays of numbers stay on one line
  void write(std::ostream& os, int indent = 0) const
  {
    if(std::holds_alternative<std::nullptr_t>(value_)) os << "null";
    else if(const bool* b = std::get_if<bool>(&value_)) os << (*b ? "true" : "false");
    else if(const double* d = std::get_if<double>(&value_)) write_number(os, *d);
    else if(const std::string* s = std::get_if<std::string>(&value_)) write_string(os, *s);
    else if(const Array* a = std::get_if<Array>(&value_)) {
      os << '[';
      for(std::size_t i = 0; i < a->size(); ++i) {
        if(i) os << ", ";
        (*a)[i].write(os, indent);
      }
      os << ']';
    } else {
      const Object& o = std::get<Object>(value_);
      if(o.empty()) {
        os << "{}";
        return;
      }
      os << "{\n";
      for(std::size_t i = 0; i < o.size(); ++i) {
        os << std::string(indent + 2, ' ');
        write_string(os, o[i].first);
        os << ": ";
        o[i].second.write(os, indent + 2);
        os << (i + 1 < o.size() ? ",\n" : "\n");
      }
      os << std::string(indent, ' ') << '}';
    }
  }

private:
  static void write_number(std::ostream& os, double d)
  {
    if(!std::isfinite(d)) {
      os << "null";
      return;
    }
    char buffer[32];
    const auto r = std::to_chars(buffer, buffer + sizeof buffer, d);
    os.write(buffer, r.ptr - buffer);
  }
  static void write_string(std::ostream& os, const std::string& s)
  {
    os << '"';
    for(unsigned char c : s) {
      if(c == '"') os << "\\\"";
      else if(c == '\\') os << "\\\\";
      else if(c == '\n') os << "\\n";
      else if(c == '\t') os << "\\t";
      else if(c < 0x20) {
        char u[8];
        std::snprintf(u, sizeof u, "\\u%04x", unsigned(c));
        os << u;
      } else os << c;
    }
    os << '"';
  }

  std::variant<std::nullptr_t, bool, double, std::string, Array, Object> value_;
};

} // namespace unwrap

#endif
