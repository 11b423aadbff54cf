/**
 * @file    rapScaledPNG.h
 * @brief   PNG pictures that carry their print scale, and paper-size tiles.
 *
 * vtkPNGWriter (VTK 9.1) writes no physical-size chunk, so a painter's
 * printer would not know how large a ground picture is meant to be. This
 * encoder writes the PNG's pHYs chunk in pixels per metre (the unit PNG
 * itself defines), so that print dialogs and image viewers show the picture
 * at its real size. PaperTiles() cuts a picture into sheets of one paper
 * size for large prints; every sheet is the full paper size (the last row
 * and column are padded with white) so that each prints at 100 % scale.
 *
 * Pictures are 8-bit RGB or RGBA in VTK's row order (row 0 at the bottom);
 * the PNG has its top row first as usual. Used by vtkRAPStreetArt and
 * rap-illusion --street-art.
 */
#ifndef rapScaledPNG_h
#define rapScaledPNG_h

#include "vtkRAPRenderingModule.h" // for export macro

#include <cstdint>
#include <string>
#include <vector>

namespace rap
{

/** A picture in memory: rows bottom first, Components 3 (RGB) or 4 (RGBA). */
struct PictureView
{
  const std::uint8_t* Pixels = nullptr;
  int Width = 0;
  int Height = 0;
  int Components = 3;
};

/** A sheet of a tiled print, in the picture's pixels counted from its top-left corner. */
struct PaperTile
{
  int Row = 0;    ///< 0: the top row of sheets (the far edge of a ground picture)
  int Column = 0; ///< 0: the left column
  int X = 0, Y = 0;
  int Width = 0, Height = 0; ///< the full sheet, part of it may lie past the picture
};

/**
 * PNG bytes of the region [x, x + width) x [y, y + height) of picture
 * (counted from its top-left corner; pixels past the picture are white), with
 * pixelsPerMetre (> 0, rounded to whole pixels) in its pHYs chunk; 0 writes
 * no pHYs. Empty, with the reason in error, when libpng fails.
 */
VTKRAPRENDERING_EXPORT std::vector<std::uint8_t> EncodeScaledPNG(const PictureView& picture,
  int x, int y, int width, int height, double pixelsPerMetre, std::string& error);

/** The whole picture, as above. */
VTKRAPRENDERING_EXPORT std::vector<std::uint8_t> EncodeScaledPNG(
  const PictureView& picture, double pixelsPerMetre, std::string& error);

/**
 * The sheets that cover a width x height picture, row by row from the top:
 * each tileWidth x tileHeight pixels (both >= 1).
 */
VTKRAPRENDERING_EXPORT std::vector<PaperTile> PaperTiles(
  int width, int height, int tileWidth, int tileHeight);

/**
 * A sheet's file name: path with "_r<row>_c<column>" (from 1) before its
 * extension, e.g. ground.png -> ground_r1_c2.png.
 */
VTKRAPRENDERING_EXPORT std::string TileFileName(const std::string& path, const PaperTile& tile);

/**
 * A paper size in millimetres from "a0" ... "a6" (portrait), "letter",
 * "legal", or "WxH" in millimetres (landscape A4 is "297x210"); false when
 * the text is none of those or a side is not positive.
 */
VTKRAPRENDERING_EXPORT bool ParsePaperSize(const std::string& text, double millimetres[2]);

/**
 * The pixels per metre in a PNG's pHYs chunk (0 when it has none or its unit
 * is not the metre); reads the chunk from the bytes, for tests and checks.
 */
VTKRAPRENDERING_EXPORT double ReadPixelsPerMetre(const std::vector<std::uint8_t>& png);

} // namespace rap

#endif
