/**
 * @file    rapFlowAdjust.h
 * @brief   VTK-free choice of one flow direction (+1 or -1) per region so that
 *          neighbouring regions flow in opposite directions where it shows
 *          most: the paper's view-dependent flow adjustment (Sect. 4.2.3).
 *
 * The input is the region adjacency graph as seen on screen: per region its
 * projected area and representative flow direction (a 2D vector), per
 * adjacent pair the length of their shared boundary on screen and the
 * integral of |d_a . d_b| along it (how parallel the two flows are there;
 * opposing flows only show where they are parallel). Following the paper:
 *
 *   w_ab = Alpha * l_ab * N_ab + Beta * (area_a + area_b)    (Eq. 2)
 *
 * with N_ab the mean |d_a . d_b| along the boundary; edges whose weight is
 * below CollapseThreshold times the largest are collapsed (their regions keep
 * one sign together), and the signs s maximise
 *
 *   E(s) = sum over edges w_ab acos(s_a s_b D_a . D_b)       (Eq. 3)
 *
 * with D the unit representative directions of the current orientation and
 * s = +1 (keep) or -1 (reverse). Since acos(x) = pi/2 - asin(x), this is the
 * Ising problem: minimise sum w_ab asin(D_a . D_b) s_a s_b. Up to ExactLimit
 * groups it is solved exactly by enumeration (Gray code); above, by local
 * search (best single flips) from all +1 and from a two-colouring of the
 * groups, keeping the better; never worse than keeping every sign.
 */
#ifndef rapFlowAdjust_h
#define rapFlowAdjust_h

#include "vtkRAPRenderingModule.h" // for export macro

#include <Eigen/Core>

#include <vector>

namespace rap
{

struct VTKRAPRENDERING_EXPORT RegionGraph
{
  struct Edge
  {
    int A = 0;
    int B = 0;
    /** Shared boundary length (pixels). */
    double Length = 0.0;
    /** Integral of |d_a . d_b| along the boundary (pixels). */
    double Parallel = 0.0;
  };
  /** Projected area of each region (square pixels). */
  std::vector<double> Area;
  /** Representative direction of each region (any length; zero if unseen). */
  std::vector<Eigen::Vector2d> Direction;
  std::vector<Edge> Edges;
};

struct VTKRAPRENDERING_EXPORT FlowAdjustOptions
{
  double Alpha = 1.0;
  double Beta = 0.0;
  /** Collapse edges lighter than this fraction of the heaviest (default 0.02). */
  double CollapseThreshold = 0.02;
  /** Largest number of groups solved exactly (default 20). */
  int ExactLimit = 20;
};

struct VTKRAPRENDERING_EXPORT FlowAdjustResult
{
  /** +1 keep, -1 reverse, per region. */
  std::vector<int> Signs;
  double InitialEnergy = 0.0;
  double FinalEnergy = 0.0;
  int Groups = 0;
  bool Exact = false;
};

/** E(s) of Eq. 3 for one sign per region (every edge counted). */
VTKRAPRENDERING_EXPORT double FlowEnergy(
  const RegionGraph& graph, const FlowAdjustOptions& options, const std::vector<int>& signs);

/** Choose the region signs; the result's energy is never below keeping all. */
VTKRAPRENDERING_EXPORT FlowAdjustResult ChooseRegionSigns(
  const RegionGraph& graph, const FlowAdjustOptions& options);

} // namespace rap

#endif
