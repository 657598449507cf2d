// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_IO_WRITE_PNG_H
#define CGAL_MESH_PARAMETERIZATION_IO_WRITE_PNG_H

/// \file write_png.h
/// A minimal PNG writer with no image library: 8-bit RGB, the image data compressed with zlib
/// when the package was configured with it (`CGAL_MESH_PARAMETERIZATION_HAS_ZLIB`), else stored
/// in uncompressed deflate blocks, which every PNG reader opens too: the package needs no
/// dependency to write its pictures.

#ifdef CGAL_MESH_PARAMETERIZATION_HAS_ZLIB
#include <zlib.h>
#endif

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace IO {
namespace internal {

// The CRC-32 of the PNG specification (reflected polynomial 0xedb88320), bit by bit: the images
// are small enough that a lookup table would not be worth its code.
inline std::uint32_t crc32(const unsigned char* data, std::size_t n,
                           std::uint32_t crc = 0xffffffffu)
{
  for(std::size_t i = 0; i < n; ++i) {
    crc ^= data[i];
    for(int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return crc;
}

// big-endian, as every integer of a PNG file
inline void put_u32(std::vector<unsigned char>& out, std::uint32_t v)
{
  for(int s = 24; s >= 0; s -= 8) out.push_back(static_cast<unsigned char>(v >> s));
}

// length, type, data, CRC of type and data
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

// A zlib stream holding `raw` in stored (uncompressed) deflate blocks of at most 65535 bytes,
// followed by the Adler-32 checksum of `raw`.
inline std::vector<unsigned char> zlib_stored(const std::vector<unsigned char>& raw)
{
  std::vector<unsigned char> z{0x78, 0x01}; // deflate, 32K window, no preset dictionary
  z.reserve(raw.size() + 5 * (raw.size() / 65535 + 1) + 6);
  std::size_t pos = 0;
  do { // at least one block, so that an empty input still gives a valid stream
    const std::size_t len = std::min<std::size_t>(65535, raw.size() - pos);
    const bool last = pos + len == raw.size();
    z.push_back(last ? 1 : 0); // BFINAL, BTYPE = 00 (stored)
    z.push_back(static_cast<unsigned char>(len & 0xff));
    z.push_back(static_cast<unsigned char>(len >> 8));
    z.push_back(static_cast<unsigned char>(~len & 0xff));
    z.push_back(static_cast<unsigned char>((~len >> 8) & 0xff));
    z.insert(z.end(), raw.begin() + std::ptrdiff_t(pos), raw.begin() + std::ptrdiff_t(pos + len));
    pos += len;
  } while(pos < raw.size());
  std::uint32_t a = 1, b = 0;
  for(unsigned char c : raw) {
    a = (a + c) % 65521u;
    b = (b + a) % 65521u;
  }
  put_u32(z, (b << 16) | a);
  return z;
}

// The image data compressed with zlib when the package was configured with it (the files are
// many times smaller: benchmark/Mesh_parameterization/results.md), else in stored blocks.
inline std::vector<unsigned char> zlib_stream(const std::vector<unsigned char>& raw)
{
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_ZLIB
  uLongf size = compressBound(uLong(raw.size()));
  std::vector<unsigned char> z(size);
  if(compress2(z.data(), &size, raw.data(), uLong(raw.size()), 6) == Z_OK) {
    z.resize(size);
    return z;
  }
#endif
  return zlib_stored(raw);
}

} // namespace internal

/// \ingroup PkgMeshParameterizationIO
/// Writes the `width` × `height` image `rgb` to the PNG file `filename`. `rgb` holds 8-bit red,
/// green, blue triples, row by row, the top row first: pixel `(x, y)` starts at
/// `rgb[3 * (y * width + x)]`. Returns `false` if the sizes are not positive, if `rgb` does not
/// hold `3 * width * height` values, or if the file cannot be written (checked once it is closed).
inline bool write_png(const std::string& filename, int width, int height,
                      const std::vector<unsigned char>& rgb)
{
  if(width <= 0 || height <= 0 || rgb.size() != 3 * std::size_t(width) * std::size_t(height))
    return false;
  std::ofstream os(filename, std::ios::binary);
  if(!os) return false;
  const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  os.write(reinterpret_cast<const char*>(signature), 8);
  std::vector<unsigned char> ihdr;
  internal::put_u32(ihdr, std::uint32_t(width));
  internal::put_u32(ihdr, std::uint32_t(height));
  ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0}); // 8 bits, RGB, deflate, no filter, no interlace
  internal::write_chunk(os, "IHDR", ihdr);

  const std::size_t row = 3 * std::size_t(width);
  std::vector<unsigned char> raw; // each row: filter type 0 (none), then its RGB bytes
  raw.reserve(std::size_t(height) * (row + 1));
  for(int y = 0; y < height; ++y) {
    raw.push_back(0);
    const auto first = rgb.begin() + std::ptrdiff_t(std::size_t(y) * row);
    raw.insert(raw.end(), first, first + std::ptrdiff_t(row));
  }
  internal::write_chunk(os, "IDAT", internal::zlib_stream(raw));
  internal::write_chunk(os, "IEND", {});
  // a small image sits in the stream's buffer until the file is closed: a full disk shows there
  os.close();
  return !os.fail();
}

} // namespace IO
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
