/**
 * @file    rapOpposition.h
 * @brief   VTK-free measure of the shape cue a picture gives: along how much
 *          of the visible salient curves the two sides move opposite ways.
 *
 * The paper's shape cue (after Chi et al.) is illusory motion in opposite
 * directions on the two sides of a salient curve. The curves are given as
 * mesh edges with the cell on each side; what the picture shows as a
 * rap::ItemBuffer whose items are triangles of those cells (itemCell), and
 * every cell's on-screen motion (a unit 2D vector, zero where it has no
 * pattern). An edge counts, with its length on screen, where the picture
 * shows both of its sides next to it: the pixel SideOffset pixels from the
 * edge's middle towards each side cell's centre, or else the one SideOffset
 * pixels straight across the edge on that cell's side (a cell seen
 * foreshortened next to a crease can be thinner than a pixel on screen),
 * shows that cell's region at about the edge's depth (within
 * DepthTolerance of the picture's depth range; hidden edges and edges on a
 * silhouette do not count). Of the
 * counted length, the result tells the parts whose two sides' motions differ
 * by more than OppositeAngle (120 degrees: opposite) and by less than
 * AlignedAngle (60: the same way); a side without a pattern is neither.
 */
#ifndef rapOpposition_h
#define rapOpposition_h

#include "rapHugePages.h" // for BigVector
#include "rapItemBuffer.h"
#include "vtkRAPRenderingModule.h" // for export macro

#include <Eigen/Core>

#include <vector>

namespace rap
{

struct VTKRAPRENDERING_EXPORT OppositionOptions
{
  double SideOffset = 2.0;
  double OppositeAngle = 120.0;
  double AlignedAngle = 60.0;
  double DepthTolerance = 0.02;
};

struct VTKRAPRENDERING_EXPORT OppositionResult
{
  /** Pixels of curve length whose two sides both show. */
  double VisibleLength = 0.0;
  double OppositeLength = 0.0;
  double AlignedLength = 0.0;
  /** OppositeLength / VisibleLength (0 with nothing visible). */
  double OppositeShare() const;
  double AlignedShare() const;
};

/** A curve edge: its two points (indices into the screen points) and the cells on its sides. */
struct VTKRAPRENDERING_EXPORT CurveEdge
{
  int A = 0;
  int B = 0;
  int Left = -1;
  int Right = -1;
};

/** Where the picture is: its items and, per cell, region, centre on screen and motion. */
struct VTKRAPRENDERING_EXPORT ScreenScene
{
  const ItemBuffer* Buffer = nullptr;
  std::vector<int> ItemCell;
  std::vector<int> CellRegion;
  // Huge-page memory (rapHugePages.h): one per cell, first touched here.
  BigVector<ItemBuffer::ScreenPoint> CellCentre;
  std::vector<ItemBuffer::ScreenPoint> Points;
  /** DepthRange(*Buffer), or negative: computed when needed. */
  double Depths = -1.0;
};

/**
 * The measure. With angles, also per curve edge the angle in degrees between
 * its two sides' motions on screen: -1 where it does not count (hidden), -2
 * where a side has no pattern.
 */
VTKRAPRENDERING_EXPORT OppositionResult MeasureOpposition(const ScreenScene& scene,
  const std::vector<Eigen::Vector2d>& cellMotion, const std::vector<CurveEdge>& curves,
  const OppositionOptions& options = OppositionOptions(), std::vector<double>* angles = nullptr);

/**
 * Share of the covered pixels whose cell shows no pattern (patterned: per
 * cell, non-zero where it has one), as the picture shows them: the neutral
 * colour, not cells whose pattern merely has no motion on screen (seen
 * edge-on).
 */
VTKRAPRENDERING_EXPORT double NeutralShare(const ScreenScene& scene,
  const std::vector<char>& patterned);

/**
 * The derivative of the projection to pixels at point p (2 x 3, pixels per
 * unit length): matrix is the camera's composite projection (world to
 * normalised device coordinates), size the picture's width and height.
 * False (and jacobian untouched) when p is not in front of the camera.
 */
VTKRAPRENDERING_EXPORT bool ProjectionJacobian(const Eigen::Matrix4d& matrix,
  const Eigen::Vector3d& p, const int size[2], Eigen::Matrix<double, 2, 3>& jacobian);

/**
 * The on-screen direction in which a surface's RAPs appear to move, as a
 * unit 2D vector (zero when the surface is seen edge-on): motion is a
 * tangent direction at a point with unit normal, jacobian the projection's
 * derivative there (pixels per unit length, 2 x 3). The bands are the
 * phase's iso-lines, and motion is seen across them (the aperture
 * problem), so the direction is the screen gradient of the phase
 * motion . p, J_t^-T m_t in a tangent basis, not the projected vector
 * J m: the two agree seen square-on and part in oblique views.
 */
VTKRAPRENDERING_EXPORT Eigen::Vector2d ScreenMotion(const Eigen::Matrix<double, 2, 3>& jacobian,
  const Eigen::Vector3d& normal, const Eigen::Vector3d& motion);

/** Range of the NDC depths of the covered pixels (0 when none). */
VTKRAPRENDERING_EXPORT double DepthRange(const ItemBuffer& buffer);

} // namespace rap

#endif
