#include "rapScaledPNG.h"

#include <png.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace rap
{
namespace
{
struct PNGOutput
{
  std::vector<std::uint8_t> Bytes;
  std::string Error;
};

void Append(png_structp png, png_bytep data, png_size_t length)
{
  auto* out = static_cast<PNGOutput*>(png_get_io_ptr(png));
  out->Bytes.insert(out->Bytes.end(), data, data + length);
}

void Flush(png_structp) {}

// libpng reports errors through longjmp; the text is kept for the caller.
void OnError(png_structp png, png_const_charp message)
{
  auto* out = static_cast<PNGOutput*>(png_get_error_ptr(png));
  out->Error = message ? message : "libpng failed";
  png_longjmp(png, 1);
}

void OnWarning(png_structp, png_const_charp) {}

std::uint32_t BigEndian32(const std::uint8_t* p)
{
  return (static_cast<std::uint32_t>(p[0]) << 24) | (static_cast<std::uint32_t>(p[1]) << 16) |
    (static_cast<std::uint32_t>(p[2]) << 8) | static_cast<std::uint32_t>(p[3]);
}
}

std::vector<std::uint8_t> EncodeScaledPNG(const PictureView& picture, int x, int y, int width,
  int height, double pixelsPerMetre, std::string& error)
{
  error.clear();
  if (!picture.Pixels || picture.Width <= 0 || picture.Height <= 0 ||
    (picture.Components != 3 && picture.Components != 4))
  {
    error = "the picture is empty or not 8-bit RGB or RGBA";
    return {};
  }
  if (width <= 0 || height <= 0 || !(pixelsPerMetre >= 0.0) || !std::isfinite(pixelsPerMetre))
  {
    error = "the region is empty or the pixels per metre are not a finite number >= 0";
    return {};
  }
  const int c = picture.Components;
  // Rows top first, white past the picture; everything is built before
  // setjmp, so libpng's longjmp skips no constructor or destructor.
  std::vector<std::uint8_t> rows(static_cast<size_t>(width) * height * c, 255);
  for (int r = 0; r < height; ++r)
  {
    const int top = y + r; // picture row from the top
    if (top < 0 || top >= picture.Height)
    {
      continue;
    }
    const std::uint8_t* src = picture.Pixels +
      static_cast<size_t>(picture.Height - 1 - top) * picture.Width * c;
    const int from = std::max(0, x), to = std::min(picture.Width, x + width);
    if (from < to)
    {
      std::copy(src + static_cast<size_t>(from) * c, src + static_cast<size_t>(to) * c,
        rows.begin() + (static_cast<size_t>(r) * width + (from - x)) * c);
    }
  }
  std::vector<png_bytep> pointers(height);
  for (int r = 0; r < height; ++r)
  {
    pointers[r] = rows.data() + static_cast<size_t>(r) * width * c;
  }
  PNGOutput out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &out, OnError, OnWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info)
  {
    png_destroy_write_struct(&png, nullptr);
    error = "libpng could not start (out of memory)";
    return {};
  }
  if (setjmp(png_jmpbuf(png)))
  {
    png_destroy_write_struct(&png, &info);
    error = "cannot encode the picture as PNG: " + out.Error;
    return {};
  }
  png_set_write_fn(png, &out, Append, Flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
    c == 4 ? PNG_COLOR_TYPE_RGB_ALPHA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
    PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (pixelsPerMetre > 0.0)
  {
    const auto ppm = static_cast<png_uint_32>(std::max(1.0, std::round(pixelsPerMetre)));
    png_set_pHYs(png, info, ppm, ppm, PNG_RESOLUTION_METER);
  }
  png_set_rows(png, info, pointers.data());
  png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  png_destroy_write_struct(&png, &info);
  return std::move(out.Bytes);
}

std::vector<std::uint8_t> EncodeScaledPNG(
  const PictureView& picture, double pixelsPerMetre, std::string& error)
{
  return EncodeScaledPNG(picture, 0, 0, picture.Width, picture.Height, pixelsPerMetre, error);
}

std::vector<PaperTile> PaperTiles(int width, int height, int tileWidth, int tileHeight)
{
  std::vector<PaperTile> tiles;
  if (width <= 0 || height <= 0 || tileWidth <= 0 || tileHeight <= 0)
  {
    return tiles;
  }
  const int rows = (height + tileHeight - 1) / tileHeight;
  const int columns = (width + tileWidth - 1) / tileWidth;
  for (int r = 0; r < rows; ++r)
  {
    for (int k = 0; k < columns; ++k)
    {
      tiles.push_back({ r, k, k * tileWidth, r * tileHeight, tileWidth, tileHeight });
    }
  }
  return tiles;
}

std::string TileFileName(const std::string& path, const PaperTile& tile)
{
  const size_t slash = path.find_last_of('/');
  size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    dot = path.size();
  }
  return path.substr(0, dot) + "_r" + std::to_string(tile.Row + 1) + "_c" +
    std::to_string(tile.Column + 1) + path.substr(dot);
}

bool ParsePaperSize(const std::string& text, double millimetres[2])
{
  std::string t;
  for (char ch : text)
  {
    t += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  }
  if (t == "letter" || t == "legal")
  {
    millimetres[0] = 215.9;
    millimetres[1] = t == "letter" ? 279.4 : 355.6;
    return true;
  }
  if (t.size() == 2 && t[0] == 'a' && t[1] >= '0' && t[1] <= '6')
  {
    // ISO 216: A0 has 1 m^2 and sides in the ratio sqrt(2); each next size halves it.
    static const double sides[8] = { 1189, 841, 594, 420, 297, 210, 148, 105 };
    const int n = t[1] - '0';
    millimetres[0] = sides[n + 1];
    millimetres[1] = sides[n];
    return true;
  }
  const size_t x = t.find('x');
  if (x == std::string::npos)
  {
    return false;
  }
  const std::string w = t.substr(0, x), h = t.substr(x + 1);
  char* end = nullptr;
  millimetres[0] = std::strtod(w.c_str(), &end);
  if (w.empty() || *end != '\0')
  {
    return false;
  }
  millimetres[1] = std::strtod(h.c_str(), &end);
  if (h.empty() || *end != '\0')
  {
    return false;
  }
  return millimetres[0] > 0.0 && millimetres[1] > 0.0 && std::isfinite(millimetres[0]) &&
    std::isfinite(millimetres[1]);
}

double ReadPixelsPerMetre(const std::vector<std::uint8_t>& png)
{
  // Chunks after the 8-byte signature: length, type, data, CRC.
  size_t at = 8;
  while (at + 12 <= png.size())
  {
    const std::uint32_t length = BigEndian32(&png[at]);
    if (at + 12 + length > png.size())
    {
      break;
    }
    if (std::memcmp(&png[at + 4], "pHYs", 4) == 0 && length == 9)
    {
      const std::uint8_t* data = &png[at + 8];
      return data[8] == 1 ? static_cast<double>(BigEndian32(data)) : 0.0;
    }
    if (std::memcmp(&png[at + 4], "IDAT", 4) == 0)
    {
      break; // pHYs comes before the image data
    }
    at += 12 + length;
  }
  return 0.0;
}

} // namespace rap
