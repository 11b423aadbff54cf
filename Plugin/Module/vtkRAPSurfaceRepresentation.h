/**
 * @class   vtkRAPSurfaceRepresentation
 * @brief   ParaView's "RAP Surface": a surface drawn with vtkRAPMapper.
 *
 * A vtkGeometryRepresentationWithFaces (ParaView's Surface) whose mappers are
 * vtkRAPCompositeMapper: every surface carrying vtkRAPOrient's arrays
 * (RAPCornerCoordinates, RAPSlice, RAPSign, RAPSingular; the output of
 * "RAP Orient" or "RAP Flow Adjust") shows its RAP tiles; surfaces without
 * them show the mapper's neutral colour (see vtkRAPMapper). The display
 * properties are the mapper's: pattern type, tiles per coordinate unit,
 * on-screen tile size (RAPScreenSize: min pixels, 0 off; the max is twice the
 * min), shading (none, Phong, Gooch), the Phong floor, the Gooch angle and the
 * neutral colour. Everything else (transform, opacity, lighting on or off,
 * visibility, picking, parallel rendering with IceT) is the Surface
 * representation's, shared with it in the XML.
 *
 * Flow adjustment does not follow the view's camera here: run "RAP Flow
 * Adjust" with the view's camera (the README's "In ParaView").
 *
 * @sa vtkRAPCompositeMapper vtkRAPMapper vtkGeometryRepresentationWithFaces
 */
#ifndef vtkRAPSurfaceRepresentation_h
#define vtkRAPSurfaceRepresentation_h

#include "vtkGeometryRepresentationWithFaces.h"
#include "vtkRAPParaViewModule.h" // for export macro

class vtkRAPCompositeMapper;

class VTKRAPPARAVIEW_EXPORT vtkRAPSurfaceRepresentation : public vtkGeometryRepresentationWithFaces
{
public:
  static vtkRAPSurfaceRepresentation* New();
  vtkTypeMacro(vtkRAPSurfaceRepresentation, vtkGeometryRepresentationWithFaces);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Forwarded to both mappers (full and level-of-detail). */
  void SetPatternType(int type);
  void SetPatternScale(double scale);
  void SetRAPScreenSize(double pixels);
  void SetShadingMode(int mode);
  void SetShadingFloor(double floor);
  void SetGoochAngle(double degrees);
  void SetNeutralColor(double r, double g, double b);
  ///@}

  vtkRAPSurfaceRepresentation(const vtkRAPSurfaceRepresentation&) = delete;
  void operator=(const vtkRAPSurfaceRepresentation&) = delete;

protected:
  vtkRAPSurfaceRepresentation();
  ~vtkRAPSurfaceRepresentation() override;

  vtkRAPCompositeMapper* RAPMapper();
  vtkRAPCompositeMapper* RAPLODMapper();
};

#endif
