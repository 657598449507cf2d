// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SEGMENTATION_INTERNAL_GROW_CHARTS_H
#define CGAL_MESH_PARAMETERIZATION_SEGMENTATION_INTERNAL_GROW_CHARTS_H

// The two loops every chart strategy is made of, written once over the dual graph of
// `face_data.h`: growing labels from seeds through a priority queue (each chart a connected
// set of faces, since a face joins a chart only through a neighbour), and greedy merging of
// adjacent charts, cheapest first (a union of two adjacent connected charts is connected).
// Both are O(F log F) and deterministic: ties are broken by face and chart index.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <queue>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

constexpr std::size_t no_chart = std::size_t(-1);

// Grows charts over the free faces (label no_chart) from `seeds`, pairs (face, chart): a seed
// is labelled first (unless it is not free), then the free face of least cost among those next
// to a labelled one joins the chart that offered it. `cost(chart, from, to)` is the cost of
// giving the free face `to` to `chart`, reached from its face `from`, computed once when
// offered; infinity (or NaN) refuses it. `joined(to, from, chart)` is called as `to` is
// labelled (`from == to` for a seed). Faces labelled before the call keep their label.
// An offer is queued only if it is cheaper than the best one already queued for its face (the
// dearer one could only be popped after the face is taken), which keeps the queue small; the
// workspace of that test is kept from call to call, so that growing many small charts one after
// the other costs only the faces they reach.
class Chart_growth
{
public:
  explicit Chart_growth(std::size_t faces) : best_(faces, std::numeric_limits<double>::infinity()) {}

  template <typename D, typename Cost, typename Joined>
  void grow(const D& d, const std::vector<std::pair<std::size_t, std::size_t>>& seeds,
            std::vector<std::size_t>& label, Cost cost, Joined joined)
  {
    struct Offer
    {
      double cost;
      std::uint32_t to, from; // the chart is label[from]
    };
    auto later = [](const Offer& a, const Offer& b) { return std::tie(a.cost, a.to) > std::tie(b.cost, b.to); };
    std::priority_queue<Offer, std::vector<Offer>, decltype(later)> offers(later);
    auto offer_neighbours = [&](std::size_t f) {
      const std::size_t chart = label[f];
      for(std::size_t k = d.offset[f]; k < d.offset[f + 1]; ++k) {
        const std::size_t g = d.neighbour[k];
        if(label[g] != no_chart) continue;
        const double c = cost(chart, f, g);
        if(c < best_[g]) {
          if(best_[g] == std::numeric_limits<double>::infinity()) touched_.push_back(g);
          best_[g] = c;
          offers.push(Offer{c, std::uint32_t(g), std::uint32_t(f)});
        }
      }
    };
    std::vector<std::size_t> planted;
    for(const auto& [f, chart] : seeds)
      if(label[f] == no_chart) {
        label[f] = chart;
        joined(f, f, chart);
        planted.push_back(f);
      }
    for(std::size_t f : planted) offer_neighbours(f);
    while(!offers.empty()) {
      const Offer o = offers.top();
      offers.pop();
      if(label[o.to] != no_chart) continue;
      label[o.to] = label[o.from];
      joined(o.to, o.from, label[o.from]);
      offer_neighbours(o.to);
    }
    for(std::size_t g : touched_) best_[g] = std::numeric_limits<double>::infinity();
    touched_.clear();
  }

private:
  std::vector<double> best_;
  std::vector<std::size_t> touched_;
};

// Chart_growth for one call.
template <typename D, typename Cost, typename Joined>
void grow_charts(const D& d, const std::vector<std::pair<std::size_t, std::size_t>>& seeds,
                 std::vector<std::size_t>& label, Cost cost, Joined joined)
{
  Chart_growth(d.size()).grow(d, seeds, label, cost, joined);
}

