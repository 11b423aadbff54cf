#include "vtkRAPArrays.h"

#include "rapPolyData.h"

#include "vtkAlgorithm.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

#include <cmath>
#include <cstring>

vtkStandardNewMacro(vtkRAPArrays);

namespace
{
struct Entry
{
  const char* Name;
  int Association;
  int MinComponents;
  int MaxComponents;
  const char* Producer;
};

constexpr int Point = vtkDataObject::POINT;
constexpr int Cell = vtkDataObject::CELL;

// In the order of vtkRAPArrays::Array.
const Entry Table[vtkRAPArrays::NUMBER_OF_ARRAYS] = {
  { "CrestType", Cell, 1, 1, "vtkCrestLines" },
  { "CrestStrength", Cell, 1, 1, "vtkCrestLines" },
  { "CrestLength", Cell, 1, 1, "vtkCrestLines" },
  { "CurveId", Cell, 1, 1, "vtkCrestLines" },
  { "CrestTangent", Point, 3, 3, "vtkCrestLines" },
  { "SurfaceEdge", Point, 2, 2, "vtkCrestLines" },
  { "SurfaceEdgeWeight", Point, 1, 1, "vtkCrestLines" },
  { "FieldTensor", Point, 6, 9, "vtkTensorFieldPropagate" },
  { "FieldDirection", Point, 3, 3, "vtkTensorFieldPropagate" },
  { "FieldMagnitude", Point, 1, 1, "vtkTensorFieldPropagate" },
  { "SingularityIndex", Cell, 1, 1, "vtkTensorFieldPropagate" },
  { "RAPDirection", Point, 3, 3, "vtkRAPOrient" },
  { "RAPSign", Point, 1, 1, "vtkRAPOrient" },
  { "RegionId", Cell, 1, 1, "vtkRAPOrient" },
  { "RAPCornerCoordinates", Cell, 6, VTK_INT_MAX, "vtkRAPOrient" },
  { "RAPSlice", Cell, 1, 1, "vtkRAPOrient" },
  { "RAPSingular", Cell, 1, 1, "vtkRAPOrient" },
  { "RAPMotion", Cell, 3, 3, "vtkRAPOrient" },
  { "CutTurn", Cell, 1, 1, "vtkRAPOrient" },
  { "ContinuesCurve", Cell, 1, 1, "vtkRAPOrient" },
  { "FlowReversed", Cell, 1, 1, "vtkFlowAdjust" },
  { "OppositionAngle", Cell, 1, 1, "vtkFlowAdjust" },
  { "Opposition", Cell, 1, 1, "vtkFlowAdjust" },
  { "MaxCurvature", Point, 1, 1, "vtkPrincipalCurvatures" },
  { "MinCurvature", Point, 1, 1, "vtkPrincipalCurvatures" },
  { "MaxCurvatureDirection", Point, 3, 3, "vtkPrincipalCurvatures" },
  { "MinCurvatureDirection", Point, 3, 3, "vtkPrincipalCurvatures" },
  { "CurvatureTensor", Point, 9, 9, "vtkPrincipalCurvatures" },
  { "MaxCurvatureDerivative", Point, 1, 1, "vtkPrincipalCurvatures" },
  { "MinCurvatureDerivative", Point, 1, 1, "vtkPrincipalCurvatures" },
};

const Entry* EntryOf(int array)
{
  return array >= 0 && array < vtkRAPArrays::NUMBER_OF_ARRAYS ? &Table[array] : nullptr;
}
}

const char* vtkRAPArrays::GetName(int array)
{
  const Entry* e = EntryOf(array);
  return e ? e->Name : nullptr;
}

int vtkRAPArrays::GetAssociation(int array)
{
  const Entry* e = EntryOf(array);
  return e ? e->Association : -1;
}

int vtkRAPArrays::GetMinimumNumberOfComponents(int array)
{
  const Entry* e = EntryOf(array);
  return e ? e->MinComponents : 0;
}

int vtkRAPArrays::GetMaximumNumberOfComponents(int array)
{
  const Entry* e = EntryOf(array);
  return e ? e->MaxComponents : 0;
}

