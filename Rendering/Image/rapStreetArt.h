/**
 * @file    rapStreetArt.h
 * @brief   The geometry of an anamorphic ground painting: where the model
 *          stands for the eye, the eye's camera, and the maps between the
 *          ground picture, the eye's picture and a photograph of the site.
 *          VTK-free (Eigen and OpenCV); private.
 *
 * Ground frame (metres): z up, the painted rectangle centred on the origin,
 * GroundWidth along x and GroundLength along y. The eye stands EyeDistance
 * (horizontally) from the rectangle's centre at EyeHeight, looking along its
 * Heading: (sin a, cos a, 0) for the azimuth a, so azimuth 0 looks along +y
 * and the rectangle's y = -L/2 edge is the near one.
 *
 * A ground picture has nx x ny pixels at ppm pixels per metre, rows in VTK's
 * order (row 0 the y = -L/2 edge): pixel (i, j) is the ground point
 * ((i + 1/2 - nx/2) / ppm, (j + 1/2 - ny/2) / ppm). The eye's picture is in
 * VTK's order too (row 0 at the bottom), so cv::Mat views of both map onto
 * these pixel indices directly.
 *
 * Anamorphosis (derived): a scene point p seen from the eye e is painted
 * where the ray from e through p meets the ground, e + (p - e) e_z / (e_z -
 * p_z); a point at or above the eye's height cannot be painted. The eye's
 * picture of the ground plane is a homography of the ground picture, which
 * is how the painting is made (warpPerspective) and how the tests check it.
 */
#ifndef rapStreetArt_h
#define rapStreetArt_h

#include "vtkRAPRenderingModule.h" // for export macro

#include <Eigen/Dense>
#include <opencv2/core.hpp>

#include <array>
#include <string>
#include <vector>

namespace rap
{

struct VTKRAPRENDERING_EXPORT StreetScene
{
  double EyeHeight = 1.6;
  double EyeDistance = 4.0;
  double EyeAzimuth = 0.0; ///< degrees
  double GroundWidth = 2.0;
  double GroundLength = 3.0;

  Eigen::Vector3d Heading() const;
  Eigen::Vector3d Eye() const;
  /** Corners: (-W/2, -L/2), (W/2, -L/2), (W/2, L/2), (-W/2, L/2). */
  std::array<Eigen::Vector3d, 4> Corners() const;
  /** Where the eye paints p on the ground; false when p is not below the eye. */
  bool Paint(const Eigen::Vector3d& p, Eigen::Vector2d& ground) const;
};

/** Model point m to ground metres: Scale * Rotation * (m - ModelCentre) + Position. */
struct ModelPlacement
{
  Eigen::Matrix3d Rotation = Eigen::Matrix3d::Identity();
  double Scale = 1.0;
  Eigen::Vector3d ModelCentre = Eigen::Vector3d::Zero();
  Eigen::Vector3d Position = Eigen::Vector3d::Zero();

  Eigen::Vector3d Apply(const Eigen::Vector3d& m) const
  {
    return this->Scale * (this->Rotation * (m - this->ModelCentre)) + this->Position;
  }
  /** The 4x4 matrix of Apply, row major. */
  std::array<double, 16> Matrix() const;
};

/**
 * The model's axes in the ground frame: +Y up and +Z towards the eye (so the
 * eye sees the model as rap-illusion's default camera does), then tilted
 * back by tilt degrees about the eye's right (90: lying face up).
 */
VTKRAPRENDERING_EXPORT Eigen::Matrix3d ModelRotation(const StreetScene& scene, double tiltDegrees);

/**
 * Places the model (its points, model coordinates) for the eye: its bounding
 * box's largest side becomes size metres (size 0: the largest for which the
 * painted model stays inside the rectangle, 4 % in from each edge), its
 * lowest point lies at height base (0 stands on the ground, > 0 floats, < 0
 * sinks in), and it stands on the eye's line of sight where its painting is
 * centred in the rectangle along that line. False with the reason in error
 * when no size fits. paintedShare: the share of the points painted inside the
 * rectangle.
 */
VTKRAPRENDERING_EXPORT bool PlaceModel(const StreetScene& scene,
  const std::vector<Eigen::Vector3d>& points,
  double size,
  double base,
  double tiltDegrees,
  ModelPlacement& placement,
  double& paintedShare,
  std::string& error);

/** Painted extent of the placed points: min x, max x, min y, max y (metres). */
VTKRAPRENDERING_EXPORT std::array<double, 4> PaintedBounds(const StreetScene& scene,
  const ModelPlacement& placement,
  const std::vector<Eigen::Vector3d>& points);

/**
 * The eye's view angle (degrees, vertical) that shows every point of
 * points, camera at eye looking at focal with z up, for a width/height
 * aspect, with margin (relative); 0 when a point is not in front of the eye.
 */
VTKRAPRENDERING_EXPORT double FitViewAngle(const Eigen::Vector3d& eye,
  const Eigen::Vector3d& focal,
  const std::vector<Eigen::Vector3d>& points,
  double aspect,
  double margin);

/** Ground picture pixels (i, j, 1) to ground metres (x, y, 1). */
VTKRAPRENDERING_EXPORT cv::Matx33d GroundPixelsToMetres(int nx, int ny, double ppm);

/**
 * Ground metres (x, y, 1) to the eye's picture pixels (VTK order), from the
 * camera's composite projection (world to normalised device coordinates,
 * row major 4x4) and the picture size.
 */
VTKRAPRENDERING_EXPORT cv::Matx33d GroundToEyePixels(const double composite[16],
  int width,
  int height);

/**
 * The ground picture: the eye's picture (CV_8UC3) seen through
 * groundToEye (ground picture pixels to eye pixels), nx x ny pixels.
 */
VTKRAPRENDERING_EXPORT cv::Mat PaintGround(const cv::Mat& eyePicture,
  const cv::Matx33d& groundToEye,
  int nx,
  int ny);

/**
 * The smallest stretch from the eye's picture onto the ground picture over
 * the rectangle: ground pixels per eye pixel along the worst direction (the
 * smallest singular value of the map's Jacobian, on a 33 x 33 grid).
 */
VTKRAPRENDERING_EXPORT double SmallestStretch(const cv::Matx33d& groundToEye, int nx, int ny);

/**
 * The ground picture composited onto a photograph (CV_8UC3, VTK order) whose
 * painting corners are photoCorners (photo pixels, VTK order: near-left,
 * near-right, far-right, far-left, as in StreetScene::Corners), the
 * homography found by cv::findHomography. Empty, with the reason, when the
 * corners are not a convex quadrilateral in that order.
 */
VTKRAPRENDERING_EXPORT cv::Mat ComposeOnPhoto(const cv::Mat& photo,
  const cv::Mat& ground,
  const std::array<cv::Point2d, 4>& photoCorners,
  std::string& error);

} // namespace rap

#endif
