/**
 * @class   vtkRAPOrient
 * @brief   From a vector, line or cross field to oriented RAP tiles:
 *          one direction per region, and per-cell RAP coordinates for
 *          vtkRAPMapper, on quad meshes and on any triangle mesh.
 *
 * Input port 0: a surface (vtkPolyData polygons) with a point field chosen by
 * SetInputArrayToProcess(0, ...): 3-vectors (used as they are for Symmetry 1,
 * as lines or crosses for 2 and 4) or symmetric tensors of 6 (XX YY ZZ XY YZ
 * XZ) or 9 components, whose tangent-projected major eigenvector gives the
 * lines (vtkTensorFieldPropagate's output). Default array: "FieldTensor", or
 * "FieldDirection" when the input has no "FieldTensor". Points where the field
 * vanishes take the direction of their neighbours.
 *
 * Input port 1 (optional): salient curves, polylines (vtkCrestLines output or
 * the user's own) on or near the surface, followed along mesh edges through
 * the vertices their samples snap to (rap::CurveEdges; an error if a curve
 * point is farther from the surface than CurveTolerance of the bounding-box
 * diagonal). Curves that carry
 * their mesh location (point arrays "SurfaceEdge" and "SurfaceEdgeWeight", as
 * vtkCrestLines writes them: input arrays 1 and 2) stay on the
 * sheet of the surface they were made on; others snap to the nearest
 * vertex. Where a curve cannot be followed along the edges (it jumps between
 * two sheets that nearly touch, or between parts of the surface) it is split
 * there, with one warning giving the number of gaps (NumberOfCurveGaps).
 *
 * Motion (rap::FlowRegions): one direction out of the Symmetry directions per
 * cell, continuous inside regions and turned by BoundaryTurn across the curves
 * (180 degrees: opposite) along their whole length, also where the curves are
 * open. A line that reverses the motion cannot end at a regular point, so the
 * motion also turns along short cuts that continue the curves' open ends
 * along the field (a shear boundary: opposite flows side by side) until they
 * meet another end, a +-1/2 or +-1/4 singularity (which needs a cut of its own
 * too) or the boundary; the cuts are reported on output port 1. Regions (cells
 * joined across edges where the motion is continuous) smaller than
 * MinimumRegionArea or narrower than MinimumRegionWidth join a neighbour
 * where that keeps the curves' turn; those smaller than a quarter of
 * MinimumRegionArea or narrower than a third of MinimumRegionWidth join one
 * in any case (a pocket of a few cells beside a curve shows a speck of a
 * tile, not a side that moves).
 *
 * Tiling (TilingMode): QUAD_CELLS, the paper's one RAP per quad: per-quad
 * direction slice in the quad's own (s, t) frame, corners (0,0) (1,0) (1,1)
 * (0,1) in cell order; FIELD_ALIGNED: a field-aligned periodic
 * parameterisation of any mesh (stripe patterns, rap::StripeParameterization):
 * per-corner (u, v) with u along the oriented field and v across it, one unit
 * per RAPSize in object space, so each unit cell of (u, v) is one RAP tile;
 * AUTOMATIC (default): QUAD_CELLS when every polygon is a quad and the quads'
 * mean side is within a factor 1.6 of RAPSize (any size while RAPSize is 0),
 * else FIELD_ALIGNED. The three corners of a cell use one branch of the periodic
 * coordinates (they may jump by whole periods between cells, never inside one);
 * a polygon whose triangles' tiles do not meet on its diagonals (a seam of
 * the stripes, a jump of the field or a cut runs through it) takes its first
 * triangle's tiles continued over it, and only polygons with a singular
 * triangle get no pattern.
 *
 * Output port 0: the input with its arrays, plus (names settable):
 * - point "RAPDirection": the motion's unit direction (at a point on a curve
 *   or a cut, that of its first cell);
 * - point "RAPSign": +1 where RAPDirection is the input's representative (the
 *   3-vector itself, or the major eigenvector at an angle in (-90, 90] degrees
 *   from the point's first tangent basis vector, rap::SurfaceMesh::TangentBasis),
 *   -1 where it is turned by more than a quarter turn;
 * - cell "RegionId";
 * - cell "RAPCornerCoordinates": 2 x corners values (6 for triangles, 8 when
 *   quads are present), (s, t) or (u, v) per corner in tile units;
 * - cell "RAPSlice": the direction slice (0 to NumberOfDirections - 1) that,
 *   turned by half a turn where the cell's RAPSign is negative (sum over its
 *   points, as vtkRAPMapper does), gives the oriented motion; for field-aligned
 *   cells the motion is along +u, so 0 or NumberOfDirections / 2; -1 for cells
 *   without a pattern;
 * - cell "RAPSingular": 1 where a singularity of the field or of the stripes
 *   leaves no pattern (vtkRAPMapper fills it with its neutral colour);
 * - cell "RAPMotion": the cell's unit motion direction (the way its pattern
 *   moves; zero for cells without faces).
 *
 * Output port 1: the cuts, lines along the mesh edges (not on a curve) where
 * the motion turns, with cell arrays "CutTurn" (degrees, counter-clockwise
 * from the face on the edge's left to the one on its right, the edge running
 * from its first point to its second) and "ContinuesCurve" (1 on the
 * continuations of open curves, 0 on cuts that join singularities only).
 *
 * Output port 2: the salient curves as the mesh edges they were snapped to
 * (lines of two of the input's points each, running the curve's way), for
 * vtkFlowAdjust's measure and for a look at where the curves went.
 *
 * Errors (vtkErrorMacro, empty output): no or an unknown field array, wrong
 * number of components, NaN values, a field that is zero everywhere (or on a
 * whole connected part), non-manifold or non-orientable surfaces, curves too far
 * from the surface, symmetry not 1, 2 or 4, a tensor field with symmetry 1, a
 * boundary turn that is not a multiple of 360 / Symmetry.
 *
 * @sa vtkRAPMapper vtkTensorFieldPropagate vtkCrestLines rap::OrientedTiling
 */
