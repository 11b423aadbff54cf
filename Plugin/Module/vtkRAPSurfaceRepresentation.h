/**
 * @class   vtkRAPSurfaceRepresentation
 * @brief   ParaView's "RAP Surface": a surface drawn with vtkRAPMapper.
 *
 * A vtkGeometryRepresentationWithFaces (ParaView's Surface) whose mappers are
 * vtkRAPCompositeMapper: every surface carrying vtkRAPOrient's arrays
 * (RAPCornerCoordinates, RAPSlice, RAPSign, RAPSingular; the output of
 * "RAP Orient" or "RAP Flow Adjust") shows its RAP tiles; surfaces without
 * them show the mapper's neutral colour (see vtkRAPMapper). The display
 * properties are the mapper's: pattern type, tiles per coordinate unit,
 * on-screen tile size (RAPScreenSize: min pixels, 0 off; the max is twice the
 * min), shading (none, Phong, Gooch), the Phong floor, the Gooch angle and the
 * neutral colour. Everything else (transform, opacity, lighting on or off,
 * visibility, picking, parallel rendering with IceT) is the Surface
 * representation's, shared with it in the XML.
 *
 * Flow adjustment follows the view (FlowAdjust, on by default): before
 * every render whose camera (position, focal point, view up, view angle,
 * projection) or view size changed since the last, vtkFlowAdjust turns the
 * regions of every block carrying RAP Orient's arrays (cell RegionId, cell
 * RAPMotion or point RAPDirection) for the view's active camera and size, and
 * the full-resolution mapper draws the result. Only the adjustment runs
 * again, on the geometry already delivered to this rank: not RAP Orient, not
 * the pipeline. Renders with an unchanged camera reuse the last result.
 * Blocks without those arrays are drawn as they are. The level-of-detail
 * mapper (decimated geometry ParaView shows while interacting with large
 * surfaces) draws its data unadjusted.
 *
 * Parallel runs: each rank adjusts the geometry it renders. The plugin's RAP
 * filters leave the whole surface on rank 0 and empty outputs elsewhere
 * (rapPieceGather.h), so rank 0 adjusts the whole surface exactly as a
 * serial run does (the camera and view size are the same on every rank) and
 * the other ranks have nothing to turn: the picture equals the serial one.
 * The limit: a surface that reaches the representation split over ranks
 * (data from another source, or ParaView redistributing geometry for
 * ordered compositing of translucent surfaces) is adjusted piece by piece,
 * and the pieces' turns need not agree.
 *
 * @sa vtkRAPCompositeMapper vtkRAPMapper vtkFlowAdjust vtkGeometryRepresentationWithFaces
 */
#ifndef vtkRAPSurfaceRepresentation_h
#define vtkRAPSurfaceRepresentation_h

#include "vtkCamera.h"     // for vtkNew<vtkCamera>
#include "vtkFlowAdjust.h" // for vtkSmartPointer<vtkFlowAdjust>
#include "vtkGeometryRepresentationWithFaces.h"
#include "vtkNew.h"               // for vtkNew
#include "vtkRAPParaViewModule.h" // for export macro
#include "vtkSmartPointer.h"      // for vtkSmartPointer

#include <vector> // for std::vector

class vtkCompositeDataSet;
class vtkRAPCompositeMapper;

class VTKRAPPARAVIEW_EXPORT vtkRAPSurfaceRepresentation : public vtkGeometryRepresentationWithFaces
{
public:
  static vtkRAPSurfaceRepresentation* New();
  vtkTypeMacro(vtkRAPSurfaceRepresentation, vtkGeometryRepresentationWithFaces);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Forwarded to both mappers (full and level-of-detail). */
  void SetPatternType(int type);
  void SetPatternScale(double scale);
  void SetRAPScreenSize(double pixels);
  void SetShadingMode(int mode);
  void SetShadingFloor(double floor);
  void SetGoochAngle(double degrees);
  void SetNeutralColor(double r, double g, double b);
  ///@}

  ///@{
  /** Flow adjustment follows the view's camera (default on; see above). */
  void SetFlowAdjust(bool follow);
  bool GetFlowAdjust() const { return this->FlowAdjust; }
  ///@}

  ///@{
  /** vtkFlowAdjust's Symmetry: 1 vector (no turns), 2 line (default), 4 cross. */
  void SetFlowSymmetry(int symmetry);
  int GetFlowSymmetry() const { return this->FlowSymmetry; }
  ///@}

  /**
   * Before the view's render (REQUEST_RENDER): the superclass hands the
   * delivered geometry to the mappers, then the full-resolution mapper gets
   * it adjusted for the view (AdjustForView).
   */
  int ProcessViewRequest(vtkInformationRequestKey* request_type,
    vtkInformation* inInfo,
    vtkInformation* outInfo) override;

  /** Regions turned, summed over the blocks, by the last adjustment (0 before any). */
  int GetNumberOfReversedRegions() const;

  vtkRAPSurfaceRepresentation(const vtkRAPSurfaceRepresentation&) = delete;
  void operator=(const vtkRAPSurfaceRepresentation&) = delete;

protected:
  vtkRAPSurfaceRepresentation();
  ~vtkRAPSurfaceRepresentation() override;

  vtkRAPCompositeMapper* RAPMapper();
  vtkRAPCompositeMapper* RAPLODMapper();

  /**
   * The delivered geometry (a polydata or a composite dataset of them) with
   * every block that has RAP Orient's arrays adjusted for the view's camera
   * and size; the data itself without a render view.
   */
  vtkDataObject* AdjustForView(vtkDataObject* data);

  bool FlowAdjust;
  int FlowSymmetry;
  // The view's camera as last used; vtkFlowAdjust's MTime includes it, so it
  // is modified (and the adjusters re-execute) only when the view changed.
  vtkNew<vtkCamera> FlowCamera;
  // One adjuster per polydata block, in traversal order.
  std::vector<vtkSmartPointer<vtkFlowAdjust>> Adjusters;
  // The delivered composite dataset's structure with the adjusted blocks.
  vtkSmartPointer<vtkCompositeDataSet> Adjusted;
  vtkTimeStamp AdjustedTime;
  vtkDataObject* AdjustedFrom;
};

#endif
