// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_PACKING_INTERNAL_CHART_RASTER_H
#define CGAL_MESH_PARAMETERIZATION_PACKING_INTERNAL_CHART_RASTER_H

// Bitmaps of texels, 64 to a word, the conservative rasterization of a chart into one, and a chart
// turned, scaled and rasterized with its gutter: what both packers place, so that two charts
// whose texels do not come within the gutter of each other cannot come closer than the gutter.

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

using Packing_point = std::array<double, 2>;

// Sets the bits x0..x1 (inclusive) of a row.
inline void set_bits(std::uint64_t* row, std::size_t x0, std::size_t x1)
{
  const std::size_t w0 = x0 >> 6, w1 = x1 >> 6;
  const std::uint64_t first = ~std::uint64_t(0) << (x0 & 63);
  const std::uint64_t last = ~std::uint64_t(0) >> (63 - (x1 & 63));
  if(w0 == w1) {
    row[w0] |= first & last;
    return;
  }
  row[w0] |= first;
  for(std::size_t w = w0 + 1; w < w1; ++w) row[w] = ~std::uint64_t(0);
  row[w1] |= last;
}

// The highest set bit among a..b (inclusive) of a row, or `no_bit`.
constexpr std::size_t no_bit = std::size_t(-1);
inline std::size_t last_set_bit(const std::uint64_t* row, std::size_t a, std::size_t b)
{
  const std::size_t wa = a >> 6, wb = b >> 6;
  for(std::size_t w = wb + 1; w-- > wa;) {
    std::uint64_t word = row[w];
    if(w == wb) word &= ~std::uint64_t(0) >> (63 - (b & 63));
    if(w == wa) word &= ~std::uint64_t(0) << (a & 63);
    if(word) return w * 64 + 63 - std::size_t(std::countl_zero(word));
  }
  return no_bit;
}

// A width x height bitmap, row by row, with `words_per_row` words a row (at least enough).
struct Texel_bitmap
{
  std::size_t width = 0, height = 0, words_per_row = 0;
  std::vector<std::uint64_t> bits;

  Texel_bitmap() = default;
  Texel_bitmap(std::size_t w, std::size_t h) : width(w), height(h), words_per_row((w + 63) / 64), bits(words_per_row * h, 0)
  {}
  std::uint64_t* row(std::size_t y) { return bits.data() + y * words_per_row; }
  const std::uint64_t* row(std::size_t y) const { return bits.data() + y * words_per_row; }
  bool test(std::size_t x, std::size_t y) const { return (row(y)[x >> 6] >> (x & 63)) & 1u; }

  // calls f(first, last) for each run of set bits of row y, left to right (the bits beyond the
  // width are never set)
  template <typename F>
  void for_each_run(std::size_t y, F&& f) const
  {
    const std::uint64_t* r = row(y);
    const std::size_t words = (width + 63) / 64;
    std::size_t x = 0;
    while(x < width) {
      std::size_t w = x >> 6;
      std::uint64_t word = r[w] & (~std::uint64_t(0) << (x & 63));
      while(!word) {
        if(++w >= words) return;
        word = r[w];
      }
      const std::size_t first = w * 64 + std::size_t(std::countr_zero(word));
      std::uint64_t clear = ~r[w] & (~std::uint64_t(0) << (first & 63));
      while(!clear && ++w < words) clear = ~r[w];
      const std::size_t end = clear ? std::min(width, w * 64 + std::size_t(std::countr_zero(clear))) : width;
      f(first, end - 1);
      x = end;
    }
  }
};

