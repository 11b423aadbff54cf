#include "rapTileFrame.h"

#include "rapMath.h"

#include <Eigen/Dense>

#include <cmath>

namespace rap
{

bool FitTileFrame(
  const Eigen::Vector3d* p, const Eigen::Vector2d* q, std::size_t n, TileFrame& frame)
{
  frame.setZero();
  if (n == 0)
  {
    return false;
  }
  Eigen::Vector3d pc = Eigen::Vector3d::Zero();
  Eigen::Vector2d qc = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < n; ++k)
  {
    pc += p[k];
    qc += q[k];
  }
  pc /= static_cast<double>(n);
  qc /= static_cast<double>(n);
  Eigen::Matrix2d a = Eigen::Matrix2d::Zero();
  TileFrame b = TileFrame::Zero();
  for (std::size_t k = 0; k < n; ++k)
  {
    a += (q[k] - qc) * (q[k] - qc).transpose();
    b += (p[k] - pc) * (q[k] - qc).transpose();
  }
  // Relative to the coordinates' own scale, so that tiles of any size fit.
  if (!(std::abs(a.determinant()) > 1e-20 * (a.squaredNorm() + 1e-300)))
  {
    return false;
  }
  frame = b * a.inverse();
  return frame.allFinite();
}

int SliceOfDirection(const TileFrame& frame, const Eigen::Vector3d& w, int slices)
{
  if (slices < 1 || !w.allFinite())
  {
    return -1;
  }
  const Eigen::Vector2d dq = (frame.transpose() * frame).ldlt().solve(frame.transpose() * w);
  if (!dq.allFinite() || !(dq.norm() > 0.0))
  {
    return -1;
  }
  const double angle = std::atan2(dq.y(), dq.x());
  return static_cast<int>(std::fmod(std::round(angle / TwoPi * slices) + slices, slices));
}

} // namespace rap
