#include "rapStreetArt.h"

#include "rapMath.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rap
{
namespace
{
// How far in from each edge the fitted model's painting stays (share of the side).
constexpr double kFitMargin = 0.04;

struct Painted
{
  std::array<double, 4> Bounds = { std::numeric_limits<double>::max(),
    -std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
    -std::numeric_limits<double>::max() };
  double AlongMin = std::numeric_limits<double>::max();
  double AlongMax = -std::numeric_limits<double>::max();
  bool AllBelowEye = true;
};

// The placed points' painting: their bounds, and their extent along the heading.
Painted Paint(const StreetScene& scene, const ModelPlacement& placement,
  const std::vector<Eigen::Vector3d>& points)
{
  Painted painted;
  const Eigen::Vector3d heading = scene.Heading();
  for (const Eigen::Vector3d& m : points)
  {
    Eigen::Vector2d g;
    if (!scene.Paint(placement.Apply(m), g))
    {
      painted.AllBelowEye = false;
      continue;
    }
    auto& b = painted.Bounds;
    b[0] = std::min(b[0], g.x());
    b[1] = std::max(b[1], g.x());
    b[2] = std::min(b[2], g.y());
    b[3] = std::max(b[3], g.y());
    const double along = g.x() * heading.x() + g.y() * heading.y();
    painted.AlongMin = std::min(painted.AlongMin, along);
    painted.AlongMax = std::max(painted.AlongMax, along);
  }
  return painted;
}

// Moves the placement along the line of sight until its painting is centred
// on the rectangle's centre along that line (the painting moves with the
// model: every painted point by a fixed positive multiple of the move).
void CentreAlongSight(const StreetScene& scene, ModelPlacement& placement,
  const std::vector<Eigen::Vector3d>& points)
{
  const Eigen::Vector3d heading = scene.Heading();
  const double reach = 100.0 * (scene.EyeDistance + scene.GroundWidth + scene.GroundLength);
  double lo = -reach, hi = reach;
  for (int iteration = 0; iteration < 60; ++iteration)
  {
    const double t = 0.5 * (lo + hi);
    placement.Position.x() = t * heading.x();
    placement.Position.y() = t * heading.y();
    const Painted painted = Paint(scene, placement, points);
    const double centre = 0.5 * (painted.AlongMin + painted.AlongMax);
    (painted.AllBelowEye && centre > 0.0 ? hi : lo) = t;
  }
  placement.Position.x() = 0.5 * (lo + hi) * heading.x();
  placement.Position.y() = 0.5 * (lo + hi) * heading.y();
}

// Places the model at scale (metres per model unit); true when all of it is
// painted inside the rectangle shrunk by margin.
bool PlaceAt(const StreetScene& scene, const std::vector<Eigen::Vector3d>& points, double scale,
  double lowest, double base, double margin, ModelPlacement& placement)
{
  placement.Scale = scale;
  placement.Position.z() = base - scale * lowest;
  CentreAlongSight(scene, placement, points);
  const Painted painted = Paint(scene, placement, points);
  const double w = 0.5 * scene.GroundWidth * (1.0 - 2.0 * margin);
  const double l = 0.5 * scene.GroundLength * (1.0 - 2.0 * margin);
  const auto& b = painted.Bounds;
  return painted.AllBelowEye && b[0] >= -w && b[1] <= w && b[2] >= -l && b[3] <= l;
}

// The share of the placed points painted inside the rectangle.
double PaintedShare(const StreetScene& scene, const ModelPlacement& placement,
  const std::vector<Eigen::Vector3d>& points)
{
  size_t inside = 0;
  for (const Eigen::Vector3d& m : points)
  {
    Eigen::Vector2d g;
    inside += scene.Paint(placement.Apply(m), g) && std::abs(g.x()) <= 0.5 * scene.GroundWidth &&
        std::abs(g.y()) <= 0.5 * scene.GroundLength
      ? 1
      : 0;
  }
  return static_cast<double>(inside) / points.size();
}

std::string Metres(double value)
{
  char text[32];
  std::snprintf(text, sizeof text, "%g m", value);
  return text;
}
}

Eigen::Vector3d StreetScene::Heading() const
{
  const double a = this->EyeAzimuth * rap::Pi / 180.0;
  return Eigen::Vector3d(std::sin(a), std::cos(a), 0.0);
}

Eigen::Vector3d StreetScene::Eye() const
{
  return -this->EyeDistance * this->Heading() + Eigen::Vector3d(0.0, 0.0, this->EyeHeight);
}

std::array<Eigen::Vector3d, 4> StreetScene::Corners() const
{
  const double w = 0.5 * this->GroundWidth, l = 0.5 * this->GroundLength;
  return { Eigen::Vector3d(-w, -l, 0.0), Eigen::Vector3d(w, -l, 0.0), Eigen::Vector3d(w, l, 0.0),
    Eigen::Vector3d(-w, l, 0.0) };
}

bool StreetScene::Paint(const Eigen::Vector3d& p, Eigen::Vector2d& ground) const
{
  const Eigen::Vector3d e = this->Eye();
  const double drop = e.z() - p.z();
  if (!(drop > 1e-9 * std::max(1.0, e.z())))
  {
    return false;
  }
  const Eigen::Vector3d g = e + (p - e) * (e.z() / drop);
  ground = Eigen::Vector2d(g.x(), g.y());
  return true;
}

std::array<double, 16> ModelPlacement::Matrix() const
{
  const Eigen::Matrix3d a = this->Scale * this->Rotation;
  const Eigen::Vector3d t = this->Position - a * this->ModelCentre;
  return { a(0, 0), a(0, 1), a(0, 2), t.x(), a(1, 0), a(1, 1), a(1, 2), t.y(), a(2, 0), a(2, 1),
    a(2, 2), t.z(), 0.0, 0.0, 0.0, 1.0 };
}

Eigen::Matrix3d ModelRotation(const StreetScene& scene, double tiltDegrees)
{
  const Eigen::Vector3d heading = scene.Heading(), up(0.0, 0.0, 1.0);
  const Eigen::Vector3d right = heading.cross(up);
  const double t = tiltDegrees * rap::Pi / 180.0;
  Eigen::Matrix3d r;
  r.col(0) = right;
  r.col(1) = std::cos(t) * up + std::sin(t) * heading;
  r.col(2) = -std::cos(t) * heading + std::sin(t) * up;
  return r;
}

bool PlaceModel(const StreetScene& scene, const std::vector<Eigen::Vector3d>& points,
  double size, double base, double tiltDegrees, ModelPlacement& placement, double& paintedShare,
  std::string& error)
{
  paintedShare = 0.0;
  if (points.empty())
  {
    error = "the model has no points";
    return false;
  }
  Eigen::Vector3d lo = points[0], hi = points[0];
  for (const Eigen::Vector3d& p : points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double side = (hi - lo).maxCoeff();
  if (!(side > 0.0))
  {
    error = "the model has no extent";
    return false;
  }
  if (!(base < scene.EyeHeight))
  {
    error = "the model's base, " + Metres(base) + " above the ground, is not below the eye (" +
      Metres(scene.EyeHeight) + "): the eye cannot see it painted on the ground";
    return false;
  }
  placement.Rotation = ModelRotation(scene, tiltDegrees);
  placement.ModelCentre = 0.5 * (lo + hi);
  // The fit works on at most 4000 of the points, evenly spread.
  std::vector<Eigen::Vector3d> sample;
  const size_t stride = std::max<size_t>(1, points.size() / 4000);
  for (size_t i = 0; i < points.size(); i += stride)
  {
    sample.push_back(points[i]);
  }
  double lowest = std::numeric_limits<double>::max(), highest = -lowest;
  for (const Eigen::Vector3d& m : points)
  {
    const double z = (placement.Rotation * (m - placement.ModelCentre)).z();
    lowest = std::min(lowest, z);
    highest = std::max(highest, z);
  }
  double scale = size / side;
  if (size <= 0.0)
  {
    // Painted size grows with the model's: the largest scale that fits.
    double fits = 0.0;
    double tooLarge = 4.0 * std::max({ scene.GroundWidth, scene.GroundLength, scene.EyeDistance }) / side;
    if (highest > lowest)
    {
      tooLarge = std::min(tooLarge, (scene.EyeHeight - base) / (highest - lowest));
    }
    for (int iteration = 0; iteration < 40; ++iteration)
    {
      const double s = 0.5 * (fits + tooLarge);
      (PlaceAt(scene, sample, s, lowest, base, kFitMargin, placement) ? fits : tooLarge) = s;
    }
    if (!(fits > 1e-6 * tooLarge))
    {
      error = "no model size fits: seen from the eye, the model standing " + Metres(base) +
        " above the ground is never painted inside the rectangle";
      return false;
    }
    scale = fits;
  }
  PlaceAt(scene, sample, scale, lowest, base, 0.0, placement);
  if (base + scale * (highest - lowest) >= scene.EyeHeight)
  {
    error = "the model's top, " + Metres(base + scale * (highest - lowest)) +
      " above the ground, is not below the eye (" + Metres(scene.EyeHeight) +
      "): a painting on the ground cannot show it; make the model smaller or lower";
    return false;
  }
  paintedShare = PaintedShare(scene, placement, points);
  return true;
}

std::array<double, 4> PaintedBounds(const StreetScene& scene, const ModelPlacement& placement,
  const std::vector<Eigen::Vector3d>& points)
{
  return Paint(scene, placement, points).Bounds;
}

double FitViewAngle(const Eigen::Vector3d& eye, const Eigen::Vector3d& focal,
  const std::vector<Eigen::Vector3d>& points, double aspect, double margin)
{
  const Eigen::Vector3d f = (focal - eye).normalized();
  Eigen::Vector3d r = f.cross(Eigen::Vector3d(0.0, 0.0, 1.0));
  if (r.norm() < 1e-6)
  {
    r = f.unitOrthogonal();
  }
  r.normalize();
  const Eigen::Vector3d u = r.cross(f);
  double tangent = 0.0;
  for (const Eigen::Vector3d& p : points)
  {
    const Eigen::Vector3d d = p - eye;
    const double z = d.dot(f);
    if (!(z > 1e-9 * d.norm()))
    {
      return 0.0;
    }
    tangent = std::max({ tangent, std::abs(d.dot(u)) / z, std::abs(d.dot(r)) / (z * aspect) });
  }
  return 2.0 * std::atan(tangent * (1.0 + margin)) * 180.0 / rap::Pi;
}

cv::Matx33d GroundPixelsToMetres(int nx, int ny, double ppm)
{
  return cv::Matx33d(1.0 / ppm, 0.0, (0.5 - 0.5 * nx) / ppm, 0.0, 1.0 / ppm,
    (0.5 - 0.5 * ny) / ppm, 0.0, 0.0, 1.0);
}

cv::Matx33d GroundToEyePixels(const double m[16], int width, int height)
{
  // A ground point (x, y, 0, 1) through the composite matrix: its columns 0,
  // 1 and 3, rows x, y and w; then NDC to pixel centres.
  const cv::Matx33d clip(m[0], m[1], m[3], m[4], m[5], m[7], m[12], m[13], m[15]);
  const cv::Matx33d pixels(0.5 * width, 0.0, 0.5 * width - 0.5, 0.0, 0.5 * height,
    0.5 * height - 0.5, 0.0, 0.0, 1.0);
  return pixels * clip;
}

cv::Mat PaintGround(const cv::Mat& eyePicture, const cv::Matx33d& groundToEye, int nx, int ny)
{
  cv::Mat ground;
  cv::warpPerspective(eyePicture, ground, cv::Mat(groundToEye), cv::Size(nx, ny),
    cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REPLICATE);
  return ground;
}

double SmallestStretch(const cv::Matx33d& h, int nx, int ny)
{
  double smallest = std::numeric_limits<double>::max();
  const int n = 33;
  for (int a = 0; a < n; ++a)
  {
    for (int b = 0; b < n; ++b)
    {
      const cv::Vec3d v(-0.5 + nx * a / (n - 1.0), -0.5 + ny * b / (n - 1.0), 1.0);
      const cv::Vec3d e = h * v;
      // Jacobian of (e0 / e2, e1 / e2) with respect to (v0, v1).
      Eigen::Matrix2d j;
      for (int c = 0; c < 2; ++c)
      {
        j(0, c) = (h(0, c) * e[2] - e[0] * h(2, c)) / (e[2] * e[2]);
        j(1, c) = (h(1, c) * e[2] - e[1] * h(2, c)) / (e[2] * e[2]);
      }
      const double largest = Eigen::JacobiSVD<Eigen::Matrix2d>(j).singularValues()(0);
      smallest = std::min(smallest, 1.0 / largest);
    }
  }
  return smallest;
}

cv::Mat ComposeOnPhoto(const cv::Mat& photo, const cv::Mat& ground,
  const std::array<cv::Point2d, 4>& photoCorners, std::string& error)
{
  for (int k = 0; k < 4; ++k)
  {
    const cv::Point2d a = photoCorners[k], b = photoCorners[(k + 1) % 4],
                      c = photoCorners[(k + 2) % 4];
    const double turn = (b - a).cross(c - b);
    if (!(turn > 0.0))
    {
      error = "the four photo points are not the painting's corners in order (near-left, "
              "near-right, far-right, far-left: a convex quadrilateral, counter-clockwise "
              "seen from above)";
      return cv::Mat();
    }
  }
  const double nx = ground.cols, ny = ground.rows;
  const std::vector<cv::Point2d> from = { { -0.5, -0.5 }, { nx - 0.5, -0.5 },
    { nx - 0.5, ny - 0.5 }, { -0.5, ny - 0.5 } };
  const std::vector<cv::Point2d> to(photoCorners.begin(), photoCorners.end());
  const cv::Mat h = cv::findHomography(from, to, 0);
  if (h.empty())
  {
    error = "no homography maps the painting onto the four photo points";
    return cv::Mat();
  }
  cv::Mat paint, cover;
  cv::warpPerspective(ground, paint, h, photo.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  cv::warpPerspective(cv::Mat(ground.size(), CV_32F, cv::Scalar(1.0)), cover, h, photo.size(),
    cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0.0));
  cv::Mat composite = photo.clone();
  for (int y = 0; y < composite.rows; ++y)
  {
    for (int x = 0; x < composite.cols; ++x)
    {
      const float alpha = cover.at<float>(y, x);
      if (alpha > 0.0f)
      {
        cv::Vec3b& out = composite.at<cv::Vec3b>(y, x);
        const cv::Vec3b in = paint.at<cv::Vec3b>(y, x);
        for (int c = 0; c < 3; ++c)
        {
          out[c] = cv::saturate_cast<uchar>(alpha * in[c] + (1.0f - alpha) * out[c]);
        }
      }
    }
  }
  return composite;
}

} // namespace rap
