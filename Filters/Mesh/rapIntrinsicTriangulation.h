/**
 * @class   rap::IntrinsicTriangulation
 * @brief   The intrinsic Delaunay triangulation of a rap::SurfaceMesh: the
 *          same piecewise-flat surface and the same vertices, with edges
 *          flipped (using edge lengths only) until every interior edge is
 *          Delaunay, so that every cotangent weight is non-negative.
 *
 * Why: the cotangent weight (cot a + cot b) / 2 of an edge is negative where
 * its two opposite angles a, b sum to more than pi. A scanned mesh whose
 * triangles reach 179 degrees has thousands of such edges, and its connection
 * Laplacian is indefinite. An intrinsic flip replaces edge ab of the triangles
 * abc and bad by the straight line cd across the two triangles laid flat:
 * the surface does not move, no vertex is added or removed, and flipping
 * non-Delaunay edges terminates with every interior edge satisfying
 * a + b <= pi (Bobenko and Springborn 2007; Sharp, Soliman and Crane,
 * "Navigating intrinsic triangulations", 2019; shared/docs/algorithms.md
 * section 8). Such an edge's quad is always convex at a and b (their angles
 * sum to less than pi), so every non-Delaunay edge can be flipped; the one
 * exception kept is a flip that would join a vertex to itself (c == d).
 * Boundary edges cannot be flipped, and the single cotangent of one opposite
 * an obtuse angle (a needle lying along the boundary) is negative: such an
 * edge is split at the foot of the altitude from the opposite vertex, which
 * leaves two right angles there (intrinsic Delaunay refinement, as in Sharp
 * and Crane's work, restricted to the boundary), and flips follow. The
 * inserted vertices lie on the straight boundary edges (angle sum pi); the
 * connection eliminates them exactly (rap::FieldConnection). Splits are
 * capped at four per boundary edge (sharp boundary corners can cascade); what
 * the cap leaves is clamped at zero weight.
 *
 * An edge counts as non-Delaunay when cot a + cot b < -Tolerance (1e-9):
 * the rectangles of a grid split along a diagonal have cot a + cot b = 0 up
 * to round-off, and flipping those would change nothing but the run time.
 * When no edge needs a flip or a split, nothing is stored: IsMesh() is true
 * and the mesh's own edges, weights and spoke angles are the answer.
 *
 * Storage mirrors rap::SurfaceMesh: half-edge h = 3 f + k runs from corner k
 * of triangle f to corner k + 1; edge ids start with the mesh's (a flip
 * replaces edge e by a new edge with the same id, a split adds two edges and
 * a face), vertex ids with the mesh's (inserted ones follow). Per edge its
 * length; per half-edge its twin, the corner angle at its tail (the corner it
 * leaves) and its direction at its tail.
 *
 * Directions along edges ("signposts", Sharp et al.). Half-edge h stores the
 * angle of its direction at v = From(h), counter-clockwise from v's first
 * spoke in the intrinsic metric: raw radians in [0, Theta_v), Theta_v the
 * angle sum (0 for the outgoing boundary edge of a boundary vertex, Theta_v
 * for the incoming one). Initially these are the running sums of corner
 * angles around the mesh's fans, that is SurfaceMesh::SpokeAngle divided by
 * SurfaceMesh::AngleScale. In a counter-clockwise triangle (v, w, u) the
 * direction to u follows the direction to w by the corner angle at v; so a
 * flip keeps every other direction and gives the new edge c->d the angle of
 * c->a plus the new corner angle at c in triangle (c, a, d), and d->c the
 * angle of d->b plus the corner angle at d in (d, b, c) (mod Theta inside).
 *
 * Transport across an intrinsic edge (what the connection Laplacian needs;
 * derived). The vertex frames do not change: they are the mesh's, a frame
 * angle being s_v times a raw angle (s_v = 2 pi / Theta_v inside, see
 * rap::FieldConnection at the boundary). An intrinsic edge ij is a straight
 * segment of the flattened surface, so the transport along it keeps a
 * direction's angle to the segment, whose direction is theta_i(ij) at i and
 * theta_j(ji) + pi at j: rho_ij = theta_j(ji) + pi - theta_i(ij), with
 * theta = s * signpost - the formula the mesh uses for its own edges, which
 * is also what the signposts give on every edge that no flip touched. The
 * field stays a set of values in the same vertex frames, so indices and
 * outputs are still computed on the input's triangles.
 */
