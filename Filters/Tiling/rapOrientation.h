/**
 * @class   rap::Orientation
 * @brief   VTK-free sign choice for the tiles: one direction out of a line or
 *          cross field, consistent except on short cuts between singularities.
 *
 * Input: a rap::SurfaceMesh and per vertex one representative d_v (a unit
 * tangent vector) of an N-direction field (N = 1 vector, 2 line, 4 cross; the N
 * directions are d_v turned about the vertex normal by b 2 pi / N, b the
 * "branch"). Plain 3D tangent vectors rather than frame angles: the frames'
 * boundary straightening cannot hold every direction at a convex boundary
 * corner.
 *
 * - Matching: across half-edge h = (i, j), branch b at i continues as branch
 *   b + m_h at j, the branch whose 3D tangent direction is closest. A face whose
 *   matchings do not add up to 0 mod N is a branch face (fractional index, e.g.
 *   a +-1/2 singularity of a line field): no orientation is consistent around it.
 * - In each connected part of the mesh, branches are propagated from one vertex
 *   along the edges (breadth first) without crossing the cut candidates: short
 *   dual paths that join the branch faces to each other or to the boundary (a
 *   Steiner tree of shortest paths, Mehlhorn's construction on the dual graph).
 *   Every cycle the propagation can close then has trivial holonomy, so the
 *   oriented field jumps only on those paths ("cuts", reported) and, on parts
 *   with handles around which the field cannot be oriented, where the breadth
 *   first fronts meet.
 *
 * This orients the field that the stripes (rap::StripeParameterization) tile.
 * Which way the patterns then move, opposite across salient curves, is
 * rap::FlowRegions' choice, made per face on top of it. Branches are kept per
 * face corner (a corner's branch differs from its vertex's only next to cuts).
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
  };

  /**
   * directions: one unit tangent vector per mesh vertex. Returns false with an
   * error on bad input (wrong sizes, symmetry not 1, 2 or 4).
   */
  bool Compute(const SurfaceMesh& mesh, const std::vector<Vec3>& directions,
    const Options& options, std::string& error);

  int Symmetry() const { return this->N; }
  /** Connected parts of the mesh (faces joined across interior edges). */
  int NumberOfComponents() const { return this->ComponentCount; }
  int FaceComponent(int f) const { return this->Components[f]; }
  /** Branch of corner k of face f: the oriented direction there is Direction(v, b). */
  int CornerBranch(int f, int k) const { return this->Corners[3 * f + k]; }
  /** Branch of vertex v: that of its corner in its first fan face. */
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
   * Cuts: interior edges across which the oriented direction jumps, with the
   * jump in units of 2 pi / N, and the length of the cut curve (through the
   * faces: the distance between the centres of each cut edge's two faces).
   */
  const std::vector<int>& CutEdges() const { return this->Cuts; }
  const std::vector<int>& CutTurns() const { return this->CutJumps; }
  double CutLength() const { return this->CutTotal; }
  ///@}

private:
  /** Edge and half-edge matchings of the branches, and the branch faces. */
  void MatchBranches(const SurfaceMesh& mesh);
  /** Each component's corners (OrientComponent), after FindComponents. */
  void OrientComponents(const SurfaceMesh& mesh);
  void FindComponents(const SurfaceMesh& mesh);
  void OrientComponent(const SurfaceMesh& mesh, const BigVector<int>& faces, int component);
  void MarkSteinerCuts(const SurfaceMesh& mesh, const BigVector<int>& faces);
  void FindCuts(const SurfaceMesh& mesh);

  int N = 2;
  int ComponentCount = 0;
  int BranchFaceCount = 0;
  double CutTotal = 0.0;
  // Per vertex, edge or half-edge: huge-page memory, whose first touch is cheap.
  BigVector<Vec3> Directions;
  BigVector<int> EdgeMatchings;
  BigVector<int> HalfEdgeMatchings;
  BigVector<int> OrientedMatchings;
  BigVector<char> BranchFaces;
  BigVector<int> Components;
  BigVector<int> Corners;
  BigVector<int> VertexBranches;
  std::vector<int> Cuts;
  std::vector<int> CutJumps;
  // Work arrays of the propagation.
  BigVector<char> Blocked;
  BigVector<int> Stamp;
  BigVector<int> FaceLocal;
  BigVector<int> VertexLocal;
};

} // namespace rap

#endif
