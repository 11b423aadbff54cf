#include "vtkPrincipalCurvatures.h"

#include "vtkRAPArrays.h"

#include "rapPolyData.h"
#include "rapPrincipalCurvatures.h"

#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <vector>

vtkStandardNewMacro(vtkPrincipalCurvatures);

namespace
{
// Fresh memory in huge pages (the core's writes are its first touch).
vtkSmartPointer<vtkDoubleArray> NewArray(const char* name, int components, vtkIdType tuples)
{
  return rap::NewHugeArray<vtkDoubleArray>(name, components, tuples);
}

// One tuple per input point from one per mesh vertex: welded points share
// their vertex's value, a split point takes its first sheet's, unused points
// zeros (as the core gives vertices no face uses).
vtkSmartPointer<vtkDoubleArray> PerPoint(
  const rap::PolyDataMesh& mesh, vtkDoubleArray* perVertex)
{
  const int components = perVertex->GetNumberOfComponents();
  const vtkIdType n = mesh.NumberOfInputPoints();
  auto perPoint = NewArray(perVertex->GetName(), components, n);
  const double* from = perVertex->GetPointer(0);
  double* to = perPoint->GetPointer(0);
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType p = begin; p < end; ++p)
    {
      const int v = mesh.VertexOfPoint(p);
      for (int c = 0; c < components; ++c)
      {
        to[components * p + c] = v >= 0 ? from[components * v + c] : 0.0;
      }
    }
  });
  return perPoint;
}
}

vtkPrincipalCurvatures::vtkPrincipalCurvatures()
  : SmoothingIterations(0)
  , ComputeDerivatives(true)
  , MaxCurvatureArrayName(nullptr)
  , MinCurvatureArrayName(nullptr)
  , MaxDirectionArrayName(nullptr)
  , MinDirectionArrayName(nullptr)
  , TensorArrayName(nullptr)
  , MaxDerivativeArrayName(nullptr)
  , MinDerivativeArrayName(nullptr)
  , Curvatures(new rap::PrincipalCurvatures)
{
  this->SetMaxCurvatureArrayName(vtkRAPArrays::GetName(vtkRAPArrays::MAX_CURVATURE));
  this->SetMinCurvatureArrayName(vtkRAPArrays::GetName(vtkRAPArrays::MIN_CURVATURE));
  this->SetMaxDirectionArrayName(vtkRAPArrays::GetName(vtkRAPArrays::MAX_CURVATURE_DIRECTION));
  this->SetMinDirectionArrayName(vtkRAPArrays::GetName(vtkRAPArrays::MIN_CURVATURE_DIRECTION));
  this->SetTensorArrayName(vtkRAPArrays::GetName(vtkRAPArrays::CURVATURE_TENSOR));
  this->SetMaxDerivativeArrayName(vtkRAPArrays::GetName(vtkRAPArrays::MAX_CURVATURE_DERIVATIVE));
  this->SetMinDerivativeArrayName(vtkRAPArrays::GetName(vtkRAPArrays::MIN_CURVATURE_DERIVATIVE));
}

vtkPrincipalCurvatures::~vtkPrincipalCurvatures()
{
  this->SetMaxCurvatureArrayName(nullptr);
  this->SetMinCurvatureArrayName(nullptr);
  this->SetMaxDirectionArrayName(nullptr);
  this->SetMinDirectionArrayName(nullptr);
  this->SetTensorArrayName(nullptr);
  this->SetMaxDerivativeArrayName(nullptr);
  this->SetMinDerivativeArrayName(nullptr);
}

int vtkPrincipalCurvatures::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!input || input->GetNumberOfPoints() == 0)
  {
    return 1; // nothing in, nothing out
  }
  // Curvatures need no vertex frames: the lighter Topology build.
  rap::PolyDataMesh converted;
  std::string error;
  if (!converted.BuildTopologyFor(input,
        { this->MaxCurvatureArrayName,
          this->MinCurvatureArrayName,
          this->MaxDirectionArrayName,
          this->MinDirectionArrayName,
          this->TensorArrayName,
          this->MaxDerivativeArrayName,
          this->MinDerivativeArrayName },
        "compute curvatures",
        error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  if (!converted.Warnings().empty())
  {
    vtkWarningMacro(<< converted.Warnings());
  }
  this->UpdateProgress(0.3);

  // The core writes straight into the output arrays' memory when mesh
  // vertices are the input points; a repaired mesh's vertices go to buffers
  // first, then to one tuple per input point.
  const vtkIdType n = input->GetNumberOfPoints();
  const bool direct = converted.KeepsPointIds();
  const vtkIdType tuples = direct ? n : converted.Mesh.NumberOfVertices();
  auto kmax = NewArray(this->MaxCurvatureArrayName, 1, tuples);
  auto kmin = NewArray(this->MinCurvatureArrayName, 1, tuples);
  auto tmax = NewArray(this->MaxDirectionArrayName, 3, tuples);
  auto tmin = NewArray(this->MinDirectionArrayName, 3, tuples);
  auto tensor = NewArray(this->TensorArrayName, 9, tuples);
  auto emax = NewArray(this->MaxDerivativeArrayName, 1, tuples);
  auto emin = NewArray(this->MinDerivativeArrayName, 1, tuples);
  rap::CurvatureOutput out;
  out.MaxCurvature = kmax->GetPointer(0);
  out.MinCurvature = kmin->GetPointer(0);
  out.MaxDirection = tmax->GetPointer(0);
  out.MinDirection = tmin->GetPointer(0);
  out.Tensor = tensor->GetPointer(0);
  out.MaxDerivative = emax->GetPointer(0);
  out.MinDerivative = emin->GetPointer(0);

  rap::PrincipalCurvatures& core = *this->Curvatures;
  core.SetSmoothingIterations(this->SmoothingIterations);
  core.SetComputeDerivatives(this->ComputeDerivatives);
  core.Compute(
    converted.Mesh, out, rap::SMPFor, [this](double f) { this->UpdateProgress(0.3 + 0.6 * f); });
  std::vector<vtkSmartPointer<vtkDoubleArray>> arrays = { kmax, kmin, tmax, tmin, tensor, emax,
    emin };
  if (!direct)
  {
    for (auto& array : arrays)
    {
      array = PerPoint(converted, array);
    }
  }

  output->ShallowCopy(input);
  vtkPointData* pd = output->GetPointData();
  for (const auto& array : arrays)
  {
    pd->AddArray(array);
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPrincipalCurvatures::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto name = [](const char* s) { return s ? s : "(none)"; };
  os << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
  os << indent << "ComputeDerivatives: " << (this->ComputeDerivatives ? "On" : "Off") << "\n";
  os << indent << "MaxCurvatureArrayName: " << name(this->MaxCurvatureArrayName) << "\n";
  os << indent << "MinCurvatureArrayName: " << name(this->MinCurvatureArrayName) << "\n";
  os << indent << "MaxDirectionArrayName: " << name(this->MaxDirectionArrayName) << "\n";
  os << indent << "MinDirectionArrayName: " << name(this->MinDirectionArrayName) << "\n";
  os << indent << "TensorArrayName: " << name(this->TensorArrayName) << "\n";
  os << indent << "MaxDerivativeArrayName: " << name(this->MaxDerivativeArrayName) << "\n";
  os << indent << "MinDerivativeArrayName: " << name(this->MinDerivativeArrayName) << "\n";
}
