/**
 * @class   vtkCrestLines
 * @brief   Ridge and valley lines (and sharp feature edges) of a surface, as
 *          polylines lying on it: the salient curves of the illusion pipeline.
 *
 * vtkCrestLines finds crest lines the way Ohtake et al. (2004) and Yoshizawa
 * et al. (2005) do: where the derivative of the dominant principal curvature
 * along its own direction crosses zero (rap::CrestLines has the rules). Ridges
 * are maxima of k_max where k_max > |k_min| (convex crests, seen from the
 * outward normal); valleys are minima of k_min where k_min < -|k_max|
 * (concave ones). Reversing the surface's orientation swaps the two.
 *
 * Curvatures: when the input has the point arrays of vtkPrincipalCurvatures
 * (input arrays 0 to 5, by default vtkRAPArrays' "MaxCurvature",
 * "MinCurvature", "MaxCurvatureDirection", "MinCurvatureDirection",
 * "MaxCurvatureDerivative", "MinCurvatureDerivative"; change them with
 * SetInputArrayToProcess) they are used; one of another shape than the
 * contract's is an error. Otherwise they are computed with the same core, using
 * SmoothingIterations (default 2; vtkPrincipalCurvatures' default is 0, so
 * give it the same value upstream to get the same lines).
 *
 * Scale (world units, default 0) asks for the crests of the form rather than
 * of the mesh: on scanned or fine meshes the curvatures are then computed on a
 * copy smoothed to that size, and the lines found there are laid back on the
 * input's own edges (see SetScale).
 *
 * Feature-edge mode, for CAD-like meshes with sharp edges: ExtractFeatureEdges
 * adds the chains of edges whose dihedral angle exceeds FeatureAngle; with
 * ExtractRidges and ExtractValleys off it is the only mode.
 *
 * Output: vtkPolyData polylines (closed ones repeat their first point) whose
 * points lie on edges or vertices of the input surface, sorted by decreasing
 * strength. Cell arrays (names settable):
 *  - "CrestType" (int): 1 ridge, 2 valley, 3 feature edge (0 is left free for
 *    curves that users add);
 *  - "CrestStrength" (double): the integral of |k| along the line (k_max for
 *    ridges, k_min for valleys), dimensionless; for feature edges the
 *    integral of the dihedral angle over the mean edge length;
 *  - "CrestLength" (double): the line's length;
 *  - "CurveId" (int): 0, 1, ... in output order (0 is the strongest).
 * Point arrays: "CrestTangent" (unit tangent of the line), "SurfaceEdge"
 * (2 ids: the input points of the edge the point lies on, twice the same id
 * for a point on a vertex) and "SurfaceEdgeWeight" (w: the point is
 * (1 - w) p0 + w p1).
 *
 * The output feeds vtkTensorFieldPropagate's constraint port as it is. To
 * edit it, use ordinary filters: vtkThreshold on CurveId, CrestType or
 * CrestStrength (then vtkGeometryFilter) removes curves, vtkAppendPolyData
 * adds the user's own polylines.
 *
 * A surface with no crest (a plane, flat regions) gives an empty output, not
 * an error. Where the dominant curvature is constant along its own lines
 * (spheres, cylinders) its derivative is zero and there is no crest; on a
 * torus, whose tube curvature is constant too, the discretisation error of
 * the estimate can still make lines, which MinimumStrength cannot tell
 * apart.
 *
 * The mesh is repaired first where it needs it (rap::PolyDataMesh with
 * Repair::Full: seams welded, so that crests run across them; duplicate
 * faces dropped; non-manifold edges and points split into sheets), with one
 * warning line saying what changed; given curvature arrays are read per input
 * point, and SurfaceEdge names input points. Bad input (NaN coordinates, no
 * polygons) is an error with an empty output.
 *
 * @sa vtkPrincipalCurvatures vtkFeatureEdges vtkThreshold vtkAppendPolyData
 */
#ifndef vtkCrestLines_h
#define vtkCrestLines_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkRAPFiltersModule.h" // for export macro

#include <memory> // for std::unique_ptr

namespace rap
{
class CrestLines;
class PrincipalCurvatures;
}

