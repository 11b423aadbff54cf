/**
 * @class   rap::SurfaceMesh
 * @brief   VTK-free triangle mesh with half-edge connectivity and intrinsic
 *          vertex tangent frames, shared by every vtkRAP algorithm.
 *
 * Half-edge h = 3 f + k runs from corner k of triangle f to corner k+1; its
 * twin is the opposite half-edge of the neighbouring triangle (-1 on the
 * boundary). Each vertex keeps its one-ring as "spokes" in counter-clockwise
 * order (seen from the outward side of a consistently oriented mesh): for a
 * boundary vertex the fan starts and ends on its two boundary edges.
 *
 * Vertex tangent frames follow Knoeppel et al. 2013 (see
 * shared/docs/algorithms.md section 2): spoke k has angle
 * theta_k = s * sum_{m<k} alpha_m, with alpha the corner angles of the fan and
 * s = 2 pi / Theta (interior) or pi / Theta (boundary), Theta the angle sum.
 * A tangent direction is one real angle in that frame, and the transport
 * across edge ij is rho_ij = theta_j(ji) + pi - theta_i(ij).
 *
 * Build() validates: NaN or infinite coordinates, out-of-range indices,
 * repeated corners, non-manifold edges (three or more triangles) and
 * non-manifold vertices (more than one fan) are errors (rap::RepairTriangles,
 * which rap::PolyDataMesh runs for the VTK filters, makes users' meshes
 * acceptable first). Triangles that are
 * oriented inconsistently with a neighbour are flipped (reported in
 * FlippedTriangles()); zero-area triangles are dropped (reported in
 * DroppedTriangles()), because their cotangent weights do not exist.
 *
 * Build levels: BuildLevel::Full (the default) computes everything below.
 * BuildLevel::Topology stops after the connectivity, the fans, the face
 * normals and areas and the mean edge length, which is all that the
 * curvature and crest line filters read; it skips the corner angles,
 * cotangent weights, vertex normals, areas and angle sums and the intrinsic
 * vertex frames (about half the time and memory of a build on big meshes).
 * Validation, flips and drops are the same at both levels. CompleteGeometry()
 * turns a Topology build into a Full one with identical results.
 */
#ifndef rapSurfaceMesh_h
#define rapSurfaceMesh_h

#include "rapHugePages.h"
#include "vtkRAPFiltersModule.h" // for export macro

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <complex>
#include <string>
#include <vector>

namespace rap
{

using Vec3 = Eigen::Vector3d;
using Triangle = std::array<int, 3>;

/**
 * v turned by k 2 pi / n (n = 1, 2 or 4) about the unit normal: exact, and
 * without a sine (the turns of N-direction fields between regions).
 */
inline Vec3 Turned(const Vec3& v, const Vec3& normal, int k, int n)
{
  switch ((k * (4 / n)) & 3)
  {
    case 0:
      return v;
    case 1:
      return normal.cross(v);
    case 2:
      return -v;
    default:
      return -normal.cross(v);
  }
}

class VTKRAPFILTERS_EXPORT SurfaceMesh
{
public:
  /** How much of the geometry Build() computes (see the class description). */
  enum class BuildLevel
  {
    Topology,
    Full
  };

  /**
   * Build the mesh. Returns false and sets error (one line) on bad input.
   * Indices in triangles refer to points. After success, face f of this mesh
   * is input triangle OriginalTriangle(f).
   */
  bool Build(std::vector<Vec3> points, std::vector<Triangle> triangles, std::string& error,
    BuildLevel level = BuildLevel::Full);

  /** The level of the last successful Build() (or CompleteGeometry()). */
  BuildLevel GetBuildLevel() const { return this->Level; }
  /** Compute what a Topology build left out; nothing to do after a Full one. */
  void CompleteGeometry();

  /**
   * Move every vertex (points has one per vertex; false and nothing changed
   * otherwise) and recompute the geometry of the build level, keeping the
   * connectivity: a smoothed copy of a mesh, for instance. Triangles that the
   * move makes degenerate stay, with zero area and a zero normal (so a Full
   * build's cotangent weights want a move that keeps every triangle whole).
   */
  bool MovePoints(std::vector<Vec3> points);

