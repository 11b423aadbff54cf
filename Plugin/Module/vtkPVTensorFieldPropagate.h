/**
 * @class   vtkPVTensorFieldPropagate
 * @brief   vtkTensorFieldPropagate with its optional arrays chosen by name,
 *          "None" for none, as ParaView's array lists give them.
 *
 * vtkTensorFieldPropagate reads a guidance array (input array 0) and a
 * constraint mask (input array 1) only when one is requested with
 * SetInputArrayToProcess; ParaView's array-list widgets always send a name,
 * "None" when the user picks none. SetInputArrayToProcess here (what the
 * XML's array lists call), SetGuidanceArrayName and SetMaskArrayName turn
 * "None" (or an empty name) for input array 0 or 1 into no request. Under MPI it runs on rank 0 on
 * the gathered pieces (rapPieceGather.h). Everything else is vtkTensorFieldPropagate's.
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

  using Superclass::SetInputArrayToProcess;
  /** "None" or an empty name for input array 0 or 1: no request (see above). */
  void SetInputArrayToProcess(int idx,
    int port,
    int connection,
    int fieldAssociation,
    const char* name) override;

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
