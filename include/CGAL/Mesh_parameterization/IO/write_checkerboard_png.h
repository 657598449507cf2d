// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_IO_WRITE_CHECKERBOARD_PNG_H
#define CGAL_MESH_PARAMETERIZATION_IO_WRITE_CHECKERBOARD_PNG_H

/// \file write_checkerboard_png.h
/// A checkerboard texture written as a PNG file, with no image library: the image data is
/// stored in uncompressed deflate blocks.

#include <algorithm>
#include <array>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace IO {
namespace internal {

inline std::uint32_t crc32(const unsigned char* data, std::size_t n, std::uint32_t crc = 0xffffffffu)
{
  for(std::size_t i = 0; i < n; ++i) {
    crc ^= data[i];
    for(int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return crc;
}

inline void put_u32(std::vector<unsigned char>& out, std::uint32_t v)
{
  for(int s = 24; s >= 0; s -= 8) out.push_back(static_cast<unsigned char>(v >> s));
}

inline void write_chunk(std::ofstream& os, const char* type, const std::vector<unsigned char>& data)
{
  std::vector<unsigned char> chunk(type, type + 4);
  chunk.insert(chunk.end(), data.begin(), data.end());
  std::vector<unsigned char> head;
  put_u32(head, std::uint32_t(data.size()));
  std::vector<unsigned char> tail;
  put_u32(tail, crc32(chunk.data(), chunk.size()) ^ 0xffffffffu);
  os.write(reinterpret_cast<const char*>(head.data()), 4);
  os.write(reinterpret_cast<const char*>(chunk.data()), std::streamsize(chunk.size()));
  os.write(reinterpret_cast<const char*>(tail.data()), 4);
}

} // namespace internal

/// \ingroup PkgMeshParameterizationIO
/// Writes a `size` × `size` RGB checkerboard of `squares` × `squares` squares to the PNG file
/// `filename`, the texture that shows the stretch and shear of a uv map at a glance. Returns
/// `false` if the file cannot be written.
inline bool write_checkerboard_png(const std::string& filename, int size = 512, int squares = 16)
{
  std::ofstream os(filename, std::ios::binary);
  if(!os || size <= 0 || squares <= 0) return false;
  const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  os.write(reinterpret_cast<const char*>(signature), 8);
  std::vector<unsigned char> ihdr;
  internal::put_u32(ihdr, std::uint32_t(size));
  internal::put_u32(ihdr, std::uint32_t(size));
  ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0}); // 8 bits, RGB, deflate, no filter, no interlace
  internal::write_chunk(os, "IHDR", ihdr);

  std::vector<unsigned char> raw; // one filter byte (0) per row, then RGB
  raw.reserve(std::size_t(size) * (3 * std::size_t(size) + 1));
  for(int y = 0; y < size; ++y) {
    raw.push_back(0);
    for(int x = 0; x < size; ++x) {
      const bool dark = ((x * squares / size) + (y * squares / size)) % 2 == 1;
      const std::array<unsigned char, 3> c = dark ? std::array<unsigned char, 3>{40, 60, 120}
                                                  : std::array<unsigned char, 3>{235, 235, 235};
      raw.insert(raw.end(), c.begin(), c.end());
    }
  }
  // zlib stream of stored (uncompressed) deflate blocks, then the Adler-32 of the data
  std::vector<unsigned char> z{0x78, 0x01};
  for(std::size_t pos = 0; pos < raw.size() || pos == 0;) {
    const std::size_t len = std::min<std::size_t>(65535, raw.size() - pos);
    const bool last = pos + len == raw.size();
    z.push_back(last ? 1 : 0);
    z.push_back(static_cast<unsigned char>(len & 0xff));
    z.push_back(static_cast<unsigned char>(len >> 8));
    z.push_back(static_cast<unsigned char>(~len & 0xff));
    z.push_back(static_cast<unsigned char>((~len >> 8) & 0xff));
    z.insert(z.end(), raw.begin() + std::ptrdiff_t(pos), raw.begin() + std::ptrdiff_t(pos + len));
    pos += len;
    if(last) break;
  }
  std::uint32_t a = 1, b = 0;
  for(unsigned char c : raw) {
    a = (a + c) % 65521u;
    b = (b + a) % 65521u;
  }
  internal::put_u32(z, (b << 16) | a);
  internal::write_chunk(os, "IDAT", z);
  internal::write_chunk(os, "IEND", {});
  return bool(os);
}

} // namespace IO
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
