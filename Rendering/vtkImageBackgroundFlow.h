/**
 * @class   vtkImageBackgroundFlow
 * @brief   The opposite background flow (the paper's Sect. 4.3.1): RAP bricks
 *          on a picture's background whose motion runs against the surface's
 *          across the silhouette and follows salient curves.
 *
 * Inputs, all of the picture's size:
 * - 0: the picture (unsigned char RGB or RGBA, see vtkImageEnhancementAlgorithm).
 * - 1 (SetSurfaceConnection): where the surface is, one component: a mask
 *   (non-zero on the surface, SurfaceMode MASK) or a depth image (surface
 *   where depth < BackgroundDepth, SurfaceMode DEPTH; VTK's z-buffer is 1 on
 *   the background).
 * - 2 (SetDirectionConnection): the projected motion direction of each
 *   surface pixel, 2 or 3 components (x and y in pixels; only the direction
 *   counts), the array chosen with SetInputArrayToProcess(0, 2, 0,
 *   vtkDataObject::FIELD_ASSOCIATION_POINTS, name), by default the active
 *   vectors, else the active scalars.
 * - 3 (optional, SetCurvesConnection): projected salient curves, lines or
 *   polylines whose points' x and y are pixel coordinates (x from 0 at the
 *   picture's left edge to its width at the right edge).
 *
 * The background's direction field solves Laplace's equation on a grid of
 * Coarsening x Coarsening pixel cells, with boundary values minus the surface
 * direction in the surface cells next to it (so the background flows against
 * the surface across the silhouette) and the curves' tangents in the cells
 * the curves cross (so the background follows them near them), Neumann at
 * the picture's border (rap::BackgroundField). CurveSense chooses which way
 * a curve runs: ALIGNED (default) the way the background without curves runs
 * along it, AS_GIVEN from its first point to its last. The background pixels
 * are then painted with RAP bricks of RAPSize pixels (rap::BrickTiles, tiles
 * from GetPatternSource()) following the field; surface pixels are kept.
 *
 * Defaults: RAPSize 32, Coarsening 8, SurfaceMode MASK, BackgroundDepth 1,
 * CurveSense ALIGNED, the pattern source's defaults (QUAD, 64 texels, 36
 * directions) with vtkRAPIllusion's complementary colours for a background:
 * brick red (210, 75, 60) as the dark band and cyan (110, 215, 215) as the
 * light one, black and white. With OutputField on, the output also holds the
 * field, "BackgroundDirection" (2 float components per pixel, unit; the
 * surface's own directions on the surface). Threads: vtkSMPTools for the
 * conversions, the solve on one thread.
 *
 * @sa vtkImageEnhancementAlgorithm vtkRAPPatternSource vtkImageRAPTexture
 * vtkRAPIllusion
 */
#ifndef vtkImageBackgroundFlow_h
#define vtkImageBackgroundFlow_h

#include "vtkImageEnhancementAlgorithm.h"
#include "vtkNew.h"                // for vtkNew
#include "vtkRAPRenderingModule.h" // for export macro

class vtkRAPPatternSource;

class VTKRAPRENDERING_EXPORT vtkImageBackgroundFlow : public vtkImageEnhancementAlgorithm
{
public:
  static vtkImageBackgroundFlow* New();
  vtkTypeMacro(vtkImageBackgroundFlow, vtkImageEnhancementAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum SurfaceModes
  {
    MASK = 0,
    DEPTH = 1
  };
  enum CurveSenses
  {
    ALIGNED = 0,
    AS_GIVEN = 1
  };

  ///@{
  /** The surface (input 1), direction (input 2) and curves (input 3, optional) inputs. */
  void SetSurfaceConnection(vtkAlgorithmOutput* output);
  void SetDirectionConnection(vtkAlgorithmOutput* output);
  void SetCurvesConnection(vtkAlgorithmOutput* output);
  void SetCurvesData(vtkDataObject* curves);
  ///@}

  ///@{
  /** How input 1 marks the surface (default MASK). */
  vtkSetClampMacro(SurfaceMode, int, MASK, DEPTH);
  vtkGetMacro(SurfaceMode, int);
  void SetSurfaceModeToMask() { this->SetSurfaceMode(MASK); }
  void SetSurfaceModeToDepth() { this->SetSurfaceMode(DEPTH); }
  ///@}

  ///@{
  /** With SurfaceMode DEPTH, the depth from which on a pixel is background (default 1). */
  vtkSetMacro(BackgroundDepth, double);
  vtkGetMacro(BackgroundDepth, double);
  ///@}

  ///@{
  /** Which way the curves run as boundary values (default ALIGNED). */
  vtkSetClampMacro(CurveSense, int, ALIGNED, AS_GIVEN);
  vtkGetMacro(CurveSense, int);
  void SetCurveSenseToAligned() { this->SetCurveSense(ALIGNED); }
  void SetCurveSenseToAsGiven() { this->SetCurveSense(AS_GIVEN); }
  ///@}

  ///@{
  /** Brick (RAP tile) size in pixels (default 32, at least 2). */
  vtkSetClampMacro(RAPSize, double, 2.0, 4096.0);
  vtkGetMacro(RAPSize, double);
  ///@}

  ///@{
  /** Cell size of the Laplace grid in pixels (default 8). */
  vtkSetClampMacro(Coarsening, int, 1, 256);
  vtkGetMacro(Coarsening, int);
  ///@}

  ///@{
  /** Add the "BackgroundDirection" array to the output (default off). */
  vtkSetMacro(OutputField, bool);
  vtkGetMacro(OutputField, bool);
  vtkBooleanMacro(OutputField, bool);
  ///@}

  /** The tiles' source: pattern type, colours, resolution, directions. */
  vtkRAPPatternSource* GetPatternSource();

  /** Includes the pattern source's modification time. */
  vtkMTimeType GetMTime() override;

  vtkImageBackgroundFlow(const vtkImageBackgroundFlow&) = delete;
  void operator=(const vtkImageBackgroundFlow&) = delete;

protected:
  vtkImageBackgroundFlow();
  ~vtkImageBackgroundFlow() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  std::string Enhance(
    rap::Picture& picture, vtkInformationVector** inputVector, vtkImageData* extra) override;

  int SurfaceMode;
  double BackgroundDepth;
  int CurveSense;
  double RAPSize;
  int Coarsening;
  bool OutputField;
  vtkNew<vtkRAPPatternSource> Patterns;
};

#endif
