/**
 * @class   vtkImageGoochTone
 * @brief   The modified Gooch shading of a RAP picture in CIELAB, in image
 *          space: the light band's chroma turns with the shading, every
 *          band keeps its L*.
 *
 * Input 0: a picture (unsigned char RGB or RGBA, see
 * vtkImageEnhancementAlgorithm). Input 1 (SetIntensityConnection): the
 * shading intensity, one component of the picture's size, in [0, 1] (float)
 * or 0-255 (unsigned char), e.g. a rendering of the same view with a white
 * diffuse material.
 *
 * Light-band pixels: with an RGBA picture whose alpha is the band phase
 * (vtkImageRAPTexture's OutputAlpha, vtkRAPPatternSource's alpha) those with
 * alpha in (0.6, 0.9) * 255, as vtkRAPMapper's GOOCH shading decides; with
 * RGB, those whose nearest band colour (Black/Dark/White/LightColor) is the
 * light one and within ColourTolerance. Each becomes rap::TurnChroma(colour,
 * GoochAngle * (1 - 2 intensity)): the same L*, the (a*, b*) chroma turned
 * about the L axis, towards warm (orange) where lit and cool (green) in
 * shadow, shrunk into the sRGB gamut where needed (shared/docs/algorithms.md
 * section 6). The luminance order that makes the illusion stays.
 *
 * Defaults: GoochAngle 35 degrees (vtkRAPMapper's), the four colours of
 * vtkRAPPatternSource, ColourTolerance 60 (RGB distance, 0-255 units).
 * Threads: vtkSMPTools over rows.
 *
 * @sa vtkImageEnhancementAlgorithm vtkRAPMapper vtkImageRAPTexture
 */
#ifndef vtkImageGoochTone_h
#define vtkImageGoochTone_h

#include "vtkImageEnhancementAlgorithm.h"
#include "vtkRAPRenderingModule.h" // for export macro

class VTKRAPRENDERING_EXPORT vtkImageGoochTone : public vtkImageEnhancementAlgorithm
{
public:
  static vtkImageGoochTone* New();
  vtkTypeMacro(vtkImageGoochTone, vtkImageEnhancementAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The intensity image (input 1). */
  void SetIntensityConnection(vtkAlgorithmOutput* output);

  ///@{
  /** Largest turn of the light band's chroma, degrees (default 35). */
  vtkSetClampMacro(GoochAngle, double, -180.0, 180.0);
  vtkGetMacro(GoochAngle, double);
  ///@}

  ///@{
  /** Band colours that find the light band in an RGB picture, sRGB in [0, 1]. */
  vtkSetVector3Macro(BlackColor, double);
  vtkGetVector3Macro(BlackColor, double);
  vtkSetVector3Macro(DarkColor, double);
  vtkGetVector3Macro(DarkColor, double);
  vtkSetVector3Macro(WhiteColor, double);
  vtkGetVector3Macro(WhiteColor, double);
  vtkSetVector3Macro(LightColor, double);
  vtkGetVector3Macro(LightColor, double);
  ///@}

  ///@{
  /** Largest RGB distance (0-255 units) of a light-band pixel from LightColor (default 60). */
  vtkSetClampMacro(ColourTolerance, double, 0.0, 442.0);
  vtkGetMacro(ColourTolerance, double);
  ///@}

  vtkImageGoochTone(const vtkImageGoochTone&) = delete;
  void operator=(const vtkImageGoochTone&) = delete;

protected:
  vtkImageGoochTone();
  ~vtkImageGoochTone() override;

  std::string Enhance(
    rap::Picture& picture, vtkInformationVector** inputVector, vtkImageData* extra) override;

  double GoochAngle;
  double BlackColor[3];
  double DarkColor[3];
  double WhiteColor[3];
  double LightColor[3];
  double ColourTolerance;
};

#endif
