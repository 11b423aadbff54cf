/**
 * @class   vtkFlowAdjust
 * @brief   View-dependent flow adjustment: turns whole regions so that
 *          neighbouring regions flow opposite ways on screen, and measures
 *          how much of the salient curves the picture shows with opposite
 *          flows on their two sides.
 *
 * The paper's Sect. 4.2.3. A line field's RAPs must pick one of two motion
 * directions (a cross field's one of four); vtkRAPOrient picks one per region,
 * turned across the salient curves. Which boundaries show best depends on the
 * view. vtkFlowAdjust renders, in software, which cell each pixel of a
 * picture of ImageSize pixels shows through Camera (rap::ItemBuffer: depth
 * tested, so hidden boundaries do not count; front and back faces alike, as
 * the mapper draws them), and builds the region adjacency graph from the
 * pixels: per boundary its length on screen and, along it, the cosines
 * between the two sides' on-screen motions for every pair of turns (a cell's
 * on-screen motion is the one seen across its bands, the screen gradient of
 * the stripes' phase: rap::ScreenMotion, not the projected motion vector,
 * which parts from it in oblique views). It then
 * chooses a turn per region (rap::ChooseRegionTurns: the paper's Eqs. 2-3,
 * weights Alpha l N + Beta A, light edges collapsed, energy
 * sum w acos(mean cosine) maximised, exactly for small graphs). With
 * Symmetry 2 a turn reverses a region; with 4 it turns it by quarter turns; a
 * vector field (Symmetry 1) keeps its signs.
 *
 * With salient curves on input port 1 (lines along the surface's edges that
 * share its points, as vtkRAPOrient's output port 2 gives them) it measures
 * the result (rap::MeasureOpposition): the share of the visible on-screen
 * curve length across which the motions of the cells on the two sides
 * differ by more than 120 degrees (GetOppositeShare) and by less than 60
 * (GetAlignedShare). An edge counts where the picture shows both of its
 * cells next to it (SideOffset pixels to each side). Output port 1 holds the
 * measured curve edges with cell arrays "OppositionAngle" (degrees between
 * the two sides' motions on screen; -1 not counted, -2 a side without a
 * pattern) and "Opposition" (0 not counted, 1 opposite, 2 aligned, 3 other). The adjustment is kept
 * only if it does not lower the opposite share (GetUnadjustedOppositeShare tells the share without
 * it). With Adjust off it only measures.
 *
 * Input: vtkRAPOrient's output (or any surface with the same arrays), the
 * arrays chosen with SetInputArrayToProcess (defaults vtkRAPArrays' names):
 * - 0: cell "RegionId" (required);
 * - 1: cell "RAPMotion" (unit motion per cell; without it the mean of the
 *   cell's point "RAPDirection");
 * - 2: point "RAPDirection" (required without RAPMotion);
 * - 3: cell "RAPSlice" (optional).
 * The Set...ArrayName methods below forward to these. A present array of
 * another shape (components, or tuples other than one per cell or point) is
 * an error. Output: the input with, in turned regions, RAPSlice
 * turned by the same angle (NumberOfDirections / Symmetry slices per turn, so
 * vtkRAPMapper draws the turned motion), RAPMotion turned, and RAPDirection
 * turned at points whose first cell lies in a turned region; plus a cell
 * array "FlowReversed" (the region's turn: 0 kept, 1 reversed for lines,
 * 1-3 quarter turns for crosses). RAPSign is left alone: it still says how the
 * tiles relate to the input field before this adjustment.
 *
 * Without a camera nothing changes and nothing is measured. Defaults: Alpha
 * 1, Beta 0, CollapseThreshold 0.02, ImageSize 1000 x 1000, Symmetry 2,
 * NumberOfDirections 36, SideOffset 2, MaximumBufferSize 1024, Adjust on.
 *
 * @sa vtkRAPOrient vtkRAPMapper rap::ChooseRegionTurns rap::MeasureOpposition
 */
#ifndef vtkFlowAdjust_h
#define vtkFlowAdjust_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkRAPRenderingModule.h" // for export macro

#include <vector> // for std::vector

class vtkCamera;
class vtkUnsignedCharArray;
namespace rap
{
struct CurveEdge;
}

