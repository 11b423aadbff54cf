/**
 * @class   vtkImageLIC
 * @brief   Line integral convolution (Cabral and Leedom 1993) of a planar
 *          vector or line field.
 *
 * Input 0: a planar field image (see vtkImageFieldAlgorithm: the array, the
 * output's geometry, OutputScale and the errors). Optionally a mask, a point
 * array of input 0 chosen with SetInputArrayToProcess(1, 0, 0,
 * vtkDataObject::FIELD_ASSOCIATION_POINTS, name): where it is zero
 * (sampled nearest) there is no LIC, the output is 0.5 and streamlines stop.
 * Input 1 (optional, SetNoiseConnection): the noise, a one-component image
 * whose pixels are used by index, repeated if it is smaller than the output
 * (unsigned char noise is divided by 255); without it, white noise uniform
 * in [0, 1) drawn from std::mt19937(Seed) row by row.
 *
 * Each output pixel is the mean of the noise at the pixels along the
 * streamline through it, HalfLength unit steps each way (a box kernel of
 * 2 HalfLength + 1 samples; midpoint-rule steps; a line field is followed
 * the way the step came). A streamline stops at the image's edge, the mask
 * or a singularity. ContrastMode then restores the contrast that averaging
 * takes away, over the masked pixels: STRETCH (mean 0.5, standard deviation
 * 0.18, clamped), EQUALIZE (histogram equalisation to a uniform spread over
 * [0, 1]) or NONE.
 *
 * Output: one-component point scalars "LIC", float in [0, 1] or unsigned char
 * 0-255 (OutputScalarType). With the defaults, a unit-direction input and a
 * mask it computes exactly what rap::LineIntegralConvolution (vtkRAPIllusion's
 * LIC) does. Defaults: HalfLength 10 pixels, Seed 1, STRETCH, VTK_FLOAT.
 * Threads: vtkSMPTools over rows.
 *
 * @sa vtkImageFieldAlgorithm vtkImageRAPLICBlend vtkImageRAPTexture
 */
#ifndef vtkImageLIC_h
#define vtkImageLIC_h

#include "vtkImageFieldAlgorithm.h"
#include "vtkRAPRenderingModule.h" // for export macro

class VTKRAPRENDERING_EXPORT vtkImageLIC : public vtkImageFieldAlgorithm
{
public:
  static vtkImageLIC* New();
  vtkTypeMacro(vtkImageLIC, vtkImageFieldAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ContrastModes
  {
    NONE = 0,
    STRETCH = 1,
    EQUALIZE = 2
  };

  ///@{
  /** The noise image (input 1, optional). */
  void SetNoiseConnection(vtkAlgorithmOutput* output);
  void SetNoiseData(vtkDataObject* noise);
  ///@}

  ///@{
  /** Kernel half length in output pixels: 2 HalfLength + 1 samples (default 10). */
  vtkSetClampMacro(HalfLength, int, 1, 1000);
  vtkGetMacro(HalfLength, int);
  ///@}

  ///@{
  /** Seed of the internal white noise (default 1). */
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);
  ///@}

  ///@{
  /** Contrast enhancement after the convolution (default STRETCH). */
  vtkSetClampMacro(ContrastMode, int, NONE, EQUALIZE);
  vtkGetMacro(ContrastMode, int);
  void SetContrastModeToNone() { this->SetContrastMode(NONE); }
  void SetContrastModeToStretch() { this->SetContrastMode(STRETCH); }
  void SetContrastModeToEqualize() { this->SetContrastMode(EQUALIZE); }
  ///@}

  ///@{
  /** VTK_FLOAT (default, values in [0, 1]) or VTK_UNSIGNED_CHAR (0-255). */
  vtkSetMacro(OutputScalarType, int);
  vtkGetMacro(OutputScalarType, int);
  void SetOutputScalarTypeToFloat() { this->SetOutputScalarType(VTK_FLOAT); }
  void SetOutputScalarTypeToUnsignedChar() { this->SetOutputScalarType(VTK_UNSIGNED_CHAR); }
  ///@}

  vtkImageLIC(const vtkImageLIC&) = delete;
  void operator=(const vtkImageLIC&) = delete;

protected:
  vtkImageLIC();
  ~vtkImageLIC() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void GetOutputScalars(int& type, int& components) override;
  std::string Texture(const rap::PlanarGrid& grid, const rap::PlanarField& field,
    vtkImageData* input, vtkInformationVector** inputVector, vtkImageData* output) override;

  int HalfLength;
  unsigned int Seed;
  int ContrastMode;
  int OutputScalarType;
};

#endif
