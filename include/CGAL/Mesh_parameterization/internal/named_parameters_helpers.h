// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_INTERNAL_NAMED_PARAMETERS_HELPERS_H
#define CGAL_MESH_PARAMETERIZATION_INTERNAL_NAMED_PARAMETERS_HELPERS_H

#include <CGAL/Mesh_parameterization/parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Dynamic_property_map.h>

#include <array>
#include <string>

#include <type_traits>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// true if the named parameter `Tag` was given in `NP`
template <typename NP, typename Tag>
constexpr bool has_parameter()
{
  using T = typename CGAL::internal_np::Lookup_named_param_def<Tag, NP,
                                                              CGAL::internal_np::Param_not_found>::type;
  return !std::is_same_v<T, CGAL::internal_np::Param_not_found>;
}

// Whether the method named `method` must refuse the named parameter `constraints` of NP, which
// only lscm(), discrete_conformal_map() and minimize_distortion() read: then `message` says so.
template <typename NP>
bool refuses_constraints(const std::string& method, std::string& message)
{
  if constexpr(!has_parameter<NP, CGAL::internal_np::constraints_t>()) return false;
  message = (method.empty() ? std::string("this method") : method) +
            " does not take constraints (lscm(), discrete_conformal_map() and minimize_distortion() do)";
  return true;
}

// np with the named parameter Tag set to value, overriding a value np may already have
template <typename Tag, typename T, typename NP>
CGAL::Named_function_parameters<T, Tag, NP> with_parameter(const NP& np, const T& value)
{
  return CGAL::Named_function_parameters<T, Tag, NP>(value, np);
}

// The named parameters of `np` that `Tags` name, in a chain of their own (np's others dropped):
// a function that passes its caller's parameters on to a heavy template that reads only a few
// of them passes these instead, so that calls with other options share one instantiation of it.
template <typename NP, typename Selected>
auto select_parameters_into(const NP&, const Selected& selected)
{
  return selected;
}

template <typename Tag, typename... Tags, typename NP, typename Selected>
auto select_parameters_into(const NP& np, const Selected& selected)
{
  if constexpr(has_parameter<NP, Tag>()) {
    using T = typename CGAL::internal_np::Lookup_named_param_def<Tag, NP, CGAL::internal_np::Param_not_found>::type;
    return select_parameters_into<Tags...>(
      np, CGAL::Named_function_parameters<T, Tag, Selected>(CGAL::parameters::get_parameter(np, Tag{}), selected));
  } else {
    return select_parameters_into<Tags...>(np, selected);
  }
}

template <typename... Tags, typename NP>
auto select_parameters(const NP& np)
{
  return select_parameters_into<Tags...>(np, CGAL::parameters::default_values());
}

// Dynamic property maps filled with an initial value (CGAL 5.5 has no such overload of get()).
template <typename T, typename G>
auto vertex_map(const G& g, const T& init)
{
  auto m = get(CGAL::dynamic_vertex_property_t<T>(), g);
  for(auto v : vertices(g)) put(m, v, init);
  return m;
}
template <typename T, typename G>
auto halfedge_map(const G& g, const T& init)
{
  auto m = get(CGAL::dynamic_halfedge_property_t<T>(), g);
  for(auto h : halfedges(g)) put(m, h, init);
  return m;
}
template <typename T, typename G>
auto edge_map(const G& g, const T& init)
{
  auto m = get(CGAL::dynamic_edge_property_t<T>(), g);
  for(auto e : edges(g)) put(m, e, init);
  return m;
}
template <typename T, typename G>
auto face_map(const G& g, const T& init)
{
  auto m = get(CGAL::dynamic_face_property_t<T>(), g);
  for(auto f : faces(g)) put(m, f, init);
  return m;
}

template <typename Point>
std::array<double, 3> to_array(const Point& p)
{
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
