#include "vtkRAPSurfaceRepresentation.h"

#include "vtkCellData.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkPVRenderView.h"
#include "vtkPVView.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRAPArrays.h"
#include "vtkRAPCompositeMapper.h"

#include <algorithm>
#include <cstring>
#include <string>

vtkStandardNewMacro(vtkRAPSurfaceRepresentation);

vtkRAPSurfaceRepresentation::vtkRAPSurfaceRepresentation()
  : FlowAdjust(true)
  , FlowSymmetry(2)
  , AdjustedFrom(nullptr)
{
  // As ParaView's representation example does: replace the superclass's
  // mappers, then let it wire its pipeline to the new ones.
  this->Mapper->Delete();
  this->LODMapper->Delete();
  this->Mapper = vtkRAPCompositeMapper::New();
  this->LODMapper = vtkRAPCompositeMapper::New();
  this->SetupDefaults();
}

vtkRAPSurfaceRepresentation::~vtkRAPSurfaceRepresentation() = default;

vtkRAPCompositeMapper* vtkRAPSurfaceRepresentation::RAPMapper()
{
  return static_cast<vtkRAPCompositeMapper*>(this->Mapper);
}

vtkRAPCompositeMapper* vtkRAPSurfaceRepresentation::RAPLODMapper()
{
  return static_cast<vtkRAPCompositeMapper*>(this->LODMapper);
}

void vtkRAPSurfaceRepresentation::SetPatternType(int type)
{
  this->RAPMapper()->SetPatternType(type);
  this->RAPLODMapper()->SetPatternType(type);
}

void vtkRAPSurfaceRepresentation::SetPatternScale(double scale)
{
  this->RAPMapper()->SetPatternScale(scale);
  this->RAPLODMapper()->SetPatternScale(scale);
}

void vtkRAPSurfaceRepresentation::SetRAPScreenSize(double pixels)
{
  const double range[2] = { pixels > 0.0 ? pixels : 0.0, pixels > 0.0 ? 2.0 * pixels : 0.0 };
  this->RAPMapper()->SetScreenSizeRange(range[0], range[1]);
  this->RAPLODMapper()->SetScreenSizeRange(range[0], range[1]);
}

void vtkRAPSurfaceRepresentation::SetShadingMode(int mode)
{
  this->RAPMapper()->SetShadingMode(mode);
  this->RAPLODMapper()->SetShadingMode(mode);
}

void vtkRAPSurfaceRepresentation::SetShadingFloor(double floor)
{
  this->RAPMapper()->SetShadingFloor(floor);
  this->RAPLODMapper()->SetShadingFloor(floor);
}

void vtkRAPSurfaceRepresentation::SetGoochAngle(double degrees)
{
  this->RAPMapper()->SetGoochAngle(degrees);
  this->RAPLODMapper()->SetGoochAngle(degrees);
}

void vtkRAPSurfaceRepresentation::SetNeutralColor(double r, double g, double b)
{
  this->RAPMapper()->SetNeutralColor(r, g, b);
  this->RAPLODMapper()->SetNeutralColor(r, g, b);
}

void vtkRAPSurfaceRepresentation::SetFlowAdjust(bool follow)
{
  if (follow != this->FlowAdjust)
  {
    this->FlowAdjust = follow;
    this->Modified();
  }
}

void vtkRAPSurfaceRepresentation::SetFlowSymmetry(int symmetry)
{
  if (symmetry != this->FlowSymmetry)
  {
    this->FlowSymmetry = symmetry;
    this->Modified();
  }
}

int vtkRAPSurfaceRepresentation::GetNumberOfReversedRegions() const
{
  int reversed = 0;
  for (const auto& adjuster : this->Adjusters)
  {
    reversed += adjuster->GetNumberOfReversedRegions();
  }
  return reversed;
}

int vtkRAPSurfaceRepresentation::ProcessViewRequest(vtkInformationRequestKey* request_type,
  vtkInformation* inInfo,
  vtkInformation* outInfo)
{
  if (!this->Superclass::ProcessViewRequest(request_type, inInfo, outInfo))
  {
    return 0;
  }
  if (request_type == vtkPVView::REQUEST_RENDER() && this->FlowAdjust)
  {
    // The superclass has just given the mapper the delivered piece.
    vtkDataObject* data = vtkPVView::GetDeliveredPiece(inInfo, this);
    vtkDataObject* adjusted = this->AdjustForView(data);
    if (adjusted != data)
    {
      this->Mapper->SetInputDataObject(adjusted);
      this->RAPMapper()->KeepBlockMappersIfInputUnchanged();
    }
  }
  return 1;
}

