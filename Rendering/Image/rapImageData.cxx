#include "rapImageData.h"

#include "rapPolyData.h" // for SMPFor

#include "vtkAlgorithm.h"
#include "vtkArrayDispatch.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArrayRange.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <sstream>

namespace rap
{

namespace
{
/** Tuple c (components) of a field array as a vector or a line form on the plane. */
struct TupleReader
{
  const PlanarGrid& Grid;
  int Components;
  bool Minor;

  /** World (or index-frame) 3x3 tensor T to the plane's line form, via D^T T D. */
  cv::Vec2f PlaneLines(const double t[9]) const
  {
    const double* d = this->Grid.Direction;
    const int a = this->Grid.Axes[0], b = this->Grid.Axes[1];
    // (D^T T D)_ij = sum_kl D_ki T_kl D_lj, only for i, j in {a, b}.
    auto entry = [&](int i, int j) {
      double sum = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        for (int l = 0; l < 3; ++l)
        {
          sum += d[3 * k + i] * t[3 * k + l] * d[3 * l + j];
        }
      }
      return sum;
    };
    return LineForm(entry(a, a), 0.5 * (entry(a, b) + entry(b, a)), entry(b, b));
  }

  cv::Vec2f operator()(const double* c) const
  {
    const double* d = this->Grid.Direction;
    const int a = this->Grid.Axes[0], b = this->Grid.Axes[1];
    cv::Vec2f z;
    switch (this->Components)
    {
      case 2:
        return cv::Vec2f(static_cast<float>(c[0]), static_cast<float>(c[1]));
      case 3:
      {
        // Index-frame components: D^T v.
        auto component = [&](int i) { return d[i] * c[0] + d[3 + i] * c[1] + d[6 + i] * c[2]; };
        return cv::Vec2f(static_cast<float>(component(a)), static_cast<float>(component(b)));
      }
      case 4:
        z = LineForm(c[0], 0.5 * (c[1] + c[2]), c[3]);
        break;
      case 6:
      {
        const double t[9] = { c[0], c[3], c[5], c[3], c[1], c[4], c[5], c[4], c[2] };
        z = this->PlaneLines(t);
        break;
      }
      default:
        z = this->PlaneLines(c);
        break;
    }
    return this->Minor ? -z : z;
  }
};

struct ReadFieldWorker
{
  template <class ArrayT>
  void operator()(ArrayT* array, const TupleReader& reader, cv::Mat& values,
    std::atomic<vtkIdType>& firstBad) const
  {
    const auto tuples = vtk::DataArrayTupleRange(array);
    cv::Vec2f* out = values.ptr<cv::Vec2f>(0); // continuous: point i is element i
    const int n = reader.Components;
    SMPFor(static_cast<int>(tuples.size()), [&](int begin, int end) {
      double c[9];
      for (int i = begin; i < end; ++i)
      {
        const auto tuple = tuples[i];
        bool finite = true;
        for (int k = 0; k < n; ++k)
        {
          c[k] = static_cast<double>(tuple[k]);
          finite = finite && std::isfinite(c[k]);
        }
        if (!finite)
        {
          vtkIdType seen = firstBad.load();
          while (i < seen && !firstBad.compare_exchange_weak(seen, i))
          {
          }
          continue;
        }
        out[i] = reader(c);
      }
    });
  }
};

struct ReadScalarsWorker
{
  template <class ArrayT>
  void operator()(ArrayT* array, cv::Mat& values, std::atomic<vtkIdType>& firstBad) const
  {
    const auto scalars = vtk::DataArrayValueRange<1>(array);
    float* out = values.ptr<float>(0);
    SMPFor(static_cast<int>(scalars.size()), [&](int begin, int end) {
      for (int i = begin; i < end; ++i)
      {
        const double v = static_cast<double>(scalars[i]);
        if (!std::isfinite(v))
        {
          vtkIdType seen = firstBad.load();
          while (i < seen && !firstBad.compare_exchange_weak(seen, i))
          {
          }
          continue;
        }
        out[i] = static_cast<float>(v);
      }
    });
  }
};

/** The lines and polylines of curves, each point through toPixels. */
template <class ToPixels>
std::vector<Polyline2f> ReadLines(vtkPolyData* curves, const ToPixels& toPixels)
{
  std::vector<Polyline2f> lines;
  if (!curves || !curves->GetLines())
  {
    return lines;
  }
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  auto cells = vtk::TakeSmartPointer(curves->GetLines()->NewIterator());
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell())
  {
    cells->GetCurrentCell(count, ids);
    Polyline2f line;
    for (vtkIdType i = 0; i < count; ++i)
    {
      double p[3];
      curves->GetPoint(ids[i], p);
      line.push_back(toPixels(p));
    }
    lines.push_back(std::move(line));
  }
  return lines;
}

