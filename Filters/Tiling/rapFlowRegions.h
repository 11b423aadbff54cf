/**
 * @class   rap::FlowRegions
 * @brief   VTK-free choice of the motion direction of every face: continuous
 *          inside regions, turned (opposite, by default) across every salient
 *          curve along its whole length, also where the curves are open.
 *
 * Input: per face the direction its pattern moves along when it keeps its
 * tile (a unit tangent vector a_f, e.g. rap::OrientedTiling's tile direction;
 * the N motions a face can show are a_f turned by t 2 pi / N about its normal,
 * t = 0..N-1), per face a "hole" flag (no pattern there: singular faces), the
 * line field per vertex (for the cost of cuts), and the mesh edges on salient
 * curves.
 *
 * The wanted relation across every interior edge between two patterned faces
 * f, g (a "link"): the same motion (transported across the edge), or across a
 * curve edge the motion turned by BoundaryTurn. This asks for the impossible
 * around some vertices: at the open end of a curve (a line that flips the
 * motion cannot stop at a regular point), at junctions of an odd number of
 * curve edges, and around holes whose field turns by a fraction of a turn
 * (+-1/2 singularities of a line field). These "terminals" (a vertex, or the
 * vertices of a connected set of holes taken together; the mesh boundary is
 * one free terminal) have a holonomy in Z_N, and some links must give up
 * their wanted relation: a set of cuts joining the terminals so that each
 * joined set's holonomies add up to zero, or reach the boundary. That is a
 * minimum T-join (Steiner forest for N = 4) problem; it is solved with
 * Mehlhorn's construction: multi-source Dijkstra from all terminals on the
 * mesh edges, then the cheapest bridges between their Voronoi cells in
 * Kruskal order, merging while a component's holonomy is not zero.
 *
 * Edge costs make the cuts what a viewer can read: an edge along the field
 * costs AlignedCost per unit length, one across it 1 (|sin| of the angle in
 * between, for lines; of twice it, for crosses), so a cut from an open curve's
 * end follows the field like a streamline continuing the curve, until it meets
 * another end, a singularity or the boundary; across such a cut the flows run
 * opposite side by side (a shear boundary, not a collision). Leaving a curve
 * edge without its turn costs CurveWeight per unit length, so curves keep
 * their turn wherever a cut can go around. Within CurveClearance of a curve
 * (but not of the curve ends that cuts leave from) a cut costs up to
 * 1 + NearCurveCost times more, so that continuations do not hug a
 * neighbouring curve and leave a sliver between them. The chosen paths
 * are then routed again near where they run with each edge's cost taken
 * along the mean of its and the previous edge's direction: a cut along the
 * field at an angle to the mesh edges alternates them finely instead of
 * making a staircase of long runs.
 *
 * The turns then come from one breadth-first search over the faces that
 * crosses the chosen cuts last. Regions are the sets of faces joined by links
 * across which the motion is continuous. A region smaller than
 * MinimumRegionArea, or narrower than MinimumRegionWidth (2 area / perimeter),
 * is turned to continue its neighbour with the longest shared boundary (the
 * paper's edge collapse: no region of a handful of faces); then whole
 * regions turn where that gives curves back their turn (a sliver between two
 * curves joined to one side leaves both without; turning the other side
 * restores one). Last, a region that is still too small to show a pattern
 * (below TinyRegionArea or TinyRegionWidth: a pocket of a few faces between a
 * curve and a cut, which the joins above keep for the curve's turn) joins its
 * neighbour in the same way, whatever curve length that costs: on screen it
 * is a speck of a tile, not a side of the curve that a viewer sees moving.
 *
 * A join cannot give a curve its turn back where the small region is a
 * pocket between the curve and a cut a cell or so away (on a mesh whose
 * cells are about a tile, cuts from the ends of close crest lines leave
 * many): the region on the pocket's far side is the one across the curve,
 * so the curve runs inside one region after the join. The cuts are then
 * chosen again (up to Replans times) with the cut edges of every pocket that
 * lost curve length costing what a curve edge costs (CurveWeight), so that
 * the Steiner forest's paths go around them; of the plans, the one that
 * keeps the most curve length (CurveAgreement) is kept, so a replan never
 * keeps less than the first plan. (The streamline continuations are traced
 * as before; only the paths the forest chooses and routes see the cost.)
 * A replan costs a fraction of the first plan, with the same result as
 * planning from scratch: what the dearer edges cannot change is made once
 * (the terminals, the continuations, the searches from the curves, the edge
 * costs off those edges), the bridges' search is made again only for the
 * vertices whose path crossed a newly dear edge (ReuseSearch), a route is
 * searched again only where its search read one, and the replans stop when
 * the cuts come out as before (the same plan again).
 */
#ifndef rapFlowRegions_h
#define rapFlowRegions_h

#include "rapHugePages.h" // for BigVector
#include "rapParallelFor.h" // for ParallelFor
#include "rapSurfaceMesh.h"
#include "vtkRAPFiltersModule.h" // for export macro

#include <string>
#include <vector>

