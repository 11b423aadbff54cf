/**
 * @class   vtkRAPIllusion
 * @brief   The whole illusion chain in one algorithm: surface in, picture out.
 *
 * vtkRAPIllusion wires vtkRAP's default chain for the command-line program and
 * for scripts: it takes a surface (input port 0, vtkPolyData) and produces the
 * rendered illusion as an RGB vtkImageData of ImageSize pixels, rendered
 * offscreen. GetProcessedMesh() returns the surface with every array the chain
 * computed (for export).
 *
 * Stages, in order: the field (FieldSource: a point vector or tensor array of
 * the input; principal curvature directions (vtkPrincipalCurvatures); or salient
 * curves, crest lines (vtkCrestLines) or the user's polylines on input port 1,
 * propagated over the surface (vtkTensorFieldPropagate; a surface without
 * crests gets the smoothest field)), orientation and tiling
 * (vtkRAPOrient: one direction per region, field-aligned RAP tiles whose
 * on-screen length is RAPSize pixels at the focal point), view-dependent flow
 * adjustment (vtkFlowAdjust, with FlowAdjust on), RAP placement
 * (vtkRAPMapper, pattern from PatternType), rendering with the camera looking
 * along -Z with +Y up at the reset camera, then moved by Azimuth, Elevation and
 * Zoom, on a mid-grey background; then the image-space enhancements
 * (rapImageEnhancements): BackgroundFlow (default on) tiles the background
 * with brick-laid RAPs in complementary colours flowing against the surface
 * across its silhouette, UnsharpMask darkens the far side of depth edges, LIC
 * streaks the surface along the projected field.
 *
 * Settings that cannot work are reported with a clear error
 * (GetSettingsError(); RequestData then fails).
 *
 * Failures and warnings: a failing update raises one vtkErrorMacro,
 * "<stage>: <reason>", where the stage is the one ProgressText named
 * (settings, input, curvature, crest lines, propagate, orient, flow adjust,
 * render, ...) and the reason is the failing filter's own message;
 * GetFailedStage() and GetLastErrorText() give the two parts. A stage's
 * warnings are raised again on this object as vtkWarningMacro
 * "<stage>: <text>" and kept in GetWarningText(). Bad input (a cell that
 * refers to a missing point, NaN coordinates on the surface), a picture that
 * needs more memory than the machine has (MemoryLimit), and a render in which
 * the surface covers no pixel fail this way; a vector or tensor field that
 * is normal to the surface or isotropic everywhere (so its directions would
 * be round-off) gets a warning.
 *
 * Scale: a surface whose bounding box is smaller than 1e-4 or larger than
 * 1e4, or lies farther than 1e4 box sizes from the origin, runs through the
 * chain and the render translated and scaled into a unit box (the picture is
 * the same as for the same surface at unit scale; distances in stage
 * messages are then in those units). Points that no polygon uses are moved
 * onto the surface's centre for the chain, so they cannot stretch the
 * bounds. Triangle strips are split into triangles for the chain
 * (vtkRAPOrient gives each cell one tile direction), so the processed mesh
 * has those triangles. GetProcessedMesh() always has the input's own points,
 * and its curvature arrays are in the input's units.
 *
 * Progress: UpdateProgress with ProgressText naming the running stage.
 *
 * @sa vtkRAPMapper vtkRAPPatternSource
 */
#ifndef vtkRAPIllusion_h
#define vtkRAPIllusion_h

#include "vtkImageAlgorithm.h"
#include "vtkRAPRenderingModule.h" // for export macro
#include "vtkSmartPointer.h"       // for vtkSmartPointer

#include <string>  // for std::string
#include <utility> // for std::pair
#include <vector>  // for std::vector

class vtkActor;
class vtkCamera;
class vtkDataArray;
class vtkPolyData;
class vtkRenderWindow;
class vtkRenderer;

