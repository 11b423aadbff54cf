/**
 * @class   vtkRAPArrays
 * @brief   The contract between the stages of vtkRAP: the arrays one stage
 *          writes and the next reads, with their names, where they live,
 *          their shape and their encoding, and the functions that read them.
 *
 * The chain is vtkCrestLines (curves) -> vtkTensorFieldPropagate (field) ->
 * vtkRAPOrient (tiles and motion) -> vtkFlowAdjust (view-dependent turns) ->
 * vtkRAPMapper (the picture). Each stage's array names are settable, and
 * their defaults are the names below, so that stages connect without any
 * setting; a stage reads its input arrays under the same defaults. The
 * table here is the one place they are spelled: the classes' constructors
 * take their defaults from GetName(), and TestRapArrays checks that every
 * stage's output carries each array with the association and number of
 * components given here.
 *
 * Curves (vtkCrestLines output; the curves port of vtkTensorFieldPropagate
 * and vtkRAPOrient, and of vtkRAPIllusion):
 * - CREST_TYPE, cell "CrestType" (int): 1 ridge, 2 valley, 3 feature edge (0:
 *   a curve drawn in vtkRAPInteractiveView);
 * - CREST_STRENGTH, cell "CrestStrength": the integral of |k| along the line;
 * - CREST_LENGTH, cell "CrestLength": the line's length;
 * - CURVE_ID, cell "CurveId" (int): 0, 1, ... strongest first;
 * - CREST_TANGENT, point "CrestTangent": the line's unit tangent;
 * - SURFACE_EDGE, point "SurfaceEdge" (2, ids): the input points of the mesh
 *   edge a curve point lies on (the same id twice on a vertex);
 * - SURFACE_EDGE_WEIGHT, point "SurfaceEdgeWeight" (1): w, the point is
 *   (1 - w) p0 + w p1 on that edge.
 * User curves need none of these; with the last two they skip the search.
 *
 * Field (vtkTensorFieldPropagate output, vtkRAPOrient's default input):
 * - FIELD_TENSOR, point "FieldTensor" (9, row-major, world coordinates): the
 *   field's power form as a traceless tangential tensor (see
 *   vtkTensorFieldPropagate); 6-component symmetric tensors (XX YY ZZ XY YZ
 *   XZ) are read too;
 * - FIELD_DIRECTION, point "FieldDirection" (3): a unit direction of the
 *   field (the vector itself for Symmetry 1);
 * - FIELD_MAGNITUDE, point "FieldMagnitude" (1): |z|, small near
 *   singularities;
 * - SINGULARITY_INDEX, cell "SingularityIndex" (1, int): the polygon's index
 *   in units of 1/Symmetry.
 *
 * Tiles and motion (vtkRAPOrient output 0; vtkFlowAdjust and vtkRAPMapper
 * read them):
 * - RAP_DIRECTION, point "RAPDirection" (3): the motion's unit direction;
 * - RAP_SIGN, point "RAPSign" (1): +1 where RAPDirection is the input
 *   field's representative, -1 where it is turned by more than a quarter turn;
 * - REGION_ID, cell "RegionId" (1): cells joined where the motion is
 *   continuous;
 * - RAP_CORNER_COORDINATES, cell "RAPCornerCoordinates" (6, 8, ...: an (s, t)
 *   pair per corner, in cell order, one unit per tile);
 * - RAP_SLICE, cell "RAPSlice" (1): the pattern's direction slice, 0 to
 *   slices - 1, before the sign rule (SignedSlice); -1 no pattern;
 * - RAP_SINGULAR, cell "RAPSingular" (1): 1 where a singularity leaves no
 *   pattern;
 * - RAP_MOTION, cell "RAPMotion" (3): the cell's unit motion direction.
 * Cuts (vtkRAPOrient output 1):
 * - CUT_TURN, cell "CutTurn" (1): degrees the motion turns across the cut;
 * - CONTINUES_CURVE, cell "ContinuesCurve" (1): 1 on continuations of open
 *   curves.
 *
 * Flow adjustment (vtkFlowAdjust output 0, and output 1's measured curve
 * edges):
 * - FLOW_REVERSED, cell "FlowReversed" (1): the region's turn, 0 kept, 1
 *   reversed (lines), 1-3 quarter turns (crosses);
 * - OPPOSITION_ANGLE, cell "OppositionAngle" (1): degrees between the two
 *   sides' motions on screen (-1 not counted, -2 a side without a pattern);
 * - OPPOSITION, cell "Opposition" (1): 0 not counted, 1 opposite, 2 aligned,
 *   3 other.
 *
 * Curvatures (vtkPrincipalCurvatures output; vtkCrestLines reads all but the
 * tensor when the input has them):
 * - MAX_CURVATURE, MIN_CURVATURE, point "MaxCurvature", "MinCurvature" (1):
 *   k_max >= k_min;
 * - MAX_CURVATURE_DIRECTION, MIN_CURVATURE_DIRECTION, point
 *   "MaxCurvatureDirection", "MinCurvatureDirection" (3): unit tangents;
 * - CURVATURE_TENSOR, point "CurvatureTensor" (9, row-major);
 * - MAX_CURVATURE_DERIVATIVE, MIN_CURVATURE_DERIVATIVE, point
 *   "MaxCurvatureDerivative", "MinCurvatureDerivative" (1): the derivatives
 *   of k_max and k_min along their directions.
 *
 * Input arrays: every stage chooses the arrays it reads with
 * vtkAlgorithm::SetInputArrayToProcess (each stage's header lists its
 * indices), by default under the names here; SetInputArray sets one in the
 * contract's association, GetInputArrayName tells which name it asks for,
 * and FindInput reads it back through Find, so a misshapen array is one
 * error line naming the stage, the array and what is wrong. Values
 * are read with array ranges on the concrete array type (rapArrayRanges.h,
 * the generic vtkDataArray API as the fallback), not per-value virtual calls.
 *
 * From Python: vtkRAPArrays.GetName(vtkRAPArrays.RAP_DIRECTION).
 *
 * @sa vtkCrestLines vtkTensorFieldPropagate vtkRAPOrient vtkFlowAdjust
 * vtkRAPMapper
 */
