#include "rapPlanarField.h"

#include <algorithm>
#include <cmath>

namespace rap
{

namespace
{
/** Bilinear sample of a CV_32FC2 matrix at continuous index (u, v), clamped. */
cv::Vec2f Bilinear(const cv::Mat& values, double u, double v)
{
  const int w = values.cols, h = values.rows;
  u = std::min(std::max(u, 0.0), w - 1.0);
  v = std::min(std::max(v, 0.0), h - 1.0);
  const int i = std::min(static_cast<int>(u), std::max(w - 2, 0));
  const int j = std::min(static_cast<int>(v), std::max(h - 2, 0));
  const int i1 = std::min(i + 1, w - 1), j1 = std::min(j + 1, h - 1);
  const float fu = static_cast<float>(u - i), fv = static_cast<float>(v - j);
  const cv::Vec2f* r0 = values.ptr<cv::Vec2f>(j);
  const cv::Vec2f* r1 = values.ptr<cv::Vec2f>(j1);
  return (r0[i] * (1.0f - fu) + r0[i1] * fu) * (1.0f - fv) +
    (r1[i] * (1.0f - fu) + r1[i1] * fu) * fv;
}

/** A world direction (or line form) to a unit direction in the output's pixel frame. */
cv::Vec2f ToPixelDirection(const PlanarField& field, cv::Vec2f value)
{
  if (!(std::sqrt(value.dot(value)) >= field.Threshold) || value.dot(value) <= 0.0f)
  {
    return cv::Vec2f(0.0f, 0.0f);
  }
  double dx = value[0], dy = value[1];
  if (field.Kind == FieldKind::Line)
  {
    const double angle = 0.5 * std::atan2(dy, dx);
    dx = std::cos(angle);
    dy = std::sin(angle);
  }
  dx /= field.PixelSize[0];
  dy /= field.PixelSize[1];
  const double length = std::hypot(dx, dy);
  return cv::Vec2f(static_cast<float>(dx / length), static_cast<float>(dy / length));
}
}

cv::Vec2f SampleDirection(const PlanarField& field, double x, double y)
{
  return ToPixelDirection(
    field, Bilinear(field.Values, (x - 0.5) * field.Scale[0], (y - 0.5) * field.Scale[1]));
}

cv::Mat SampleDirections(
  const PlanarField& field, int width, int height, const ParallelFor& parallelFor)
{
  cv::Mat directions(height, width, CV_32FC2);
  if (field.Scale[0] == 1.0 && field.Scale[1] == 1.0 && field.Values.size() == directions.size())
  {
    // The output's pixels are the input's points: no interpolation.
    parallelFor(height, [&](int begin, int end) {
      for (int y = begin; y < end; ++y)
      {
        const cv::Vec2f* in = field.Values.ptr<cv::Vec2f>(y);
        cv::Vec2f* row = directions.ptr<cv::Vec2f>(y);
        for (int x = 0; x < width; ++x)
        {
          row[x] = ToPixelDirection(field, in[x]);
        }
      }
    });
    return directions;
  }
  parallelFor(height, [&](int begin, int end) {
    for (int y = begin; y < end; ++y)
    {
      cv::Vec2f* row = directions.ptr<cv::Vec2f>(y);
      for (int x = 0; x < width; ++x)
      {
        row[x] = SampleDirection(field, x + 0.5, y + 0.5);
      }
    }
  });
  return directions;
}

std::vector<cv::Vec2f> BrickDirections(const PlanarField& field, const BrickLayout& layout)
{
  std::vector<cv::Vec2f> directions(layout.GetNumberOfBricks());
  for (int b = 0; b < layout.GetNumberOfBricks(); ++b)
  {
    const cv::Point2d c = layout.Centre(b);
    directions[b] = SampleDirection(field, std::min(std::max(c.x, 0.5), layout.GetWidth() - 0.5),
      std::min(std::max(c.y, 0.5), layout.GetHeight() - 0.5));
  }
  return directions;
}

} // namespace rap
