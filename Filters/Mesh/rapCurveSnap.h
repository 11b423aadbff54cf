/**
 * @class   rap::CurveSnap
 * @brief   VTK-free placement of curve points on a SurfaceMesh: the one
 *          snapper of vtkTensorFieldPropagate and vtkRAPOrient.
 *
 * A salient curve is a polyline on or near the surface. The filters sample
 * it (every half mean edge length) and give each sample to a mesh vertex, by
 * one of two rules:
 *  - NearestCorner (vtkTensorFieldPropagate, where a sample constrains a
 *    vertex): among the faces as near to the sample as the nearest one
 *    (within a slack of 1e-9 (distance + half the mean edge length)), the
 *    corner nearest to the sample; near-ties (within the slack) go to the
 *    smaller vertex id, so that rounding cannot change the choice;
 *  - NearestVertex (vtkRAPOrient, which follows the curves along edges
 *    through the vertices its samples snap to, see rap::CurveEdges): the
 *    vertex nearest to the sample, exact ties to the smaller id.
 * Nearest gives the distance of a point from the surface, for the filters'
 * tolerance checks.
 *
 * Curves made on the mesh (vtkCrestLines: every point on a mesh edge or
 * vertex, every segment inside one triangle) need no search: a
 * MeshLocation per curve point gives SegmentFace, the face that holds a
 * segment, and the rules are then evaluated on that face and the faces
 * around it (NearestCornerOnFace, NearestVertexAroundFace). The results are
 * those of the searches unless another part of the surface passes nearer to
 * the sample (two sheets that nearly touch): the sample then stays on the
 * sheet its curve was made on, where a search would jump to the other.
 *
 * Other curves (a user's polylines, or curve points whose location does not
 * fit this mesh) are searched for in bounding-volume hierarchies (median
 * splits, four items per leaf) over the faces and over the vertices, each
 * built on first use, so a filter whose curves all carry their location
 * builds no face hierarchy. Queries are const and keep no state: they may
 * run in parallel once the hierarchies exist (BuildFaceIndex,
 * BuildVertexIndex).
 */
#ifndef rapCurveSnap_h
#define rapCurveSnap_h

