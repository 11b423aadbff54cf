/**
 * @class   vtkRAPFlowerSource
 * @brief   The built-in model of vtkRAP: a closed flower with petals.
 *
 * vtkRAPFlowerSource makes a closed genus-0 surface whose top (seen along -Z)
 * is a flower of NumberOfPetals petals around a domed heart. Each petal's
 * centre line is a ridge and the gap between two petals is a valley, so the
 * model has clear crest lines for the illusion pipeline. Parameterised by the
 * polar angle theta (from +Z) and the azimuth phi:
 *
 *   petal(phi) = |cos(NumberOfPetals phi / 2)|^PetalSharpness
 *   R(phi)     = InnerRadius + (1 - InnerRadius) petal(phi)
 *   x, y       = R(phi) sin(theta) (cos phi, sin phi)
 *   z          = Height cos(theta) + Curl sin^2(theta) (petal(phi) - 1/2)
 *
 * The output is a quad grid (ThetaResolution x PhiResolution) closed by a
 * triangle fan at each pole, or all triangles with OutputTrianglesOn().
 * Point arrays: "Normals" (analytic, outward) and "PetalDirection" (unit
 * tangent along the meridians: from the heart out along each petal on top).
 * Cell array "RAPCornerCoordinates": the model's own parameterisation as RAP
 * coordinates, s = TilesAlong theta / pi and t = TilesAround phi / (2 pi), per
 * corner (8 components; triangles use the first 6), continuous across the
 * phi = 0 seam, so vtkRAPMapper can tile the flower without vtkRAPOrient.
 * Defaults: 8 petals, sharpness 1, inner radius 0.55, height 0.4, curl 0.15,
 * 64 x 128 samples, 16 x 48 tiles, quads.
 */
#ifndef vtkRAPFlowerSource_h
#define vtkRAPFlowerSource_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkRAPFiltersModule.h" // for export macro

class VTKRAPFILTERS_EXPORT vtkRAPFlowerSource : public vtkPolyDataAlgorithm
{
public:
  static vtkRAPFlowerSource* New();
  vtkTypeMacro(vtkRAPFlowerSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Number of petals (default 8). */
  vtkSetClampMacro(NumberOfPetals, int, 1, 64);
  vtkGetMacro(NumberOfPetals, int);
  ///@}

  ///@{
  /** Exponent of the petal profile; below 1 fattens petals (default 1). */
  vtkSetClampMacro(PetalSharpness, double, 0.1, 10.0);
  vtkGetMacro(PetalSharpness, double);
  ///@}

  ///@{
  /** Radius at the valleys between petals, relative to the tips (default 0.55). */
  vtkSetClampMacro(InnerRadius, double, 0.05, 1.0);
  vtkGetMacro(InnerRadius, double);
  ///@}

  ///@{
  /** Half height of the flower along Z (default 0.4). */
  vtkSetClampMacro(Height, double, 0.01, 10.0);
  vtkGetMacro(Height, double);
  ///@}

  ///@{
  /** How much petals lift above the valleys around the rim (default 0.15). */
  vtkSetClampMacro(Curl, double, -1.0, 1.0);
  vtkGetMacro(Curl, double);
  ///@}

  ///@{
  /** Samples from pole to pole (default 64) and around (default 128). */
  vtkSetClampMacro(ThetaResolution, int, 4, 4096);
  vtkGetMacro(ThetaResolution, int);
  vtkSetClampMacro(PhiResolution, int, 8, 8192);
  vtkGetMacro(PhiResolution, int);
  ///@}

  ///@{
  /** RAP tiles from pole to pole (default 16) and around (default 48). */
  vtkSetClampMacro(TilesAlong, int, 1, 4096);
  vtkGetMacro(TilesAlong, int);
  vtkSetClampMacro(TilesAround, int, 1, 8192);
  vtkGetMacro(TilesAround, int);
  ///@}

  ///@{
  /** Split every quad into two triangles (default off). */
  vtkSetMacro(OutputTriangles, bool);
  vtkGetMacro(OutputTriangles, bool);
  vtkBooleanMacro(OutputTriangles, bool);
  ///@}

  vtkRAPFlowerSource(const vtkRAPFlowerSource&) = delete;
  void operator=(const vtkRAPFlowerSource&) = delete;

protected:
  vtkRAPFlowerSource();
  ~vtkRAPFlowerSource() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfPetals;
  double PetalSharpness;
  double InnerRadius;
  double Height;
  double Curl;
  int ThetaResolution;
  int PhiResolution;
  int TilesAlong;
  int TilesAround;
  bool OutputTriangles;
};

#endif
