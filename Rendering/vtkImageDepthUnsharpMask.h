/**
 * @class   vtkImageDepthUnsharpMask
 * @brief   Unsharp masking of the depth buffer (Luft, Colditz and Deussen
 *          2006): dark halos behind depth edges that separate a shape from
 *          what lies behind it.
 *
 * Input 0: a picture (unsigned char RGB or RGBA, see
 * vtkImageEnhancementAlgorithm). Input 1 (SetDepthConnection): the depth
 * image, one component of the picture's size, 0 near to 1 far as VTK's
 * z-buffer (vtkRenderWindow::GetZbufferData, vtkWindowToImageFilter's
 * ZBUFFER mode); pixels at BackgroundDepth or farther are background.
 *
 * With dD = G_sigma * D - D, the picture darkens where dD < 0 (the far side
 * of a depth edge) by Strength * |dD| / range, range from the nearest
 * surface pixel to the farthest pixel, so the halo does not depend on the
 * near and far planes. This is rap::DepthUnsharpMask, the one vtkRAPIllusion
 * uses (with StandardDeviation 1.2 % of the picture's height and Strength 1).
 * Defaults: StandardDeviation 12 pixels, Strength 1, BackgroundDepth 1.
 *
 * @sa vtkImageEnhancementAlgorithm vtkImageBackgroundFlow vtkRAPIllusion
 */
#ifndef vtkImageDepthUnsharpMask_h
#define vtkImageDepthUnsharpMask_h

#include "vtkImageEnhancementAlgorithm.h"
#include "vtkRAPRenderingModule.h" // for export macro

class VTKRAPRENDERING_EXPORT vtkImageDepthUnsharpMask : public vtkImageEnhancementAlgorithm
{
public:
  static vtkImageDepthUnsharpMask* New();
  vtkTypeMacro(vtkImageDepthUnsharpMask, vtkImageEnhancementAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The depth image (input 1). */
  void SetDepthConnection(vtkAlgorithmOutput* output);

  ///@{
  /** Standard deviation of the depth blur, pixels (default 12, at least 0.5). */
  vtkSetClampMacro(StandardDeviation, double, 0.5, 1000.0);
  vtkGetMacro(StandardDeviation, double);
  ///@}

  ///@{
  /** Darkening per unit of relative depth difference (default 1; 0 changes nothing). */
  vtkSetClampMacro(Strength, double, 0.0, 100.0);
  vtkGetMacro(Strength, double);
  ///@}

  ///@{
  /** Depth at and beyond which a pixel is background (default 1, the far plane). */
  vtkSetMacro(BackgroundDepth, double);
  vtkGetMacro(BackgroundDepth, double);
  ///@}

  vtkImageDepthUnsharpMask(const vtkImageDepthUnsharpMask&) = delete;
  void operator=(const vtkImageDepthUnsharpMask&) = delete;

protected:
  vtkImageDepthUnsharpMask();
  ~vtkImageDepthUnsharpMask() override;

  std::string Enhance(
    rap::Picture& picture, vtkInformationVector** inputVector, vtkImageData* extra) override;

  double StandardDeviation;
  double Strength;
  double BackgroundDepth;
};

#endif
