#include "rapTestFields.h"

#include "rapBrickTexture.h"

#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"

#include <cmath>

namespace rap
{
namespace test
{

vtkSmartPointer<vtkImageData> FieldImage(int nx, int ny, double sx, double sy, int components,
  const FieldFunction& f, double ox, double oy)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, ny, 1);
  image->SetSpacing(sx, sy, 1.0);
  image->SetOrigin(ox, oy, 0.0);
  vtkNew<vtkDoubleArray> field;
  field->SetName("Field");
  field->SetNumberOfComponents(components);
  field->SetNumberOfTuples(static_cast<vtkIdType>(nx) * ny);
  std::vector<double> tuple(components);
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      f(ox + i * sx, oy + j * sy, tuple.data());
      field->SetTypedTuple(static_cast<vtkIdType>(j) * nx + i, tuple.data());
    }
  }
  image->GetPointData()->AddArray(field);
  if (components == 3)
  {
    image->GetPointData()->SetVectors(field);
  }
  else if (components == 6 || components == 9)
  {
    image->GetPointData()->SetTensors(field);
  }
  return image;
}

FieldFunction AlongAngle(const std::function<double(double x, double y)>& angle, int components)
{
  return [angle, components](double x, double y, double* t) {
    const double a = angle(x, y), c = std::cos(a), s = std::sin(a);
    switch (components)
    {
      case 2:
        t[0] = c;
        t[1] = s;
        break;
      case 3:
        t[0] = c;
        t[1] = s;
        t[2] = 0.25; // out of the plane: ignored
        break;
      case 4:
        t[0] = c * c;
        t[1] = t[2] = c * s;
        t[3] = s * s;
        break;
      case 6: // xx, yy, zz, xy, yz, xz
        t[0] = c * c;
        t[1] = s * s;
        t[2] = 0.0;
        t[3] = c * s;
        t[4] = t[5] = 0.0;
        break;
      default: // 9, row-major
        for (int k = 0; k < 9; ++k)
        {
          t[k] = 0.0;
        }
        t[0] = c * c;
        t[1] = t[3] = c * s;
        t[4] = s * s;
        break;
    }
  };
}

std::vector<BrickMotion> DecodeBricks(
  const RGBImage& image, double tile, const std::array<Colour, 4>& colours, int minPairs)
{
  const BrickLayout layout(image.Width, image.Height, tile);
  std::vector<BrickMotion> bricks;
  for (int b = 0; b < layout.GetNumberOfBricks(); ++b)
  {
    const cv::Point2d c = layout.Corner(b);
    if (c.x < 0.0 || c.y < 0.0 || c.x + tile > image.Width || c.y + tile > image.Height)
    {
      continue;
    }
    BrickMotion m;
    m.Brick = b;
    m.X = c.x + 0.5 * tile;
    m.Y = c.y + 0.5 * tile;
    m.Decoded = DecodeMotion(image, static_cast<int>(std::ceil(c.x)) + 1,
      static_cast<int>(std::ceil(c.y)) + 1, static_cast<int>(std::ceil(c.x + tile)) - 1,
      static_cast<int>(std::ceil(c.y + tile)) - 1, colours);
    if (m.Decoded.Pairs >= minPairs && m.Decoded.Strength > 0.0)
    {
      bricks.push_back(m);
    }
  }
  return bricks;
}

} // namespace test
} // namespace rap