  int NumberOfVertices() const { return static_cast<int>(this->Points.size()); }
  int NumberOfFaces() const { return static_cast<int>(this->Triangles.size()); }
  int NumberOfEdges() const { return static_cast<int>(this->EdgeHalfEdge.size()); }
  int NumberOfBoundaryEdges() const;
  /** Euler characteristic V - E + F (vertices unused by any triangle excluded). */
  int EulerCharacteristic() const;
  /** Connected components of faces: per-face component id; returns the count. */
  int FaceComponents(std::vector<int>& faceComponent) const;

  const Vec3& Point(int v) const { return this->Points[v]; }
  const std::vector<Vec3>& GetPoints() const { return this->Points; }
  const Triangle& Face(int f) const { return this->Triangles[f]; }
  const std::vector<Triangle>& GetTriangles() const { return this->Triangles; }
  int OriginalTriangle(int f) const { return this->FaceOrigin[f]; }
  int FlippedTriangles() const { return this->NumberFlipped; }
  int DroppedTriangles() const { return this->NumberDropped; }
  /** Vertices referenced by no (kept) triangle. */
  int IsolatedVertices() const { return this->NumberIsolated; }

  ///@{
  /** Half-edge navigation. */
  static int FaceOf(int h) { return h / 3; }
  static int Next(int h) { return 3 * (h / 3) + (h % 3 + 1) % 3; }
  static int Prev(int h) { return 3 * (h / 3) + (h % 3 + 2) % 3; }
  int From(int h) const { return this->Triangles[h / 3][h % 3]; }
  int To(int h) const { return this->Triangles[h / 3][(h % 3 + 1) % 3]; }
  int Twin(int h) const { return this->HalfEdgeTwin[h]; }
  int EdgeOf(int h) const { return this->HalfEdgeEdge[h]; }
  /** One half-edge of edge e (the one with the smaller face index). */
  int EdgeHalfEdgeOf(int e) const { return this->EdgeHalfEdge[e]; }
  /** Half-edge from a to b, or -1 when there is none. */
  int FindHalfEdge(int a, int b) const;
  ///@}

  ///@{
  /**
   * The one-ring of vertex v: spokes (neighbour vertices) counter-clockwise.
   * SpokeFace(v, k) is the face between spoke k and k+1 (k+1 taken cyclically
   * for interior vertices); boundary vertices have one spoke more than faces.
   */
  int NumberOfSpokes(int v) const { return this->SpokeStart[v + 1] - this->SpokeStart[v]; }
  int NumberOfFanFaces(int v) const
  {
    return this->NumberOfSpokes(v) - (this->Boundary[v] ? 1 : 0);
  }
  int Spoke(int v, int k) const { return this->SpokeVertex[this->SpokeStart[v] + k]; }
  int SpokeFace(int v, int k) const { return this->SpokeFaceIds[this->SpokeStart[v] + k]; }
  /** Angle of spoke k in the vertex frame (radians, in [0, 2 pi) or [0, pi]). */
  double SpokeAngle(int v, int k) const { return this->SpokeTheta[this->SpokeStart[v] + k]; }
  /** Index of the spoke of v that points to vertex w, or -1. */
  int SpokeIndex(int v, int w) const;
  bool IsBoundaryVertex(int v) const { return this->Boundary[v] != 0; }
  /** Vertex used by at least one triangle. */
  bool IsUsedVertex(int v) const { return this->SpokeStart[v + 1] > this->SpokeStart[v]; }
  ///@}

