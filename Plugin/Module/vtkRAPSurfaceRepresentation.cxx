#include "vtkRAPSurfaceRepresentation.h"

#include "vtkObjectFactory.h"
#include "vtkRAPCompositeMapper.h"

vtkStandardNewMacro(vtkRAPSurfaceRepresentation);

vtkRAPSurfaceRepresentation::vtkRAPSurfaceRepresentation()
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

void vtkRAPSurfaceRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RAP mapper:\n";
  this->RAPMapper()->PrintSelf(os, indent.GetNextIndent());
}