class VTKRAPFILTERS_EXPORT vtkCrestLines : public vtkPolyDataAlgorithm
{
public:
  static vtkCrestLines* New();
  vtkTypeMacro(vtkCrestLines, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum CrestTypes
  {
    USER_CURVE = 0,
    RIDGE = 1,
    VALLEY = 2,
    FEATURE_EDGE = 3
  };

  ///@{
  /** Which lines to extract: ridges (default on), valleys (on), feature edges (off). */
  vtkSetMacro(ExtractRidges, bool);
  vtkGetMacro(ExtractRidges, bool);
  vtkBooleanMacro(ExtractRidges, bool);
  vtkSetMacro(ExtractValleys, bool);
  vtkGetMacro(ExtractValleys, bool);
  vtkBooleanMacro(ExtractValleys, bool);
  vtkSetMacro(ExtractFeatureEdges, bool);
  vtkGetMacro(ExtractFeatureEdges, bool);
  vtkBooleanMacro(ExtractFeatureEdges, bool);
  ///@}

  /** Feature edges only: ridges and valleys off, feature edges on. */
  void SetModeToFeatureEdges();

  ///@{
  /** Dihedral angle in degrees above which an edge is a feature edge (default 30). */
  vtkSetClampMacro(FeatureAngle, double, 0.0, 180.0);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /** Lines weaker than this CrestStrength are dropped (default 1). */
  vtkSetClampMacro(MinimumStrength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MinimumStrength, double);
  ///@}

  ///@{
  /** Lines shorter than this, in world units, are dropped (default 0). */
  vtkSetClampMacro(MinimumLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MinimumLength, double);
  ///@}

  ///@{
  /**
   * Tensor smoothing passes when the curvatures are computed here (default 2;
   * see vtkPrincipalCurvatures): crests follow third derivatives, which
   * discretisation noise disturbs. Noisy meshes want more (5 to 20); creases
   * fade with many. Ignored when the input brings its own curvature arrays.
   */
  vtkSetClampMacro(SmoothingIterations, int, 0, 1000);
  vtkGetMacro(SmoothingIterations, int);
  ///@}

  ///@{
  /**
   * The size, in world units, of the smallest crest worth a line (default 0:
   * the mesh's own, every crest its curvature resolves). When it is more than
   * twice the mean edge length and the curvatures are computed here, they
   * are computed on a copy of the surface low-pass filtered to that size
   * (vtkWindowedSincPolyDataFilter, Taubin's windowed-sinc smoothing, with a
   * pass band that keeps bumps wider than about Scale): noise, scan texture
   * and bumps narrower than Scale lose their crests, and the crests of the
   * larger forms come out whole instead of in pieces. The lines are laid on
   * the input surface at the same edge locations (SurfaceEdge and
   * SurfaceEdgeWeight name the same edges), and their lengths and tangents
   * are the input's. Feature edges are always the input's own. The
   * smoothing stops at bumps of about 70 mean edges (the narrowest pass band
   * the filter makes in its iterations), so a larger Scale smooths no more.
   * A picture wants the scale of its patterns: vtkRAPIllusion sets it from
   * RAPSize.
   */
  vtkSetClampMacro(Scale, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Scale, double);
  ///@}

  /** Whether the last update found its crests on a smoothed copy (see Scale). */
  vtkGetMacro(Smoothed, bool);

  ///@{
  /** Output array names (defaults in the class description). */
  vtkSetStringMacro(TypeArrayName);
  vtkGetStringMacro(TypeArrayName);
  vtkSetStringMacro(StrengthArrayName);
  vtkGetStringMacro(StrengthArrayName);
  vtkSetStringMacro(LengthArrayName);
  vtkGetStringMacro(LengthArrayName);
  vtkSetStringMacro(CurveIdArrayName);
  vtkGetStringMacro(CurveIdArrayName);
  vtkSetStringMacro(TangentArrayName);
  vtkGetStringMacro(TangentArrayName);
  vtkSetStringMacro(SurfaceEdgeArrayName);
  vtkGetStringMacro(SurfaceEdgeArrayName);
  vtkSetStringMacro(SurfaceEdgeWeightArrayName);
  vtkGetStringMacro(SurfaceEdgeWeightArrayName);
  ///@}

  /** Whether the last update computed the curvatures itself (false: it used input arrays). */
  vtkGetMacro(ComputedCurvatures, bool);

  vtkCrestLines(const vtkCrestLines&) = delete;
  void operator=(const vtkCrestLines&) = delete;

protected:
  vtkCrestLines();
  ~vtkCrestLines() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  bool ExtractRidges;
  bool ExtractValleys;
  bool ExtractFeatureEdges;
  double FeatureAngle;
  double MinimumStrength;
  double MinimumLength;
  int SmoothingIterations;
  double Scale;
  bool Smoothed;
  char* TypeArrayName;
  char* StrengthArrayName;
  char* LengthArrayName;
  char* CurveIdArrayName;
  char* TangentArrayName;
  char* SurfaceEdgeArrayName;
  char* SurfaceEdgeWeightArrayName;
  bool ComputedCurvatures;

private:
  std::unique_ptr<rap::PrincipalCurvatures> Curvatures;
  std::unique_ptr<rap::CrestLines> Crests;
};

#endif
