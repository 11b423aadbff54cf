/**
 * @class   vtkImageEnhancementAlgorithm
 * @brief   Superclass of the image-space enhancements of a rendered picture
 *          (the paper's Sect. 4.3): vtkImageBackgroundFlow,
 *          vtkImageDepthUnsharpMask, vtkImageGoochTone, vtkImageRAPLICBlend.
 *
 * Input 0 is the picture: a planar vtkImageData whose active point scalars
 * are unsigned char RGB or RGBA (alpha passes through). The other inputs are
 * images of the same size (a depth, mask, direction, intensity or LIC image)
 * or curves. The output is the picture with its scalars replaced by the
 * enhanced colours (the same name) and its other point arrays passed.
 *
 * Bad input (a picture that is not unsigned char RGB or RGBA, an input of
 * another size, a missing array, NaN values) gives an error that names the
 * filter and the reason, and an empty output.
 *
 * @sa vtkImageBackgroundFlow vtkImageDepthUnsharpMask vtkImageGoochTone
 * vtkImageRAPLICBlend
 */
#ifndef vtkImageEnhancementAlgorithm_h
#define vtkImageEnhancementAlgorithm_h

#include "vtkImageAlgorithm.h"
#include "vtkRAPRenderingModule.h" // for export macro

#include <string> // for std::string

namespace rap
{
struct Picture;
}

class VTKRAPRENDERING_EXPORT vtkImageEnhancementAlgorithm : public vtkImageAlgorithm
{
public:
  vtkTypeMacro(vtkImageEnhancementAlgorithm, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkImageEnhancementAlgorithm(const vtkImageEnhancementAlgorithm&) = delete;
  void operator=(const vtkImageEnhancementAlgorithm&) = delete;

protected:
  vtkImageEnhancementAlgorithm();
  ~vtkImageEnhancementAlgorithm() override;

  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /**
   * Enhance picture's colours in place, reading the other inputs from
   * inputVector; point arrays added to extra join the output. Return an
   * error message, or the empty string on success.
   */
  virtual std::string Enhance(
    rap::Picture& picture, vtkInformationVector** inputVector, vtkImageData* extra) = 0;
};

#endif