std::string Name(vtkDataArray* array)
{
  return array->GetName() ? std::string("'") + array->GetName() + "'" : std::string("(unnamed)");
}
}

void RequestWholeInputs(vtkAlgorithm* algorithm, vtkInformationVector** inputVector)
{
  for (int port = 0; port < algorithm->GetNumberOfInputPorts(); ++port)
  {
    for (int i = 0; i < inputVector[port]->GetNumberOfInformationObjects(); ++i)
    {
      vtkInformation* info = inputVector[port]->GetInformationObject(i);
      if (info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
      {
        info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
          info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
      }
    }
  }
}

void PlanarGrid::GetOutputExtent(int extent[6]) const
{
  const int normal = this->Normal;
  for (int k = 0; k < 3; ++k)
  {
    extent[2 * k] = 0;
    extent[2 * k + 1] = 0;
  }
  extent[2 * normal] = extent[2 * normal + 1] = this->InputExtent[2 * normal];
  extent[2 * this->Axes[0] + 1] = this->OutputSize[0] - 1;
  extent[2 * this->Axes[1] + 1] = this->OutputSize[1] - 1;
}

void PlanarGrid::GetOutputOrigin(double origin[3]) const
{
  // The input's first point along the plane axes, through the direction matrix.
  double offset[3] = { 0, 0, 0 };
  for (int k : this->Axes)
  {
    offset[k] = this->InputExtent[2 * k] * this->Spacing[k];
  }
  for (int i = 0; i < 3; ++i)
  {
    origin[i] = this->Origin[i];
    for (int k = 0; k < 3; ++k)
    {
      origin[i] += this->Direction[3 * i + k] * offset[k];
    }
  }
}

void PlanarGrid::GetOutputSpacing(double spacing[3]) const
{
  spacing[this->Normal] = this->Spacing[this->Normal];
  spacing[this->Axes[0]] = this->OutputSpacing[0];
  spacing[this->Axes[1]] = this->OutputSpacing[1];
}

cv::Point2f PlanarGrid::ToPixels(const double world[3]) const
{
  // Index-frame offset from the input's origin: D^T (world - origin).
  double p[2];
  for (int m = 0; m < 2; ++m)
  {
    const int k = this->Axes[m];
    double sum = 0.0;
    for (int i = 0; i < 3; ++i)
    {
      sum += this->Direction[3 * i + k] * (world[i] - this->Origin[i]);
    }
    p[m] = (sum - this->InputExtent[2 * k] * this->Spacing[k]) / this->OutputSpacing[m] + 0.5;
  }
  return cv::Point2f(static_cast<float>(p[0]), static_cast<float>(p[1]));
}

void PlanarGrid::SetUpField(PlanarField& field) const
{
  for (int m = 0; m < 2; ++m)
  {
    field.Scale[m] = (this->InputSize[m] - 1.0) / (this->OutputSize[m] - 1.0);
    field.PixelSize[m] = this->OutputSpacing[m];
  }
}

std::string MakePlanarGrid(const int extent[6], const double origin[3], const double spacing[3],
  const double* direction, double outputScale, PlanarGrid& grid)
{
  int dims[3], axes = 0;
  for (int k = 0; k < 3; ++k)
  {
    dims[k] = extent[2 * k + 1] - extent[2 * k] + 1;
    if (dims[k] <= 0)
    {
      return "the input image is empty";
    }
    grid.InputExtent[2 * k] = extent[2 * k];
    grid.InputExtent[2 * k + 1] = extent[2 * k + 1];
    grid.Origin[k] = origin[k];
    grid.Spacing[k] = spacing[k];
    if (dims[k] > 1 && axes < 2)
    {
      grid.Axes[axes] = k;
    }
    axes += dims[k] > 1 ? 1 : 0;
  }
  std::ostringstream s;
  if (axes == 3)
  {
    s << "the input is a 3D volume of " << dims[0] << " x " << dims[1] << " x " << dims[2]
      << " points; give it one slice (vtkExtractVOI)";
    return s.str();
  }
  if (axes < 2)
  {
    s << "the input image has " << dims[0] << " x " << dims[1] << " x " << dims[2]
      << " points; a planar field needs at least 2 x 2";
    return s.str();
  }
  grid.Normal = 3 - grid.Axes[0] - grid.Axes[1];
  if (direction)
  {
    std::copy(direction, direction + 9, grid.Direction);
  }
  const double sa = spacing[grid.Axes[0]], sb = spacing[grid.Axes[1]];
  if (!(sa > 0.0) || !(sb > 0.0) || !std::isfinite(sa) || !std::isfinite(sb) ||
    !std::isfinite(origin[0] + origin[1] + origin[2]))
  {
    s << "the spacing (" << spacing[0] << ", " << spacing[1] << ", " << spacing[2]
      << ") is not positive along the image's axes, or the origin is not finite";
    return s.str();
  }
  const double pixel = std::min(sa, sb) / outputScale;
  for (int m = 0; m < 2; ++m)
  {
    const int k = grid.Axes[m];
    grid.InputSize[m] = dims[k];
    const double world = (dims[k] - 1) * spacing[k];
    grid.OutputSize[m] = static_cast<int>(std::min(std::lround(world / pixel), 1L << 20)) + 1;
    grid.OutputSize[m] = std::max(grid.OutputSize[m], 2);
    grid.OutputSpacing[m] = world / (grid.OutputSize[m] - 1);
  }
  if (static_cast<double>(grid.OutputSize[0]) * grid.OutputSize[1] > double(1 << 28))
  {
    s << "the output would have " << grid.OutputSize[0] << " x " << grid.OutputSize[1]
      << " pixels (OutputScale " << outputScale << ", spacing " << sa << " x " << sb
      << "); at most 2^28";
    return s.str();
  }
  return std::string();
}

std::string MakePlanarGrid(vtkImageData* image, double outputScale, PlanarGrid& grid)
{
  if (!image)
  {
    return "there is no input image";
  }
  int extent[6];
  image->GetExtent(extent);
  return MakePlanarGrid(extent, image->GetOrigin(), image->GetSpacing(),
    image->GetDirectionMatrix()->GetData(), outputScale, grid);
}

std::string ReadPlanarField(
  vtkDataArray* array, const PlanarGrid& grid, bool minorDirection, PlanarField& field)
{
  const int n = array->GetNumberOfComponents();
  std::ostringstream s;
  if (n != 2 && n != 3 && n != 4 && n != 6 && n != 9)
  {
    s << "the field array " << Name(array) << " has " << n
      << " components; give a vector (2 or 3 components) or a tensor (4, 6 or 9)";
    return s.str();
  }
  const int width = grid.InputSize[0], height = grid.InputSize[1];
  if (array->GetNumberOfTuples() != static_cast<vtkIdType>(width) * height)
  {
    s << "the field array " << Name(array) << " has " << array->GetNumberOfTuples()
      << " tuples for " << width << " x " << height << " points";
    return s.str();
  }
  field.Kind = n <= 3 ? FieldKind::Vector : FieldKind::Line;
  field.Values.create(height, width, CV_32FC2);
  const TupleReader reader{ grid, n, minorDirection };
  std::atomic<vtkIdType> firstBad(array->GetNumberOfTuples());
  ReadFieldWorker worker;
  if (!vtkArrayDispatch::Dispatch::Execute(array, worker, reader, field.Values, firstBad))
  {
    worker(array, reader, field.Values, firstBad);
  }
  if (firstBad.load() < array->GetNumberOfTuples())
  {
    s << "the field array " << Name(array) << " holds NaN or infinite values (first at point "
      << firstBad.load() << ")";
    return s.str();
  }
  double largest = 0.0;
  cv::minMaxLoc(field.Values.reshape(1), nullptr, &largest);
  double smallest = 0.0;
  cv::minMaxLoc(field.Values.reshape(1), &smallest, nullptr);
  // Singular where the magnitude is 1e-4 of the field's largest component.
  field.Threshold = 1e-4 * std::max(largest, -smallest);
  grid.SetUpField(field);
  return std::string();
}

std::string ReadScalars(vtkDataArray* array, int width, int height, cv::Mat& values)
{
  std::ostringstream s;
  if (array->GetNumberOfComponents() != 1)
  {
    s << "the array " << Name(array) << " has " << array->GetNumberOfComponents()
      << " components, not 1";
    return s.str();
  }
  if (array->GetNumberOfTuples() != static_cast<vtkIdType>(width) * height)
  {
    s << "the array " << Name(array) << " has " << array->GetNumberOfTuples() << " values for "
      << width << " x " << height << " points";
    return s.str();
  }
  values.create(height, width, CV_32F);
  std::atomic<vtkIdType> firstBad(array->GetNumberOfTuples());
  ReadScalarsWorker worker;
  if (!vtkArrayDispatch::Dispatch::Execute(array, worker, values, firstBad))
  {
    worker(array, values, firstBad);
  }
  if (firstBad.load() < array->GetNumberOfTuples())
  {
    s << "the array " << Name(array) << " holds NaN or infinite values (first at point "
      << firstBad.load() << ")";
    return s.str();
  }
  return std::string();
}

std::string ReadColours(vtkDataArray* array, int width, int height, cv::Mat& colours)
{
  std::ostringstream s;
  const int n = array->GetNumberOfComponents();
  auto* bytes = vtkUnsignedCharArray::SafeDownCast(array);
  if (!bytes || (n != 3 && n != 4))
  {
    s << "the colour array " << Name(array) << " is " << n << "-component "
      << array->GetDataTypeAsString() << "; it must be unsigned char RGB or RGBA";
    return s.str();
  }
  if (array->GetNumberOfTuples() != static_cast<vtkIdType>(width) * height)
  {
    s << "the colour array " << Name(array) << " has " << array->GetNumberOfTuples()
      << " tuples for " << width << " x " << height << " points";
    return s.str();
  }
  colours.create(height, width, n == 3 ? CV_8UC3 : CV_8UC4);
  std::memcpy(colours.data, bytes->GetPointer(0), static_cast<size_t>(width) * height * n);
  return std::string();
}

std::vector<Polyline2f> ReadCurves(vtkPolyData* curves, const PlanarGrid& grid)
{
  return ReadLines(curves, [&](const double p[3]) { return grid.ToPixels(p); });
}

std::vector<Polyline2f> ReadPixelCurves(vtkPolyData* curves)
{
  return ReadLines(curves, [](const double p[3]) {
    return cv::Point2f(static_cast<float>(p[0]), static_cast<float>(p[1]));
  });
}

std::string CheckSize(vtkImageData* image, int width, int height, const char* what)
{
  PlanarGrid grid;
  const std::string error = MakePlanarGrid(image, 1.0, grid);
  if (!error.empty())
  {
    return std::string(what) + ": " + error;
  }
  if (grid.InputSize[0] != width || grid.InputSize[1] != height)
  {
    std::ostringstream s;
    s << what << " has " << grid.InputSize[0] << " x " << grid.InputSize[1]
      << " points; it must match the " << width << " x " << height << " image";
    return s.str();
  }
  return std::string();
}

std::string ReadPicture(vtkImageData* image, Picture& picture)
{
  std::string error = MakePlanarGrid(image, 1.0, picture.Grid);
  if (!error.empty())
  {
    return "the picture (input 0): " + error;
  }
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars)
  {
    return "the picture (input 0) has no point scalars";
  }
  error =
    ReadColours(scalars, picture.Grid.InputSize[0], picture.Grid.InputSize[1], picture.Colours);
  return error.empty() ? error : "the picture (input 0): " + error;
}

