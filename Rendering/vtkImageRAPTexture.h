/**
 * @class   vtkImageRAPTexture
 * @brief   RAP texture of a planar vector or line field: brick-laid RAP
 *          tiles whose illusory motion follows the field.
 *
 * Input 0: a planar field image (see vtkImageFieldAlgorithm: the array, the
 * output's geometry, OutputScale and the errors). Input 1 (optional): lines
 * or polylines (vtkPolyData) in the image's world coordinates across which a
 * line field's flow reverses (SetCurvesConnection).
 *
 * Output: unsigned char point scalars "RAPTexture", RGB, or RGBA with
 * OutputAlpha on (alpha the band phase as in vtkRAPPatternSource: black 0,
 * dark 64, white 128, light 191, 255 on neutral bricks). The picture is the
 * paper's background tiling (Sect. 4.3.1): rows of RAPSize output pixels,
 * every other row shifted by half a tile; each brick shows one RAP tile
 * (vtkRAPPatternSource's pattern, NumberOfDirections slices) turned to the
 * field's direction at its centre, so the illusory motion (black -> dark ->
 * white -> light) follows the field brick by brick.
 *
 * Orientation: a vector field's bricks move with the vectors. A line field's
 * sign is free; the bricks take signs that agree with their neighbours
 * (a maximum spanning tree of the brick graph weighted by alignment, see
 * rap::OrientBricks), opposite across the curves of input 1, so the picture
 * flows one way along each line except where it must turn (half-integer
 * singularities, past an open curve's ends, where the flip continues along
 * the field). Bricks on a singularity show NeutralColor.
 *
 * Defaults: PatternType QUAD, RAPSize 32 pixels, NumberOfDirections 72 (5
 * degrees), the four colours of vtkRAPPatternSource (black, blue (40, 105,
 * 255), white, yellow (209, 211, 18)), band widths 1:2:1:2, NeutralColor
 * mid-grey, RGB output. The pattern tiles are rasterised at RAPSize texels
 * (at most 512) by the held vtkRAPPatternSource, and cached until a setting
 * changes. Threads: vtkSMPTools.
 *
 * @sa vtkImageFieldAlgorithm vtkRAPPatternSource vtkImageLIC vtkImageRAPLICBlend
 * vtkImageBackgroundFlow
 */
#ifndef vtkImageRAPTexture_h
#define vtkImageRAPTexture_h

#include "vtkImageFieldAlgorithm.h"
#include "vtkNew.h"                // for vtkNew
#include "vtkRAPRenderingModule.h" // for export macro
#include "vtkWrappingHints.h"       // for VTK_SIZEHINT

class vtkRAPPatternSource;

class VTKRAPRENDERING_EXPORT vtkImageRAPTexture : public vtkImageFieldAlgorithm
{
public:
  static vtkImageRAPTexture* New();
  vtkTypeMacro(vtkImageRAPTexture, vtkImageFieldAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The curves (input 1, optional) across which a line field's flow reverses. */
  void SetCurvesConnection(vtkAlgorithmOutput* output);
  void SetCurvesData(vtkDataObject* curves);
  ///@}

  ///@{
  /** Pattern type, a vtkRAPPatternSource type (default vtkRAPPatternSource::QUAD). */
  void SetPatternType(int type);
  int GetPatternType();
  ///@}

  ///@{
  /**
   * Size of a RAP tile (brick) in output pixels (default 32, at least 4).
   * Also sets the pattern source's resolution to RAPSize texels (8 to 512),
   * so that a texel is about a pixel.
   */
  void SetRAPSize(double size);
  vtkGetMacro(RAPSize, double);
  ///@}

  ///@{
  /** Number of precomputed tile directions (default 72, one every 5 degrees). */
  void SetNumberOfDirections(int directions);
  int GetNumberOfDirections();
  ///@}

  ///@{
  /** Band colours, sRGB in [0, 1] (defaults: vtkRAPPatternSource's). */
  void SetBlackColor(double r, double g, double b);
  void SetDarkColor(double r, double g, double b);
  void SetWhiteColor(double r, double g, double b);
  void SetLightColor(double r, double g, double b);
  double* GetBlackColor() VTK_SIZEHINT(3);
  double* GetDarkColor() VTK_SIZEHINT(3);
  double* GetWhiteColor() VTK_SIZEHINT(3);
  double* GetLightColor() VTK_SIZEHINT(3);
  ///@}

  /**
   * The source of the tiles: type, colours, band widths, resolution and
   * directions are its settings (the setters above forward to it). Set
   * anything else of it here, for example GetPatternSource()->SetBandWidths().
   */
  vtkRAPPatternSource* GetPatternSource();

  /** Includes the pattern source's modification time. */
  vtkMTimeType GetMTime() override;

  ///@{
  /** Colour of bricks on a singularity of the field, sRGB (default 0.5 grey). */
  vtkSetVector3Macro(NeutralColor, double);
  vtkGetVector3Macro(NeutralColor, double);
  ///@}

  ///@{
  /** RGBA output with the band phase in alpha (default off: RGB). */
  vtkSetMacro(OutputAlpha, bool);
  vtkGetMacro(OutputAlpha, bool);
  vtkBooleanMacro(OutputAlpha, bool);
  ///@}

  vtkImageRAPTexture(const vtkImageRAPTexture&) = delete;
  void operator=(const vtkImageRAPTexture&) = delete;

protected:
  vtkImageRAPTexture();
  ~vtkImageRAPTexture() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void GetOutputScalars(int& type, int& components) override;
  std::string Texture(const rap::PlanarGrid& grid, const rap::PlanarField& field,
    vtkImageData* input, vtkInformationVector** inputVector, vtkImageData* output) override;

  double RAPSize;
  double NeutralColor[3];
  bool OutputAlpha;
  /** The tiles, cached between executions. */
  vtkNew<vtkRAPPatternSource> Patterns;
};

#endif
