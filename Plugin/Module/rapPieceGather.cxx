#include "rapPieceGather.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCleanPolyData.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <map>
#include <tuple>

namespace rap
{
namespace pv
{
namespace
{

vtkDataArray* GlobalIds(vtkDataSetAttributes* attributes, const char* fallbackName)
{
  vtkDataArray* ids = attributes->GetGlobalIds();
  return ids ? ids : attributes->GetArray(fallbackName);
}

// Pieces with global ids: points and cells in global-id order, each once.
// Long by design: one merge whose three passes (index by global id, points, cells) share the
// id maps, the field lists and the new-id table.
vtkSmartPointer<vtkPolyData> MergeByGlobalIds(const std::vector<vtkPolyData*>& pieces)
{
  // (global id) -> (piece, local id), first occurrence wins.
  std::map<vtkIdType, std::pair<int, vtkIdType>> points, cells;
  vtkDataSetAttributes::FieldList pointFields(static_cast<int>(pieces.size()));
  vtkDataSetAttributes::FieldList cellFields(static_cast<int>(pieces.size()));
  for (size_t p = 0; p < pieces.size(); ++p)
  {
    vtkPolyData* piece = pieces[p];
    vtkDataArray* pids = GlobalIds(piece->GetPointData(), "GlobalPointIds");
    vtkDataArray* cids = GlobalIds(piece->GetCellData(), "GlobalCellIds");
    for (vtkIdType i = 0; i < piece->GetNumberOfPoints(); ++i)
    {
      points.emplace(static_cast<vtkIdType>(pids->GetTuple1(i)), std::make_pair(int(p), i));
    }
    for (vtkIdType i = 0; i < piece->GetNumberOfCells(); ++i)
    {
      cells.emplace(static_cast<vtkIdType>(cids->GetTuple1(i)), std::make_pair(int(p), i));
    }
    if (p == 0)
    {
      pointFields.InitializeFieldList(piece->GetPointData());
      cellFields.InitializeFieldList(piece->GetCellData());
    }
    else
    {
      pointFields.IntersectFieldList(piece->GetPointData());
      cellFields.IntersectFieldList(piece->GetCellData());
    }
  }

  auto whole = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> coordinates;
  coordinates->SetDataTypeToDouble();
  coordinates->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
  // Global ids are copied too: the whole is the same data, not a new one.
  whole->GetPointData()->CopyGlobalIdsOn();
  whole->GetCellData()->CopyGlobalIdsOn();
  whole->GetPointData()->CopyAllocate(pointFields, static_cast<vtkIdType>(points.size()));
  // (piece, local id) -> new id, for the cells' connectivity.
  std::vector<std::vector<vtkIdType>> newId(pieces.size());
  for (size_t p = 0; p < pieces.size(); ++p)
  {
    newId[p].assign(pieces[p]->GetNumberOfPoints(), -1);
  }
  vtkIdType next = 0;
  for (const auto& entry : points)
  {
    const int p = entry.second.first;
    const vtkIdType i = entry.second.second;
    coordinates->SetPoint(next, pieces[p]->GetPoint(i));
    whole->GetPointData()->CopyData(pointFields, pieces[p]->GetPointData(), p, i, next);
    ++next;
  }
  // Points shared by pieces have one new id for every copy.
  std::map<vtkIdType, vtkIdType> byGlobal;
  next = 0;
  for (const auto& entry : points)
  {
    byGlobal[entry.first] = next++;
  }
  for (size_t p = 0; p < pieces.size(); ++p)
  {
    vtkDataArray* pids = GlobalIds(pieces[p]->GetPointData(), "GlobalPointIds");
    for (vtkIdType i = 0; i < pieces[p]->GetNumberOfPoints(); ++i)
    {
      newId[p][i] = byGlobal[static_cast<vtkIdType>(pids->GetTuple1(i))];
    }
  }
  whole->SetPoints(coordinates);

  whole->AllocateEstimate(static_cast<vtkIdType>(cells.size()), 3);
  whole->GetCellData()->CopyAllocate(cellFields, static_cast<vtkIdType>(cells.size()));
  vtkNew<vtkIdList> ids;
  for (const auto& entry : cells)
  {
    const int p = entry.second.first;
    const vtkIdType c = entry.second.second;
    pieces[p]->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      ids->SetId(k, newId[p][ids->GetId(k)]);
    }
    const vtkIdType out = whole->InsertNextCell(pieces[p]->GetCellType(c), ids);
    whole->GetCellData()->CopyData(cellFields, pieces[p]->GetCellData(), p, c, out);
  }
  return whole;
}

}

vtkSmartPointer<vtkPolyData> MergePieces(const std::vector<vtkSmartPointer<vtkDataObject>>& objects)
{
  std::vector<vtkPolyData*> pieces;
  bool globalIds = true;
  for (const auto& object : objects)
  {
    auto* piece = vtkPolyData::SafeDownCast(object);
    if (!piece || piece->GetNumberOfPoints() == 0)
    {
      continue;
    }
    pieces.push_back(piece);
    globalIds = globalIds && GlobalIds(piece->GetPointData(), "GlobalPointIds") &&
      GlobalIds(piece->GetCellData(), "GlobalCellIds");
  }
  if (pieces.empty())
  {
    return vtkSmartPointer<vtkPolyData>::New();
  }
  if (pieces.size() == 1)
  {
    auto whole = vtkSmartPointer<vtkPolyData>::New();
    whole->ShallowCopy(pieces[0]);
    return whole;
  }
  if (globalIds)
  {
    return MergeByGlobalIds(pieces);
  }
  vtkNew<vtkAppendPolyData> append;
  for (vtkPolyData* piece : pieces)
  {
    append->AddInputData(piece);
  }
  vtkNew<vtkCleanPolyData> merge;
  merge->SetInputConnection(append->GetOutputPort());
  merge->SetTolerance(0.0);
  merge->PointMergingOn();
  merge->ConvertLinesToPointsOff();
  merge->ConvertPolysToLinesOff();
  merge->ConvertStripsToPolysOff();
  merge->Update();
  auto whole = vtkSmartPointer<vtkPolyData>::New();
  whole->ShallowCopy(merge->GetOutput());
  return whole;
}

GatheredInputs::GatheredInputs(vtkInformationVector** inputVector, int numberOfPorts)
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (!controller || controller->GetNumberOfProcesses() < 2)
  {
    return;
  }
  this->Root = controller->GetLocalProcessId() == 0;
  for (int port = 0; port < numberOfPorts; ++port)
  {
    vtkInformationVector* vector = inputVector[port];
    // Every rank has the same pipeline, so the same connections.
    for (int c = 0; c < vector->GetNumberOfInformationObjects(); ++c)
    {
      vtkInformation* info = vector->GetInformationObject(c);
      vtkDataObject* local = info->Get(vtkDataObject::DATA_OBJECT());
      vtkNew<vtkPolyData> empty;
      vtkDataObject* send = vtkPolyData::SafeDownCast(local) ? local : empty.GetPointer();
      std::vector<vtkSmartPointer<vtkDataObject>> received;
      controller->Gather(send, received, 0);
      Swap swap{ vector, c, local, nullptr };
      swap.Whole = this->Root ? vtkSmartPointer<vtkDataObject>(MergePieces(received))
                              : vtkSmartPointer<vtkDataObject>(vtkSmartPointer<vtkPolyData>::New());
      info->Set(vtkDataObject::DATA_OBJECT(), swap.Whole);
      this->Swaps.push_back(swap);
    }
  }
}

GatheredInputs::~GatheredInputs()
{
  for (const Swap& swap : this->Swaps)
  {
    swap.Vector->GetInformationObject(swap.Connection)
      ->Set(vtkDataObject::DATA_OBJECT(), swap.Local);
  }
}

}
}
