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
 * Boundary edges are never flipped: their single cotangent is negative only
 * opposite an obtuse angle (rap::FieldConnection clamps that at zero).
 *
 * An edge counts as non-Delaunay when cot a + cot b < -Tolerance (1e-9):
 * the rectangles of a grid split along a diagonal have cot a + cot b = 0 up
 * to round-off, and flipping those would change nothing but the run time.
 * When no edge needs a flip, nothing is stored: NumberOfFlips() is 0 and the
 * mesh's own edges, weights and spoke angles are the answer.
 *
 * Storage mirrors rap::SurfaceMesh: half-edge h = 3 f + k runs from corner k
 * of triangle f to corner k + 1; edge ids are the mesh's (a flip replaces
 * edge e by a new edge with the same id). Per edge its length; per half-edge
 * its twin, the corner angle at its tail (the corner it leaves) and its
 * direction at its tail.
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

  /** Flips made; 0 means the mesh itself is Delaunay and nothing is stored. */
  int NumberOfFlips() const { return this->Flips; }
  /** Interior edges still not Delaunay (only where a flip would make a loop). */
  int NumberOfNonDelaunayEdges() const;

  /** One intrinsic edge, as the connection Laplacian reads it. */
  struct Edge
  {
    int A, B;
    /** Raw direction angles (signposts) of the edge at A (towards B) and at B. */
    double AngleA, AngleB;
    /** (cot a + cot b) / 2, one term on the boundary; the mesh's own on untouched edges. */
    double Weight;
  };
  /** Edge e (0 <= e < mesh.NumberOfEdges()); needs NumberOfFlips() > 0. */
  Edge GetEdge(int e) const;

  ///@{
  /** The triangulation itself (needs NumberOfFlips() > 0). */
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
  bool IsDelaunay(int e) const;
  bool Flip(int e);
  void SetCornerAngles(int f);
  void Initialise();

  const SurfaceMesh& Mesh;
  int Flips = 0;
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
