/**
 * @file    rapMeshRepair.h
 * @brief   VTK-free repair of a triangle soup into a manifold, consistently
 *          oriented mesh that rap::SurfaceMesh::Build accepts: what users'
 *          meshes that any viewer shows need (shared/docs/algorithms.md
 *          section 8).
 *
 * RepairTriangles, in this order:
 *  1. drops faces with repeated corners or no area (SurfaceMesh's test);
 *  2. welds points that lie within WeldTolerance (relative to the bounding-box
 *     diagonal, default 1e-9) of each other, among the points on edges that
 *     do not have exactly two faces (seams of parametric surfaces, poles,
 *     caps stored with their own points) and among the points that only
 *     dropped faces use (a pole's collapsed copies, which thus get the pole's
 *     value). Welding only such points finds every seam and leaves the (far
 *     more numerous) interior points alone. A welded point maps to the
 *     smallest id of its cluster; faces that welding collapses are dropped
 *     with the zero-area ones;
 *  3. drops faces with the same three points as an earlier face (either
 *     orientation);
 *  4. glues the two faces of every edge that has two; an edge with three or
 *     more (non-manifold) glues the flattest, consistently oriented pairs
 *     (faces whose sides point most nearly opposite ways: a sphere keeps its
 *     two faces, a fin is cut off), the others get their own boundary there;
 *  5. orients each connected component consistently (the orientation most of
 *     its faces have wins); where that is impossible (a Moebius band, Boy's
 *     surface) the gluing edges where the orientations clash are cut;
 *  6. gives each point one vertex per sheet: the faces around it that are
 *     connected through glued edges. The first sheet keeps the point's id,
 *     every other one gets a new vertex (after the input points) at the same
 *     place. Where two faces would still meet along an edge that is not glued
 *     (a sheet that comes back to its own edge), one more edge is cut next to
 *     it, until every pair of vertices bounds at most one glued edge.
 *
 * Vertex ids of the result: input point ids (welded points are left unused),
 * then the extra sheets. PointOfVertex and VertexOfPoint are the maps both
 * ways. Bad input that no repair can fix (NaN coordinates, out-of-range
 * indices, no faces with area) is an error with the same one-line text as
 * SurfaceMesh::Build's.
 */
#ifndef rapMeshRepair_h
#define rapMeshRepair_h

#include "rapSurfaceMesh.h"
#include "vtkRAPFiltersModule.h" // for export macro

#include <string>
#include <vector>

namespace rap
{

/** Default weld tolerance, relative to the bounding-box diagonal. */
constexpr double DefaultWeldTolerance = 1e-9;

/** What a repair changed; Describe() is the one warning line. */
struct VTKRAPFILTERS_EXPORT RepairReport
{
  int WeldedPoints = 0;     ///< points merged into a coincident one
  int ZeroAreaFaces = 0;    ///< dropped: no area, repeated or welded corners
  int DuplicateFaces = 0;   ///< dropped: the same three points as an earlier face
  int NonManifoldEdges = 0; ///< edges of three or more faces
  int SplitPoints = 0;      ///< points given one vertex per sheet
  int OrientationCuts = 0;  ///< edges cut where a component cannot be oriented
  int SeparationCuts = 0;   ///< edges cut so that sheets do not meet along an edge
  int ReorientedFaces = 0;  ///< faces flipped to agree with their neighbours

  bool Empty() const;
  /** "repaired the mesh: welded 240 seam points, dropped 2 duplicate faces, ..." or "". */
  std::string Describe() const;
};

/** The result of RepairTriangles (see the file comment). */
struct VTKRAPFILTERS_EXPORT RepairedTriangles
{
  /** The input points, then one copy of a point for each of its extra sheets. */
  std::vector<Vec3> Points;
  std::vector<Triangle> Triangles;
  /** The input triangle each kept triangle comes from. */
  std::vector<int> Origin;
  /** Per input point: its vertex (welded points share one; split ones: the first sheet). */
  std::vector<int> VertexOfPoint;
  /** Per vertex: the input point it stands for. */
  std::vector<int> PointOfVertex;
  RepairReport Report;
};

/**
 * Repair a triangle soup. weldTolerance is relative to the bounding-box
 * diagonal. Returns false with a one-line error only for input that no
 * repair can fix.
 */
VTKRAPFILTERS_EXPORT bool RepairTriangles(const std::vector<Vec3>& points,
  const std::vector<Triangle>& triangles, RepairedTriangles& out, std::string& error,
  double weldTolerance = DefaultWeldTolerance);

/**
 * Per point its representative: the smallest id among the candidates within
 * tolerance (absolute) of it, chained into clusters; the other points map to
 * themselves. RepairTriangles' welding (step 2), for other stages that must
 * treat points at one place as one (the view choice's crease sides, the flow
 * adjustment's curve edges). withNearby: every other point within tolerance
 * of a candidate joins that candidate's cluster too (without chaining the
 * others among themselves), so that a few places that matter (curve points)
 * find all the mesh's points there at the cost of one grid of the few; the
 * representative is then the smallest id of the whole cluster.
 */
VTKRAPFILTERS_EXPORT std::vector<int> WeldMap(const std::vector<Vec3>& points,
  const std::vector<int>& candidates,
  double tolerance,
  bool withNearby = false);

/**
 * Whether two of the candidate points lie within tolerance (absolute) of each
 * other: the cheap test for seams on a mesh that built cleanly.
 */
VTKRAPFILTERS_EXPORT bool HasCoincidentPoints(
  const std::vector<Vec3>& points, const std::vector<int>& candidates, double tolerance);

/**
 * Whether a built mesh has a face glued to one other face along all three
 * edges (a duplicated lone triangle, which builds as a flat "pillow").
 */
VTKRAPFILTERS_EXPORT bool HasPillowFaces(const SurfaceMesh& mesh);

} // namespace rap

#endif
