#include "rapPatterns.h"

#include <algorithm>
#include <cmath>

namespace rap
{

namespace
{
double Linear(double c)
{
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

/**
 * Is (x, y), in tile coordinates centred on the element and rotated so that
 * x runs along d, inside the element shape of half-extent r along d?
 */
bool Inside(PatternType type, double x, double y, double r)
{
  switch (type)
  {
    case PatternType::Circle:
      return x * x + y * y <= r * r;
    case PatternType::Diamond:
      return std::abs(x) + std::abs(y) <= r;
    case PatternType::Quad:
    case PatternType::NestedQuad:
    default:
      return std::abs(x) <= r && std::abs(y) <= r;
  }
}

/**
 * Band of one element: -1 outside; otherwise offset (0 trailing crescent,
 * 1 body, 2 leading crescent) relative to the band that follows the surround.
 */
int ElementPart(PatternType type, double x, double y, double r, double wTrail, double wLead)
{
  if (!Inside(type, x, y, r))
  {
    return -1;
  }
  if (!Inside(type, x - wTrail, y, r))
  {
    return 0;
  }
  if (!Inside(type, x + wLead, y, r))
  {
    return 2;
  }
  return 1;
}
}

double RelativeLuminance(const Colour& c)
{
  return 0.2126 * Linear(c[0]) + 0.7152 * Linear(c[1]) + 0.0722 * Linear(c[2]);
}

double BandPhase(int band)
{
  return band >= BandLight ? 0.75 : 0.25 * band;
}

int PatternBand(const PatternStyle& style, double angle, double s, double t)
{
  double total = 0.0;
  for (double w : style.BandWidths)
  {
    total += std::max(w, 0.0);
  }
  if (!(total > 0.0))
  {
    total = 1.0;
  }
  const double wBlack = std::max(style.BandWidths[0], 0.0) / total;
  const double wDark = std::max(style.BandWidths[1], 0.0) / total;
  const double wWhite = std::max(style.BandWidths[2], 0.0) / total;
  const double cosA = std::cos(angle);
  const double sinA = std::sin(angle);

  // Centre the tile and rotate into the motion frame (x along d).
  const double ds = s - std::floor(s) - 0.5;
  const double dt = t - std::floor(t) - 0.5;
  const double x = cosA * ds + sinA * dt;
  const double y = -sinA * ds + cosA * dt;

  // Half-extent along d through the centre: black + dark + white.
  double r = 0.5 * (wBlack + wDark + wWhite);
  double trail = wBlack, lead = wWhite;
  if (style.Type == PatternType::NestedQuad)
  {
    // Fixed proportions that leave room for a second element in the dark
    // body: half-extent 0.34 (fits the cell at every angle), crescents 30 %
    // of it, split between black and white as the band widths say.
    const double sum = std::max(wBlack + wWhite, 1e-9);
    r = 0.34;
    trail = 0.6 * r * wBlack / sum;
    lead = 0.6 * r * wWhite / sum;
  }
  const int outer = ElementPart(style.Type, x, y, r, trail, lead);
  if (outer < 0)
  {
    return style.UseLightBackground ? BandLight : BandBackground;
  }
  if (outer == 1 && style.Type == PatternType::NestedQuad)
  {
    // Inner element, NestingScale of the outer's size, same proportions. Its
    // bands continue the cycle from the dark surround: trailing white, light
    // body, leading black.
    const double k = std::min(std::max(style.NestingScale, 0.05), 0.95);
    const double innerR = std::min(k * r, r - std::max(trail, lead) - 0.02);
    const int inner =
      ElementPart(style.Type, x, y, innerR, innerR * lead / r, innerR * trail / r);
    if (inner >= 0)
    {
      return (BandWhite + inner) % 4;
    }
  }
  return BandBlack + outer;
}

void RasterizePattern(
  const PatternStyle& style, double angle, int size, std::vector<std::uint8_t>& rgba)
{
  constexpr int kSuper = 4;
  rgba.assign(static_cast<size_t>(size) * size * 4, 0);
  for (int row = 0; row < size; ++row)
  {
    for (int col = 0; col < size; ++col)
    {
      double acc[3] = { 0.0, 0.0, 0.0 };
      int counts[5] = { 0, 0, 0, 0, 0 };
      for (int sy = 0; sy < kSuper; ++sy)
      {
        for (int sx = 0; sx < kSuper; ++sx)
        {
          const double s = (col + (sx + 0.5) / kSuper) / size;
          const double t = (row + (sy + 0.5) / kSuper) / size;
          const int band = PatternBand(style, angle, s, t);
          const Colour& c = band == BandBackground ? style.Background : style.Colours[band];
          for (int i = 0; i < 3; ++i)
          {
            acc[i] += c[i];
          }
          ++counts[band];
        }
      }
      const int majority = static_cast<int>(std::max_element(counts, counts + 5) - counts);
      std::uint8_t* px = &rgba[(static_cast<size_t>(row) * size + col) * 4];
      for (int i = 0; i < 3; ++i)
      {
        px[i] = static_cast<std::uint8_t>(
          std::lround(std::min(std::max(acc[i] / (kSuper * kSuper), 0.0), 1.0) * 255.0));
      }
      px[3] = majority == BandBackground
        ? 255
        : static_cast<std::uint8_t>(std::lround(BandPhase(majority) * 255.0));
    }
  }
}

} // namespace rap
