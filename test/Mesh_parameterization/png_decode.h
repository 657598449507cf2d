// Decodes a PNG file with libpng, so that the tests check the package's PNG writer against an
// independent reader.
#ifndef MP_TEST_PNG_DECODE_H
#define MP_TEST_PNG_DECODE_H

#include <png.h>

#include <array>
#include <string>
#include <vector>

namespace mp_test {

struct Png_image
{
  int width = 0, height = 0;
  std::vector<unsigned char> rgb; // row-major, top row first
  std::array<unsigned char, 3> pixel(int x, int y) const
  {
    const std::size_t i = 3 * (std::size_t(y) * std::size_t(width) + std::size_t(x));
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

// The image as 8-bit RGB, or width = height = 0 if libpng cannot read it.
inline Png_image decode_png(const std::string& filename)
{
  Png_image result;
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if(!png_image_begin_read_from_file(&image, filename.c_str())) return result;
  image.format = PNG_FORMAT_RGB;
  std::vector<unsigned char> buffer(PNG_IMAGE_SIZE(image));
  if(!png_image_finish_read(&image, nullptr, buffer.data(), 0, nullptr)) {
    png_image_free(&image);
    return result;
  }
  result.width = int(image.width);
  result.height = int(image.height);
  result.rgb = std::move(buffer);
  return result;
}

} // namespace mp_test

#endif