class VTKRAPRENDERING_EXPORT vtkRAPIllusion : public vtkImageAlgorithm
{
public:
  static vtkRAPIllusion* New();
  vtkTypeMacro(vtkRAPIllusion, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum FieldSources
  {
    FIELD_VECTORS = 0,   ///< point 3-vector array FieldArrayName
    FIELD_TENSORS = 1,   ///< point symmetric tensor array FieldArrayName
    FIELD_CREST = 2,     ///< crest lines propagated over the surface
    FIELD_CURVATURE = 3, ///< principal curvature directions
    FIELD_CURVES = 4     ///< user polylines (input port 1) propagated
  };

  ///@{
  /**
   * Where the field comes from (default FIELD_CREST) and the array it reads
   * (FIELD_VECTORS and FIELD_TENSORS).
   */
  vtkSetClampMacro(FieldSource, int, FIELD_VECTORS, FIELD_CURVES);
  vtkGetMacro(FieldSource, int);
  vtkSetStringMacro(FieldArrayName);
  vtkGetStringMacro(FieldArrayName);
  ///@}

  ///@{
  /** Symmetry of the field: 1 vector, 2 line (default), 4 cross. */
  vtkSetMacro(Symmetry, int);
  vtkGetMacro(Symmetry, int);
  ///@}

  ///@{
  /** Pattern type, a vtkRAPPatternSource type (default QUAD). */
  vtkSetMacro(PatternType, int);
  vtkGetMacro(PatternType, int);
  ///@}

  ///@{
  /** Wanted RAP length on screen in pixels (default 48). */
  vtkSetClampMacro(RAPSize, double, 4.0, 4096.0);
  vtkGetMacro(RAPSize, double);
  ///@}

  ///@{
  /** Picture size in pixels (default 1920 x 1080). */
  vtkSetVector2Macro(ImageSize, int);
  vtkGetVector2Macro(ImageSize, int);
  ///@}

  ///@{
  /** Camera moves from the default view, degrees and factor (defaults 0, 0, 1). */
  vtkSetMacro(Azimuth, double);
  vtkGetMacro(Azimuth, double);
  vtkSetMacro(Elevation, double);
  vtkGetMacro(Elevation, double);
  vtkSetClampMacro(Zoom, double, 1e-3, 1e3);
  vtkGetMacro(Zoom, double);
  ///@}

  ///@{
  /**
   * A camera of the caller's, in the input's coordinates (default none).
   * When set, the picture is taken through a copy of it (position, focal
   * point, view up, view angle; the clipping range is fitted to the
   * surface) instead of the default framing, and Azimuth, Elevation and
   * Zoom are ignored. The RAP size holds at its focal point, and the flow
   * adjustment and the background flow are those of its view.
   * vtkRAPStreetArt uses it for the eye of an anamorphic painting.
   */
  void SetCamera(vtkCamera* camera);
  vtkCamera* GetCamera() const;
  ///@}

  /** Modified also when the Camera moves. */
  vtkMTimeType GetMTime() override;

  ///@{
  /** Shading, a vtkRAPMapper mode (default PHONG). */
  vtkSetMacro(ShadingMode, int);
  vtkGetMacro(ShadingMode, int);
  ///@}

  ///@{
  /** Enhancements (defaults: flow adjustment and background on, the others off). */
  vtkSetMacro(FlowAdjust, bool);
  vtkGetMacro(FlowAdjust, bool);
  vtkSetMacro(BackgroundFlow, bool);
  vtkGetMacro(BackgroundFlow, bool);
  vtkSetMacro(UnsharpMask, bool);
  vtkGetMacro(UnsharpMask, bool);
  vtkSetMacro(LIC, bool);
  vtkGetMacro(LIC, bool);
  ///@}

  ///@{
  /**
   * The user's salient curves (input port 1, optional): polylines on or near
   * the surface for FIELD_CURVES.
   */
  void SetCurvesConnection(vtkAlgorithmOutput* output);
  void SetCurvesData(vtkPolyData* curves);
  ///@}

  /** Salient curves the last update used (crest lines or the user's). */
  vtkGetMacro(NumberOfCurves, vtkIdType);

  ///@{
  /**
   * What the last picture achieves (vtkFlowAdjust's measure, on the final
   * mesh and view): the share of the visible salient-curve length with
   * opposite flows on its two sides (over 120 degrees apart), with aligned
   * ones (under 60), the opposite share the picture would have without the
   * flow adjustment, the visible curve length in pixels (0: no curves to
   * measure), the share of the surface's pixels without a pattern, and the
   * number of regions vtkRAPOrient made.
   */
  vtkGetMacro(OppositeShare, double);
  vtkGetMacro(AlignedShare, double);
  vtkGetMacro(UnadjustedOppositeShare, double);
  vtkGetMacro(VisibleCurveLength, double);
  vtkGetMacro(NeutralShare, double);
  vtkGetMacro(NumberOfRegions, int);
  ///@}

  ///@{
  /** Wall-clock seconds of each stage of the last update, in order. */
  int GetNumberOfStages() const { return static_cast<int>(this->StageTimes.size()); }
  const char* GetStageName(int i) const { return this->StageTimes[i].first.c_str(); }
  double GetStageSeconds(int i) const { return this->StageTimes[i].second; }
  ///@}

  /** The surface with every array the chain computed (after Update). */
  vtkPolyData* GetProcessedMesh();

  /**
   * The last update's error: the stage that failed ("" after a successful
   * update) and the reason, one line without the stage.
   */
  const char* GetFailedStage() const { return this->FailedStage.c_str(); }
  const char* GetLastErrorText() const { return this->LastErrorText.c_str(); }

  /** The last update's warnings, "<stage>: <text>", one per line ("" when none). */
  const char* GetWarningText() const { return this->WarningText.c_str(); }

  ///@{
  /**
   * Memory the picture may take, in MiB (default 0: what the machine has
   * free, and what this process's resource limits allow). An ImageSize whose
   * estimated peak (EstimatePictureBytes) exceeds it is refused.
   */
  vtkSetClampMacro(MemoryLimit, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MemoryLimit, double);
  ///@}

  /**
   * Estimated peak memory in bytes that rendering and enhancing an ImageSize
   * picture takes with the current settings (the offscreen window with its
   * multisampled buffers, the read-back pictures and the enhancements'
   * images), not counting the mesh.
   */
  double EstimatePictureBytes() const;

  /**
   * What in the current settings cannot work (a symmetry other than 1, 2 or
   * 4, a vector or tensor source without an array name, a NaN or infinite
   * camera setting or RAP size), as one line ("" when everything can run).
   */
  std::string GetSettingsError() const;

  vtkRAPIllusion(const vtkRAPIllusion&) = delete;
  void operator=(const vtkRAPIllusion&) = delete;

protected:
  vtkRAPIllusion();
  ~vtkRAPIllusion() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /**
   * The image-space enhancements on the rendered picture: background flow,
   * depth unsharp masking, LIC (rap::BackgroundField and friends).
   */
  void Enhance(vtkRenderWindow* window, vtkRenderer* renderer, vtkActor* actor,
    vtkImageData* picture);
  /** Start timing stage `name` (ending the previous one) and name it in ProgressText. */
  void BeginStage(const char* name);
  /**
   * Record a one-line error of the running stage (ProgressText) and raise it
   * with vtkErrorMacro as "<stage>: <message>".
   */
  void Fail(const std::string& message);
  /**
   * Update one inner filter, forwarding its progress into [from, to] of ours
   * and its warnings (see the class description); returns its first error as
   * one line, or why it failed without one ("" on success). An empty output
   * is a failure unless mayBeEmpty.
   */
  std::string RunStage(vtkAlgorithm* stage, double from, double to, bool mayBeEmpty = false);
  /** The input checks of RequestData; false after Fail. */
  bool CheckInput(vtkPolyData* input);
  /** The memory check of RequestData; false after Fail. */
  bool CheckPictureMemory();
  /** Warn when a vector or tensor field's directions would be round-off. */
  void CheckFieldDirections(vtkPolyData* mesh, vtkDataArray* field);
  /** Fail when the rendered surface covers no pixel of the picture (z-buffer). */
  bool CheckCoverage(vtkRenderWindow* window);
  /**
   * Point camera as Camera (the caller's, user coordinates) is, in the chain's
   * coordinates (chain = (user - centre) / scale).
   */
  void ApplyCamera(vtkCamera* camera, const double centre[3], double scale) const;

  int FieldSource;
  char* FieldArrayName;
  int Symmetry;
  int PatternType;
  double RAPSize;
  int ImageSize[2];
  double Azimuth;
  double Elevation;
  double Zoom;
  int ShadingMode;
  bool FlowAdjust;
  bool BackgroundFlow;
  bool UnsharpMask;
  bool LIC;
  vtkIdType NumberOfCurves;
  double OppositeShare;
  double AlignedShare;
  double UnadjustedOppositeShare;
  double VisibleCurveLength;
  double NeutralShare;
  int NumberOfRegions;
  std::vector<std::pair<std::string, double>> StageTimes;
  double StageStart;
  double MemoryLimit;

  vtkSmartPointer<vtkCamera> Camera;
  vtkSmartPointer<vtkPolyData> ProcessedMesh;
  std::string FailedStage;
  std::string LastErrorText;
  std::string WarningText;
};

#endif
