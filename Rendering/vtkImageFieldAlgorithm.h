/**
 * @class   vtkImageFieldAlgorithm
 * @brief   Superclass of the image filters that texture a planar vector or
 *          line field: vtkImageRAPTexture and vtkImageLIC.
 *
 * Input 0 is a planar vtkImageData (one slice: exactly two axes with more
 * than one point, XY, XZ or YZ) with a point array chosen with
 * SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
 * name); by default the active vectors, or the active tensors when there are
 * no vectors (VTK keeps 2- and 4-component arrays from being active vectors or
 * tensors: choose those by name). The array gives:
 * - a vector field: 2 components (along the plane's two axes) or 3 (world
 *   x, y, z; the part in the plane is used). The sign matters.
 * - a line field: a tensor of 4 (2x2 along the plane's axes, row-major),
 *   6 (symmetric xx, yy, zz, xy, yz, xz, VTK's order) or 9 components
 *   (3x3 row-major, symmetrised), along its major eigenvector (the minor one
 *   with MinorDirection on). The sign is free.
 * World vectors and tensors are taken through the image's direction matrix.
 *
 * The output covers the input's world rectangle (the same origin and
 * extent in world space, the same direction matrix) with square pixels of
 * min(spacing) / OutputScale (the spacing then adjusted by at most half a
 * pixel over the rectangle so that it fits exactly): a field with spacing
 * (2, 1) gives an output twice as wide in pixels as the input, and
 * OutputScale 4 a print-size picture. The field is sampled bilinearly (lines
 * through their doubled-angle form). Where its magnitude is below 1e-4 of
 * its largest component the field counts as singular.
 *
 * Bad input (no field array, a wrong number of components, NaN or infinite
 * values, fewer than 2 x 2 points, a 3D volume, zero or negative spacing)
 * gives an error that names the filter and the reason, and an empty output.
 *
 * @sa vtkImageRAPTexture vtkImageLIC
 */
#ifndef vtkImageFieldAlgorithm_h
#define vtkImageFieldAlgorithm_h

#include "vtkImageAlgorithm.h"
#include "vtkRAPRenderingModule.h" // for export macro

#include <string> // for std::string

namespace rap
{
struct PlanarGrid;
struct PlanarField;
}

class VTKRAPRENDERING_EXPORT vtkImageFieldAlgorithm : public vtkImageAlgorithm
{
public:
  vtkTypeMacro(vtkImageFieldAlgorithm, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Output pixels per input pixel along the input's finer axis (default 1,
   * from 0.05 to 16). Larger values make a larger picture of the same field
   * (for print).
   */
  vtkSetClampMacro(OutputScale, double, 0.05, 16.0);
  vtkGetMacro(OutputScale, double);
  ///@}

  ///@{
  /** For tensors: follow the minor eigenvector instead of the major one (default off). */
  vtkSetMacro(MinorDirection, bool);
  vtkGetMacro(MinorDirection, bool);
  vtkBooleanMacro(MinorDirection, bool);
  ///@}

  vtkImageFieldAlgorithm(const vtkImageFieldAlgorithm&) = delete;
  void operator=(const vtkImageFieldAlgorithm&) = delete;

protected:
  vtkImageFieldAlgorithm();
  ~vtkImageFieldAlgorithm() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /** The output's scalar type and components, for RequestInformation. */
  virtual void GetOutputScalars(int& type, int& components) = 0;

  /**
   * Fill output (its geometry already set) from the field read from input 0.
   * Return an error message, or the empty string on success.
   */
  virtual std::string Texture(const rap::PlanarGrid& grid, const rap::PlanarField& field,
    vtkImageData* input, vtkInformationVector** inputVector, vtkImageData* output) = 0;

  double OutputScale;
  bool MinorDirection;

private:
  vtkDataArray* FieldArray(vtkImageData* input);
};

#endif
