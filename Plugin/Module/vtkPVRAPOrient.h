/**
 * @class   vtkPVRAPOrient
 * @brief   vtkRAPOrient for ParaView: runs on the whole surface in parallel runs.
 *
 * Under MPI the inputs' pieces are gathered on rank 0, which runs
 * vtkRAPOrient on the whole data; the other ranks' outputs are empty (see
 * rapPieceGather.h for why and for the limit). Serial runs are
 * vtkRAPOrient's exactly.
 *
 * @sa vtkRAPOrient rap::pv::GatheredInputs
 */
#ifndef vtkPVRAPOrient_h
#define vtkPVRAPOrient_h

#include "vtkRAPOrient.h"
#include "vtkRAPParaViewModule.h" // for export macro

class VTKRAPPARAVIEW_EXPORT vtkPVRAPOrient : public vtkRAPOrient
{
public:
  static vtkPVRAPOrient* New();
  vtkTypeMacro(vtkPVRAPOrient, vtkRAPOrient);

  /**
   * The point field by name: SetInputArrayToProcess(0, ...) (null:
   * vtkRAPArrays' FieldTensor). The plugin's XML sets input array 0 itself.
   */
  void SetFieldArrayName(const char* name);

  vtkPVRAPOrient(const vtkPVRAPOrient&) = delete;
  void operator=(const vtkPVRAPOrient&) = delete;

protected:
  vtkPVRAPOrient() = default;
  ~vtkPVRAPOrient() override = default;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
};

#endif
