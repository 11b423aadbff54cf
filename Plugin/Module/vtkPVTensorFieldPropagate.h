/**
 * @class   vtkPVTensorFieldPropagate
 * @brief   vtkTensorFieldPropagate with its optional arrays chosen by name,
 *          "None" for none, as ParaView's array lists give them.
 *
 * vtkTensorFieldPropagate reads a guidance array only when one is requested
 * with SetInputArrayToProcess, and a constraint mask only when its name is not
 * empty; ParaView's array-list widgets always send a name, "None" when the
 * user picks none. SetGuidanceArrayName and SetMaskArrayName turn "None" (or
 * an empty name) into no request. Under MPI it runs on rank 0 on the
 * gathered pieces (rapPieceGather.h). Everything else is
 * vtkTensorFieldPropagate's.
 *
 * @sa vtkTensorFieldPropagate
 */
#ifndef vtkPVTensorFieldPropagate_h
#define vtkPVTensorFieldPropagate_h

#include "vtkRAPParaViewModule.h" // for export macro
#include "vtkTensorFieldPropagate.h"

class VTKRAPPARAVIEW_EXPORT vtkPVTensorFieldPropagate : public vtkTensorFieldPropagate
{
public:
  static vtkPVTensorFieldPropagate* New();
  vtkTypeMacro(vtkPVTensorFieldPropagate, vtkTensorFieldPropagate);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Point array (3-vectors, 6- or 9-component tensors) guiding the field; "None": none. */
  void SetGuidanceArrayName(const char* name);
  /** Point array marking hard constraints; "None": none. */
  void SetMaskArrayName(const char* name);

  vtkPVTensorFieldPropagate(const vtkPVTensorFieldPropagate&) = delete;
  void operator=(const vtkPVTensorFieldPropagate&) = delete;

protected:
  vtkPVTensorFieldPropagate() = default;
  ~vtkPVTensorFieldPropagate() override = default;

  /** Under MPI: runs on rank 0 on the gathered inputs (rap::pv::GatheredInputs). */
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
};

#endif