  ///@{
  /**
   * Geometry, computed by Build(). FaceNormal, FaceArea, MeanEdgeLength and
   * BoundsDiagonal exist at every build level; the others, and everything
   * below that uses vertex frames, need a Full build.
   */
  const Vec3& FaceNormal(int f) const { return this->FaceNormals[f]; }
  double FaceArea(int f) const { return this->FaceAreas[f]; }
  /** Angle-weighted unit vertex normal. */
  const Vec3& VertexNormal(int v) const { return this->VertexNormals[v]; }
  /** Sum of the corner angles around v. */
  double AngleSum(int v) const { return this->AngleSums[v]; }
  /** Angle scale s of the vertex frame (2 pi / Theta or pi / Theta). */
  double AngleScale(int v) const { return this->AngleScales[v]; }
  /** Interior angle of face f at its corner k. */
  double CornerAngle(int f, int k) const { return this->CornerAngles[3 * f + k]; }
  /** Cotangent weight (cot a + cot b) / 2 of edge e. */
  double CotanWeight(int e) const { return this->EdgeCotanWeights[e]; }
  /** Barycentric (one third of the incident face areas) area of vertex v. */
  double VertexArea(int v) const { return this->VertexAreas[v]; }
  /** Mean edge length, a natural length scale of the mesh. */
  double MeanEdgeLength() const { return this->MeanEdge; }
  /** Length of the bounding-box diagonal. */
  double BoundsDiagonal() const;
  ///@}

  ///@{
  /**
   * Tangent directions in the intrinsic vertex frame. DirectionAngle converts
   * a 3D vector (projected to the tangent plane) to its frame angle: the
   * tangent-plane angle between two neighbouring projected spokes is mapped
   * linearly onto their frame angles, so each spoke maps to its SpokeAngle.
   * It returns false when the projection vanishes. DirectionVector is the
   * exact inverse: a unit 3D vector in the tangent plane of v.
   */
  bool DirectionAngle(int v, const Vec3& direction, double& angle) const;
  Vec3 DirectionVector(int v, double angle) const;
  /** Orthonormal tangent basis of v: b1 along the projected spoke 0, b2 = n x b1. */
  void TangentBasis(int v, Vec3& b1, Vec3& b2) const;
  ///@}

  /**
   * Transport angle rho for half-edge h (from i = From(h) to j = To(h)):
   * a frame angle phi at i corresponds to phi + rho at j.
   */
  double TransportAngle(int h) const;

  /**
   * Index of an N-direction field around face f, in units of 1/N: the sum of
   * the wrapped jumps of the power representation z (one complex per vertex,
   * z = r exp(i N phi)) around the face, divided by 2 pi. Exact integer.
   */
  int FaceIndex(int f, const std::vector<std::complex<double>>& z, int symmetry) const;

private:
  bool BuildConnectivity(std::string& error);
  /** Numbers and twins the edges, bucket by bucket (half-edges in order, by smaller vertex). */
  bool PairEdges(const BigVector<int>& start, const BigVector<int>& order, std::string& error);
  bool OrientConsistently(std::string& error);
  bool BuildFans(std::string& error);
  /** Vertex v's spokes, walked through the twins from half-edge start; false if no one fan. */
  bool WalkFan(int v, int start, std::string& error);
  void BuildFaceGeometry();
  void BuildVertexGeometry();
  /** Vertex v's angle scale and its spokes' intrinsic (theta) and projected (psi) angles. */
  void BuildSpokeAngles(int v);

  std::vector<Vec3> Points;
  std::vector<Triangle> Triangles;
  BigVector<int> FaceOrigin;
  BigVector<int> HalfEdgeTwin;
  BigVector<int> HalfEdgeEdge;
  BigVector<int> EdgeHalfEdge;

  BigVector<int> SpokeStart;
  BigVector<int> SpokeVertex;
  BigVector<int> SpokeFaceIds;
  BigVector<double> SpokeTheta;
  BigVector<double> SpokePsi;
  BigVector<char> Boundary;

  BigVector<Vec3> FaceNormals;
  BigVector<double> FaceAreas;
  BigVector<Vec3> VertexNormals;
  BigVector<double> AngleSums;
  BigVector<double> AngleScales;
  BigVector<double> CornerAngles;
  BigVector<double> EdgeCotanWeights;
  BigVector<double> VertexAreas;
  double MeanEdge = 0.0;
  BuildLevel Level = BuildLevel::Full;
  int NumberFlipped = 0;
  int NumberDropped = 0;
  int NumberIsolated = 0;
};

/** Wrap an angle to (-pi, pi]. */
VTKRAPFILTERS_EXPORT double WrapAngle(double a);

} // namespace rap

#endif
