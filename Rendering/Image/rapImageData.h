/**
 * @file    rapImageData.h
 * @brief   What the vtkImage* filters of RAP::Rendering share: the planar
 *          grid of an input image and of the output that covers the same
 *          rectangle, the checks that give their error messages, and
 *          conversions between vtkImageData arrays and the OpenCV matrices
 *          of the VTK-free image cores. Private (needs OpenCV).
 *
 * A planar image has exactly two axes with more than one point (XY, XZ or
 * YZ); its point arrays are then row-major over those two axes, the first
 * one fastest, so a cv::Mat of rows along the second axis maps onto them
 * directly (row 0 at the bottom in VTK's usual XY view). Every function that
 * checks returns the empty string when all is well, else the reason in a
 * sentence fragment for the filter's vtkErrorMacro. The filters run the
 * cores' loops on rap::SMPFor (rapPolyData.h: vtkSMPTools).
 */
#ifndef rapImageData_h
#define rapImageData_h

#include "rapPlanarField.h"

#include "vtkSmartPointer.h"

#include <opencv2/core.hpp>

#include <string>

class vtkAlgorithm;
class vtkDataArray;
class vtkImageData;
class vtkInformationVector;
class vtkPolyData;

namespace rap
{

/**
 * RequestUpdateExtent of the image filters whose work reaches across the
 * picture (blurs, Laplace solves, streamlines, bricks): every input of every
 * port asks for its whole extent.
 */
void RequestWholeInputs(vtkAlgorithm* algorithm, vtkInformationVector** inputVector);

struct PlanarGrid
{
  int Axes[2] = { 0, 1 }; ///< the plane's axes (0 x, 1 y, 2 z)
  int Normal = 2;         ///< the flat axis
  int InputExtent[6] = { 0, -1, 0, -1, 0, -1 };
  double Origin[3] = { 0, 0, 0 };
  double Spacing[3] = { 1, 1, 1 };
  double Direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  int InputSize[2] = { 0, 0 };
  /**
   * Output pixels along each plane axis: the input's world rectangle at
   * square pixels of min(spacing) / OutputScale, the spacing then adjusted
   * so that the output covers exactly that rectangle.
   */
  int OutputSize[2] = { 0, 0 };
  double OutputSpacing[2] = { 1, 1 };

  /** Output extent (from 0 along the plane; the input's index on the flat axis). */
  void GetOutputExtent(int extent[6]) const;
  /** World position of the output's index (0, 0, 0). */
  void GetOutputOrigin(double origin[3]) const;
  void GetOutputSpacing(double spacing[3]) const;
  /** World point to output pixel coordinates (x from 0 at the left edge, see rapBrickTexture.h). */
  cv::Point2f ToPixels(const double world[3]) const;
  /** A field on this grid, ready to be sampled on the output's pixels. */
  void SetUpField(PlanarField& field) const;
};

/** The grid of an image with this extent, origin, spacing and direction (may be null). */
std::string MakePlanarGrid(const int extent[6], const double origin[3], const double spacing[3],
  const double* direction, double outputScale, PlanarGrid& grid);
std::string MakePlanarGrid(vtkImageData* image, double outputScale, PlanarGrid& grid);

/**
 * Read a field array: 2 components (a vector along the plane's axes), 3 (a
 * world vector), 4 (a 2x2 tensor along the plane's axes, row-major), 6 (a
 * symmetric tensor xx, yy, zz, xy, yz, xz, VTK's order) or 9 (a 3x3 tensor,
 * row-major; symmetrised). World vectors and tensors are taken into the
 * image's index frame (its direction matrix) and onto the plane. Tensors
 * give a line field along their major eigenvector (minor when asked).
 * NaN or infinite values are an error.
 */
std::string ReadPlanarField(
  vtkDataArray* array, const PlanarGrid& grid, bool minorDirection, PlanarField& field);

/** A one-component array (any type) as CV_32F, width x height; NaN is an error. */
std::string ReadScalars(vtkDataArray* array, int width, int height, cv::Mat& values);

/** A colour array (unsigned char, 3 or 4 components) copied into CV_8UC3 / CV_8UC4. */
std::string ReadColours(vtkDataArray* array, int width, int height, cv::Mat& colours);

/** The lines and polylines of curves as pixel-coordinate polylines of grid's output. */
std::vector<Polyline2f> ReadCurves(vtkPolyData* curves, const PlanarGrid& grid);

/** The lines and polylines of curves, their points' x and y taken as pixel coordinates. */
std::vector<Polyline2f> ReadPixelCurves(vtkPolyData* curves);

/** "" if image is a planar image of exactly width x height points. */
std::string CheckSize(vtkImageData* image, int width, int height, const char* what);

/** A picture (a colour image) as the enhancement filters read it. */
struct Picture
{
  PlanarGrid Grid;
  cv::Mat Colours; ///< CV_8UC3 or CV_8UC4, rows along the grid's second axis
};

/** The active scalars of a planar image as a picture. */
std::string ReadPicture(vtkImageData* image, Picture& picture);

/**
 * The active scalars (one component) of image as CV_32F, which must have the
 * picture's size; what names the image in the message.
 */
std::string ReadPlane(
  vtkImageData* image, const Picture& picture, const char* what, cv::Mat& values);

/** Apply f to the RGB part of colours (CV_8UC3, or CV_8UC4 whose alpha is kept). */
void OnRGB(cv::Mat& colours, const std::function<void(cv::Mat&)>& f);

/**
 * output becomes input with its point data, the active scalars replaced by
 * colours (same name, "Picture" if unnamed).
 */
void WritePicture(vtkImageData* input, const cv::Mat& colours, vtkImageData* output);

/** New VTK arrays holding a copy of a CV_8UCn or CV_32F(Cn) matrix. */
vtkSmartPointer<vtkDataArray> ToArray(const cv::Mat& values, const char* name);

} // namespace rap

#endif
