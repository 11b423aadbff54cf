/**
 * @class   vtkTensorFieldPropagate
 * @brief   Smooth line, vector or cross field on a surface, propagated from
 *          salient curves and/or a vector or tensor point array.
 *
 * vtkTensorFieldPropagate solves Laplace's equation for a tangential
 * symmetric traceless tensor field with parallel transport between vertex
 * tangent planes (the paper's Sect. 4.1; shared/docs/algorithms.md section
 * 2), in the power form of an N-direction field: Symmetry 1 (vector
 * field), 2 (line field, the default) or 4 (cross field). The work is done by
 * the VTK-free rap::FieldPropagation, which this class holds while it
 * executes; this class validates, converts arrays, snaps the curves to the
 * surface and fills the output.
 *
 * Input port 0: the surface (triangles; quads, polygons and strips are
 * triangulated internally; verts and lines are ignored). Meshes that any
 * viewer shows are repaired first (rap::PolyDataMesh with Repair::Full: seams
 * welded, duplicate faces dropped, non-manifold edges and points split into
 * sheets, orientation made consistent; one warning line says what was
 * repaired); the output still has the input's points and cells, welded
 * points getting the same values and a split point its first sheet's. The
 * operator is built on the intrinsic Delaunay triangulation of the surface
 * (rap::IntrinsicTriangulation), so that needle-like triangles up to 180
 * degrees keep the system positive definite. Input port 1
 * (optional, SetCurvesConnection): polylines on or near the surface,
 * e.g. vtkCrestLines' output or curves a user drew. Each polyline point must
 * lie within CurveTolerance (relative to the surface's bounding-box diagonal)
 * of the surface; the polyline is sampled every half mean edge length, each
 * sample snapped to the nearest surface point (rap::CurveSnap) and given to
 * that triangle's nearest vertex with its segment's tangent. Curves that
 * carry their mesh location (point arrays "SurfaceEdge" and
 * "SurfaceEdgeWeight", as vtkCrestLines writes them: input arrays 2 and 3)
 * need no search:
 * each segment is put on the face that holds it (the faces around it found
 * once per segment), and a located point is checked against its location.
 * A point between two segments is snapped once and gives both tangents. A
 * vertex's constraint is the mean power form of its samples' tangents
 * projected to its tangent plane; for N = 2 and 4 a tangent's sign is
 * irrelevant, for N = 1 the polyline's point order gives the direction.
 * Every line cell is used (cell arrays such as vtkCrestLines' CrestType are
 * not read: select lines upstream, e.g. with vtkThreshold and
 * vtkGeometryFilter). A polyline point, or a point of a segment between two,
 * farther than the tolerance from the surface is an error: a chord through
 * the surface would snap arbitrarily.
 *
 * Besides or instead of curves, a point array chosen with
 * SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
 * name): 3-vectors, or symmetric 3x3 tensors with 6 (XX YY ZZ XY YZ XZ) or 9
 * components, e.g. a simulation's stress, projected to the tangent plane as
 * P S P (tensors need N = 2 or 4). Where the point array chosen as input
 * array 1 (SetConstraintMaskArrayName, or SetInputArrayToProcess(1, 0, 0,
 * vtkDataObject::FIELD_ASSOCIATION_POINTS, name)) is non-zero, its value is a hard constraint
 * (curves win where both constrain a vertex). Elsewhere, with SoftGuidance
 * on, it guides the field softly: SmoothingWeight 0 reproduces the projected
 * field, larger weights smooth it over about sqrt(SmoothingWeight) edges.
 * The array's magnitude is kept (FieldMagnitude is in its units).
 *
 * A connected component with no constraint and no guidance gets the
 * Fallback: FALLBACK_SMOOTHEST (default: the smoothest field, RMS magnitude
 * 1), FALLBACK_PRINCIPAL_CURVATURE (alignment with the maximum-curvature
 * direction of a curvature tensor estimated inside, N = 2 or 4; to use
 * another curvature estimate such as vtkPrincipalCurvatures' CurvatureTensor,
 * give it as the input array instead), or FALLBACK_NONE, which makes such a
 * component an error rather than a silent zero field.
 *
 * Output: the input surface (same points, cells and arrays) with
 *  - point "FieldTensor" (9 components, world coordinates, row-major): for
 *    N = 2 the line field's tangential traceless tensor |z| (d d^T - e e^T),
 *    d the major direction, e = n x d. For N = 1 and N = 4 it is the power
 *    form z read as such a tensor: its major direction u is at half (N = 1)
 *    or twice (N = 4) the field's angle in the intrinsic vertex frame, so
 *    the vector (N = 1) or any cross arm (N = 4) is at N / 2 times u's frame
 *    angle. It is continuous, free of sign and arm choices, and determines z;
 *    for the directions themselves use FieldDirection;
 *  - point "FieldDirection" (unit tangent): one of the N directions; for
 *    N = 1 the vector's own direction with its sign; the other directions of
 *    a cross are quarter turns about the normal;
 *  - point "FieldMagnitude": |z| (small near singularities);
 *  - cell "SingularityIndex" (int, units of 1/N): the index of each input
 *    polygon, the sum over its triangles, which for a quad is the index
 *    around its four edges; 0 for verts and lines.
 * Points used by no polygon get zeros. Each name is settable.
 *
 * Solvers: SOLVER_DIRECT (sparse Cholesky, Eigen SimplicialLDLT),
 * SOLVER_MULTILEVEL (conjugate gradients preconditioned by smoothed
 * aggregation multigrid, rap::MultilevelSolver, down to SolverTolerance), or
 * SOLVER_AUTOMATIC (default): direct up to DirectSolverMaximumSize unknowns,
 * where it is as fast and exact, multilevel above.
 *
 * Defaults: Symmetry 2, FALLBACK_SMOOTHEST, no mask, SoftGuidance on,
 * SmoothingWeight 1, CurveTolerance 0.01, SOLVER_AUTOMATIC,
 * DirectSolverMaximumSize 5000, SolverTolerance 1e-5, MaximumIterations 500.
 *
 * @sa rap::FieldPropagation rap::FieldConnection rap::MultilevelSolver
 * vtkRAPOrient vtkCrestLines vtkPrincipalCurvatures
 */
