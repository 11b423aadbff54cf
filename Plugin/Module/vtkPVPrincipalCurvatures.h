/**
 * @class   vtkPVPrincipalCurvatures
 * @brief   vtkPrincipalCurvatures for ParaView: runs on the whole surface in parallel runs.
 *
 * Under MPI the inputs' pieces are gathered on rank 0, which runs
 * vtkPrincipalCurvatures on the whole data; the other ranks' outputs are empty (see
 * rapPieceGather.h for why and for the limit). Serial runs are
 * vtkPrincipalCurvatures's exactly.
 *
 * @sa vtkPrincipalCurvatures rap::pv::GatheredInputs
 */
#ifndef vtkPVPrincipalCurvatures_h
#define vtkPVPrincipalCurvatures_h

#include "vtkPrincipalCurvatures.h"
#include "vtkRAPParaViewModule.h" // for export macro

class VTKRAPPARAVIEW_EXPORT vtkPVPrincipalCurvatures : public vtkPrincipalCurvatures
{
public:
  static vtkPVPrincipalCurvatures* New();
  vtkTypeMacro(vtkPVPrincipalCurvatures, vtkPrincipalCurvatures);

  vtkPVPrincipalCurvatures(const vtkPVPrincipalCurvatures&) = delete;
  void operator=(const vtkPVPrincipalCurvatures&) = delete;

protected:
  vtkPVPrincipalCurvatures() = default;
  ~vtkPVPrincipalCurvatures() override = default;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
};

#endif
