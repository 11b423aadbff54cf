/**
 * @class   vtkPrincipalCurvatures
 * @brief   Per-point principal curvatures and directions, the curvature
 *          tensor, and the derivatives of the principal curvatures along
 *          their directions, on any triangle (or polygon) surface.
 *
 * vtkPrincipalCurvatures estimates the shape operator at every point of a
 * vtkPolyData surface by per-face least-squares fitting (Rusinkiewicz 2004)
 * and, one order up, the derivative (cubic) tensor, from which it takes the
 * derivatives that crest lines need (see rap::PrincipalCurvatures). Polygons
 * and strips are triangulated on the fly; lines and vertices are ignored;
 * boundary points use the faces they have. It complements vtkCurvatures,
 * which gives scalars only.
 *
 * Output: the input with these point arrays added (all doubles; each name
 * can be changed with its setter, other arrays pass through):
 *  - "MaxCurvature", "MinCurvature": k_max >= k_min (signed);
 *  - "MaxCurvatureDirection", "MinCurvatureDirection": unit tangent
 *    3-vectors, MinCurvatureDirection = normal x MaxCurvatureDirection;
 *  - "CurvatureTensor": 9 components (row-major, world coordinates), the
 *    tangential shape operator k_max t_max t_max^T + k_min t_min t_min^T;
 *  - "MaxCurvatureDerivative", "MinCurvatureDerivative": e_max and e_min,
 *    the derivatives of k_max (k_min) along the output direction. Their sign
 *    flips with the direction, which is defined up to sign.
 *
 * Sign convention: curvature is positive where the surface bends away from
 * the outward normal, the normal of counter-clockwise polygons (a sphere with
 * outward-facing polygons has k = +1/R; a cylinder of radius R has
 * k_max = 1/R around it and k_min = 0 along it). Inconsistently oriented
 * polygons are reoriented to match their neighbours first.
 *
 * The mesh is repaired first where it needs it (rap::PolyDataMesh with
 * Repair::Full: seams welded, so that a parametric surface's seam does not
 * look like a boundary; duplicate faces dropped; non-manifold edges and
 * points split into sheets), with one warning line saying what changed; the
 * output keeps one tuple per input point (welded points share their value, a
 * split point has its first sheet's). Points used by no polygon get zeros.
 * Bad input (NaN coordinates, no polygons) is an error: empty output. An
 * input without points gives an empty output without error.
 *
 * Threading: vtkSMPTools over faces and points.
 *
 * @sa vtkCurvatures vtkCrestLines
 */
#ifndef vtkPrincipalCurvatures_h
#define vtkPrincipalCurvatures_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkRAPFiltersModule.h" // for export macro

#include <memory> // for std::unique_ptr

namespace rap
{
class PrincipalCurvatures;
}

class VTKRAPFILTERS_EXPORT vtkPrincipalCurvatures : public vtkPolyDataAlgorithm
{
public:
  static vtkPrincipalCurvatures* New();
  vtkTypeMacro(vtkPrincipalCurvatures, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * One-ring smoothing passes applied to the curvature tensor before the
   * principal values and the derivatives are taken (default 0). A few passes
   * make noisy meshes usable at the price of blurring small features.
   */
  vtkSetClampMacro(SmoothingIterations, int, 0, 1000);
  vtkGetMacro(SmoothingIterations, int);
  ///@}

  ///@{
  /** Compute the curvature derivatives (default on); off writes zeros, faster. */
  vtkSetMacro(ComputeDerivatives, bool);
  vtkGetMacro(ComputeDerivatives, bool);
  vtkBooleanMacro(ComputeDerivatives, bool);
  ///@}

  ///@{
  /** Output array names (defaults in the class description). */
  vtkSetStringMacro(MaxCurvatureArrayName);
  vtkGetStringMacro(MaxCurvatureArrayName);
  vtkSetStringMacro(MinCurvatureArrayName);
  vtkGetStringMacro(MinCurvatureArrayName);
  vtkSetStringMacro(MaxDirectionArrayName);
  vtkGetStringMacro(MaxDirectionArrayName);
  vtkSetStringMacro(MinDirectionArrayName);
  vtkGetStringMacro(MinDirectionArrayName);
  vtkSetStringMacro(TensorArrayName);
  vtkGetStringMacro(TensorArrayName);
  vtkSetStringMacro(MaxDerivativeArrayName);
  vtkGetStringMacro(MaxDerivativeArrayName);
  vtkSetStringMacro(MinDerivativeArrayName);
  vtkGetStringMacro(MinDerivativeArrayName);
  ///@}

  vtkPrincipalCurvatures(const vtkPrincipalCurvatures&) = delete;
  void operator=(const vtkPrincipalCurvatures&) = delete;

protected:
  vtkPrincipalCurvatures();
  ~vtkPrincipalCurvatures() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int SmoothingIterations;
  bool ComputeDerivatives;
  char* MaxCurvatureArrayName;
  char* MinCurvatureArrayName;
  char* MaxDirectionArrayName;
  char* MinDirectionArrayName;
  char* TensorArrayName;
  char* MaxDerivativeArrayName;
  char* MinDerivativeArrayName;

private:
  std::unique_ptr<rap::PrincipalCurvatures> Curvatures;
};

#endif