// The texels that the triangles `points` (three by three, in the chart's local frame where every
// coordinate is at least `safety`) touch, each grown by `safety` texels: texel (i, j) is set when
// a triangle meets the square [i - safety, i + 1 + safety] x [j - safety, j + 1 + safety]. The
// safety is far above the rounding of the coordinates, so that a point placed with the chart
// stays inside its texels whatever the rounding of its translation.
inline Texel_bitmap rasterize_triangles(const std::vector<Packing_point>& points, double safety)
{
  double max_x = 0, max_y = 0;
  for(const auto& p : points) max_x = std::max(max_x, p[0]), max_y = std::max(max_y, p[1]);
  const std::size_t width = std::size_t(std::floor(max_x + safety)) + 1;
  const std::size_t height = std::size_t(std::floor(max_y + safety)) + 1;
  Texel_bitmap bitmap(width, height);
  auto clamp_x = [&](double x) {
    return x <= 0 ? std::size_t(0) : std::min(width - 1, std::size_t(x));
  };
  std::array<double, 9> xs;
  for(std::size_t t = 0; t + 2 < points.size(); t += 3) {
    const Packing_point* p = &points[t];
    const double y_low = std::min({p[0][1], p[1][1], p[2][1]}) - safety;
    const double y_high = std::max({p[0][1], p[1][1], p[2][1]}) + safety;
    const std::size_t j0 = std::size_t(std::max(0.0, std::floor(y_low)));
    const std::size_t j1 = std::min(height - 1, std::size_t(std::max(0.0, std::floor(y_high))));
    if(j1 <= j0 + 1) {
      // a small triangle, the common case: the columns of its box in its one or two rows, a
      // superset of the texels it meets, at most one more at either end
      const std::size_t i0 = clamp_x(std::floor(std::min({p[0][0], p[1][0], p[2][0]}) - safety));
      const std::size_t i1 = clamp_x(std::floor(std::max({p[0][0], p[1][0], p[2][0]}) + safety));
      for(std::size_t j = j0; j <= j1; ++j) set_bits(bitmap.row(j), i0, i1);
      continue;
    }
    for(std::size_t j = j0; j <= j1; ++j) {
      // the x-range of the triangle within the slab [j - safety, j + 1 + safety]
      const double s0 = double(j) - safety, s1 = double(j) + 1 + safety;
      std::size_t n = 0;
      for(int k = 0; k < 3; ++k) {
        const Packing_point& a = p[k];
        const Packing_point& b = p[(k + 1) % 3];
        if(a[1] >= s0 && a[1] <= s1) xs[n++] = a[0];
        for(const double s : {s0, s1})
          if((a[1] - s) * (b[1] - s) < 0) xs[n++] = a[0] + (s - a[1]) * (b[0] - a[0]) / (b[1] - a[1]);
      }
      if(n == 0) continue;
      const double lo = *std::min_element(xs.begin(), xs.begin() + n);
      const double hi = *std::max_element(xs.begin(), xs.begin() + n);
      set_bits(bitmap.row(j), clamp_x(std::floor(lo - safety)), clamp_x(std::floor(hi + safety)));
    }
  }
  return bitmap;
}

// The bitmap grown by r texels in every direction (the square of side 2r + 1 around each set
// texel), in a frame shifted by r: texel (x, y) of `b` is texel (x + r, y + r) of the result.
inline Texel_bitmap dilate(const Texel_bitmap& b, std::size_t r)
{
  if(r == 0) return b;
  Texel_bitmap wide(b.width + 2 * r, b.height);
  for(std::size_t y = 0; y < b.height; ++y)
    b.for_each_run(y, [&](std::size_t first, std::size_t last) { set_bits(wide.row(y), first, last + 2 * r); });
  Texel_bitmap out(b.width + 2 * r, b.height + 2 * r);
  for(std::size_t y = 0; y < b.height; ++y) {
    const std::uint64_t* from = wide.row(y);
    for(std::size_t k = 0; k <= 2 * r; ++k) {
      std::uint64_t* to = out.row(y + k);
      for(std::size_t w = 0; w < out.words_per_row; ++w) to[w] |= from[w];
    }
  }
  return out;
}

// The bitmap turned by k quarter turns counterclockwise (k in 0..3) within its own box: texel
// (x, y) goes to (h - 1 - y, x) for one turn, (w - 1 - x, h - 1 - y) for two, (y, w - 1 - x)
// for three, w x h being the size of `b`.
inline Texel_bitmap quarter_turned(const Texel_bitmap& b, int k)
{
  if(k == 0) return b;
  const std::size_t w = b.width, h = b.height;
  Texel_bitmap out(k == 2 ? w : h, k == 2 ? h : w);
  for(std::size_t y = 0; y < h; ++y)
    b.for_each_run(y, [&](std::size_t f, std::size_t l) {
      if(k == 2) {
        set_bits(out.row(h - 1 - y), w - 1 - l, w - 1 - f);
        return;
      }
      for(std::size_t x = f; x <= l; ++x) {
        const std::size_t i = k == 1 ? h - 1 - y : y, j = k == 1 ? x : w - 1 - x;
        out.row(j)[i >> 6] |= std::uint64_t(1) << (i & 63);
      }
    });
  return out;
}

// A chart turned by the rotation (c, s), scaled by `scale` and rasterized, then turned by a number
// of quarter turns within its box of texels: the local frame of the unturned chart puts the lower
// left corner of its bounding box at (margin, margin), and a quarter turn maps the box of its
// texels onto itself turned, so that the raster of a turned chart is the turned raster, exactly
// (one rasterization serves the four orientations). `texels` are the texels the chart touches
// and `grown` those within the gutter radius r of them (frame shifted by r, see `dilate()`),
// whose rows are described for the raster packer by their runs.
struct Oriented_chart
{
  double cos = 1, sin = 0;     // the rotation of the unturned chart
  double min_x = 0, min_y = 0; // lower left corner of the unturned chart, rotated and scaled
  int quarter_turns = 0;
  double box_width = 0, box_height = 0; // the size in texels of the unturned chart's raster
  Texel_bitmap texels, grown;
  // the runs of set texels of row y of `grown` are runs[run_begin[y]] to runs[run_begin[y + 1] - 1],
  // each its first and last texel
  std::vector<std::uint32_t> run_begin;
  std::vector<std::array<std::uint32_t, 2>> runs;
  // a few rows of `grown` that are one run, widest first: a row of the atlas whose longest free
  // run is shorter than such a row's cannot be under it
  std::vector<std::uint32_t> filter_rows;
  // the rows of `grown` in the order in which to test them: coarse to fine (every 32nd row, then
  // the rows between...), so that a chart in the way is met after a few rows
  std::vector<std::uint32_t> probe_order;