class VTKRAPRENDERING_EXPORT vtkFlowAdjust : public vtkPolyDataAlgorithm
{
public:
  static vtkFlowAdjust* New();
  vtkTypeMacro(vtkFlowAdjust, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The view to adjust for (default none: no change). */
  void SetCamera(vtkCamera* camera);
  vtkGetObjectMacro(Camera, vtkCamera);
  ///@}

  /** Salient curves along the surface's edges, to measure along (input port 1, optional). */
  void SetCurvesConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetCurvesData(vtkDataObject* curves) { this->SetInputData(1, curves); }

  ///@{
  /** Size in pixels of the picture the camera takes (default 1000 x 1000). */
  vtkSetVector2Macro(ImageSize, int);
  vtkGetVector2Macro(ImageSize, int);
  ///@}

  ///@{
  /** Symmetry of the field: 1 vector (no turns), 2 line (default), 4 cross. */
  vtkSetClampMacro(Symmetry, int, 1, 4);
  vtkGetMacro(Symmetry, int);
  ///@}

  ///@{
  /** Turn regions (default on); off only measures. */
  vtkSetMacro(Adjust, bool);
  vtkGetMacro(Adjust, bool);
  vtkBooleanMacro(Adjust, bool);
  ///@}

  ///@{
  /** Weights of Eq. 2: boundary (default 1) and area (default 0) terms. */
  vtkSetClampMacro(Alpha, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Alpha, double);
  vtkSetClampMacro(Beta, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Beta, double);
  ///@}

  ///@{
  /** Edges lighter than this fraction of the heaviest are collapsed (default 0.02). */
  vtkSetClampMacro(CollapseThreshold, double, 0.0, 1.0);
  vtkGetMacro(CollapseThreshold, double);
  ///@}

  ///@{
  /** How far from a curve edge its sides are looked for, pixels (default 2). */
  vtkSetClampMacro(SideOffset, double, 0.5, 100.0);
  vtkGetMacro(SideOffset, double);
  ///@}

  ///@{
  /**
   * Largest side in pixels of the buffer the picture is rasterised into
   * (default 1024): a bigger picture is judged at this resolution (its
   * boundaries and curves are many pixels long either way), which keeps the
   * cost near that of an image pass. Lengths are still reported in the
   * picture's pixels.
   */
  vtkSetClampMacro(MaximumBufferSize, int, 16, 16384);
  vtkGetMacro(MaximumBufferSize, int);
  ///@}

  ///@{
  /** Direction slices of the pattern set (default 36). */
  vtkSetClampMacro(NumberOfDirections, int, 2, 360);
  vtkGetMacro(NumberOfDirections, int);
  ///@}

  ///@{
  /**
   * The input arrays 0 to 3 by name (see the class description): these
   * forward to SetInputArrayToProcess in the contract's association; null or
   * empty asks for none (the getters then give nullptr).
   */
  void SetRegionArrayName(const char* name);
  const char* GetRegionArrayName();
  void SetMotionArrayName(const char* name);
  const char* GetMotionArrayName();
  void SetDirectionArrayName(const char* name);
  const char* GetDirectionArrayName();
  void SetSliceArrayName(const char* name);
  const char* GetSliceArrayName();
  ///@}

  ///@{
  /** The output cell array of the regions' turns (default "FlowReversed"). */
  vtkSetStringMacro(ReversedArrayName);
  vtkGetStringMacro(ReversedArrayName);
  ///@}

  /** The input array indices, for SetInputArrayToProcess. */
  enum InputArrayIndex
  {
    REGION_INPUT = 0,
    MOTION_INPUT = 1,
    DIRECTION_INPUT = 2,
    SLICE_INPUT = 3
  };

  ///@{
  /** What the last update did. */
  vtkGetMacro(NumberOfRegions, int);
  vtkGetMacro(NumberOfReversedRegions, int);
  vtkGetMacro(InitialEnergy, double);
  vtkGetMacro(FinalEnergy, double);
  /**
   * The measure (with curves on port 1): share of the visible curve length
   * with opposite flows (over 120 degrees apart) and with aligned ones (under
   * 60), that share without the adjustment, the visible length in pixels
   * (0: nothing to measure) and the share of surface pixels without a pattern
   * (cells with a negative slice or no region: what the picture shows in the
   * neutral colour; a pattern seen edge-on, without motion on screen, is
   * not neutral).
   */
  vtkGetMacro(OppositeShare, double);
  vtkGetMacro(AlignedShare, double);
  vtkGetMacro(UnadjustedOppositeShare, double);
  vtkGetMacro(VisibleCurveLength, double);
  vtkGetMacro(NeutralShare, double);
  ///@}

  vtkMTimeType GetMTime() override;

  vtkFlowAdjust(const vtkFlowAdjust&) = delete;
  void operator=(const vtkFlowAdjust&) = delete;

protected:
  vtkFlowAdjust();
  ~vtkFlowAdjust() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  void ApplyTurns(vtkPolyData* input, vtkPolyData* output, const std::vector<int>& cellRegion,
    const std::vector<int>& turns, vtkUnsignedCharArray* reversed);
  void WriteMeasuredCurves(vtkPolyData* input, const std::vector<rap::CurveEdge>& edges,
    const std::vector<double>& angles, vtkPolyData* output);

  vtkCamera* Camera;
  int ImageSize[2];
  int Symmetry;
  bool Adjust;
  double Alpha;
  double Beta;
  double CollapseThreshold;
  int NumberOfDirections;
  double SideOffset;
  int MaximumBufferSize;
  char* ReversedArrayName;
  int NumberOfRegions;
  int NumberOfReversedRegions;
  double InitialEnergy;
  double FinalEnergy;
  double OppositeShare;
  double AlignedShare;
  double UnadjustedOppositeShare;
  double VisibleCurveLength;
  double NeutralShare;
};

#endif
