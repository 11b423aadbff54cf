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
 * crests, or a curves input without lines, gets the smoothest field)), orientation and tiling
 * (vtkRAPOrient: one direction per region, field-aligned RAP tiles whose
 * on-screen length is RAPSize pixels at the focal point), view-dependent flow
 * adjustment (vtkFlowAdjust, with FlowAdjust on), RAP placement
 * (vtkRAPMapper, pattern from PatternType), rendering on a mid-grey
 * background with the camera that View chooses (the automatic view by default,
 * see below), turned by Azimuth, Elevation and Roll, framed so that the
 * model's projected silhouette fills FrameFill of the picture's limiting
 * dimension, then zoomed by Zoom; then the image-space enhancements, the
 * public image filters run on the picture with the surface's mask, projected
 * motion directions and depth as images (vtkImageBackgroundFlow,
 * vtkImageDepthUnsharpMask, vtkImageLIC with vtkImageRAPLICBlend):
 * BackgroundFlow (default on) tiles the background with brick-laid RAPs in
 * complementary colours flowing against the surface across its silhouette,
 * UnsharpMask darkens the far side of depth edges, LIC streaks the surface
 * along the motion seen on screen (across the bands, rap::ScreenMotion, as
 * vtkFlowAdjust judges it).
 *
 * The view (stage "view", after the field so that the salient curves count;
 * the automatic choice, which needs the curves but not the field, runs on a
 * thread of its own beside the propagation):
 * VIEW_AUTO (default) chooses the direction by a measured criterion over 48
 * candidates that keep the model's +Y axis up (projected area and the visible
 * share of the salient curves' length, from low-resolution item buffers,
 * where a curve on a sharp crease counts only from views in which its two
 * faces' bands let the flows read as opposite, not as a chevron:
 * rap::ChooseView, rapViewSelection.h); VIEW_MINUS_Z (looking along -Z with
 * +Y up, the view before the automatic one existed), VIEW_PLUS_Z,
 * VIEW_MINUS_X, VIEW_PLUS_X (+Y up), VIEW_MINUS_Y (+Z up) and VIEW_PLUS_Y (-Z
 * up) look along that axis. GetViewDirection() and GetViewUp() tell the
 * camera the last update used.
 *
 * Symmetry 0 (default) is the field source's own: 1 for vectors (they keep
 * their sign), 2 for everything else; GetUsedSymmetry() tells. Tensor and
 * curvature fields have no sign: with symmetry 1 the orient stage fails and
 * says so.
 * PatternType -1 (default) is DIAMOND for cross fields (symmetry 4, as in the
 * paper) and QUAD else.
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
 * "<stage>: <text>" and kept in GetWarningText(), each text once (after the
 * first stage that gave it: every stage repairs the same mesh). Bad input (a cell that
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
 * has those triangles. GetProcessedMesh() has the input's own points (see
 * below for coarse meshes), and its curvature arrays are in the input's units.
 *
 * Coarse meshes (stage "refine", FIELD_CREST and FIELD_CURVES): a triangle
 * mesh whose mean edge is longer than twice RefineEdgeLength (a share of the
 * bounding-box diagonal, default 0.0125, about half a RAP in the default
 * picture; 0 turns it off) keeps its crest lines from the mesh as given, and
 * the field, the tiles and the picture are made on a copy whose edges are
 * split (vtkAdaptiveSubdivisionFilter, linear: the surface's shape is kept
 * exactly) down to RefineEdgeLength, with a warning saying so. A low-poly
 * model then gets tiles smaller than its facets, so the few cells at the
 * field's singularities are small, and regions that follow the curves; its
 * curvature (and so its crest lines) stays that of the given facets. The
 * processed mesh is then the refined one (the input's points first, as the
 * filter keeps them, in the input's coordinates).
 *
 * Progress: UpdateProgress with ProgressText naming the running stage.
 *
 * Cached chain: the object keeps its stage filters, their outputs and its
 * offscreen window between updates, so that an update re-executes only the
 * stages whose inputs or settings changed. A change of the input or of the
 * field settings runs the chain again from the field; a change of the camera
 * (View, Azimuth, Elevation, Roll, FrameFill, Zoom, a moved UserCamera) or of
 * ImageSize runs the view, the flow adjustment, the render and the
 * enhancements, and the orientation only when the tiles' wanted size on the
 * surface changed (the view's distance, view angle or the picture's height):
 * by more than TileSizeTolerance (default 1: any change re-tiles, so a cached
 * update gives the picture a fresh object would). Orbiting a UserCamera about
 * its focal point keeps the tiles. Shading, pattern and enhancement settings
 * run only the render and the enhancements. GetStageExecuted() tells which
 * stages ran in the last update; a reused stage's warnings are kept in
 * GetWarningText() (not raised again). ReleaseCache() drops it all (the
 * window's memory included); a failed update drops it before the next one.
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
class vtkRAPMapper;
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
  /**
   * Symmetry of the field: 1 vector, 2 line, 4 cross, or 0 (default): the
   * field source's own (see the class description). GetUsedSymmetry() is the
   * one the settings give.
   */
  vtkSetClampMacro(Symmetry, int, 0, 4);
  vtkGetMacro(Symmetry, int);
  int GetUsedSymmetry() const;
  ///@}

  ///@{
  /**
   * Pattern type, a vtkRAPPatternSource type, or -1 (default): DIAMOND for
   * cross fields, QUAD else. GetUsedPatternType() is the one the settings give.
   */
  vtkSetMacro(PatternType, int);
  vtkGetMacro(PatternType, int);
  int GetUsedPatternType() const;
  ///@}

  ///@{
  /** How vtkRAPOrient tiles the surface, a vtkRAPOrient::TilingModes value (default AUTOMATIC). */
  vtkSetClampMacro(TilingMode, int, 0, 2);
  vtkGetMacro(TilingMode, int);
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

  enum Views
  {
    VIEW_AUTO = 0,    ///< chosen by a measured criterion (see the class description)
    VIEW_MINUS_Z = 1, ///< looking along -Z, +Y up
    VIEW_PLUS_Z = 2,  ///< looking along +Z, +Y up
    VIEW_MINUS_X = 3, ///< looking along -X, +Y up
    VIEW_PLUS_X = 4,  ///< looking along +X, +Y up
    VIEW_MINUS_Y = 5, ///< looking along -Y, +Z up
    VIEW_PLUS_Y = 6   ///< looking along +Y, -Z up
  };

  ///@{
  /**
   * The camera's direction (default VIEW_AUTO); by name: "auto", "-z", "+z",
   * "-x", "+x", "-y", "+y" (SetViewByName is false for any other name).
   */
  vtkSetClampMacro(View, int, VIEW_AUTO, VIEW_PLUS_Y);
  vtkGetMacro(View, int);
  bool SetViewByName(const char* name);
  static const char* GetViewName(int view);
  ///@}

  ///@{
  /**
   * Camera moves on top of the view, degrees (defaults 0): Azimuth about the
   * view-up axis, Elevation up or down, Roll about the view direction.
   */
  vtkSetMacro(Azimuth, double);
  vtkGetMacro(Azimuth, double);
  vtkSetMacro(Elevation, double);
  vtkGetMacro(Elevation, double);
  vtkSetMacro(Roll, double);
  vtkGetMacro(Roll, double);
  ///@}

  ///@{
  /**
   * Share of the picture's limiting dimension (the larger of the width and
   * height shares) that the model's projected silhouette fills (default
   * 0.85), and a zoom factor on top of that framing (default 1, > 1 closer).
   */
  vtkSetClampMacro(FrameFill, double, 0.01, 1.0);
  vtkGetMacro(FrameFill, double);
  vtkSetClampMacro(Zoom, double, 1e-3, 1e3);
  vtkGetMacro(Zoom, double);
  ///@}

  ///@{
  /**
   * The last update's camera (a copy; the processed mesh carries it too, as
   * the field array "RAPCamera": position, focal point, view up and view
   * angle, 10 values), the direction it looked along and its view-up vector.
   */
  vtkCamera* GetCamera();
  vtkGetVector3Macro(ViewDirection, double);
  vtkGetVector3Macro(ViewUp, double);
  ///@}

  ///@{
  /**
   * A camera of the caller's, in the input's coordinates (default none).
   * When set, the picture is taken through a copy of it (position, focal
   * point, view up, view angle; the clipping range is fitted to the
   * surface) instead of the view that View, FrameFill and the turns give
   * (they are ignored). The RAP size holds at its focal point, and the flow
   * adjustment and the background flow are those of its view.
   * vtkRAPStreetArt uses it for the eye of an anamorphic painting.
   */
  void SetUserCamera(vtkCamera* camera);
  vtkCamera* GetUserCamera() const;
  ///@}

  /** Modified also when the UserCamera moves. */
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

  /**
   * Those curves as polylines in the input's coordinates (the crest lines
   * with their arrays, or the user's curves as the chain used them; nullptr
   * when the last update had none or failed). vtkRAPInteractiveView's curve
   * mode starts its edits from them.
   */
  vtkPolyData* GetSalientCurves();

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
  /**
   * Wall-clock seconds of each stage of the last update, in order, and
   * whether the stage's filter executed (false: its cached output was
   * reused; see "Cached chain" in the class description).
   */
  int GetNumberOfStages() const { return static_cast<int>(this->StageTimes.size()); }
  const char* GetStageName(int i) const { return this->StageTimes[i].Name.c_str(); }
  double GetStageSeconds(int i) const { return this->StageTimes[i].Seconds; }
  bool GetStageExecuted(int i) const { return this->StageTimes[i].Executed; }
  ///@}
  ///@{
  /**
   * How far the tiles' wanted size on the surface may drift (a factor, at
   * least 1, default 1) before a camera or picture-size change re-tiles the
   * surface; within it the cached tiles are drawn, and their on-screen size
   * follows the camera (an interactive view may allow 1.5 or 2). The crest
   * lines' scale (CrestScale) follows a picture-size or RAPSize change under
   * the same rule.
   */
  vtkSetClampMacro(TileSizeTolerance, double, 1.0, 1e6);
  vtkGetMacro(TileSizeTolerance, double);
  ///@}
  ///@{
  /**
   * The scale of the crest lines (FieldSource FIELD_CREST), in RAPs of the
   * picture (default 1.5): vtkCrestLines' Scale is CrestScale RAPs on the
   * surface, estimated before the view from RAPSize, the picture's smaller
   * side, FrameFill and the bounding-box diagonal (at Zoom 1: the camera
   * and Zoom are the view's and leave the curves alone), and its
   * MinimumLength half that. Crests of bumps narrower than that, and
   * shorter lines, are ones a pattern cannot show opposite flows across: on
   * scanned and fine meshes the crest lines then follow the forms a viewer
   * sees instead of the scan's texture, in lines long enough to separate
   * regions. 0 gives the crest lines of the mesh as it is (the filter's
   * defaults). A change of RAPSize or of the picture size that moves the
   * scale by more than TileSizeTolerance finds the crest lines again (and
   * so the field). The processed mesh carries
   * the two lengths used, in the input's units, as the field array
   * "RAPCrestScale" (Scale, MinimumLength), so that vtkCrestLines finds the
   * same lines on it.
   */
  vtkSetClampMacro(CrestScale, double, 0.0, 1e3);
  vtkGetMacro(CrestScale, double);
  ///@}
  ///@{
  /**
   * Coarse meshes are refined to this edge length, a share of the bounding-box
   * diagonal (default 0.0125; 0: never), when their mean edge is more than
   * twice it (see "Coarse meshes" in the class description).
   */
  vtkSetClampMacro(RefineEdgeLength, double, 0.0, 1.0);
  vtkGetMacro(RefineEdgeLength, double);
  ///@}

  ///@{
  /**
   * vtkTensorFieldPropagate's ResolveZeroLines for the field from curves
   * (default off): the field turns continuously where it would jump by 90
   * degrees (flat faces between perpendicular crease lines), and the tiles
   * then fan around such faces' corners instead of meeting at a seam.
   */
  vtkSetMacro(ResolveZeroLines, bool);
  vtkGetMacro(ResolveZeroLines, bool);
  vtkBooleanMacro(ResolveZeroLines, bool);
  ///@}
  ///@{
  /**
   * Keep the propagation's and the orientation's surface structures
   * between updates (their ReuseMesh, vtkTensorFieldPropagate's and
   * vtkRAPOrient's; default off): after a change of the curves or the field
   * on the same surface (a curve edit) the two stages read their repaired
   * half-edge meshes, the propagation's intrinsic connection and curve
   * index, the orientation's quad count and curve snapper, instead of
   * making them again. The picture is the one a fresh object gives, bit for
   * bit. Off by default because the kept structures stay resident (the
   * orientation's about 50 MiB at 100k vertices, 360 MiB at 1M; the
   * propagation's are held through the orientation, whose stripe solve is
   * a one-shot chain's peak); vtkRAPInteractiveView turns it on. A camera
   * or picture change reuses the stages' outputs either way.
   */
  vtkSetMacro(ReuseMesh, bool);
  vtkGetMacro(ReuseMesh, bool);
  vtkBooleanMacro(ReuseMesh, bool);
  /**
   * Whether the surface stages that executed in the last update (the
   * propagation, the orientation) all read their kept mesh structures
   * instead of building them; false when neither executed.
   */
  vtkGetMacro(MeshReused, bool);
  ///@}
  /** Triangles of the refined copy the last update tiled (0 when the mesh was not refined). */
  vtkGetMacro(NumberOfRefinedTriangles, vtkIdType);
  /** Drop the cached stages and the offscreen window (see the class description). */
  void ReleaseCache();

  /** The surface with every array the chain computed (after Update). */
  vtkPolyData* GetProcessedMesh();

  /**
   * Sets mapper up as the render stage sets its own (pattern type, shading,
   * the on-screen size range around RAPSize), so that the processed mesh
   * drawn by it looks like the picture's surface (vtkRAPInteractiveView's
   * drag-time view).
   */
  void ConfigureMapper(vtkRAPMapper* mapper) const;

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
   * What in the current settings cannot work (a symmetry other than 0, 1, 2
   * or 4, an image size outside 16x16 to 16384x16384, a vector or tensor source
   * without an array name, a pattern type that does
   * not exist, a NaN or infinite camera setting or RAP size), as one line (""
   * when everything can run).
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
  void Enhance(vtkPolyData* mesh, vtkImageData* picture);
  /**
   * Enhance's second pass: the mesh rendered with each pixel's projected
   * motion direction (in a window of its own, without multisampling, with
   * the picture's camera), as an image of the picture's size with the float
   * 2-vectors "Direction" (unit, zero off the surface) and the scalars
   * "Mask" (255 on the surface).
   */
  vtkSmartPointer<vtkImageData> RenderMotionImage(vtkPolyData* mesh);
  /**
   * The chain's input (and, for FIELD_CURVES, curves) in the chain's frame,
   * made again only when the user's data changed; false after Fail.
   */
  bool PrepareInput(vtkPolyData* userInput, vtkPolyData* userCurves);
  /**
   * The surface the field and the tiles are made on: input itself, or for a
   * coarse triangle mesh its refined copy (stage "refine"); nullptr after Fail.
   */
  vtkPolyData* RefineCoarseMesh(vtkPolyData* input);
  /** The offscreen window at the picture's size, made on first use; false after Fail. */
  bool PrepareWindow();
  /**
   * Stage 1: the mesh with the field (and its array's name), the salient
   * curves (nullptr when none) and the arrays to bring back to the user's
   * units (name, power of the length); false after Fail.
   */
  bool RunField(vtkPolyData*& fieldMesh, std::string& fieldName, vtkPolyData*& curves,
    std::vector<std::pair<std::string, double>>& lengthArrays);
  /** RunField's principal curvature directions (FIELD_CURVATURE). */
  bool RunCurvature(vtkPolyData*& fieldMesh, std::string& fieldName,
    std::vector<std::pair<std::string, double>>& lengthArrays);
  /** RunField's propagation from crest lines or the user's curves (refined when coarse). */
  bool RunPropagation(vtkPolyData*& fieldMesh, std::string& fieldName, vtkPolyData*& curves);
  /** The view on the renderer's camera; returns pixels per unit length at the focal point. */
  double PlaceView(vtkPolyData* curves);
  /**
   * Stage 2: vtkRAPOrient on fieldMesh's field fieldName with the curves, its
   * tiles sized for pixelsPerUnit (kept while within TileSizeTolerance);
   * false after Fail.
   */
  bool RunOrient(vtkPolyData* fieldMesh, const std::string& fieldName, vtkPolyData* curves,
    double pixelsPerUnit);
  /** Stage 3: vtkFlowAdjust on the tiles for this view and its measure; nullptr after Fail. */
  vtkPolyData* RunFlowAdjust();
  /** Clear what the last update measured and produced. */
  void ClearResults();
  /**
   * ProcessedMesh from the final mesh: the user's points, length arrays
   * back in the user's units, and the camera it was adjusted for.
   */
  void ExportMesh(vtkPolyData* mesh, vtkPolyData* userInput,
    const std::vector<std::pair<std::string, double>>& lengthArrays);
  /** Render mesh with vtkRAPMapper and enhance the picture into output; false after Fail. */
  bool RenderPicture(vtkPolyData* mesh, vtkImageData* output);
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
   * The camera for the picture: View (choosing among candidates with the
   * salient curves, if any), Azimuth, Elevation and Roll, the silhouette
   * framing and Zoom.
   */
  void PlaceCamera(vtkCamera* camera, vtkPolyData* curves);
  /**
   * Start choosing the automatic view for these curves (the surface and the
   * curves are all it reads) on a thread of its own, unless the last choice
   * was for them; RunPropagation starts it beside the propagation, and
   * PlaceCamera waits for it (or starts it, for the other field sources).
   */
  void StartAutomaticView(vtkPolyData* curves);
  /** Keep the chain's camera in the user's coordinates (GetCamera, "RAPCamera"). */
  void RecordCamera(vtkCamera* camera, const double centre[3], double scale);
  /**
   * Point camera as UserCamera (the caller's, user coordinates) is, in the
   * chain's coordinates (chain = (user - centre) / scale).
   */
  void ApplyCamera(vtkCamera* camera, const double centre[3], double scale) const;

  int FieldSource;
  char* FieldArrayName;
  int Symmetry;
  int PatternType;
  int TilingMode;
  double RAPSize;
  int ImageSize[2];
  int View;
  double Azimuth;
  double Elevation;
  double Roll;
  double FrameFill;
  double Zoom;
  double ViewDirection[3];
  double ViewUp[3];
  int ShadingMode;
  bool FlowAdjust;
  bool ResolveZeroLines;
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
  struct StageTime
  {
    std::string Name;
    double Seconds;
    bool Executed;
  };
  std::vector<StageTime> StageTimes;
  double StageStart;
  double MemoryLimit;
  double TileSizeTolerance;
  double RefineEdgeLength;
  double CrestScale;
  vtkIdType NumberOfRefinedTriangles;
  bool ReuseMesh;
  bool MeshReused;
  bool CacheStale;
  struct vtkInternals;
  vtkInternals* Internals;

  vtkSmartPointer<vtkCamera> Camera;
  vtkSmartPointer<vtkPolyData> ProcessedMesh;
  vtkSmartPointer<vtkCamera> UserCamera;
  std::string FailedStage;
  std::string LastErrorText;
  std::string WarningText;
};

#endif
