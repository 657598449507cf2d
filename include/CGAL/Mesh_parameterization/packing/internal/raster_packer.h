// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_PACKING_INTERNAL_RASTER_PACKER_H
#define CGAL_MESH_PARAMETERIZATION_PACKING_INTERNAL_RASTER_PACKER_H

// The raster packer: each chart, grown by its gutter, goes to the lowest free position of an
// occupancy bitmap of the atlas over its orientations (xatlas's brute force), found by a scan in
// row order that jumps over occupied spans instead of trying every texel.

#include <CGAL/Mesh_parameterization/packing/internal/chart_raster.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// Where a chart goes: which of its orientations, and the texel of the atlas at which the lower
// left texel of its raster lies.
struct Chart_placement
{
  std::size_t orientation = 0;
  std::size_t x = 0, y = 0;
};

// The texels the placed charts cover, in an atlas padded by the gutter radius r on every side:
// a chart grown by r may reach into the padding, which stays free, so that the gutter is kept
// between charts but not towards the edges of the atlas. A grown chart at padded (x, y) is the
// chart at atlas texel (x, y).
class Atlas_occupancy
{
public:
  Atlas_occupancy(std::size_t resolution, std::size_t r)
    : r_(r), bitmap_(resolution + 2 * r, resolution + 2 * r), longest_free_(resolution + 2 * r, resolution + 2 * r)
  {}

  // Whether the grown chart may fit at padded row y: the atlas rows under its filter rows have
  // free runs as long as these.
  bool rows_may_fit(const Oriented_chart& c, std::size_t y) const
  {
    for(const std::size_t k : c.filter_rows) {
      const auto [f, l] = c.runs[c.run_begin[k]];
      if(longest_free_[y + k] < std::size_t(l - f + 1)) return false;
    }
    return true;
  }

  // x if the grown chart fits at padded (x, y); else a larger x before which it cannot fit on
  // this row: past the last occupied texel under the first run of the chart found to meet one
  // (at any x in between, that run would still cover that texel). The row `hint`, which stopped
  // the last try, is tried first, then the rows in the chart's probe order.
  std::size_t next_candidate(const Oriented_chart& c, std::size_t x, std::size_t y, std::size_t& hint) const
  {
    for(std::size_t i = 0; i <= c.grown.height; ++i) {
      const std::size_t k = i == 0 ? hint : c.probe_order[i - 1];
      const std::uint64_t* a = bitmap_.row(y + k);
      for(std::size_t r = c.run_begin[k]; r < c.run_begin[k + 1]; ++r) {
        const auto [f, l] = c.runs[r];
        const std::size_t o = last_set_bit(a, x + f, x + l);
        if(o != no_bit) {
          hint = k;
          return o + 1 - f;
        }
      }
    }
    return x;
  }

  void place(const Oriented_chart& c, std::size_t x, std::size_t y)
  {
    for(std::size_t k = 0; k < c.texels.height; ++k) {
      std::uint64_t* row = bitmap_.row(y + r_ + k);
      c.texels.for_each_run(k, [&](std::size_t f, std::size_t l) { set_bits(row, x + r_ + f, x + r_ + l); });
      std::size_t longest = 0, free_from = 0;
      bitmap_.for_each_run(y + r_ + k, [&](std::size_t f, std::size_t l) {
        longest = std::max(longest, f - free_from);
        free_from = l + 1;
      });
      longest_free_[y + r_ + k] = std::max(longest, bitmap_.width - free_from);
    }
  }

private:
  std::size_t r_;
  Texel_bitmap bitmap_;
  std::vector<std::size_t> longest_free_;
};

// Places the charts in `order`, each at the orientation whose top row is lowest at its lowest
// free position (then the first orientation). `charts[i]` are the orientations of chart i.
// Returns false when a chart fits nowhere; `used_height` is then meaningless.
inline bool raster_pack(const std::vector<std::vector<Oriented_chart>>& charts, const std::vector<std::size_t>& order,
                        std::size_t resolution, std::size_t r, std::vector<Chart_placement>& placements,
                        std::size_t& used_height)
{
  Atlas_occupancy atlas(resolution, r);
  placements.assign(charts.size(), Chart_placement());
  used_height = 0;
  for(const std::size_t i : order) {
    std::size_t best_top = resolution + 1;
    Chart_placement best;
    for(std::size_t o = 0; o < charts[i].size(); ++o) {
      const Oriented_chart& c = charts[i][o];
      const std::size_t w = c.width(), h = c.height();
      if(w > resolution || h > resolution) continue;
      std::size_t hint = 0;
      for(std::size_t y = 0; y + h <= resolution && y + h < best_top; ++y) {
        if(!atlas.rows_may_fit(c, y)) continue;
        std::size_t x = 0;
        while(x + w <= resolution) {
          const std::size_t next = atlas.next_candidate(c, x, y, hint);
          if(next == x) break;
          x = next;
        }
        if(x + w <= resolution) {
          best_top = y + h;
          best = {o, x, y};
          break;
        }
      }
    }
    if(best_top > resolution) return false;
    atlas.place(charts[i][best.orientation], best.x, best.y);
    placements[i] = best;
    used_height = std::max(used_height, best_top);
  }
  return true;
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