// Merges adjacent charts greedily, cheapest first, until no allowed merge is left.
// `cost(a, b)` is the price of folding chart b into chart a, from their current statistics
// (infinity or NaN: not allowed); `merge(a, b)` folds b's statistics into a. A candidate whose
// charts changed since its cost was computed is priced again when it comes out of the queue, and
// goes back in: a chart that absorbs many others one by one (the seeds of a smooth region) would
// otherwise push all its neighbours again at every merge, a quadratic number of candidates. For
// the same reason the neighbours of a merged chart are the two lists joined, the shorter into the
// longer, their entries (which may name charts merged since) resolved when read. `label` gets the surviving ids
// (not compact: see compact_labels()).
// `accept(a, b)`, when given, is asked only of the candidate that comes out of the queue with its
// charts unchanged since it was priced: false drops it (it is tried again only if one of the two
// charts gains a neighbour of the other by a merge). An expensive test whose outcome does not
// change the price (iso_charts(): the union's LSCM map) is thus run on the merges about to be made
// only, not on every candidate at every change of its charts.
template <typename D, typename Cost, typename Merge, typename Accept>
void merge_adjacent_charts(const D& d, std::vector<std::size_t>& label, std::size_t charts,
                           Cost cost, Merge merge, Accept accept)
{
  std::vector<std::vector<std::size_t>> adjacent(charts);
  for(std::size_t f = 0; f < d.size(); ++f)
    for(std::size_t k = d.offset[f]; k < d.offset[f + 1]; ++k)
      if(label[f] != label[d.neighbour[k]]) adjacent[label[f]].push_back(label[d.neighbour[k]]);
  for(auto& a : adjacent) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  std::vector<std::size_t> parent(charts), version(charts, 0);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  auto find = [&](std::size_t c) {
    while(parent[c] != c) c = parent[c] = parent[parent[c]];
    return c;
  };
  struct Candidate
  {
    double cost;
    std::size_t into, from, version_into, version_from;
  };
  auto later = [](const Candidate& a, const Candidate& b) {
    return std::tie(a.cost, a.into, a.from) > std::tie(b.cost, b.into, b.from);
  };
  std::priority_queue<Candidate, std::vector<Candidate>, decltype(later)> queue(later);
  std::set<std::array<std::size_t, 4>> asked; // (into, from, their versions) given to accept()
  auto consider = [&](std::size_t a, std::size_t b) {
    const double c = cost(a, b);
    if(c < std::numeric_limits<double>::infinity()) queue.push(Candidate{c, a, b, version[a], version[b]});
  };
  for(std::size_t a = 0; a < charts; ++a)
    for(std::size_t b : adjacent[a]) consider(a, b);
  while(!queue.empty()) {
    const Candidate m = queue.top();
    queue.pop();
    if(parent[m.into] != m.into || parent[m.from] != m.from) continue; // one of them is gone
    if(version[m.into] != m.version_into || version[m.from] != m.version_from) {
      consider(m.into, m.from); // priced again, from the charts as they are now
      continue;
    }
    // a pair can be queued twice at the same versions (once as a neighbour gained by a merge,
    // once priced again): it is asked only once
    if(!asked.insert({m.into, m.from, m.version_into, m.version_from}).second || !accept(m.into, m.from)) continue;
    merge(m.into, m.from);
    parent[m.from] = m.into;
    ++version[m.into];
    // the neighbours of `from` are those of `into` now: their pairs are new candidates (those
    // `into` had are in the queue and are priced again when they come out)
    std::vector<std::size_t>& into_list = adjacent[m.into];
    std::vector<std::size_t>& from_list = adjacent[m.from];
    std::vector<std::size_t> gained;
    gained.reserve(from_list.size());
    for(std::size_t c : from_list)
      if((c = find(c)) != m.into) gained.push_back(c);
    std::sort(gained.begin(), gained.end());
    gained.erase(std::unique(gained.begin(), gained.end()), gained.end());
    if(from_list.size() > into_list.size()) std::swap(from_list, into_list);
    into_list.insert(into_list.end(), from_list.begin(), from_list.end());
    from_list.clear();
    from_list.shrink_to_fit();
    for(std::size_t c : gained) {
      consider(m.into, c);
      consider(c, m.into);
    }
  }
  for(auto& l : label) l = find(l);
}

template <typename D, typename Cost, typename Merge>
void merge_adjacent_charts(const D& d, std::vector<std::size_t>& label, std::size_t charts,
                           Cost cost, Merge merge)
{
  merge_adjacent_charts(d, label, charts, cost, merge, [](std::size_t, std::size_t) { return true; });
}

// Renumbers the labels 0..n-1 in the order of their lowest face index; returns n.
inline std::size_t compact_labels(std::vector<std::size_t>& label)
{
  std::vector<std::size_t> renamed;
  std::size_t count = 0;
  for(auto& l : label) {
    if(l >= renamed.size()) renamed.resize(l + 1, no_chart);
    if(renamed[l] == no_chart) renamed[l] = count++;
    l = renamed[l];
  }
  return count;
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
