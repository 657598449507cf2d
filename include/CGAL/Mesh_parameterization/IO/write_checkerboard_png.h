// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_IO_WRITE_CHECKERBOARD_PNG_H
#define CGAL_MESH_PARAMETERIZATION_IO_WRITE_CHECKERBOARD_PNG_H

/// \file write_checkerboard_png.h
/// A checkerboard texture written as a PNG file, with no image library (see write_png.h).

#include <CGAL/Mesh_parameterization/IO/write_png.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace IO {
namespace internal {

// The colour of the checkerboard texture at texture coordinates (s, t), with `squares` squares
// per unit: the one definition that the texture file and the renderer of textured views both
// sample, so that they agree texel for texel. The square (i, j) covers [i / squares, (i + 1) /
// squares) in s and [j / squares, (j + 1) / squares) in t; the pattern repeats with period 1 in
// s and t, as a texture in wrap mode. t = 0 is the bottom row of the image (the OBJ convention
// for `vt`), and the top-left square of the image is light. Non-finite coordinates get the
// light colour rather than an undefined conversion to an integer.
inline std::array<unsigned char, 3> checkerboard_color(double s, double t, int squares)
{
  constexpr std::array<unsigned char, 3> light{235, 235, 235}, dark{40, 60, 120};
  if(squares <= 0 || !std::isfinite(s) || !std::isfinite(t)) return light;
  const double n = squares;
  // square index in [0, squares), computed in double so that a huge coordinate cannot overflow
  auto index = [n](double x) {
    const double k = std::floor(x * n);
    const double i = k - n * std::floor(k / n);
    return i < 0 || i >= n ? 0 : int(i); // rounding of a huge k may leave [0, n)
  };
  const int i = index(s), j = index(t);
  // counted from the top row, square (i, squares - 1 - j) is dark when its index sum is odd
  return (i + squares - 1 - j) % 2 == 1 ? dark : light;
}

} // namespace internal

/// \ingroup PkgMeshParameterizationIO
/// Writes a `size` × `size` RGB checkerboard of `squares` × `squares` squares to the PNG file
/// `filename`, the texture that shows the stretch and shear of a uv map at a glance. Texel
/// `(x, y)` has the colour of the texture coordinates of its centre, `((x + 1/2) / size,
/// 1 - (y + 1/2) / size)`, so that the file covers exactly one period of the texture that
/// `write_textured_views_png()` draws. Returns `false` if `size` or `squares` is not positive
/// or if the file cannot be written.
inline bool write_checkerboard_png(const std::string& filename, int size = 512, int squares = 16)
{
  if(size <= 0 || squares <= 0) return false;
  std::vector<unsigned char> rgb;
  rgb.reserve(3 * std::size_t(size) * std::size_t(size));
  for(int y = 0; y < size; ++y)
    for(int x = 0; x < size; ++x) {
      const double s = (x + 0.5) / size, t = (size - y - 0.5) / size;
      const auto c = internal::checkerboard_color(s, t, squares);
      rgb.insert(rgb.end(), c.begin(), c.end());
    }
  return write_png(filename, size, size, rgb);
}

} // namespace IO
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
