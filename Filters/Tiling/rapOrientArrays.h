/**
 * @file    rapOrientArrays.h
 * @brief   vtkRAPOrient's conversions between VTK data and the tiling core
 *          (rap::OrientedTiling): the field and the curves in, the point and
 *          cell arrays of the tiles, the cuts and the snapped curves out.
 *
 * The adapter vtkRAPOrient validates its settings, calls these and the
 * core, and reports; the per-cell work (a polygon's triangles' tiles
 * continued over it, its slice by the rule of rapTileFrame and
 * vtkRAPArrays::SignedSlice) is here, in parallel over cells.
 */
#ifndef rapOrientArrays_h
#define rapOrientArrays_h

#include "rapOrientedTiling.h"
#include "rapPolyData.h"
#include "vtkRAPFiltersModule.h" // for export macro

#include "vtkType.h"

#include <string>
#include <vector>

class vtkDataArray;
class vtkPolyData;

namespace rap
{

/**
 * Representative unit tangent directions of the field (a point array of 3,
 * 6 or 9 components) on pmesh's vertices; false with an error on bad values.
 * Points where the field vanishes (or is normal to the surface, or an
 * isotropic tensor) take the mean direction of their neighbours (power form
 * in their tangent plane), layer by layer; filled counts them.
 */
VTKRAPFILTERS_EXPORT bool ReadField(const PolyDataMesh& pmesh, vtkDataArray* array,
  int symmetry, std::vector<Vec3>& directions, vtkIdType& filled, std::string& error);

/**
 * The curves as the mesh edges they run along (rap::CurveEdges):
 * curveEdges[e] is +1 where a curve runs along edge e's half-edge
 * mesh.EdgeHalfEdgeOf(e), -1 where it runs against it; gaps counts where a
 * curve was split. Curves that carry their mesh location (edgeArray,
 * weightArray, as vtkCrestLines writes them, checked by the caller; null
 * names: none) keep it. False with an error (rap::CurveTooFar's wording) for
 * curves farther than curveTolerance, a share of the bounding-box diagonal,
 * from the surface. snap and quadDiagonals (pmesh.QuadDiagonals()) may be
 * given, built on pmesh.Mesh, by a caller that keeps them between calls
 * (vtkRAPOrient's ReuseMesh); null: made here for this call.
 */
VTKRAPFILTERS_EXPORT bool SnapCurves(const PolyDataMesh& pmesh,
  vtkPolyData* curves,
  double curveTolerance,
  const char* edgeArray,
  const char* weightArray,
  std::vector<signed char>& curveEdges,
  int& gaps,
  std::string& error,
  const CurveSnap* snap = nullptr,
  const std::vector<char>* quadDiagonals = nullptr);

// The input's polygons: how many, how many are quads (not strips of four
// points) and their mean side length, and the most corners of a cell.
struct QuadCount
{
  vtkIdType Quads = 0;
  vtkIdType Polygons = 0;
  double MeanSide = 0.0;
  int MaxCorners = 3;
};

/** The QuadCount of the input's polygon cells, ids polyOffset to numCells - 1. */
VTKRAPFILTERS_EXPORT QuadCount CountQuads(
  vtkPolyData* input, vtkIdType polyOffset, vtkIdType numCells);

// The output arrays' names, as vtkRAPOrient's settings give them.
struct OrientArrayNames
{
  const char* Direction;
  const char* Sign;
  const char* Region;
  const char* Corners;
  const char* Slice;
  const char* Singular;
  const char* Motion;
};

/**
 * The point arrays (oriented direction, sign) and the cell arrays (region,
 * tile corners, slice, singular flag, motion) of the tiling (see
 * vtkRAPArrays for their encoding), written into huge-page memory in
 * parallel and added to output; returns the number of singular cells.
 * directionCount is the pattern's number of direction slices; maxCorners the
 * most corners of an input cell (QuadCount::MaxCorners).
 */
VTKRAPFILTERS_EXPORT int WriteTilingArrays(const PolyDataMesh& pmesh,
  const OrientedTiling& tiling, int n, bool quadCells, int directionCount, int maxCorners,
  const OrientArrayNames& names, vtkPolyData* input, vtkPolyData* output);

/**
 * The cuts (where the motion turns away from the curves) as lines of the
 * input's points into cutOutput, with their turn in degrees (n: the
 * symmetry) and whether each continues a curve; returns the continuations'
 * length.
 */
VTKRAPFILTERS_EXPORT double WriteCuts(const FlowRegions& flow, const PolyDataMesh& pmesh,
  int n, vtkPolyData* input, vtkPolyData* cutOutput);

/** The curves as the mesh edges they were snapped to, in their direction. */
VTKRAPFILTERS_EXPORT void WriteCurveEdges(const PolyDataMesh& pmesh,
  const std::vector<signed char>& curveEdges, vtkPolyData* input, vtkPolyData* curveOutput);

} // namespace rap

#endif
