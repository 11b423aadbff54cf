/**
 * @file    rapViewSelection.h
 * @brief   VTK-free camera choice for a picture of a surface: the axis views,
 *          the automatic view (a measured criterion over candidate
 *          directions) and the framing of the projected silhouette.
 *
 * A view is the direction the camera looks along and its view-up vector
 * (orthogonal, unit). The axis views look along -Z, +Z, -X, +X with +Y up,
 * along -Y with +Z up and along +Y with -Z up.
 *
 * The automatic view keeps the model's up axis (+Y) up: its candidates are
 * the -Z view turned by an azimuth about +Y (every 30 degrees) and raised by
 * an elevation (0, 20, 40 or 60 degrees; looking from below or straight down
 * would not keep anything up). Each candidate is scored from an item buffer
 * (rap::ItemBuffer) of the surface rendered at low resolution (Resolution
 * pixels square) with the bounding sphere fitted:
 *
 *   score = (A / (pi R^2) + CurveWeight * C) * sqrt(cos(elevation))
 *
 * A is the projected (silhouette) area in object units, R the bounding
 * sphere's radius, so the first term is in [0, 1] (1 for a sphere); C is the
 * share of the salient curves' length the view shows, foreshortened (visible
 * projected length over the curves' 3D length, both at the focal plane's
 * scale), counting only what can read as opposite flows from there: where a
 * curve runs along a crease (its two sides' normals, CurveSides, part by more
 * than CreaseAngle), the
 * motions along it on the two faces are seen across their bands
 * (rap::ScreenMotion), and the bands of a face seen obliquely slant on screen
 * (chevrons at the crease), so the two sides' motions, opposite along the
 * curve on the surface, part by less than OppositeAngle on screen in views
 * that show one face skewed; such a segment does not count (a curve inside
 * a face, with one normal on both sides, always reads). Both terms are
 * absolute, so scores of different candidate sets compare; the last factor
 * prefers level views a little (an upright model is seen from about its
 * height, a flat one still from above, where its face shows). This is the
 * viewpoint-entropy family (Vazquez et al. 2001) cut to its two strongest
 * cues: how much of the surface a view shows and how much of its
 * shape-defining curves. The first candidate (-Z) wins ties: a model the
 * criterion cannot tell apart keeps today's default view.
 *
 * ScoreView also predicts the picture's opposite share (ViewScore::Opposite,
 * what rap::MeasureOpposition will measure from that direction): of the
 * projected length of the segments whose two sides both show next to them
 * (SideOffset buffer pixels straight across, at about the segment's depth),
 * the share that reads as above. Silhouette segments (the far side is the
 * background, or a crease's second face turns away) do not count there, as
 * the measure does not count them; the score's C still counts them. On the
 * fandisk (nine views, 1920x1080) the prediction is within 0.04 of the
 * measure on average (0.10 before silhouettes were left out); it does not
 * model the tiles (grey sides, regions joined), so on organic meshes it
 * reads about 0.05-0.1 above the measure.
 *
 * The framing places the camera for a given view so that the projected
 * silhouette (all surface points through the perspective projection) is
 * centred and fills Fill of the picture's limiting dimension (the larger of
 * its width and height shares), by a few fixed-point steps on the camera's
 * distance and its sideways offset.
 */
#ifndef rapViewSelection_h
#define rapViewSelection_h

