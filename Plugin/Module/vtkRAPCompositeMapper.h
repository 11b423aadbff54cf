/**
 * @class   vtkRAPCompositeMapper
 * @brief   vtkRAPMapper for every polydata block of a composite dataset.
 *
 * ParaView's representations hand their mapper a composite dataset (one block
 * per piece). vtkCompositePolyDataMapper makes one polydata mapper per leaf
 * through MakeAMapper(); this subclass makes vtkRAPMapper and gives every one
 * of them the same settings, which are vtkRAPMapper's (and of its default
 * pattern source) with vtkRAPMapper's defaults: pattern QUAD, PatternScale 1,
 * ScreenSizeRange off (0, 0), ShadingMode PHONG, ShadingFloor 0.55,
 * GoochAngle 35, NeutralColor 0.5 grey.
 *
 * @sa vtkRAPMapper vtkRAPSurfaceRepresentation vtkCompositePolyDataMapper
 */
#ifndef vtkRAPCompositeMapper_h
#define vtkRAPCompositeMapper_h

#include "vtkCompositePolyDataMapper.h"
#include "vtkRAPParaViewModule.h" // for export macro
#include "vtkWeakPointer.h"       // for vtkWeakPointer

#include <vector> // for std::vector

class vtkRAPMapper;

class VTKRAPPARAVIEW_EXPORT vtkRAPCompositeMapper : public vtkCompositePolyDataMapper
{
public:
  static vtkRAPCompositeMapper* New();
  vtkTypeMacro(vtkRAPCompositeMapper, vtkCompositePolyDataMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** vtkRAPPatternSource::PatternType of the patterns (default QUAD). */
  vtkSetClampMacro(PatternType, int, 0, 3);
  vtkGetMacro(PatternType, int);
  ///@}

  ///@{
  /** vtkRAPMapper's settings (see vtkRAPMapper). */
  vtkSetClampMacro(PatternScale, double, 1e-6, 1e6);
  vtkGetMacro(PatternScale, double);
  vtkSetVector2Macro(ScreenSizeRange, double);
  vtkGetVector2Macro(ScreenSizeRange, double);
  vtkSetClampMacro(ShadingMode, int, 0, 2);
  vtkGetMacro(ShadingMode, int);
  vtkSetClampMacro(ShadingFloor, double, 0.0, 1.0);
  vtkGetMacro(ShadingFloor, double);
  vtkSetClampMacro(GoochAngle, double, 0.0, 180.0);
  vtkGetMacro(GoochAngle, double);
  vtkSetVector3Macro(NeutralColor, double);
  vtkGetVector3Macro(NeutralColor, double);
  ///@}

  void Render(vtkRenderer* ren, vtkActor* actor) override;

  /**
   * The superclass rebuilds every block mapper (patterns, buffers) whenever
   * its input connection changed. vtkRAPSurfaceRepresentation hands this
   * mapper the same view-adjusted data through a new connection at every
   * render and then calls this: the block mappers are kept unless the input
   * data object or one of its blocks changed since the last call.
   */
  void KeepBlockMappersIfInputUnchanged();

  vtkRAPCompositeMapper(const vtkRAPCompositeMapper&) = delete;
  void operator=(const vtkRAPCompositeMapper&) = delete;

protected:
  vtkRAPCompositeMapper();
  ~vtkRAPCompositeMapper() override;

  vtkPolyDataMapper* MakeAMapper() override;
  void Configure(vtkRAPMapper* mapper) const;

  int PatternType;
  double PatternScale;
  double ScreenSizeRange[2];
  int ShadingMode;
  double ShadingFloor;
  double GoochAngle;
  double NeutralColor[3];

  // The block mappers (owned by the superclass, which drops them on rebuild).
  std::vector<vtkWeakPointer<vtkRAPMapper>> BlockMappers;
  // The input at the last KeepBlockMappersIfInputUnchanged, and its newest MTime.
  vtkWeakPointer<vtkDataObject> BuiltInput;
  vtkMTimeType BuiltInputTime = 0;
};

#endif
