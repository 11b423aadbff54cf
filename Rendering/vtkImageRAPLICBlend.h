/**
 * @class   vtkImageRAPLICBlend
 * @brief   RAP texture times LIC intensity: the RAP+LIC picture.
 *
 * Input 0: a picture (unsigned char RGB or RGBA, see
 * vtkImageEnhancementAlgorithm), usually vtkImageRAPTexture's output.
 * Input 1 (SetLICConnection): a one-component image of the same size, LIC
 * intensities in [0, 1] (float) or 0-255 (unsigned char), usually
 * vtkImageLIC's output.
 *
 * Each colour channel is multiplied by (1 - Blend) + Blend * 2 * lic,
 * clamped to 0-255 (alpha is kept): mid-grey LIC (0.5) leaves the colour as
 * it is, the streaks darken and lighten it, so the RAPs' luminance order
 * survives at moderate Blend. This is vtkRAPIllusion's LIC blend
 * (rap::BlendLIC); its masked blend is this filter on a LIC image that is 0.5
 * off the mask (vtkImageLIC with a mask array). Default Blend 0.4.
 *
 * @sa vtkImageLIC vtkImageRAPTexture vtkRAPIllusion
 */
#ifndef vtkImageRAPLICBlend_h
#define vtkImageRAPLICBlend_h

#include "vtkImageEnhancementAlgorithm.h"
#include "vtkRAPRenderingModule.h" // for export macro

class VTKRAPRENDERING_EXPORT vtkImageRAPLICBlend : public vtkImageEnhancementAlgorithm
{
public:
  static vtkImageRAPLICBlend* New();
  vtkTypeMacro(vtkImageRAPLICBlend, vtkImageEnhancementAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The LIC image (input 1). */
  void SetLICConnection(vtkAlgorithmOutput* output);

  ///@{
  /** Weight of the LIC in [0, 1] (default 0.4; 0 leaves the picture as it is). */
  vtkSetClampMacro(Blend, double, 0.0, 1.0);
  vtkGetMacro(Blend, double);
  ///@}

  vtkImageRAPLICBlend(const vtkImageRAPLICBlend&) = delete;
  void operator=(const vtkImageRAPLICBlend&) = delete;

protected:
  vtkImageRAPLICBlend();
  ~vtkImageRAPLICBlend() override;

  std::string Enhance(
    rap::Picture& picture, vtkInformationVector** inputVector, vtkImageData* extra) override;

  double Blend;
};

#endif