#ifndef vtkTensorFieldPropagate_h
#define vtkTensorFieldPropagate_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkRAPFiltersModule.h" // for export macro

#include <memory> // for std::unique_ptr
#include <string> // for the array names

class VTKRAPFILTERS_EXPORT vtkTensorFieldPropagate : public vtkPolyDataAlgorithm
{
public:
  static vtkTensorFieldPropagate* New();
  vtkTypeMacro(vtkTensorFieldPropagate, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum FallbackModes
  {
    FALLBACK_NONE = 0,
    FALLBACK_SMOOTHEST = 1,
    FALLBACK_PRINCIPAL_CURVATURE = 2
  };
  enum SolverTypes
  {
    SOLVER_AUTOMATIC = 0,
    SOLVER_DIRECT = 1,
    SOLVER_MULTILEVEL = 2
  };

  ///@{
  /**
   * The constraint polylines (input port 1, optional): the curves port, named
   * as in vtkRAPOrient, vtkFlowAdjust and vtkRAPIllusion.
   */
  void SetCurvesConnection(vtkAlgorithmOutput* output);
  void SetCurvesData(vtkDataObject* curves);
  ///@}

  ///@{
  /**
   * 1 (vector field), 2 (line field) or 4 (cross field); default 2, the
   * setting of the same name in vtkRAPOrient, vtkFlowAdjust and
   * vtkRAPIllusion. Values are clamped to 1-4; 3 is an error when the filter
   * runs.
   */
  vtkSetClampMacro(Symmetry, int, 1, 4);
  vtkGetMacro(Symmetry, int);
  ///@}

  ///@{
  /**
   * The names of earlier versions, kept for scripts: SetConstraintCurves* is
   * SetCurves*, SymmetryOrder is Symmetry.
   */
  void SetConstraintCurvesConnection(vtkAlgorithmOutput* output)
  {
    this->SetCurvesConnection(output);
  }
  void SetConstraintCurvesData(vtkDataObject* curves) { this->SetCurvesData(curves); }
  void SetSymmetryOrder(int symmetry) { this->SetSymmetry(symmetry); }
  int GetSymmetryOrder() { return this->GetSymmetry(); }
  ///@}

  ///@{
  /** What unconstrained components get (default FALLBACK_SMOOTHEST). */
  vtkSetClampMacro(Fallback, int, FALLBACK_NONE, FALLBACK_PRINCIPAL_CURVATURE);
  vtkGetMacro(Fallback, int);
  void SetFallbackToNone() { this->SetFallback(FALLBACK_NONE); }
  void SetFallbackToSmoothest() { this->SetFallback(FALLBACK_SMOOTHEST); }
  void SetFallbackToPrincipalCurvature() { this->SetFallback(FALLBACK_PRINCIPAL_CURVATURE); }
  ///@}

  ///@{
  /**
   * Point array whose non-zero values mark where the input array is a hard
   * constraint: input array 1 (default none; null or empty sets none,
   * GetConstraintMaskArrayName then gives nullptr).
   */
  void SetConstraintMaskArrayName(const char* name);
  const char* GetConstraintMaskArrayName();
  ///@}

  ///@{
  /** Use the input array as soft guidance where it is not hard (default on). */
  vtkSetMacro(SoftGuidance, bool);
  vtkGetMacro(SoftGuidance, bool);
  vtkBooleanMacro(SoftGuidance, bool);
  ///@}

  ///@{
  /**
   * Turn line and cross fields from curves continuously across their zero
   * lines (default off). Where every constraint is the same direction up to
   * transport, as on a flat face between perpendicular curves (a CAD part's
   * face with crease lines on its sides), the propagated power form is real
   * and vanishes along a line, across which the direction jumps by 90
   * degrees (lines; 45 for crosses). On: around such a line the field turns
   * through the middle direction instead (rap::FieldPropagation::
   * ResolveZeroLines); the constraints and everything away from the lines
   * stay as they are, and no edge is made to jump that did not. Vector
   * fields and fields from data are never changed. Off by default because
   * the picture is a trade: a continuous field fans around the corners of
   * such faces, and vtkRAPOrient's tiles then stretch with the fans (7-8% of
   * a creased box's cells by more than 1.5 times, against 0.5-1% where
   * each side of the jump keeps straight tiles up to a seam).
   */
  vtkSetMacro(ResolveZeroLines, bool);
  vtkGetMacro(ResolveZeroLines, bool);
  vtkBooleanMacro(ResolveZeroLines, bool);
  ///@}

  ///@{
  /** Smoothness against soft guidance; 0 reproduces the guidance (default 1). */
  vtkSetClampMacro(SmoothingWeight, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SmoothingWeight, double);
  ///@}

  ///@{
  /**
   * Largest distance of a curve point from the surface, as a fraction of the
   * surface's bounding-box diagonal (default 0.01).
   */
  vtkSetClampMacro(CurveTolerance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(CurveTolerance, double);
  ///@}

  ///@{
  /** Linear solver (default SOLVER_AUTOMATIC). */
  vtkSetClampMacro(Solver, int, SOLVER_AUTOMATIC, SOLVER_MULTILEVEL);
  vtkGetMacro(Solver, int);
  void SetSolverToAutomatic() { this->SetSolver(SOLVER_AUTOMATIC); }
  void SetSolverToDirect() { this->SetSolver(SOLVER_DIRECT); }
  void SetSolverToMultilevel() { this->SetSolver(SOLVER_MULTILEVEL); }
  ///@}

  ///@{
  /** SOLVER_AUTOMATIC solves directly up to this many unknowns (default 5000). */
  vtkSetClampMacro(DirectSolverMaximumSize, int, 0, VTK_INT_MAX);
  vtkGetMacro(DirectSolverMaximumSize, int);
  ///@}

  ///@{
  /** Multilevel solver: relative residual to reach (default 1e-5) and iteration limit (500). */
  vtkSetClampMacro(SolverTolerance, double, 1e-15, 1.0);
  vtkGetMacro(SolverTolerance, double);
  vtkSetClampMacro(MaximumIterations, int, 1, VTK_INT_MAX);
  vtkGetMacro(MaximumIterations, int);
  ///@}

  ///@{
  /** Output array names (defaults FieldTensor, FieldDirection, FieldMagnitude, SingularityIndex).
   */
  vtkSetStdStringFromCharMacro(FieldTensorArrayName);
  vtkGetCharFromStdStringMacro(FieldTensorArrayName);
  vtkSetStdStringFromCharMacro(FieldDirectionArrayName);
  vtkGetCharFromStdStringMacro(FieldDirectionArrayName);
  vtkSetStdStringFromCharMacro(FieldMagnitudeArrayName);
  vtkGetCharFromStdStringMacro(FieldMagnitudeArrayName);
  vtkSetStdStringFromCharMacro(SingularityIndexArrayName);
  vtkGetCharFromStdStringMacro(SingularityIndexArrayName);
  ///@}

  ///@{
  /**
   * Point arrays of the curves that say where on the mesh each curve point
   * lies, as vtkCrestLines writes them: input arrays 2 and 3 (on port 1;
   * defaults vtkRAPArrays' SurfaceEdge, SurfaceEdgeWeight; these setters
   * forward to SetInputArrayToProcess): curves that carry them are put on the
   * mesh without a search. Curves without them, or whose locations do not
   * fit this mesh, are searched for; an array of another shape is an error.
   */
  void SetSurfaceEdgeArrayName(const char* name);
  const char* GetSurfaceEdgeArrayName();
  void SetSurfaceEdgeWeightArrayName(const char* name);
  const char* GetSurfaceEdgeWeightArrayName();
  ///@}

  ///@{
  /**
   * About the last update: hard-constrained points, CG iterations (0 when
   * direct) plus, for the smoothest field, the eigen-solver's iterations
   * (one preconditioner application and one matrix product each, with either
   * solver), and edges flipped to make the operator's triangulation intrinsic
   * Delaunay (0 when the mesh is Delaunay already).
   */
  vtkGetMacro(NumberOfConstrainedPoints, vtkIdType);
  vtkGetMacro(NumberOfIterations, int);
  vtkGetMacro(NumberOfIntrinsicFlips, int);
  ///@}

  ///@{
  /**
   * About the last update: zero lines made continuous (ResolveZeroLines;
   * counted in pieces, a line's part between curves), and the points changed.
   */
  vtkGetMacro(NumberOfZeroLines, int);
  vtkGetMacro(NumberOfZeroLinePoints, vtkIdType);
  ///@}

  ///@{
  /**
   * About the last update's curves: their segments of non-zero length, and
   * those of them whose face came from the points' mesh locations
   * (SurfaceEdge, SurfaceEdgeWeight), sampled among the faces around it
   * without a search of the surface.
   */
  vtkGetMacro(NumberOfCurveSegments, vtkIdType);
  vtkGetMacro(NumberOfLocatedCurveSegments, vtkIdType);
  ///@}

  ///@{
  /**
   * Where the last update's time went, in seconds: putting the curves on the
   * mesh (CurveSeconds), and the linear algebra of the propagation
   * (SolveSeconds: assembly, factorisation or multigrid setup, and the
   * solve or iterations).
   */
  vtkGetMacro(CurveSeconds, double);
  vtkGetMacro(SolveSeconds, double);
  ///@}

  ///@{
  /**
   * Keep the surface's structures between updates (default on): the
   * repaired half-edge mesh, its intrinsic Delaunay connection and the
   * curve index are built once and reused while the input surface is the
   * same: its points and its cells are the same objects with the same
   * modification times (rap::SurfaceKey, as in vtkRAPOrient), so that an
   * update after a change of the curves, the data or the settings only snaps the curves and
   * solves (what a live window needs after a curve edit). The result is the
   * one a fresh filter gives, bit for bit. Off builds everything each update
   * and keeps nothing; ReleaseCache() frees the kept structures now.
   * (Starting CG from the last field instead of the coarse solution is not
   * done: measured on a noisy 99k-vertex sphere with 803 crest lines, one
   * line added or removed, it took 4 or 5 iterations instead of 7, but the
   * solve, whose time is the assembly and the multigrid setup for the new
   * system, took 0.17 to 0.26 s against 0.18 to 0.33 s, within the noise;
   * the field differed from a fresh solve by 5e-6 relative.)
   */
  vtkSetMacro(ReuseMesh, bool);
  vtkGetMacro(ReuseMesh, bool);
  vtkBooleanMacro(ReuseMesh, bool);
  void ReleaseCache();
  /** Whether the last update reused the kept surface. */
  vtkGetMacro(MeshReused, bool);
  ///@}

  vtkTensorFieldPropagate(const vtkTensorFieldPropagate&) = delete;
  void operator=(const vtkTensorFieldPropagate&) = delete;

protected:
  vtkTensorFieldPropagate();
  ~vtkTensorFieldPropagate() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Symmetry;
  int Fallback;
  bool ResolveZeroLines;
  bool SoftGuidance;
  double SmoothingWeight;
  double CurveTolerance;
  int Solver;
  int DirectSolverMaximumSize;
  double SolverTolerance;
  int MaximumIterations;
  std::string FieldTensorArrayName;
  std::string FieldDirectionArrayName;
  std::string FieldMagnitudeArrayName;
  std::string SingularityIndexArrayName;

  vtkIdType NumberOfConstrainedPoints;
  int NumberOfIterations;
  int NumberOfIntrinsicFlips;
  int NumberOfZeroLines;
  vtkIdType NumberOfZeroLinePoints;
  vtkIdType NumberOfCurveSegments;
  vtkIdType NumberOfLocatedCurveSegments;
  double CurveSeconds;
  double SolveSeconds;
  bool ReuseMesh;
  bool MeshReused;

private:
  struct Core;
  /** The kept surface structures (ReuseMesh), or null. */
  std::unique_ptr<Core> Cache;
  /** Core for this input: the kept one if it is still valid, else a new one (null on error). */
  Core* SurfaceCore(vtkPolyData* input, std::string& error);
  /** The core's propagation options from this filter's settings. */
  void SetCoreOptions(Core& core) const;
  bool ReadInputArrays(vtkPolyData* input, Core& core, std::string& error);
  bool SnapCurves(vtkPolyData* curves, Core& core, std::string& error);
  void FillOutput(vtkPolyData* input, const Core& core, vtkPolyData* output);
};

#endif