namespace rap
{

struct FlowTerminals;
struct EdgeDijkstra;
struct CutPlanning;

class VTKRAPFILTERS_EXPORT FlowRegions
{
public:
  struct Options
  {
    /** 1, 2 or 4 (1: vectors, nothing to choose; every turn is 0). */
    int Symmetry = 2;
    /** Turn across curves in units of 2 pi / N (-1: N / 2, opposite). See Compute. */
    int BoundaryTurn = -1;
    /** Cost per unit length of a cut along the field (1 across it). */
    double AlignedCost = 0.05;
    /** Cost per unit length of a curve edge without its turn. */
    double CurveWeight = 10.0;
    /** Distance from curves within which cuts cost more (0: no such cost). */
    double CurveClearance = 0.0;
    /** Extra cost factor of a cut on a curve's vertices (falls to 0 at CurveClearance). */
    double NearCurveCost = 2.0;
    /**
     * Longest streamline continuation of an open curve end (0: none; the
     * ends are then joined by the Steiner forest alone).
     */
    double ContinuationLength = 0.0;
    /** Regions smaller than this area join a neighbour (0: none). */
    double MinimumRegionArea = 0.0;
    /** Regions narrower than this (2 area / perimeter) join a neighbour (0: none). */
    double MinimumRegionWidth = 0.0;
    /**
     * Regions smaller or narrower than these are joined to a neighbour last
     * even where that costs curve length (0: none; see the class description).
     */
    double TinyRegionArea = 0.0;
    double TinyRegionWidth = 0.0;
    /**
     * Times the cuts are chosen again around the pockets whose joins lost
     * curve length (0: never; see the class description).
     */
    int Replans = 2;
    /**
     * Whether a replan searches the bridges again only where the dearer
     * edges change the search (true), or all over (false: the same
     * distances, for comparison; see the class description).
     */
    bool ReuseSearch = true;
  };

  /**
   * faceDirections: per face a unit tangent vector (ignored on holes); holes:
   * per face non-zero where there is no pattern (or empty: none); field: per
   * vertex a unit tangent representative of the line field (for the cut
   * costs; or empty: every cut costs 1 per unit length); curveEdges: per edge
   * 0 off the curves, +1 where a curve runs along the edge's half-edge
   * mesh.EdgeHalfEdgeOf(e), -1 where it runs against it (or empty: no curves).
   * Across a curve the motion turns by BoundaryTurn counter-clockwise (about
   * the outward normal) from the curve's left side to its right side.
   * Returns false with an error on bad input (sizes, symmetry).
   * parallelFor runs the independent loops (the cuts' edge costs, the two searches
   * from the curves and from their ends, and the routes; see rapParallelFor.h):
   * the result does not depend on it.
   */
  bool Compute(const SurfaceMesh& mesh, const std::vector<Vec3>& faceDirections,
    const std::vector<char>& holes, const std::vector<Vec3>& field,
    const std::vector<signed char>& curveEdges, const Options& options, std::string& error,
    const ParallelFor& parallelFor = SequentialFor);

  int Symmetry() const { return this->N; }
  /** Turn of face f's motion, in units of 2 pi / N, relative to its direction a_f. */
  int FaceTurn(int f) const { return this->Turns[f]; }
  /** a_f turned by FaceTurn(f) (unit, tangent to f). */
  Vec3 Motion(const SurfaceMesh& mesh, int f) const;
  int NumberOfRegions() const { return this->RegionCount; }
  int FaceRegion(int f) const { return this->Regions[f]; }

  ///@{
  /**
   * Cuts: interior edges between patterned faces, not on a curve, across which
   * the motion turns; the turn in units of 2 pi / N (from FaceOf(h) to its
   * twin's face, h = mesh.EdgeHalfEdgeOf(e)); whether the cut continues a curve
   * (its Steiner component holds the end of a curve) or joins singularities
   * only; and the total length.
   */
  const std::vector<int>& CutEdges() const { return this->Cuts; }
  const std::vector<int>& CutTurns() const { return this->CutTurnValues; }
  const std::vector<char>& CutContinuesCurve() const { return this->CutKinds; }
  double CutLength() const { return this->CutTotal; }
  ///@}