const char* vtkRAPArrays::GetProducer(int array)
{
  const Entry* e = EntryOf(array);
  return e ? e->Producer : nullptr;
}

int vtkRAPArrays::FromName(const char* name)
{
  for (int a = 0; name && a < NUMBER_OF_ARRAYS; ++a)
  {
    if (std::strcmp(Table[a].Name, name) == 0)
    {
      return a;
    }
  }
  return -1;
}

int vtkRAPArrays::SignedSlice(int slice, double signSum, int slices)
{
  if (slice < 0 || slices < 1)
  {
    return slice < 0 ? -1 : slice;
  }
  return signSum < 0.0 ? (slice + slices / 2) % slices : slice % slices;
}

int vtkRAPArrays::UnsignedSlice(int slice, double signSum, int slices)
{
  if (slice < 0 || slices < 1)
  {
    return slice < 0 ? -1 : slice;
  }
  return signSum < 0.0 ? (slice + slices - slices / 2) % slices : slice % slices;
}

vtkDataArray* vtkRAPArrays::Find(vtkDataSet* data, int array, const char* name, std::string& error)
{
  error.clear();
  const Entry* e = EntryOf(array);
  if (!e)
  {
    error = "vtkRAPArrays: no array " + std::to_string(array) + " in the contract";
    return nullptr;
  }
  name = name && *name ? name : e->Name;
  const bool onPoints = e->Association == Point;
  vtkDataSetAttributes* attributes = !data ? nullptr
                                     : onPoints
                                       ? static_cast<vtkDataSetAttributes*>(data->GetPointData())
                                       : data->GetCellData();
  vtkDataArray* a = attributes ? attributes->GetArray(name) : nullptr;
  if (!a)
  {
    return nullptr;
  }
  const char* kind = onPoints ? "point" : "cell";
  const int comps = a->GetNumberOfComponents();
  if (comps < e->MinComponents || comps > e->MaxComponents ||
      (array == RAP_CORNER_COORDINATES && comps % 2 != 0) ||
      (array == FIELD_TENSOR && comps != 6 && comps != 9))
  {
    error =
      std::string(kind) + " array '" + name + "' has " + std::to_string(comps) + " components; " +
      (array == RAP_CORNER_COORDINATES         ? "it needs (s, t) pairs, at least 3"
        : array == FIELD_TENSOR                ? "expected 6 (XX YY ZZ XY YZ XZ) or 9"
        : e->MinComponents == e->MaxComponents ? "expected " + std::to_string(e->MinComponents)
                                               : "expected " + std::to_string(e->MinComponents) +
                                                   " to " + std::to_string(e->MaxComponents));
    return nullptr;
  }
  if (!rap::CheckArrayLength(a, data, e->Association, error))
  {
    return nullptr;
  }
  return a;
}

void vtkRAPArrays::SetInputArray(vtkAlgorithm* algorithm,
  int index,
  int port,
  int array,
  const char* name)
{
  const Entry* e = EntryOf(array);
  if (!algorithm || !e)
  {
    return;
  }
  name = name ? name : e->Name;
  if (*name)
  {
    algorithm->SetInputArrayToProcess(index,
      port,
      0,
      e->Association == Point ? vtkDataObject::FIELD_ASSOCIATION_POINTS
                              : vtkDataObject::FIELD_ASSOCIATION_CELLS,
      name);
    return;
  }
  // No array: SetInputArrayToProcess ignores an empty name, so drop it here.
  vtkInformation* info = algorithm->GetInputArrayInformation(index);
  if (info && info->Has(vtkDataObject::FIELD_NAME()))
  {
    info->Remove(vtkDataObject::FIELD_NAME());
    algorithm->Modified();
  }
}

const char* vtkRAPArrays::GetInputArrayName(vtkAlgorithm* algorithm, int index)
{
  vtkInformation* info = algorithm ? algorithm->GetInputArrayInformation(index) : nullptr;
  const char* name = info && info->Has(vtkDataObject::FIELD_NAME())
                       ? info->Get(vtkDataObject::FIELD_NAME())
                       : nullptr;
  return name && *name ? name : nullptr;
}