#ifndef vtkRAPOrient_h
#define vtkRAPOrient_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkRAPFiltersModule.h" // for export macro

#include <memory> // for std::unique_ptr
#include <string> // for std::string
#include <vector> // for std::vector

namespace rap
{
class OrientedTiling;
struct QuadCount;
class SurfaceMesh;
}

class VTKRAPFILTERS_EXPORT vtkRAPOrient : public vtkPolyDataAlgorithm
{
public:
  static vtkRAPOrient* New();
  vtkTypeMacro(vtkRAPOrient, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Salient curves (input port 1, optional). */
  void SetCurvesConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetCurvesData(vtkDataObject* curves) { this->SetInputData(1, curves); }

  ///@{
  /**
   * Symmetry of the field: 1 vector, 2 line (default), 4 cross (clamped to
   * 1-4; 3 is an error when the filter runs). The setting of the same name in
   * vtkTensorFieldPropagate, vtkFlowAdjust and vtkRAPIllusion.
   */
  vtkSetClampMacro(Symmetry, int, 1, 4);
  vtkGetMacro(Symmetry, int);
  ///@}

  ///@{
  /**
   * Turn of the motion across salient curves, degrees, counter-clockwise (about
   * the outward normal) from the curve's left side to its right side, the
   * curve running in the order of its points (default 180: opposite). A
   * multiple of 360 / Symmetry: 0 or 180 for lines, 0, 90, 180 or 270 for
   * crosses.
   */
  vtkSetMacro(BoundaryTurn, double);
  vtkGetMacro(BoundaryTurn, double);
  ///@}

  enum TilingModes
  {
    AUTOMATIC = 0,
    QUAD_CELLS = 1,
    FIELD_ALIGNED = 2
  };

  ///@{
  /** How cells get RAP coordinates (default AUTOMATIC, see the class description). */
  vtkSetClampMacro(TilingMode, int, AUTOMATIC, FIELD_ALIGNED);
  vtkGetMacro(TilingMode, int);
  void SetTilingModeToAutomatic() { this->SetTilingMode(AUTOMATIC); }
  void SetTilingModeToQuadCells() { this->SetTilingMode(QUAD_CELLS); }
  void SetTilingModeToFieldAligned() { this->SetTilingMode(FIELD_ALIGNED); }
  ///@}

  ///@{
  /**
   * Object-space length of one RAP tile for field-aligned tiling (default 0:
   * 1/40 of the bounding-box diagonal). GetUsedRAPSize() tells the value used.
   */
  vtkSetMacro(RAPSize, double);
  vtkGetMacro(RAPSize, double);
  vtkGetMacro(UsedRAPSize, double);
  ///@}

  ///@{
  /**
   * Largest distance of a curve point from the surface, as a fraction of the
   * surface's bounding-box diagonal (default 0.01): the unit and default of
   * vtkTensorFieldPropagate's CurveTolerance, so that curves the field stage
   * takes are taken here too.
   */
  vtkSetClampMacro(CurveTolerance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(CurveTolerance, double);
  ///@}

  ///@{
  /**
   * The curves' point arrays that say where on the surface each curve point
   * lies, as vtkCrestLines writes them: input arrays 1 and 2 (on port 1, the
   * curves; defaults vtkRAPArrays' "SurfaceEdge", "SurfaceEdgeWeight"); these
   * setters forward to SetInputArrayToProcess. Curves without them, or whose
   * locations do not fit this surface, are snapped by distance alone; an
   * array of another shape is an error.
   */
  void SetSurfaceEdgeArrayName(const char* name);
  const char* GetSurfaceEdgeArrayName();
  void SetSurfaceEdgeWeightArrayName(const char* name);
  const char* GetSurfaceEdgeWeightArrayName();
  ///@}

  ///@{
  /** Number of direction slices of the pattern set, for RAPSlice (default 36). */
  vtkSetClampMacro(NumberOfDirections, int, 1, 360);
  vtkGetMacro(NumberOfDirections, int);
  ///@}

  ///@{
  /** Inverse iterations of the stripe eigen-solve (default 4; see rap::StripeParameterization). */
  vtkSetClampMacro(StripeIterations, int, 1, 100);
  vtkGetMacro(StripeIterations, int);
  ///@}

  ///@{
  /**
   * Regions smaller than this many tile areas (default 1), or narrower than
   * this many tile lengths (default 0.3; width = 2 area / perimeter), join
   * their neighbour with the longest shared boundary where no turn of whole
   * regions gives the curves on their boundary their turn back; regions below
   * a quarter of this area or a third of this width join one in any case.
   * The tile is RAPSize for field-aligned tiling, two mean edge lengths for
   * one RAP per quad.
   */
  vtkSetClampMacro(MinimumRegionArea, double, 0.0, 1e6);
  vtkGetMacro(MinimumRegionArea, double);
  vtkSetClampMacro(MinimumRegionWidth, double, 0.0, 1e6);
  vtkGetMacro(MinimumRegionWidth, double);
  ///@}

  ///@{
  /** Output array names (defaults in the class description). */
  vtkSetStringMacro(DirectionArrayName);
  vtkGetStringMacro(DirectionArrayName);
  vtkSetStringMacro(SignArrayName);
  vtkGetStringMacro(SignArrayName);
  vtkSetStringMacro(RegionArrayName);
  vtkGetStringMacro(RegionArrayName);
  vtkSetStringMacro(CornerCoordinatesArrayName);
  vtkGetStringMacro(CornerCoordinatesArrayName);
  vtkSetStringMacro(SliceArrayName);
  vtkGetStringMacro(SliceArrayName);
  vtkSetStringMacro(SingularArrayName);
  vtkGetStringMacro(SingularArrayName);
  vtkSetStringMacro(MotionArrayName);
  vtkGetStringMacro(MotionArrayName);
  ///@}

  ///@{
  /** What the last update found. */
  vtkGetMacro(NumberOfRegions, int);
  vtkGetMacro(NumberOfCutEdges, int);
  vtkGetMacro(CutLength, double);
  /** Length of the cuts that continue open curves (a part of CutLength). */
  vtkGetMacro(ContinuationLength, double);
  /** Regions joined to a neighbour for being too small or narrow. */
  vtkGetMacro(NumberOfMergedRegions, int);
  /** Faces around which the field has a fractional index (half or quarter). */
  vtkGetMacro(NumberOfBranchFaces, int);
  vtkGetMacro(NumberOfSingularCells, vtkIdType);
  /** Points whose zero field was filled in from their neighbours. */
  vtkGetMacro(NumberOfFilledPoints, vtkIdType);
  /** Share of the curves' length where the motion turns by BoundaryTurn across them. */
  vtkGetMacro(BoundaryAgreement, double);
  /** True when the last update tiled one RAP per quad. */
  vtkGetMacro(UsedQuadCells, bool);
  /** Places where a curve could not be followed along the mesh edges and was split. */
  vtkGetMacro(NumberOfCurveGaps, int);
  ///@}

  ///@{
  /**
   * Wall-clock seconds of the parts of the last update, for benchmarks and
   * profiles: 0 "mesh" (the half-edge mesh and its repair, or the check
   * that the kept one fits: ReuseMesh), 1 "field", 2
   * "curves" (following them along the edges), 3 "orientation" (the tiles'
   * signs, rap::Orientation), 4 "stripes" (rap::StripeParameterization), 5
   * "coordinates" (per-face (u, v)), 6 "flow regions" (rap::FlowRegions, on
   * a thread of its own beside steps 4 and 5, so the steps' sum exceeds the
   * update), 7 "arrays" (the outputs). Step i out of GetNumberOfSteps().
   */
  static int GetNumberOfSteps();
  static const char* GetStepName(int i);
  double GetStepSeconds(int i) const;
  ///@}

  ///@{
  /**
   * Keep the surface's structures between updates (default off): the
   * repaired half-edge mesh, its quad count and diagonals and the curve
   * snapper (with its spatial index, once a curve without a mesh location
   * needed it) are built once and reused while the input surface is the
   * same: its points and its cells are the same objects with the same
   * modification times (a field stage that shallow-copies the surface, such
   * as vtkTensorFieldPropagate, passes them on unchanged), so that an update
   * after a change of the field, the curves or the settings only reads them
   * and tiles (what a live window needs after a curve edit). The result is
   * the one a fresh filter gives, bit for bit. Off builds everything each
   * update and keeps nothing; ReleaseCache() frees the kept structures now.
   * The setting and names of vtkTensorFieldPropagate's, but off by default:
   * the kept mesh stays resident after the update (about 50 MiB at 100k
   * vertices, 360 MiB at 1M), which in a one-shot chain lifts the peak of
   * the stages after orient (the render) above the 1M chain's peak; a live
   * window that edits curves turns it on.
   */
  vtkSetMacro(ReuseMesh, bool);
  vtkGetMacro(ReuseMesh, bool);
  vtkBooleanMacro(ReuseMesh, bool);
  void ReleaseCache();
  /** Whether the last update reused the kept surface. */
  vtkGetMacro(MeshReused, bool);
  ///@}

  vtkRAPOrient(const vtkRAPOrient&) = delete;
  void operator=(const vtkRAPOrient&) = delete;

protected:
  vtkRAPOrient();
  ~vtkRAPOrient() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /**
   * The field array to orient (FieldDirection stands in for a missing
   * FieldTensor); null with an error that names what is there.
   */
  vtkDataArray* FindField(
    vtkPolyData* input, vtkInformationVector** inputVector, std::string& error);
  /** The results an update reports (counts, lengths, step times), as before any. */
  void ClearResults();
  /** Symmetry and BoundaryTurn valid (the turn in units of 360 / Symmetry degrees), else an error. */
  bool CheckSettings(double& turnUnits);
  /** Quad cells or field-aligned tiles (UsedQuadCells, UsedRAPSize), else an error. */
  bool ChooseTiling(const rap::QuadCount& count, const rap::SurfaceMesh& mesh);

  int Symmetry;
  double BoundaryTurn;
  int TilingMode;
  double RAPSize;
  double UsedRAPSize;
  double CurveTolerance;
  int NumberOfDirections;
  int StripeIterations;
  double MinimumRegionArea;
  double MinimumRegionWidth;
  char* DirectionArrayName;
  char* SignArrayName;
  char* RegionArrayName;
  char* CornerCoordinatesArrayName;
  char* SliceArrayName;
  char* SingularArrayName;
  char* MotionArrayName;

  int NumberOfRegions;
  int NumberOfCutEdges;
  double CutLength;
  double ContinuationLength;
  int NumberOfMergedRegions;
  int NumberOfBranchFaces;
  vtkIdType NumberOfSingularCells;
  vtkIdType NumberOfFilledPoints;
  double BoundaryAgreement;
  bool UsedQuadCells;
  int NumberOfCurveGaps;
  double StepSeconds[8];
  bool ReuseMesh;
  bool MeshReused;

  std::unique_ptr<rap::OrientedTiling> Tiling;

private:
  struct Core;
  /** The kept surface structures (ReuseMesh), or null. */
  std::unique_ptr<Core> Cache;
  /** Core for this input: the kept one if it is still valid, else a new one (null on error). */
  Core* SurfaceCore(vtkPolyData* input, std::string& error);
  /**
   * The curves on the kept surface's edges (curveEdges, as rap::SnapCurves
   * marks them), a warning where they had to be split; false after an error.
   */
  bool PlaceCurves(Core& kept, vtkPolyData* curves, std::vector<signed char>& curveEdges);
  /** The tiles' arrays on output 0, the cuts (1), the curve edges (2) and the counts. */
  void WriteOutputs(const Core& kept, vtkPolyData* input,
    const std::vector<signed char>& curveEdges, vtkInformationVector* outputVector);
};

#endif