  /** Share of the curves' length (between patterned faces) that has the wanted turn (1 without). */
  double CurveAgreement() const { return this->Agreement; }
  /**
   * CurveAgreement of each plan the last Compute made, the first plan and
   * then its replans in order (the kept one is the largest; see Replans).
   */
  const std::vector<double>& PlanAgreements() const { return this->PlanAgreementValues; }
  /** Terminals found (open curve ends, odd junctions, fractional singularities). */
  int NumberOfTerminals() const { return this->TerminalCount; }
  /** Regions that were joined to a neighbour for being too small or narrow (in the kept plan). */
  int NumberOfMergedRegions() const { return this->MergedCount; }

private:
  void MakeLinks(const SurfaceMesh& mesh, const std::vector<signed char>& curveEdges, int turn);
  /**
   * Plan again with the cut edges of pockets that lost curve length in a
   * join as dear as curve edges (Options::Replans times at most, and no more
   * once the cuts come out as before), keeping the plan that keeps the most
   * curve length.
   */
  void Replan(const SurfaceMesh& mesh, const std::vector<Vec3>& field,
    const std::vector<signed char>& curveEdges, const Options& options,
    const ParallelFor& parallelFor, CutPlanning& planning);
  /** For the chosen cuts: turns, regions, the joins of small ones and Summarise. */
  void Plan(const SurfaceMesh& mesh, const Options& options);
  /**
   * The cuts (Deferred, Continues), avoiding Avoid's edges; planning keeps
   * what the next plan's cuts can reuse (what Avoid does not change).
   */
  void ChooseCuts(const SurfaceMesh& mesh, const std::vector<Vec3>& field,
    const std::vector<signed char>& curveEdges, const Options& options,
    const ParallelFor& parallelFor, CutPlanning& planning);
  void TraceContinuations(const SurfaceMesh& mesh, const std::vector<Vec3>& field,
    const std::vector<signed char>& curveEdges, const Options& options, FlowTerminals& nodes,
    const EdgeDijkstra& nearest);
  void Propagate(const SurfaceMesh& mesh);
  void FindRegions(const SurfaceMesh& mesh);
  /**
   * One pass of joins of the small regions (Regions updated); false when none
   * joined. crowd: any number of them may join one neighbour that is not
   * small itself in a pass (it does not turn), not only one.
   */
  bool MergeSmallRegions(const SurfaceMesh& mesh, const Options& options, bool crowd = false);
  /** The joins of the regions below TinyRegionArea or TinyRegionWidth, after all others. */
  void JoinTinyRegions(const SurfaceMesh& mesh, const Options& options);
  /**
   * The parts of region's faces that faces (a region that joined region)
   * now continues, joined to its part.
   */
  void JoinContinuedParts(const SurfaceMesh& mesh, const std::vector<int>& faces, int region);
  /**
   * Regions after the given regions (with their faces) turned: what
   * FindRegions would give, from the unions across their boundaries only.
   */
  void JoinTurnedRegions(const SurfaceMesh& mesh, const std::vector<int>& turned,
    const std::vector<std::vector<int>>& faces);
  /**
   * The cut edges of a small region that joined a neighbour (Pockets): what
   * the next plan avoids.
   */
  void MarkPocket(const SurfaceMesh& mesh, int region, const std::vector<int>& faces);
  /**
   * The join of small region s (its faces): the neighbour and the turn,
   * neighbour * N + turn (-1: none), that keeps the most curve length on its
   * boundary, then shares the longest boundary; kept: curve length kept per
   * turn.
   */
  long long ChooseJoin(const SurfaceMesh& mesh, int s, const std::vector<int>& faces,
    std::vector<double>& kept) const;
  bool TurnRegions(const SurfaceMesh& mesh);
  int PartOf(int f);
  void Summarise(const SurfaceMesh& mesh);
  /** Turn of the motion across link h beyond what it wants (0: as wanted). */
  int Jump(const SurfaceMesh& mesh, int h) const;
  /** Turn of the motion itself across link h (0: continuous). */
  int MotionTurn(const SurfaceMesh& mesh, int h) const;

  int N = 2;
  int RegionCount = 0;
  // Regions with patterned faces: numbers 0 to this - 1 (then those of holes alone).
  int PatternedRegionCount = 0;
  int TerminalCount = 0;
  int MergedCount = 0;
  double CutTotal = 0.0;
  double Agreement = 1.0;
  std::vector<double> PlanAgreementValues;
  BigVector<Vec3> Directions;
  BigVector<char> Holes;
  // Per half-edge h (a link): the wanted turn index from FaceOf(h) to its
  // twin's face, in the faces' own directions (-1 where h is no link).
  BigVector<signed char> Wanted;
  // Per half-edge: the turn across h that curves want (0 off curves); per edge:
  // on a curve.
  BigVector<signed char> CurveTurn;
  BigVector<char> OnCurve;
  // Per edge: crossed last by the propagation (a chosen cut), and the Steiner
  // component's kind (1: holds a curve end).
  BigVector<char> Deferred;
  BigVector<char> Continues;
  BigVector<int> Turns;
  BigVector<int> Regions;
  // While small regions join: each face's region before the joins, and the
  // sets of those that joined (union-find parents).
  std::vector<int> Parts;
  std::vector<int> PartSets;
  // While small regions join: per region its area and perimeter (made once,
  // then again only for the regions that joined others).
  std::vector<double> RegionArea;
  std::vector<double> RegionPerimeter;
  // Per edge: a cut edge of a small region that joined a neighbour and lost
  // curve length by it (Pockets, made by each plan), and the edges the next
  // plan's cuts avoid (those of the earlier plans).
  BigVector<char> Pockets;
  BigVector<char> Avoid;
  std::vector<int> Cuts;
  std::vector<int> CutTurnValues;
  std::vector<char> CutKinds;
};

} // namespace rap

#endif