#include "rapParallelFor.h"
#include "vtkRAPRenderingModule.h" // for export macro

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace rap
{

/** The view directions a user can name: automatic, or one of the six axis views. */
enum class ViewAxis
{
  Auto,
  MinusZ,
  PlusZ,
  MinusX,
  PlusX,
  MinusY,
  PlusY
};

/** "auto", "-z", "+z", "-x", "+x", "-y", "+y". */
VTKRAPRENDERING_EXPORT const char* ViewAxisName(ViewAxis axis);
/** The axis view called name (as ViewAxisName spells it); false if there is none. */
VTKRAPRENDERING_EXPORT bool ParseViewAxis(const std::string& name, ViewAxis& axis);

/** A camera direction: where it looks and which way is up on screen (unit, orthogonal). */
struct VTKRAPRENDERING_EXPORT ViewDirection
{
  Eigen::Vector3d Direction = Eigen::Vector3d(0.0, 0.0, -1.0);
  Eigen::Vector3d Up = Eigen::Vector3d(0.0, 1.0, 0.0);
  /** Degrees from the -Z view that give it (automatic candidates). */
  double Azimuth = 0.0;
  double Elevation = 0.0;
};

/** The axis view (Auto gives -Z). */
VTKRAPRENDERING_EXPORT ViewDirection AxisView(ViewAxis axis);

/**
 * The -Z view turned by azimuth degrees about +Y, then raised by elevation
 * degrees (as vtkCamera::Azimuth and Elevation do, with the up vector
 * orthogonalised; elevation within (-90, 90)).
 */
VTKRAPRENDERING_EXPORT ViewDirection TurnedView(double azimuth, double elevation);

/** The surface as the view choice sees it. */
struct VTKRAPRENDERING_EXPORT ViewScene
{
  std::vector<Eigen::Vector3d> Points;
  std::vector<std::array<int, 3>> Triangles;
  /** Salient-curve segments, as pairs of points (optional). */
  std::vector<std::array<Eigen::Vector3d, 2>> Curves;
  /**
   * Per segment of Curves (or empty: none known), the unit normals of the
   * surface on its two sides (at a crease, its two faces'; equal or zero
   * inside a smooth face: the segment always counts).
   */
  std::vector<std::array<Eigen::Vector3d, 2>> CurveSides;
};

struct VTKRAPRENDERING_EXPORT ViewOptions
{
  /** Item-buffer size, pixels square. */
  int Resolution = 128;
  double CurveWeight = 0.5;
  /** Vertical view angle, degrees (vtkCamera's default). */
  double ViewAngle = 30.0;
  /** A curve point is visible within this share of the buffer's depth range. */
  double DepthTolerance = 0.02;
  /**
   * Buffer pixels from a curve segment's middle, straight across it on
   * screen, at which each of its two sides must show at about its depth
   * (SideDepthTolerance times DepthTolerance's depth) for it to count as
   * visible, as rap::MeasureOpposition counts an edge only where the picture
   * shows both of its sides (0: the middle's neighbourhood alone).
   */
  double SideOffset = 0.5;
  double SideDepthTolerance = 3.0;
  /**
   * Degrees by which the two sides' on-screen motions must part for a crease
   * segment to count (rap::OppositionOptions' OppositeAngle).
   */
  double OppositeAngle = 120.0;
  /**
   * Degrees by which a curve's two side normals must part for it to count
   * as a crease (smaller turns, a smooth crest on a coarse mesh, always count).
   */
  double CreaseAngle = 75.0;
};

struct VTKRAPRENDERING_EXPORT ViewScore
{
  ViewDirection View;
  /** A / (pi R^2). */
  double Area = 0.0;
  /** Visible share of the curves' length (0 without curves). */
  double Curves = 0.0;
  /**
   * The predicted opposite share (rap::MeasureOpposition's, for this
   * direction): of the visible curves' projected length, the share that
   * reads as opposite flows (0 with none visible).
   */
  double Opposite = 0.0;
  double Score = 0.0;
};

/**
 * ViewScene::CurveSides for the scene's surface (Points, Triangles) and
 * curves: near holds per segment of Curves the surface vertices next to it
 * (the ends of the mesh edges its two points lie on, as vtkCrestLines'
 * "SurfaceEdge" gives them; -1 for none). Of the triangles around those
 * vertices, the normals of the two that part the most (at a crease its two
 * faces; zero where there are fewer than two). Points at the same place
 * are one vertex here, so a surface whose faces have their own points along
 * the creases (flat-shaded, as OBJ and STL files with per-face normals
 * store a CAD part or a box) still shows each crease's two faces.
 */
VTKRAPRENDERING_EXPORT std::vector<std::array<Eigen::Vector3d, 2>> CurveSideNormals(
  const ViewScene& scene,
  const std::vector<std::array<int, 4>>& near);

/** The automatic view's candidates, -Z first. */
VTKRAPRENDERING_EXPORT std::vector<ViewDirection> AutomaticViewCandidates();

/** The criterion for one view. */
VTKRAPRENDERING_EXPORT ViewScore ScoreView(const ViewScene& scene, const ViewDirection& view,
  const ViewOptions& options = ViewOptions(), const ParallelFor& parallelFor = SequentialFor);

/**
 * The best of the candidates (the first of equal scores, within 1e-3); with
 * scores, every candidate's score too.
 */
VTKRAPRENDERING_EXPORT ViewScore ChooseView(const ViewScene& scene,
  const std::vector<ViewDirection>& candidates, const ViewOptions& options = ViewOptions(),
  const ParallelFor& parallelFor = SequentialFor, std::vector<ViewScore>* scores = nullptr);

/** A placed perspective camera. */
struct VTKRAPRENDERING_EXPORT ViewFrame
{
  Eigen::Vector3d Position = Eigen::Vector3d::Zero();
  Eigen::Vector3d FocalPoint = Eigen::Vector3d::Zero();
  /** Distance from the position to the focal point. */
  double Distance = 1.0;
  /** Largest share of the picture's width or height the silhouette fills. */
  double Fill = 0.0;
};

/**
 * The camera for view (vertical viewAngle degrees, picture aspect width /
 * height) that centres the points' projection and fills fill (in (0, 1]) of
 * the picture's limiting dimension. The focal point lies along the view
 * direction at the depth of the points' bounding-box centre.
 */
VTKRAPRENDERING_EXPORT ViewFrame FrameSilhouette(const std::vector<Eigen::Vector3d>& points,
  const ViewDirection& view, double viewAngle, double aspect, double fill);

/**
 * The projection of a camera (OpenGL conventions, as
 * vtkCamera::GetCompositeProjectionTransformMatrix with depths -1..1), with
 * near and far planes enclosing the sphere (centre, radius).
 */
VTKRAPRENDERING_EXPORT Eigen::Matrix4d ViewMatrix(const Eigen::Vector3d& position,
  const ViewDirection& view, double viewAngle, double aspect, const Eigen::Vector3d& centre,
  double radius);

} // namespace rap

#endif
