// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_PACKING_INTERNAL_TETRIS_PACKER_H
#define CGAL_MESH_PARAMETERIZATION_PACKING_INTERNAL_TETRIS_PACKER_H

// The Tetris packer of Lévy, Petitjean, Ray & Maillot 2002 (§4): the charts, tallest first, are
// dropped one by one onto the horizon, the upper envelope of what is packed (one height per
// column of texels), at the column where the area wasted between the horizon and the chart's
// bottom is least.

#include <CGAL/Mesh_parameterization/packing/internal/chart_raster.h>
#include <CGAL/Mesh_parameterization/packing/internal/raster_packer.h>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// Places the charts in `order` (see `raster_pack()` for the arguments). The grown chart must lie
// on or above the horizon in every column it covers, so that it keeps the gutter from every
// texel under the horizon; the horizon then rises to the top of the chart's own texels.
inline bool tetris_pack(const std::vector<std::vector<Oriented_chart>>& charts, const std::vector<std::size_t>& order,
                        std::size_t resolution, std::size_t r, std::vector<Chart_placement>& placements,
                        std::size_t& used_height)
{
  const long n = long(resolution), gutter = long(r);
  std::vector<long> horizon(resolution, 0); // rows below are (or may be) covered, per column
  std::vector<long> bottom, top;
  placements.assign(charts.size(), Chart_placement());
  used_height = 0;
  for(const std::size_t i : order) {
    double best_waste = std::numeric_limits<double>::infinity();
    long best_y = 0;
    Chart_placement best;
    for(std::size_t o = 0; o < charts[i].size(); ++o) {
      const Oriented_chart& c = charts[i][o];
      const long w = long(c.width()), h = long(c.height()), wg = long(c.grown.width);
      if(w > n || h > n) continue;
      // the lowest row of the grown chart per column, the highest of the chart per column
      bottom.assign(std::size_t(wg), std::numeric_limits<long>::max());
      top.assign(std::size_t(w), -1);
      for(std::size_t y = 0; y < c.grown.height; ++y)
        c.grown.for_each_run(y, [&](std::size_t f, std::size_t l) {
          for(std::size_t x = f; x <= l; ++x) bottom[x] = std::min(bottom[x], long(y));
        });
      for(std::size_t y = 0; y < c.texels.height; ++y)
        c.texels.for_each_run(y, [&](std::size_t f, std::size_t l) {
          for(std::size_t x = f; x <= l; ++x) top[x] = long(y);
        });
      for(long x = 0; x + w <= n; ++x) {
        // the grown column k lies over atlas column x - r + k
        const long k0 = std::max(0L, gutter - x), k1 = std::min(wg, n - x + gutter);
        long y = 0;
        for(long k = k0; k < k1; ++k)
          if(bottom[std::size_t(k)] != std::numeric_limits<long>::max())
            y = std::max(y, horizon[std::size_t(x - gutter + k)] - bottom[std::size_t(k)] + gutter);
        if(y + h > n) continue;
        double waste = 0;
        for(long k = k0; k < k1; ++k)
          if(bottom[std::size_t(k)] != std::numeric_limits<long>::max())
            waste += double(y - gutter + bottom[std::size_t(k)] - horizon[std::size_t(x - gutter + k)]);
        if(waste < best_waste || (waste == best_waste && y < best_y)) {
          best_waste = waste;
          best_y = y;
          best = {o, std::size_t(x), std::size_t(y)};
        }
      }
    }
    if(best_waste == std::numeric_limits<double>::infinity()) return false;
    const Oriented_chart& c = charts[i][best.orientation];
    top.assign(c.width(), -1);
    for(std::size_t y = 0; y < c.texels.height; ++y)
      c.texels.for_each_run(y, [&](std::size_t f, std::size_t l) {
        for(std::size_t x = f; x <= l; ++x) top[x] = long(y);
      });
    for(std::size_t k = 0; k < c.width(); ++k)
      if(top[k] >= 0) horizon[best.x + k] = std::max(horizon[best.x + k], best_y + top[k] + 1);
    placements[i] = best;
    used_height = std::max(used_height, best.y + c.height());
  }
  return true;
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