#ifndef rapIntrinsicTriangulation_h
#define rapIntrinsicTriangulation_h

#include "rapSurfaceMesh.h"
#include "vtkRAPFiltersModule.h" // for export macro

#include <vector>

namespace rap
{

class VTKRAPFILTERS_EXPORT IntrinsicTriangulation
{
public:
  /** Slack of the Delaunay test: flip when cot a + cot b < -Tolerance. */
  static constexpr double Tolerance = 1e-9;

  /**
   * Flip the mesh's triangulation to an intrinsic Delaunay one. The mesh
   * needs a Full build (corner angles, angle sums, cotangent weights) and
   * must outlive this object.
   */
  explicit IntrinsicTriangulation(const SurfaceMesh& mesh);
  IntrinsicTriangulation(SurfaceMesh&&) = delete;

  /** Nothing needed a flip or a split: the mesh is its own triangulation, nothing is stored. */
  bool IsMesh() const { return this->Faces.empty(); }
  /** Flips made. */
  int NumberOfFlips() const { return this->Flips; }
  /** Vertices inserted on boundary edges (ids from the mesh's vertex count on). */
  int NumberOfInsertedVertices() const { return this->Inserted; }
  int NumberOfVertices() const { return this->Mesh.NumberOfVertices() + this->Inserted; }
  int NumberOfEdges() const;
  /**
   * Edges still not Delaunay: interior ones only where a flip would make a
   * loop, boundary ones opposite an obtuse angle only where the cap stopped.
   */
  int NumberOfNonDelaunayEdges() const;
  /** Angle sum (raw radians) and boundary flag of any vertex, inserted ones included. */
  double AngleSum(int v) const;
  bool IsBoundaryVertex(int v) const;
  /** Where vertex v is in space (inserted ones lie on the mesh's boundary edges). */
  Vec3 InsertedPoint(int v) const;

  /** One intrinsic edge, as the connection Laplacian reads it. */
  struct Edge
  {
    int A, B;
    /** Raw direction angles (signposts) of the edge at A (towards B) and at B. */
    double AngleA, AngleB;
    /** (cot a + cot b) / 2, one term on the boundary; the mesh's own on untouched edges. */
    double Weight;
  };
  /** Edge e (0 <= e < NumberOfEdges()); needs !IsMesh(). */
  Edge GetEdge(int e) const;

  ///@{
  /** The triangulation itself (needs !IsMesh()). */
  int NumberOfFaces() const { return static_cast<int>(this->Faces.size()); }
  const Triangle& Face(int f) const { return this->Faces[f]; }
  int From(int h) const { return this->Faces[h / 3][h % 3]; }
  int To(int h) const { return this->Faces[h / 3][(h % 3 + 1) % 3]; }
  int Twin(int h) const { return this->Twins[h]; }
  double Length(int h) const { return this->Lengths[this->Edges[h]]; }
  /** Interior angle at the tail of h (corner h % 3 of face h / 3). */
  double CornerAngle(int h) const { return this->Angles[h]; }
  /** Raw direction angle of h at its tail (see the class comment). */
  double Signpost(int h) const { return this->Signposts[h]; }
  /** Cotangent of the angle opposite h in its face. */
  double OppositeCotan(int h) const;
  ///@}

private:
  /** Where an inserted vertex is: at fraction T from vertex A to vertex B. */
  struct Insertion
  {
    int A, B;
    double T;
  };
  bool IsDelaunay(int e) const;
  bool Flip(int e);
  void Split(int h, std::vector<int>& pending, std::vector<char>& queued);
  void Enqueue(int e, std::vector<int>& pending, std::vector<char>& queued);
  void FlipAll(std::vector<int>& pending, std::vector<char>& queued);
  void RefineBoundary(int cap, std::vector<int>& pending, std::vector<char>& queued);
  double WrapAt(int v, double angle) const;
  void SetCornerAngles(int f);
  void Initialise();

  const SurfaceMesh& Mesh;
  int Flips = 0;
  int Inserted = 0;
  std::vector<Insertion> Insertions;
  std::vector<Triangle> Faces;
  std::vector<int> Twins;
  std::vector<int> Edges;
  std::vector<int> EdgeHalfEdges;
  std::vector<double> Lengths;
  std::vector<double> Angles;
  std::vector<double> Signposts;
  /** Per face: made by a flip (its weights come from lengths, not the mesh). */
  std::vector<char> Changed;
};

} // namespace rap

#endif
