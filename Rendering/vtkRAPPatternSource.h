/**
 * @class   vtkRAPPatternSource
 * @brief   The precomputed set of RAP tiles, one slice per motion direction.
 *
 * vtkRAPPatternSource produces a 3D vtkImageData of Resolution x Resolution x
 * NumberOfDirections texels (unsigned char RGBA point scalars named
 * "RAPPattern"). Slice k is the tile whose illusory motion runs at angle
 * 360 k / NumberOfDirections degrees in the tile's (s, t) frame, from +s
 * (image x) towards +t (image y). Alpha holds the band phase (black 0, dark 64,
 * white 128, light 191; 255 for a separate background) so that renderers can
 * shade bands differently. This is the paper's volume texture (Sect. 4.2.2):
 * nothing is computed per pattern at render time; vtkRAPMapper samples it.
 *
 * Pattern types: Circle (Kitaoka's element), Quad (a cell-filling square),
 * NestedQuad (a RAP inside a RAP) and Diamond (four-fold symmetric, for line
 * and cross fields). Defaults: Quad, 64 texels, 36 directions, black / blue
 * (40, 105, 255; relative luminance 0.18) / white / yellow (209, 211, 18;
 * 0.60), band widths 1:2:1:2, the light colour as background.
 *
 * @sa vtkRAPMapper rap::PatternStyle
 */
#ifndef vtkRAPPatternSource_h
#define vtkRAPPatternSource_h

#include "vtkImageAlgorithm.h"
#include "vtkRAPRenderingModule.h" // for export macro

#include <memory> // for std::unique_ptr

namespace rap
{
struct PatternStyle;
}

class VTKRAPRENDERING_EXPORT vtkRAPPatternSource : public vtkImageAlgorithm
{
public:
  static vtkRAPPatternSource* New();
  vtkTypeMacro(vtkRAPPatternSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum PatternTypes
  {
    CIRCLE = 0,
    QUAD = 1,
    NESTED_QUAD = 2,
    DIAMOND = 3
  };

  ///@{
  /** Pattern type (default QUAD). */
  vtkSetClampMacro(PatternType, int, CIRCLE, DIAMOND);
  vtkGetMacro(PatternType, int);
  void SetPatternTypeToCircle() { this->SetPatternType(CIRCLE); }
  void SetPatternTypeToQuad() { this->SetPatternType(QUAD); }
  void SetPatternTypeToNestedQuad() { this->SetPatternType(NESTED_QUAD); }
  void SetPatternTypeToDiamond() { this->SetPatternType(DIAMOND); }
  /** Set the type by name: circle, quad, nested, diamond. Returns false if unknown. */
  bool SetPatternTypeByName(const char* name);
  static const char* GetPatternTypeName(int type);
  ///@}

  ///@{
  /** Texels along each side of a tile (default 64, at least 8). */
  vtkSetClampMacro(Resolution, int, 8, 1024);
  vtkGetMacro(Resolution, int);
  ///@}

  ///@{
  /** Number of precomputed directions (default 36, one every 10 degrees). */
  vtkSetClampMacro(NumberOfDirections, int, 1, 360);
  vtkGetMacro(NumberOfDirections, int);
  ///@}

  ///@{
  /** Band colours, sRGB in [0, 1]. Defaults in the class description. */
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
  /**
   * Relative band widths (black, dark, white, light) along the motion
   * direction through the tile centre (default 1, 2, 1, 2).
   */
  vtkSetVector4Macro(BandWidths, double);
  vtkGetVector4Macro(BandWidths, double);
  ///@}

  ///@{
  /**
   * Colour of the surround outside the element, used when
   * UseLightBackground is off (default mid-grey 0.5). With UseLightBackground
   * on (default) the surround is the light band.
   */
  vtkSetVector3Macro(BackgroundColor, double);
  vtkGetVector3Macro(BackgroundColor, double);
  vtkSetMacro(UseLightBackground, bool);
  vtkGetMacro(UseLightBackground, bool);
  vtkBooleanMacro(UseLightBackground, bool);
  ///@}

  ///@{
  /**
   * Size of the inner element of NESTED_QUAD relative to the outer element's
   * dark body (default 0.5). The outer element of NESTED_QUAD fills 90 % of
   * the cell.
   */
  vtkSetClampMacro(NestingScale, double, 0.05, 0.95);
  vtkGetMacro(NestingScale, double);
  ///@}

  /** The style these settings describe (for VTK-free code). */
  void GetStyle(rap::PatternStyle& style) const;

  vtkRAPPatternSource(const vtkRAPPatternSource&) = delete;
  void operator=(const vtkRAPPatternSource&) = delete;

protected:
  vtkRAPPatternSource();
  ~vtkRAPPatternSource() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int PatternType;
  int Resolution;
  int NumberOfDirections;
  double BlackColor[3];
  double DarkColor[3];
  double WhiteColor[3];
  double LightColor[3];
  double BandWidths[4];
  double BackgroundColor[3];
  bool UseLightBackground;
  double NestingScale;
};

#endif