std::string ReadPlane(
  vtkImageData* image, const Picture& picture, const char* what, cv::Mat& values)
{
  const int w = picture.Grid.InputSize[0], h = picture.Grid.InputSize[1];
  std::string error = image ? CheckSize(image, w, h, what) : std::string(what) + " is missing";
  vtkDataArray* scalars = error.empty() ? image->GetPointData()->GetScalars() : nullptr;
  if (error.empty() && !scalars)
  {
    error = std::string(what) + " has no point scalars";
  }
  if (error.empty())
  {
    error = ReadScalars(scalars, w, h, values);
    error = error.empty() ? error : std::string(what) + ": " + error;
  }
  return error;
}

void OnRGB(cv::Mat& colours, const std::function<void(cv::Mat&)>& f)
{
  if (colours.channels() == 3)
  {
    f(colours);
    return;
  }
  cv::Mat rgb(colours.size(), CV_8UC3), alpha(colours.size(), CV_8U);
  cv::Mat parts[] = { rgb, alpha };
  // Channels 0-2 are RGB and 3 alpha on both sides of the split.
  const int pairs[] = { 0, 0, 1, 1, 2, 2, 3, 3 };
  cv::mixChannels(&colours, 1, parts, 2, pairs, 4);
  f(rgb);
  cv::mixChannels(parts, 2, &colours, 1, pairs, 4);
}

void WritePicture(vtkImageData* input, const cv::Mat& colours, vtkImageData* output)
{
  output->CopyStructure(input);
  output->GetPointData()->PassData(input->GetPointData());
  vtkDataArray* old = input->GetPointData()->GetScalars();
  const char* name = old && old->GetName() ? old->GetName() : "Picture";
  output->GetPointData()->SetScalars(ToArray(colours, name));
}

vtkSmartPointer<vtkDataArray> ToArray(const cv::Mat& values, const char* name)
{
  vtkSmartPointer<vtkDataArray> array;
  if (values.depth() == CV_8U)
  {
    array = vtkSmartPointer<vtkUnsignedCharArray>::New();
  }
  else
  {
    CV_Assert(values.depth() == CV_32F);
    array = vtkSmartPointer<vtkFloatArray>::New();
  }
  array->SetName(name);
  array->SetNumberOfComponents(values.channels());
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.rows) * values.cols);
  const cv::Mat dense = values.isContinuous() ? values : values.clone();
  std::memcpy(array->GetVoidPointer(0), dense.data, dense.total() * dense.elemSize());
  return array;
}

} // namespace rap