namespace {
// What vtkFlowAdjust needs of a block (vtkRAPOrient's output has it all):
// the contract's arrays in their shape.
bool HasOrientArrays(vtkPolyData* pd)
{
  auto has = [pd](int array) {
    std::string error;
    return vtkRAPArrays::Find(pd, array, nullptr, error) != nullptr;
  };
  return pd && pd->GetNumberOfCells() > 0 && has(vtkRAPArrays::REGION_ID) &&
         (has(vtkRAPArrays::RAP_MOTION) || has(vtkRAPArrays::RAP_DIRECTION));
}

// Copies what vtkFlowAdjust reads of a camera; true if anything changed.
bool CopyView(vtkCamera* from, vtkCamera* to)
{
  double a[3], b[3];
  bool changed = false;
  auto vectorDiffers = [&](void (vtkCamera::*get)(double[3])) {
    (from->*get)(a);
    (to->*get)(b);
    return !std::equal(a, a + 3, b);
  };
  if (vectorDiffers(&vtkCamera::GetPosition) || vectorDiffers(&vtkCamera::GetFocalPoint) ||
      vectorDiffers(&vtkCamera::GetViewUp))
  {
    to->SetPosition(from->GetPosition());
    to->SetFocalPoint(from->GetFocalPoint());
    to->SetViewUp(from->GetViewUp());
    changed = true;
  }
  if (from->GetViewAngle() != to->GetViewAngle() ||
      from->GetParallelProjection() != to->GetParallelProjection() ||
      from->GetParallelScale() != to->GetParallelScale() ||
      from->GetUseHorizontalViewAngle() != to->GetUseHorizontalViewAngle())
  {
    to->SetViewAngle(from->GetViewAngle());
    to->SetParallelProjection(from->GetParallelProjection());
    to->SetParallelScale(from->GetParallelScale());
    to->SetUseHorizontalViewAngle(from->GetUseHorizontalViewAngle());
    changed = true;
  }
  return changed;
}
}

vtkDataObject* vtkRAPSurfaceRepresentation::AdjustForView(vtkDataObject* data)
{
  vtkPVRenderView* view = vtkPVRenderView::SafeDownCast(this->GetView());
  if (!data || !view || !view->GetActiveCamera())
  {
    return data;
  }
  CopyView(view->GetActiveCamera(), this->FlowCamera);
  int size[2];
  view->GetSize(size);
  size[0] = std::max(size[0], 1);
  size[1] = std::max(size[1], 1);

  // One adjuster per polydata block; blocks without RAP Orient's arrays are
  // drawn as they are.
  size_t next = 0;
  auto adjust = [&](vtkPolyData* pd) -> vtkDataObject* {
    if (!HasOrientArrays(pd))
    {
      return pd;
    }
    if (next == this->Adjusters.size())
    {
      auto adjuster = vtkSmartPointer<vtkFlowAdjust>::New();
      adjuster->SetCamera(this->FlowCamera);
      this->Adjusters.push_back(adjuster);
    }
    vtkFlowAdjust* adjuster = this->Adjusters[next++];
    adjuster->SetSymmetry(this->FlowSymmetry);
    adjuster->SetImageSize(size);
    adjuster->SetInputData(pd);
    // Re-executes only if the block, the camera or the size changed.
    adjuster->Update();
    return adjuster->GetOutput();
  };

  auto* composite = vtkCompositeDataSet::SafeDownCast(data);
  if (!composite)
  {
    vtkDataObject* result = adjust(vtkPolyData::SafeDownCast(data));
    this->Adjusters.resize(next);
    return result ? result : data;
  }
  // The adjusted blocks in the delivered structure, rebuilt only when a block
  // or its adjustment changed (the mapper then keeps its buffers).
  std::vector<vtkDataObject*> blocks;
  vtkMTimeType newest = data->GetMTime();
  vtkSmartPointer<vtkCompositeDataIterator> iter;
  iter.TakeReference(composite->NewIterator());
  for (iter->InitTraversal(); !iter->IsDoneWithTraversal(); iter->GoToNextItem())
  {
    vtkDataObject* block = iter->GetCurrentDataObject();
    vtkDataObject* shown = adjust(vtkPolyData::SafeDownCast(block));
    blocks.push_back(shown ? shown : block);
    newest = std::max(newest, blocks.back()->GetMTime());
  }
  this->Adjusters.resize(next);
  if (next == 0)
  {
    return data;
  }
  if (this->AdjustedFrom != data || newest > this->AdjustedTime)
  {
    if (!this->Adjusted || strcmp(this->Adjusted->GetClassName(), composite->GetClassName()) != 0)
    {
      this->Adjusted.TakeReference(composite->NewInstance());
    }
    this->Adjusted->CopyStructure(composite);
    size_t b = 0;
    for (iter->InitTraversal(); !iter->IsDoneWithTraversal(); iter->GoToNextItem())
    {
      this->Adjusted->SetDataSet(iter, blocks[b++]);
    }
    this->AdjustedFrom = data;
    this->AdjustedTime.Modified();
  }
  return this->Adjusted;
}

void vtkRAPSurfaceRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FlowAdjust: " << (this->FlowAdjust ? "on" : "off") << "\n";
  os << indent << "FlowSymmetry: " << this->FlowSymmetry << "\n";
  os << indent << "RAP mapper:\n";
  this->RAPMapper()->PrintSelf(os, indent.GetNextIndent());
}