#ifndef vtkRAPArrays_h
#define vtkRAPArrays_h

#include "vtkObject.h"
#include "vtkRAPFiltersModule.h" // for export macro

#ifndef __VTK_WRAP__
#include <string> // for std::string
#endif

class vtkAlgorithm;
class vtkDataArray;
class vtkDataSet;

class VTKRAPFILTERS_EXPORT vtkRAPArrays : public vtkObject
{
public:
  static vtkRAPArrays* New();
  vtkTypeMacro(vtkRAPArrays, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The arrays of the contract (see the class description). */
  enum Array
  {
    CREST_TYPE = 0,
    CREST_STRENGTH,
    CREST_LENGTH,
    CURVE_ID,
    CREST_TANGENT,
    SURFACE_EDGE,
    SURFACE_EDGE_WEIGHT,
    FIELD_TENSOR,
    FIELD_DIRECTION,
    FIELD_MAGNITUDE,
    SINGULARITY_INDEX,
    RAP_DIRECTION,
    RAP_SIGN,
    REGION_ID,
    RAP_CORNER_COORDINATES,
    RAP_SLICE,
    RAP_SINGULAR,
    RAP_MOTION,
    CUT_TURN,
    CONTINUES_CURVE,
    FLOW_REVERSED,
    OPPOSITION_ANGLE,
    OPPOSITION,
    MAX_CURVATURE,
    MIN_CURVATURE,
    MAX_CURVATURE_DIRECTION,
    MIN_CURVATURE_DIRECTION,
    CURVATURE_TENSOR,
    MAX_CURVATURE_DERIVATIVE,
    MIN_CURVATURE_DERIVATIVE,
    NUMBER_OF_ARRAYS
  };

  /** The default name of array (nullptr for a value out of range). */
  static const char* GetName(int array);
  /** vtkDataObject::POINT or vtkDataObject::CELL (-1 out of range). */
  static int GetAssociation(int array);
  ///@{
  /**
   * The numbers of components the readers accept (the corner coordinates: 6
   * to VTK_INT_MAX, an even number; 0 out of range).
   */
  static int GetMinimumNumberOfComponents(int array);
  static int GetMaximumNumberOfComponents(int array);
  ///@}
  /** The class whose output carries array. */
  static const char* GetProducer(int array);
  /** The array whose default name is name, or -1. */
  static int FromName(const char* name);

  /**
   * The sign rule that relates RAPSlice, RAPSign and the oriented motion:
   * SignedSlice reads it, the motion's slice from a cell's RAPSlice value
   * (turned by half a turn, slices / 2, where the sum of the cell's RAPSign
   * values is negative, as itself otherwise; -1 stays -1), as vtkRAPMapper
   * does; UnsignedSlice is its inverse for any number of slices (odd ones
   * too), the RAPSlice value that vtkRAPOrient writes for a motion slice.
   */
  static int SignedSlice(int slice, double signSum, int slices);
  static int UnsignedSlice(int slice, double signSum, int slices);

#ifndef __VTK_WRAP__
  /**
   * The array of data named name (GetName(array) when name is null) in the
   * association of the contract, checked: the number of components and one
   * tuple per point or cell. nullptr when it is absent (error empty) or has
   * another shape (error: one line naming the array and what is wrong).
   */
  static vtkDataArray* Find(vtkDataSet* data, int array, const char* name, std::string& error);

  /**
   * A field to lay tiles along, the point array of data named name, checked:
   * with array FIELD_DIRECTION it must have 3 components (vectors or
   * directions), with FIELD_TENSOR 6 or 9 (a symmetric tensor, as
   * FieldTensor), with -1 either; and one tuple per point. nullptr when it is
   * absent (error empty) or has another shape (error: one line naming the
   * array and what the field needs). vtkRAPOrient's input array 0 and
   * vtkRAPIllusion's vector and tensor sources and the array
   * vtkTensorFieldPropagate propagates are read through it.
   */
  static vtkDataArray* FindField(vtkDataSet* data, const char* name, int array, std::string& error);
  /** FindField's check of a field array a of data: false with the error line. */
  static bool CheckField(vtkDataSet* data, vtkDataArray* a, int array, std::string& error);

  /**
   * The names of data's point (association vtkDataObject::POINT) or cell
   * arrays, comma-separated ("none" when it has none), for messages that say
   * what a missing array could have been.
   */
  static std::string DescribeArrays(vtkDataSet* data, int association);
#endif

  ///@{
  /**
   * A stage's input arrays, through vtkAlgorithm::SetInputArrayToProcess.
   * SetInputArray asks the algorithm's input array index for the array named
   * name (GetName(array) when name is null) on input port port, in the
   * association of array; SetInputArray(..., "") asks for none (an optional
   * array the stage then goes without). GetInputArrayName is the name index
   * asks for (nullptr for none), whoever set it.
   */
  static void SetInputArray(vtkAlgorithm* algorithm,
    int index,
    int port,
    int array,
    const char* name = nullptr);
  static const char* GetInputArrayName(vtkAlgorithm* algorithm, int index);
  ///@}

#ifndef __VTK_WRAP__
  /**
   * Find for the algorithm's input array index on data: nullptr without an
   * error when index asks for no array or data lacks it; nullptr with one
   * line naming the array, the input array index and what is wrong when it
   * has another shape, or when index was set to another association than the
   * contract's (the stage puts its class name in front).
   */
  static vtkDataArray* FindInput(vtkAlgorithm* algorithm,
    int index,
    vtkDataSet* data,
    int array,
    std::string& error);
#endif

  vtkRAPArrays(const vtkRAPArrays&) = delete;
  void operator=(const vtkRAPArrays&) = delete;

protected:
  vtkRAPArrays() = default;
  ~vtkRAPArrays() override = default;
};

#endif
