#include "vtkRAPCompositeMapper.h"

#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkSmartPointer.h"
#include "vtkRAPMapper.h"
#include "vtkRAPPatternSource.h"

#include <algorithm>

vtkStandardNewMacro(vtkRAPCompositeMapper);

vtkRAPCompositeMapper::vtkRAPCompositeMapper()
  : PatternType(vtkRAPPatternSource::QUAD)
  , PatternScale(1.0)
  , ScreenSizeRange{ 0.0, 0.0 }
  , ShadingMode(vtkRAPMapper::PHONG)
  , ShadingFloor(0.55)
  , GoochAngle(35.0)
  , NeutralColor{ 0.5, 0.5, 0.5 }
{}

vtkRAPCompositeMapper::~vtkRAPCompositeMapper() = default;

vtkPolyDataMapper* vtkRAPCompositeMapper::MakeAMapper()
{
  vtkRAPMapper* mapper = vtkRAPMapper::New();
  this->Configure(mapper);
  this->BlockMappers.emplace_back(mapper);
  return mapper;
}

void vtkRAPCompositeMapper::Configure(vtkRAPMapper* mapper) const
{
  // vtkRAPMapper's setters only mark it modified when a value changes, so
  // this is cheap at every render.
  mapper->GetDefaultPatternSource()->SetPatternType(this->PatternType);
  mapper->SetPatternScale(this->PatternScale);
  mapper->SetScreenSizeRange(this->ScreenSizeRange[0], this->ScreenSizeRange[1]);
  mapper->SetShadingMode(this->ShadingMode);
  mapper->SetShadingFloor(this->ShadingFloor);
  mapper->SetGoochAngle(this->GoochAngle);
  mapper->SetNeutralColor(this->NeutralColor[0], this->NeutralColor[1], this->NeutralColor[2]);
}

namespace {
// The newest MTime of a data object and, for a composite one, of its blocks.
vtkMTimeType NewestTime(vtkDataObject* data)
{
  vtkMTimeType t = data->GetMTime();
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(data))
  {
    vtkSmartPointer<vtkCompositeDataIterator> iter;
    iter.TakeReference(composite->NewIterator());
    for (iter->InitTraversal(); !iter->IsDoneWithTraversal(); iter->GoToNextItem())
    {
      t = std::max(t, iter->GetCurrentDataObject()->GetMTime());
    }
  }
  return t;
}
}

void vtkRAPCompositeMapper::KeepBlockMappersIfInputUnchanged()
{
  vtkDataObject* input = this->GetInputDataObject(0, 0);
  const vtkMTimeType inputTime = input ? NewestTime(input) : 0;
  if (input && input == this->BuiltInput && inputTime <= this->BuiltInputTime)
  {
    // The same data through another connection: the block mappers stay.
    this->InternalMappersBuildTime.Modified();
  }
  this->BuiltInput = input;
  this->BuiltInputTime = inputTime;
}

void vtkRAPCompositeMapper::Render(vtkRenderer* ren, vtkActor* actor)
{
  this->BlockMappers.erase(std::remove_if(this->BlockMappers.begin(),
                             this->BlockMappers.end(),
                             [](const vtkWeakPointer<vtkRAPMapper>& m) { return !m; }),
    this->BlockMappers.end());
  for (const auto& mapper : this->BlockMappers)
  {
    this->Configure(mapper);
  }
  this->Superclass::Render(ren, actor);
}

void vtkRAPCompositeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PatternType: " << this->PatternType << "\n";
  os << indent << "PatternScale: " << this->PatternScale << "\n";
  os << indent << "ScreenSizeRange: " << this->ScreenSizeRange[0] << ", "
     << this->ScreenSizeRange[1] << "\n";
  os << indent << "ShadingMode: " << this->ShadingMode << "\n";
  os << indent << "ShadingFloor: " << this->ShadingFloor << "\n";
  os << indent << "GoochAngle: " << this->GoochAngle << "\n";
  os << indent << "NeutralColor: " << this->NeutralColor[0] << ", " << this->NeutralColor[1] << ", "
     << this->NeutralColor[2] << "\n";
}
