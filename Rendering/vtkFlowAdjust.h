/**
 * @class   vtkFlowAdjust
 * @brief   View-dependent flow adjustment: reverses whole regions so that
 *          neighbouring regions flow in opposite directions on screen.
 *
 * The paper's Sect. 4.2.3. A line field's RAPs must pick one of two motion
 * directions; vtkRAPOrient picks one per region, opposite across salient
 * curves where the region graph allows. Which boundaries matter most depends
 * on the view: long boundaries on screen between regions whose projected
 * flows are parallel there show opposing motion best. vtkFlowAdjust projects
 * the oriented field with Camera (and the image's AspectRatio), builds the
 * region adjacency graph of the visible (front-facing) cells with screen
 * boundary lengths, parallelism and areas, and chooses a sign per region with
 * rap::ChooseRegionSigns (the paper's Eqs. 2-3: weights
 * Alpha l N + Beta A, light edges collapsed, energy
 * sum w acos(s_a s_b D_a . D_b) maximised, exactly for small graphs).
 *
 * Input: vtkRAPOrient's output (or any surface with the same arrays): cell
 * "RegionId", point "RAPDirection" (oriented unit vectors) and cell
 * "RAPSlice" (names settable). Output: the input with, in reversed regions,
 * RAPSlice turned by half a turn (NumberOfDirections / 2, so vtkRAPMapper
 * draws the opposite motion) and RAPDirection negated at points whose first
 * cell lies in a reversed region; plus a cell array "FlowReversed" (0/1).
 * RAPSign is left alone: it still says how the tiles relate to the input
 * field before this adjustment.
 *
 * Without a camera, or with one region, nothing changes. Defaults: Alpha 1,
 * Beta 0, CollapseThreshold 0.02, AspectRatio 1, NumberOfDirections 36.
 *
 * @sa vtkRAPOrient vtkRAPMapper rap::ChooseRegionSigns
 */
#ifndef vtkFlowAdjust_h
#define vtkFlowAdjust_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkRAPRenderingModule.h" // for export macro

class vtkCamera;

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

  ///@{
  /** Width / height of the picture (default 1). */
  vtkSetClampMacro(AspectRatio, double, 1e-3, 1e3);
  vtkGetMacro(AspectRatio, double);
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
  /** Direction slices of the pattern set (default 36). */
  vtkSetClampMacro(NumberOfDirections, int, 2, 360);
  vtkGetMacro(NumberOfDirections, int);
  ///@}

  ///@{
  /** Array names (defaults in the class description). */
  vtkSetStringMacro(RegionArrayName);
  vtkGetStringMacro(RegionArrayName);
  vtkSetStringMacro(DirectionArrayName);
  vtkGetStringMacro(DirectionArrayName);
  vtkSetStringMacro(SliceArrayName);
  vtkGetStringMacro(SliceArrayName);
  vtkSetStringMacro(ReversedArrayName);
  vtkGetStringMacro(ReversedArrayName);
  ///@}

  ///@{
  /** What the last update did. */
  vtkGetMacro(NumberOfRegions, int);
  vtkGetMacro(NumberOfReversedRegions, int);
  vtkGetMacro(InitialEnergy, double);
  vtkGetMacro(FinalEnergy, double);
  ///@}

  vtkMTimeType GetMTime() override;

  vtkFlowAdjust(const vtkFlowAdjust&) = delete;
  void operator=(const vtkFlowAdjust&) = delete;

protected:
  vtkFlowAdjust();
  ~vtkFlowAdjust() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkCamera* Camera;
  double AspectRatio;
  double Alpha;
  double Beta;
  double CollapseThreshold;
  int NumberOfDirections;
  char* RegionArrayName;
  char* DirectionArrayName;
  char* SliceArrayName;
  char* ReversedArrayName;
  int NumberOfRegions;
  int NumberOfReversedRegions;
  double InitialEnergy;
  double FinalEnergy;
};

#endif
