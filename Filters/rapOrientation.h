/**
 * @class   rap::Orientation
 * @brief   VTK-free sign choice: one direction out of a line or cross field,
 *          consistent inside regions, turned by a constant across salient curves.
 *
 * Input: a rap::SurfaceMesh, per vertex one representative d_v (a unit
 * tangent vector) of an N-direction field (N = 1 vector, 2 line, 4 cross; the N
 * directions are d_v turned about the vertex normal by b 2 pi / N, b the
 * "branch"), and optionally the mesh edges that lie on salient curves. Plain 3D
 * tangent vectors rather than frame angles: the frames' boundary straightening
 * cannot hold every direction at a convex boundary corner.
 *
 * - Matching: across half-edge h = (i, j), branch b at i continues as branch
 *   b + m_h at j, the branch whose 3D tangent direction is closest. A face whose
 *   matchings do not add up to 0 mod N is a branch face (fractional index, e.g.
 *   a +-1/2 singularity of a line field): no orientation is consistent around it.
 * - Regions: connected components of faces not separated by curve edges.
 * - Inside a region, branches are propagated from one vertex along the edges
 *   (breadth first) without crossing the cut candidates: the region boundary and
 *   short dual paths that join the branch faces to each other or to the boundary
 *   (a Steiner tree of shortest paths, Mehlhorn's construction on the dual graph).
 *   Every cycle the propagation can close then has trivial holonomy, so the
 *   oriented field jumps only on those paths ("cuts", reported) and, on regions
 *   with handles around which the field cannot be oriented, where the breadth
 *   first fronts meet.
 * - Across curves: every region gets a global turn g_R in Z_N chosen so that, at
 *   as many curve vertices as possible, the branch on the higher-numbered region
 *   side is the lower side's plus BoundaryTurn (N / 2 by default: opposite
 *   directions). Exact by enumeration for small region graphs, greedy with local
 *   search otherwise.
 *
 * Branches are kept per face corner, because a vertex on a curve belongs to two
 * regions and has one direction in each.
 */
#ifndef rapOrientation_h
#define rapOrientation_h

#include "rapHugePages.h" // for BigVector
#include "rapSurfaceMesh.h"
#include "vtkRAPFiltersModule.h" // for export macro

#include <string>
#include <vector>

namespace rap
{

class VTKRAPFILTERS_EXPORT Orientation
{
public:
  struct Options
  {
    /** 1, 2 or 4. */
    int Symmetry = 2;
    /** Turn across salient curves in units of 2 pi / N; -1 means N / 2 (opposite). */
    int BoundaryTurn = -1;
  };

  /**
   * directions: one unit tangent vector per mesh vertex. curveEdges: one flag per mesh edge
   * (non-zero on a salient curve), or empty. Returns false with an error on bad
   * input (wrong sizes, symmetry not 1, 2 or 4).
   */
  bool Compute(const SurfaceMesh& mesh, const std::vector<Vec3>& directions,
    const std::vector<char>& curveEdges, const Options& options, std::string& error);

  int Symmetry() const { return this->N; }
  int NumberOfRegions() const { return this->RegionCount; }
  int FaceRegion(int f) const { return this->Regions[f]; }
  /** Branch of corner k of face f: the oriented direction there is Direction(v, b). */
  int CornerBranch(int f, int k) const { return this->Corners[3 * f + k]; }
  /** Branch of vertex v for per-point output: that of its first fan face's region. */
  int VertexBranch(int v) const { return this->VertexBranches[v]; }
  /** The representative of vertex v turned by branch b (unit, tangent). */
  Vec3 Direction(const SurfaceMesh& mesh, int v, int b) const;
  /** Oriented direction of vertex v: Direction(v, VertexBranch(v)). */
  Vec3 OrientedDirection(const SurfaceMesh& mesh, int v) const
  {
    return this->Direction(mesh, v, this->VertexBranches[v]);
  }
  /** Matching m_h of half-edge h between the representatives (see the class comment). */
  int Matching(int h) const { return this->HalfEdgeMatchings[h]; }
  /**
   * Matching of half-edge h = (i, j) between the oriented vertex directions: the
   * oriented direction of i continues as that of j turned by this many 2 pi / N.
   */
  int OrientedMatching(int h) const { return this->OrientedMatchings[h]; }
  /** Face around which no orientation is consistent (fractional index). */
  bool IsBranchFace(int f) const { return this->BranchFaces[f] != 0; }
  int NumberOfBranchFaces() const { return this->BranchFaceCount; }

  ///@{
  /**
   * Cuts: interior edges of a region across which the oriented direction jumps,
   * with the jump in units of 2 pi / N, and the length of the cut curve (through
   * the faces: the distance between the centres of each cut edge's two faces).
   */
  const std::vector<int>& CutEdges() const { return this->Cuts; }
  const std::vector<int>& CutTurns() const { return this->CutJumps; }
  double CutLength() const { return this->CutTotal; }
  ///@}

  /** Fraction of curve vertex votes that got the wanted turn (1 without curves). */
  double BoundaryAgreement() const { return this->Agreement; }

private:
  void FindRegions(const SurfaceMesh& mesh, const std::vector<char>& curveEdges);
  void OrientRegion(const SurfaceMesh& mesh, const BigVector<int>& faces, int region,
    const std::vector<char>& curveEdges);
  void MarkSteinerCuts(
    const SurfaceMesh& mesh, const BigVector<int>& faces, const std::vector<char>& curveEdges);
  void TurnRegions(const SurfaceMesh& mesh, int turn);
  void FindCuts(const SurfaceMesh& mesh, const std::vector<char>& curveEdges);
  bool IsRegionBoundary(const SurfaceMesh& mesh, int h, const std::vector<char>& curveEdges) const;

  int N = 2;
  int RegionCount = 0;
  int BranchFaceCount = 0;
  double CutTotal = 0.0;
  double Agreement = 1.0;
  // Per vertex, edge or half-edge: huge-page memory, whose first touch is cheap.
  BigVector<Vec3> Directions;
  BigVector<int> EdgeMatchings;
  BigVector<int> HalfEdgeMatchings;
  BigVector<int> OrientedMatchings;
  BigVector<char> BranchFaces;
  BigVector<int> Regions;
  BigVector<int> Corners;
  BigVector<int> VertexBranches;
  std::vector<int> Cuts;
  std::vector<int> CutJumps;
  // Work arrays of the region propagation.
  BigVector<char> Blocked;
  BigVector<int> Stamp;
  BigVector<int> FaceLocal;
  BigVector<int> VertexLocal;
};

} // namespace rap

#endif
