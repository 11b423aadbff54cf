/**
 * @class   vtkPVCrestLines
 * @brief   vtkCrestLines for ParaView: runs on the whole surface in parallel runs.
 *
 * Under MPI the inputs' pieces are gathered on rank 0, which runs
 * vtkCrestLines on the whole data; the other ranks' outputs are empty (see
 * rapPieceGather.h for why and for the limit). Serial runs are
 * vtkCrestLines's exactly.
 *
 * @sa vtkCrestLines rap::pv::GatheredInputs
 */
#ifndef vtkPVCrestLines_h
#define vtkPVCrestLines_h

#include "vtkCrestLines.h"
#include "vtkRAPParaViewModule.h" // for export macro

class VTKRAPPARAVIEW_EXPORT vtkPVCrestLines : public vtkCrestLines
{
public:
  static vtkPVCrestLines* New();
  vtkTypeMacro(vtkPVCrestLines, vtkCrestLines);

  vtkPVCrestLines(const vtkPVCrestLines&) = delete;
  void operator=(const vtkPVCrestLines&) = delete;

protected:
  vtkPVCrestLines() = default;
  ~vtkPVCrestLines() override = default;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
};

#endif
