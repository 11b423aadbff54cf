/**
 * @class   vtkPVFlowAdjust
 * @brief   vtkFlowAdjust with its camera given as plain values, for ParaView.
 *
 * ParaView's proxies set numbers, not objects: this subclass holds its own
 * vtkCamera and takes its position, focal point, view up, view angle and
 * projection as properties (a pvpython script copies them from the render
 * view; see the README's "In ParaView"). With UseCamera off (default on)
 * nothing is adjusted or measured, as vtkFlowAdjust does without a camera.
 * Under MPI it runs on rank 0 on the gathered pieces (rapPieceGather.h).
 * Everything else is vtkFlowAdjust's.
 *
 * Defaults: the camera of a new vtkCamera (position 0, 0, 1 looking at the
 * origin, view up 0, 1, 0, view angle 30, perspective, parallel scale 1).
 *
 * @sa vtkFlowAdjust vtkRAPSurfaceRepresentation
 */
#ifndef vtkPVFlowAdjust_h
#define vtkPVFlowAdjust_h

#include "vtkFlowAdjust.h"
#include "vtkNew.h"                // for vtkNew
#include "vtkRAPParaViewModule.h" // for export macro

class vtkCamera;

class VTKRAPPARAVIEW_EXPORT vtkPVFlowAdjust : public vtkFlowAdjust
{
public:
  static vtkPVFlowAdjust* New();
  vtkTypeMacro(vtkPVFlowAdjust, vtkFlowAdjust);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The view's camera, value by value. */
  void SetCameraPosition(double x, double y, double z);
  void SetCameraFocalPoint(double x, double y, double z);
  void SetCameraViewUp(double x, double y, double z);
  void SetCameraViewAngle(double degrees);
  void SetCameraParallelProjection(int on);
  void SetCameraParallelScale(double scale);
  ///@}

  ///@{
  /** Judge the view through the camera above (default on). */
  void SetUseCamera(bool use);
  bool GetUseCamera() const { return this->UseCamera; }
  ///@}

  vtkPVFlowAdjust(const vtkPVFlowAdjust&) = delete;
  void operator=(const vtkPVFlowAdjust&) = delete;

protected:
  vtkPVFlowAdjust();
  ~vtkPVFlowAdjust() override;

  /** Under MPI: runs on rank 0 on the gathered inputs (rap::pv::GatheredInputs). */
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  vtkNew<vtkCamera> ViewCamera;
  bool UseCamera;
};

#endif