  std::size_t width() const { return texels.width; }
  std::size_t height() const { return texels.height; }
  // the point p of the chart in the local frame; the same arithmetic for the rasterization and
  // the final uv, so that the final uv lie in the texels of the raster
  Packing_point local(const Packing_point& p, double scale, double margin) const
  {
    const double x = (scale * (cos * p[0] - sin * p[1]) - min_x) + margin;
    const double y = (scale * (sin * p[0] + cos * p[1]) - min_y) + margin;
    switch(quarter_turns) {
      case 1: return {box_height - y, x};
      case 2: return {box_width - x, box_height - y};
      case 3: return {y, box_width - x};
      default: return {x, y};
    }
  }
  // whether the whole rotation, (cos, sin) then the quarter turns, is not the identity
  bool is_rotated() const
  {
    double c = cos, s = sin;
    for(int k = 0; k < quarter_turns; ++k) c = std::exchange(s, c) * -1; // (c, s) -> (-s, c)
    return c != 1 || s != 0;
  }
};

// The rows of `o.grown` described for the raster packer (see `Oriented_chart`).
inline void describe_rows(Oriented_chart& o)
{
  const std::size_t h = o.grown.height;
  o.run_begin.assign(h + 1, 0);
  o.runs.clear();
  std::vector<std::pair<std::uint32_t, std::uint32_t>> solid_rows; // (length, row)
  for(std::size_t y = 0; y < h; ++y) {
    o.run_begin[y] = std::uint32_t(o.runs.size());
    o.grown.for_each_run(y, [&](std::size_t f, std::size_t l) { o.runs.push_back({std::uint32_t(f), std::uint32_t(l)}); });
    if(o.runs.size() == o.run_begin[y] + 1) {
      const auto [f, l] = o.runs.back();
      solid_rows.emplace_back(l - f + 1, std::uint32_t(y));
    }
  }
  o.run_begin[h] = std::uint32_t(o.runs.size());
  std::sort(solid_rows.begin(), solid_rows.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for(std::size_t i = 0; i < solid_rows.size() && i < 8; ++i) o.filter_rows.push_back(solid_rows[i].second);
  o.probe_order.reserve(h);
  for(std::size_t y = 0; y < h; y += 32) o.probe_order.push_back(std::uint32_t(y));
  for(std::size_t step = 32; step > 1; step /= 2)
    for(std::size_t y = step / 2; y < h; y += step) o.probe_order.push_back(std::uint32_t(y));
}

// The chart `points` turned by (c, s), scaled and rasterized once, at each of the quarter turns
// `turns` (each in 0..3), with its gutter of radius r.
inline std::vector<Oriented_chart> orient_chart(const std::vector<Packing_point>& points, double c, double s,
                                                const std::vector<int>& turns, double scale, double margin,
                                                double safety, std::size_t r)
{
  Oriented_chart base;
  base.cos = c;
  base.sin = s;
  base.min_x = base.min_y = std::numeric_limits<double>::infinity();
  for(const auto& p : points) {
    base.min_x = std::min(base.min_x, scale * (c * p[0] - s * p[1]));
    base.min_y = std::min(base.min_y, scale * (s * p[0] + c * p[1]));
  }
  std::vector<Packing_point> local(points.size());
  for(std::size_t i = 0; i < points.size(); ++i) local[i] = base.local(points[i], scale, margin);
  const Texel_bitmap texels = rasterize_triangles(local, safety);
  base.box_width = double(texels.width);
  base.box_height = double(texels.height);
  std::vector<Oriented_chart> out;
  out.reserve(turns.size());
  for(const int k : turns) {
    Oriented_chart o;
    o.cos = base.cos, o.sin = base.sin, o.min_x = base.min_x, o.min_y = base.min_y;
    o.box_width = base.box_width, o.box_height = base.box_height;
    o.quarter_turns = k;
    o.texels = quarter_turned(texels, k);
    o.grown = dilate(o.texels, r);
    describe_rows(o);
    out.push_back(std::move(o));
  }
  return out;
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
