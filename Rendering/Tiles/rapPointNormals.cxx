#include "rapPointNormals.h"

#include "rapArrayRanges.h"

#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"

#include <cmath>

namespace rap
{
vtkDataArray* PointNormals(vtkPolyData* mesh, vtkSmartPointer<vtkPolyData>& owner, bool useGiven)
{
  vtkDataArray* given = mesh->GetPointData()->GetNormals();
  if (useGiven && given && given->GetNumberOfComponents() == 3 &&
    given->GetNumberOfTuples() == mesh->GetNumberOfPoints())
  {
    return given;
  }
  if (mesh->GetNumberOfPoints() == 0)
  {
    return nullptr;
  }
  vtkNew<vtkPolyData> copy;
  copy->SetPoints(mesh->GetPoints());
  copy->SetPolys(mesh->GetPolys());
  copy->SetStrips(mesh->GetStrips());
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(copy);
  normals->SplittingOff();
  normals->ConsistencyOff();
  normals->ComputeCellNormalsOff();
  normals->Update();
  owner = normals->GetOutput();
  vtkDataArray* computed = owner->GetPointData()->GetNormals();
  return computed && computed->GetNumberOfTuples() == mesh->GetNumberOfPoints() ? computed
                                                                              : nullptr;
}

std::vector<Eigen::Vector3d> UnitPointNormals(vtkPolyData* mesh, bool useGiven)
{
  std::vector<Eigen::Vector3d> unit(
    static_cast<size_t>(mesh->GetNumberOfPoints()), Eigen::Vector3d::Zero());
  vtkSmartPointer<vtkPolyData> owner;
  vtkDataArray* normals = PointNormals(mesh, owner, useGiven);
  if (!normals)
  {
    return unit;
  }
  rap::DispatchArray(normals, [&unit](auto* typed) {
    size_t i = 0;
    for (const auto n : vtk::DataArrayTupleRange<3>(typed))
    {
      const Eigen::Vector3d v(n[0], n[1], n[2]);
      const double length = v.norm();
      unit[i++] = length > 0.0 && std::isfinite(length) ? Eigen::Vector3d(v / length)
                                                        : Eigen::Vector3d::Zero();
    }
  });
  return unit;
}
}