#include "rapSurfaceMesh.h"
#include "vtkRAPFiltersModule.h" // for export macro

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace rap
{

/**
 * Where a curve point lies on a mesh: (1 - Weight) Point(A) + Weight Point(B)
 * on the edge between vertices A and B, or on vertex A (B == A, Weight 0).
 * A < 0: unknown.
 */
struct MeshLocation
{
  int A = -1;
  int B = -1;
  double Weight = 0.0;
  bool IsKnown() const { return this->A >= 0; }
};

class VTKRAPFILTERS_EXPORT CurveSnap
{
public:
  /** The mesh must outlive this object. */
  explicit CurveSnap(const SurfaceMesh& mesh);
  CurveSnap(SurfaceMesh&&) = delete;
  ~CurveSnap();
  CurveSnap(const CurveSnap&) = delete;
  CurveSnap& operator=(const CurveSnap&) = delete;

  /** A face and a point's distance from it (Face -1: none within the search radius). */
  struct SurfacePoint
  {
    int Face = -1;
    double Distance = HUGE_VAL;
  };

  /**
   * The face nearest to x and x's distance from the surface, searching up to
   * maxDistance (Face -1 and Distance HUGE_VAL when no face is that near).
   */
  SurfacePoint Nearest(const Vec3& x, double maxDistance = HUGE_VAL) const;

  /**
   * vtkTensorFieldPropagate's rule (see the class description): the vertex,
   * and in distance x's distance from the surface; -1 when no face is within
   * maxDistance.
   */
  int NearestCorner(const Vec3& x, double& distance, double maxDistance = HUGE_VAL) const;
  /**
   * The same for a point that lies on face `face` or next to it: only that
   * face and the faces that share a corner with it are looked at.
   */
  int NearestCornerOnFace(const Vec3& x, int face, double& distance) const;
  /**
   * The faces that share a corner with face `face` (it among them), each
   * once: what NearestCornerOnFace and DistanceAroundFace look at. Samples
   * of one segment share them: find them once (FacesAround) and give them to
   * NearestCornerAmong, which is NearestCornerOnFace on these faces.
   */
  void FacesAround(int face, std::vector<int>& faces) const;
  int NearestCornerAmong(const Vec3& x, const std::vector<int>& faces, double& distance) const;
  /** The distance of x from face `face` and the faces that share a corner with it. */
  double DistanceAroundFace(const Vec3& x, int face) const;

  /**
   * vtkRAPOrient's rule: the vertex nearest to x, exact ties to the smaller
   * id (-1 for a mesh without used vertices).
   */
  int NearestVertex(const Vec3& x) const;
  /**
   * The same for a point that lies on face `face` or next to it: the nearest
   * corner of that face and the faces that share a corner with it.
   */
  int NearestVertexAroundFace(const Vec3& x, int face) const;

  ///@{
  /**
   * Curves made on the mesh. LocationFace: a face that holds the location
   * (-1 when it is not on the mesh: no such edge). SegmentFace: the face
   * that holds the segment between two locations (both on its edges or
   * corners), or -1 when there is none (the segment is not on the mesh).
   * LocationPoint: the point a location stands for.
   */
  int LocationFace(const MeshLocation& location) const;
  int SegmentFace(const MeshLocation& a, const MeshLocation& b) const;
  Vec3 LocationPoint(const MeshLocation& location) const;
  ///@}

  ///@{
  /** Build the hierarchies now (queries build them when they first need them). */
  void BuildFaceIndex() const;
  void BuildVertexIndex() const;
  ///@}

  /** The mesh the curves are put on. */
  const SurfaceMesh& GetMesh() const { return this->Mesh; }

  /** The slack of NearestCorner for a point at this distance from the surface. */
  double Slack(double distance) const { return 1e-9 * (distance + this->HalfEdge); }

private:
  class Hierarchy;
  double FaceDistance(const Vec3& x, int face) const;
  // The NearestCorner choice among faces with their distances.
  int ChooseCorner(
    const Vec3& x, const std::vector<std::pair<int, double>>& faces, double& distance) const;

  const SurfaceMesh& Mesh;
  double HalfEdge;
  mutable std::unique_ptr<Hierarchy> Faces;
  mutable std::unique_ptr<Hierarchy> Vertices;
};

/**
 * @class   rap::CurveEdges
 * @brief   Salient curves as walks along mesh edges: vtkRAPOrient's curves.
 *
 * Each polyline is sampled at its points and every half mean edge length
 * between them, and each sample goes to a vertex: a sample whose curve
 * carries its mesh location (MeshLocation, as vtkCrestLines' curves do) to
 * the nearest corner of the faces around the face that holds it
 * (CurveSnap::NearestVertexAroundFace), which keeps it on its own sheet
 * where two sheets of the surface nearly touch; any other sample to the
 * nearest vertex (CurveSnap::NearestVertex). Consecutive vertices are joined
 * by the shortest path along edges that are not blocked (the diagonals of
 * quad cells), within 4 times their distance plus 4 mean edge lengths.
 *
 * Where no such path exists (a curve that jumps between sheets or
 * components) the curve is split: the walk so far is kept and a new one
 * starts at the next vertex; NumberOfGaps counts these splits. Snapped
 * samples of a curve that runs between two rows of vertices go back and
 * forth; a walk drops such short loops (a -> b -> a, or round a few edges
 * back to a vertex it just left), so that each walk is one simple path:
 * spurs would be open ends, and small loops junctions, that the curve does
 * not have. A closed curve's walk may return to its first vertex.
 *
 * A sample farther than the tolerance from the surface is an error (its
 * distance is measured on the faces around its vertex and, where that is
 * not near enough, around the vertex's neighbours).
 */
class VTKRAPFILTERS_EXPORT CurveEdges
{
public:
  /**
   * blocked: per mesh edge, non-zero where no curve may run (empty: none).
   * curveTolerance: how far a sample may be from the surface, as a share of
   * the mesh's bounding-box diagonal (vtkRAPOrient's CurveTolerance).
   * The snapper (and its mesh) must outlive this object.
   */
  CurveEdges(const CurveSnap& snap, std::vector<char> blocked, double curveTolerance);

  /**
   * Adds one polyline; locations is empty or holds one per point (unknown
   * ones allowed). False with a one-line error when a sample is farther than
   * the tolerance from the surface.
   */
  bool AddPolyline(const std::vector<Vec3>& points, const std::vector<MeshLocation>& locations,
    std::string& error);

  /**
   * Per mesh edge: +1 where a curve runs along the edge's half-edge
   * SurfaceMesh::EdgeHalfEdgeOf(e), -1 where it runs against it, 0 off the
   * curves.
   */
  const std::vector<signed char>& GetEdges() const { return this->Edges; }
  /** Places where a curve could not be followed along the edges and was split. */
  int NumberOfGaps() const { return this->Gaps; }

private:
  int Snap(const Vec3& x, int face, std::string& error) const;
  bool Join(int a, int b, std::vector<int>& path) const;
  void Step(int v);
  void Finish();

  const CurveSnap& Snapper;
  const SurfaceMesh& Mesh;
  std::vector<char> Blocked;
  double Share;
  double Tolerance;
  std::vector<signed char> Edges;
  int Gaps = 0;
  std::vector<int> Walk;
  std::vector<int> Position; // per vertex: its place in Walk, or -1
};

/**
 * The one wording of a curve point too far from the surface, for every stage
 * that snaps curves (vtkRAPOrient through CurveEdges, vtkTensorFieldPropagate):
 * "<distance> from the surface, farther than the tolerance <share * diagonal>
 * (CurveTolerance <share> of the bounding-box diagonal)".
 */
VTKRAPFILTERS_EXPORT std::string CurveTooFar(double distance, double share, double diagonal);

/**
 * The point of triangle abc nearest to p (Ericson, Real-Time Collision
 * Detection, 5.1.5: by the Voronoi regions of the corners and edges).
 */
VTKRAPFILTERS_EXPORT Vec3 ClosestOnTriangle(
  const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

} // namespace rap

#endif
