/**
 * @class   rap::TileVertexBuilder
 * @brief   The triangles vtkRAPMapper draws: every polygon of a surface split
 *          into triangles whose corners carry their RAP coordinates (s, t)
 *          and direction slice (VTK-free but for vtkIdType).
 *
 * A tiled cell's corners need their own (s, t) and slice: where two cells
 * that share a point disagree on them (at cuts, where the slice changes),
 * the point is split into one vertex per distinct (point, s, t, slice);
 * corners that agree share one vertex, so that a continuous tiling keeps
 * about one vertex per point. Vertex ids are in first-seen order.
 *
 * Per cell (see vtkRAPMapper's class description for the rules):
 * - coordinates: the corner-coordinate values (CornerComponents per cell, an
 *   (s, t) pair per corner), else the point texture coordinates, else for
 *   quads (0,0), (1,0), (1,1), (0,1); cells with none, or singular, get
 *   slice -1 (no pattern) and coordinates (0, 0);
 * - slice: the cell's slice value, else the slice of the direction (the
 *   mean of the points' directions, or the cell's) in the affine frame of
 *   the cell's coordinates (rap::FitTileFrame, rap::SliceOfDirection), else
 *   0; then the sign rule (vtkRAPArrays::SignedSlice) with the sum of the
 *   cell's (or its points') signs.
 * Polygons are fan-triangulated from their first corner; a triangle strip's
 * triangles are added one by one, every other one turned to keep the
 * strip's orientation, their corners indexing the strip's corner list.
 *
 * Every triangle remembers its input cell and every vertex its input point
 * (what hardware selection reports); TileObjectSize is the area-weighted
 * mean world size of one tile (the square root of the world area of a unit
 * of coordinate area), for the mapper's screen-size control.
 */
#ifndef rapTileVertices_h
#define rapTileVertices_h

#include "vtkRAPRenderingModule.h" // for export macro
#include "vtkType.h"               // for vtkIdType

#include <Eigen/Core>

#include <vector>

namespace rap {

/**
 * The builder's input as contiguous values (nullptr: absent). Points and
 * Normals are required; the rest are optional.
 */
struct TileVertexInput
{
  vtkIdType NumberOfPoints = 0;
  const double* Points = nullptr;  ///< 3 per point
  const float* Normals = nullptr;  ///< 3 per point
  const double* Corners = nullptr; ///< CornerComponents per cell
  int CornerComponents = 0;
  const double* TCoords = nullptr;   ///< 2 per point
  const double* Slice = nullptr;     ///< 1 per cell
  const double* Direction = nullptr; ///< 3 per point or cell
  bool DirectionOnPoints = false;
  const double* Sign = nullptr; ///< 1 per point or cell
  bool SignOnPoints = false;
  const double* Singular = nullptr; ///< 1 per cell, non-zero: no pattern
  int Slices = 1;                   ///< direction slices of the pattern volume
};

/** What the builder makes. */
struct TileVertices
{
  std::vector<double> Points;        ///< 3 per vertex
  std::vector<float> Normals;        ///< 3 per vertex
  std::vector<float> Coordinates;    ///< (s, t, slice) per vertex; slice -1: no pattern
  std::vector<vtkIdType> InputPoint; ///< per vertex
  std::vector<vtkIdType> Triangles;  ///< 3 vertex ids per triangle
  std::vector<vtkIdType> InputCell;  ///< per triangle
  vtkIdType WithoutCoordinates = 0;  ///< polygons (strip triangles) with no coordinates
  double TileObjectSize = 0.0;
};

class VTKRAPRENDERING_EXPORT TileVertexBuilder
{
public:
  /** corners: the expected number of polygon corners (a reservation). */
  TileVertexBuilder(const TileVertexInput& input, vtkIdType corners);

  /** Polygon cellId of n >= 3 points pts (a quad when n == 4). */
  void AddPolygon(vtkIdType cellId, vtkIdType n, const vtkIdType* pts);
  /** Triangle strip cellId of n points pts. */
  void AddStrip(vtkIdType cellId, vtkIdType n, const vtkIdType* pts);

  /** The result (the builder is empty afterwards). */
  TileVertices Finish();

private:
  // One polygon of cell cellId: n points pts whose coordinates are
  // corner[k] of the cell's cellSize corners.
  void Add(vtkIdType cellId,
    vtkIdType n,
    const vtkIdType* pts,
    const int* corner,
    vtkIdType cellSize,
    bool quad);
  bool Coordinates(vtkIdType cellId,
    vtkIdType n,
    const vtkIdType* pts,
    const int* corner,
    vtkIdType cellSize,
    bool quad);
  bool SliceOf(vtkIdType cellId,
    vtkIdType n,
    const vtkIdType* pts,
    const Eigen::Matrix<double, 3, 2>& frame,
    double& slice) const;
  void AddSize(vtkIdType n, const Eigen::Matrix<double, 3, 2>& frame);
  vtkIdType VertexOf(vtkIdType point, float s, float t, float slice);

  struct Key
  {
    vtkIdType Point;
    float S, T, Slice;
  };

  const TileVertexInput In;
  TileVertices Out;
  double SizeSum = 0.0, SizeWeight = 0.0;
  // The shared vertices, chained per input point (most points have one or a
  // few): the first vertex of each point, each vertex's key and the next
  // vertex of its point, -1 ending a chain.
  std::vector<vtkIdType> FirstShared;
  std::vector<Key> Keys;
  std::vector<vtkIdType> NextShared;
  std::vector<Eigen::Vector2d> Q;
  std::vector<Eigen::Vector3d> P;
  std::vector<vtkIdType> Ids;
  std::vector<int> Identity;
};

} // namespace rap

#endif