vtkDataArray* vtkRAPArrays::FindInput(vtkAlgorithm* algorithm,
  int index,
  vtkDataSet* data,
  int array,
  std::string& error)
{
  error.clear();
  const Entry* e = EntryOf(array);
  const char* name = GetInputArrayName(algorithm, index);
  if (!e || !name)
  {
    return nullptr;
  }
  vtkInformation* info = algorithm->GetInputArrayInformation(index);
  const int association = info->Has(vtkDataObject::FIELD_ASSOCIATION())
                            ? info->Get(vtkDataObject::FIELD_ASSOCIATION())
                            : vtkDataObject::FIELD_ASSOCIATION_POINTS;
  const bool either = association == vtkDataObject::FIELD_ASSOCIATION_POINTS_THEN_CELLS;
  const bool pointsAsked = either || association == vtkDataObject::FIELD_ASSOCIATION_POINTS;
  const bool cellsAsked = either || association == vtkDataObject::FIELD_ASSOCIATION_CELLS;
  const bool onPoints = e->Association == Point;
  if ((onPoints && !pointsAsked) || (!onPoints && !cellsAsked))
  {
    error = "input array " + std::to_string(index) + " ('" + name + "', " + e->Name +
            ") must be a " + (onPoints ? "point" : "cell") + " array, not a " +
            (association == vtkDataObject::FIELD_ASSOCIATION_CELLS     ? "cell"
              : association == vtkDataObject::FIELD_ASSOCIATION_POINTS ? "point"
                                                                       : "field") +
            " array";
    return nullptr;
  }
  vtkDataArray* found = Find(data, array, name, error);
  if (!error.empty())
  {
    error += " (input array " + std::to_string(index) + ", " + e->Name + ")";
  }
  return found;
}

vtkDataArray* vtkRAPArrays::FindField(
  vtkDataSet* data, const char* name, int array, std::string& error)
{
  error.clear();
  vtkDataArray* a = data && name ? data->GetPointData()->GetArray(name) : nullptr;
  return a && CheckField(data, a, array, error) ? a : nullptr;
}

bool vtkRAPArrays::CheckField(vtkDataSet* data, vtkDataArray* a, int array, std::string& error)
{
  const int comps = a->GetNumberOfComponents();
  const bool vectors = comps == 3 && array != FIELD_TENSOR;
  const bool tensors = (comps == 6 || comps == 9) && array != FIELD_DIRECTION;
  if (!vectors && !tensors)
  {
    error = std::string("point array '") + (a->GetName() ? a->GetName() : "(unnamed)") +
      "' has " + std::to_string(comps) + " components; " +
      (array == FIELD_DIRECTION ? "vectors need 3"
          : array == FIELD_TENSOR
          ? "symmetric tensors need 6 (XX YY ZZ XY YZ XZ) or 9"
          : "the field needs 3 (vectors), 6 or 9 (symmetric tensors)");
    return false;
  }
  return rap::CheckArrayLength(a, data, Point, error);
}

std::string vtkRAPArrays::DescribeArrays(vtkDataSet* data, int association)
{
  vtkDataSetAttributes* attributes = !data ? nullptr
                                     : association == Point
                                       ? static_cast<vtkDataSetAttributes*>(data->GetPointData())
                                       : data->GetCellData();
  std::string names;
  for (int i = 0; attributes && i < attributes->GetNumberOfArrays(); ++i)
  {
    const char* name = attributes->GetArrayName(i);
    names += std::string(names.empty() ? "" : ", ") + (name ? name : "(unnamed)");
  }
  return names.empty() ? "none" : names;
}

void vtkRAPArrays::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  for (int a = 0; a < NUMBER_OF_ARRAYS; ++a)
  {
    os << indent << Table[a].Name << ": " << (Table[a].Association == Point ? "point" : "cell")
       << ", from " << Table[a].Producer << "\n";
  }
}
