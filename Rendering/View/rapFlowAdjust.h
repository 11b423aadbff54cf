/**
 * @file    rapFlowAdjust.h
 * @brief   VTK-free choice of one turn per region (a multiple of 2 pi / N:
 *          keep or reverse for lines, quarter turns for crosses) so that
 *          neighbouring regions flow opposite ways where the picture shows
 *          it: the paper's view-dependent flow adjustment (Sect. 4.2.3).
 *
 * The input is the region adjacency graph as seen on screen, judged along
 * the boundaries, not by region averages: per region its projected area, per
 * adjacent pair the length of their shared boundary on screen and, for every
 * pair of turns (t_a, t_b), the sums along it of the cosine and of the
 * absolute cosine between the two sides' on-screen motions with those turns
 * applied. Following the paper:
 *
 *   w_ab = Alpha * l_ab * N_ab + Beta * (area_a + area_b)    (Eq. 2)
 *
 * with l_ab N_ab the sum of |cos| along the boundary (opposing flows show only
 * where the two flows are parallel there), and the turns maximise
 *
 *   E(t) = sum over edges w_ab acos(c_ab)                    (Eq. 3)
 *
 * with c_ab the mean cosine along the boundary for the turns t_a, t_b.
 * Edges whose weight (without turns) is below CollapseThreshold times the
 * largest are collapsed first: their regions keep one turn together. The
 * groups' problem is solved exactly by enumeration up to ExactStates
 * assignments (N^groups), else by local search (each group's best turn given
 * its neighbours, until none changes) from no turns and from a greedy
 * breadth-first assignment; the result is never below keeping every region.
 */
#ifndef rapFlowAdjust_h
#define rapFlowAdjust_h

#include "vtkRAPRenderingModule.h" // for export macro

#include <vector>

namespace rap
{

struct VTKRAPRENDERING_EXPORT RegionGraph
{
  /** Turns a region can take: 1 (vectors: none), 2 (lines) or 4 (crosses). */
  int Turns = 2;
  /** Projected area of each region (square pixels). */
  std::vector<double> Area;
  struct Edge
  {
    int A = 0;
    int B = 0;
    /** Shared boundary length (pixels). */
    double Length = 0.0;
    /**
     * Per pair of turns, index t_a * Turns + t_b: sums along the boundary of
     * the cosine, and of its absolute value, between the two sides' motions.
     */
    std::vector<double> Cosine;
    std::vector<double> Parallel;
  };
  std::vector<Edge> Edges;
};

struct VTKRAPRENDERING_EXPORT FlowAdjustOptions
{
  double Alpha = 1.0;
  double Beta = 0.0;
  /** Collapse edges lighter than this fraction of the heaviest (default 0.02). */
  double CollapseThreshold = 0.02;
  /** Largest number of assignments (Turns^groups) searched exhaustively (default 65536). */
  double ExactStates = 65536.0;
};

struct VTKRAPRENDERING_EXPORT FlowAdjustResult
{
  /** The turn of each region, 0 to Turns - 1 (for lines, 1 reverses). */
  std::vector<int> Turns;
  double InitialEnergy = 0.0;
  double FinalEnergy = 0.0;
  int Groups = 0;
  bool Exact = false;
};

/** E(t) of Eq. 3 for one turn per region (every edge counted). */
VTKRAPRENDERING_EXPORT double FlowEnergy(
  const RegionGraph& graph, const FlowAdjustOptions& options, const std::vector<int>& turns);

/** Choose the region turns; the result's energy is never below keeping all. */
VTKRAPRENDERING_EXPORT FlowAdjustResult ChooseRegionTurns(
  const RegionGraph& graph, const FlowAdjustOptions& options);

} // namespace rap

#endif
