#include "vtkRAPFlowerSource.h"

#include "vtkMath.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <initializer_list>
#include <utility>

vtkStandardNewMacro(vtkRAPFlowerSource);

namespace
{
struct Flower
{
  int Petals;
  double Sharpness, Inner, Height, Curl;

  double Petal(double phi) const
  {
    return std::pow(std::abs(std::cos(0.5 * this->Petals * phi)), this->Sharpness);
  }
  void Point(double theta, double phi, double p[3]) const
  {
    const double petal = this->Petal(phi);
    const double radius = (this->Inner + (1.0 - this->Inner) * petal) * std::sin(theta);
    p[0] = radius * std::cos(phi);
    p[1] = radius * std::sin(phi);
    const double s = std::sin(theta);
    p[2] = this->Height * std::cos(theta) + this->Curl * s * s * (petal - 0.5);
  }
  // The point at (theta, phi) with its outward unit normal n and its unit
  // petal direction (along increasing theta), by central differences.
  void Frame(double theta, double phi, double p[3], double n[3], double dTheta[3]) const;
};

void Normalize(double v[3])
{
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (n > 0.0)
  {
    v[0] /= n;
    v[1] /= n;
    v[2] /= n;
  }
}

void Flower::Frame(double theta, double phi, double p[3], double n[3], double dTheta[3]) const
{
  const double h = 1e-5;
  double a[3], b[3], c[3], d[3];
  this->Point(theta, phi, p);
  this->Point(theta + h, phi, a);
  this->Point(theta - h, phi, b);
  this->Point(theta, phi + h, c);
  this->Point(theta, phi - h, d);
  double dPhi[3];
  for (int k = 0; k < 3; ++k)
  {
    dTheta[k] = a[k] - b[k];
    dPhi[k] = c[k] - d[k];
  }
  // d/dtheta x d/dphi points outwards for theta measured from +Z.
  n[0] = dTheta[1] * dPhi[2] - dTheta[2] * dPhi[1];
  n[1] = dTheta[2] * dPhi[0] - dTheta[0] * dPhi[2];
  n[2] = dTheta[0] * dPhi[1] - dTheta[1] * dPhi[0];
  Normalize(n);
  Normalize(dTheta);
}

// The flower's cells (fans at the poles, quads or triangle pairs between) and
// their per-corner RAP coordinates from (i, j) grid indices; j is not
// wrapped, so the last strip ends at t = TilesAround instead of jumping back
// to 0.
struct FlowerCells
{
  int Nt, Np;
  double SStep, TStep;
  vtkNew<vtkCellArray> Polys;
  vtkNew<vtkFloatArray> Corners;

  vtkIdType Ring(int i, int j) const
  {
    return 1 + static_cast<vtkIdType>(i - 1) * this->Np + ((j % this->Np) + this->Np) % this->Np;
  }
  void Add(std::initializer_list<vtkIdType> ids,
    std::initializer_list<std::pair<double, double>> grid)
  {
    this->Polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.begin());
    float c[8] = { 0, 0, 0, 0, 0, 0, 0, 0 };
    int k = 0;
    for (const auto& ij : grid)
    {
      c[2 * k] = static_cast<float>(ij.first * this->SStep);
      c[2 * k + 1] = static_cast<float>(ij.second * this->TStep);
      ++k;
    }
    this->Corners->InsertNextTypedTuple(c);
  }
  void Build(bool triangles)
  {
    const int nt = this->Nt, np = this->Np;
    const vtkIdType numPoints = static_cast<vtkIdType>(nt - 1) * np + 2;
    this->Corners->SetName("RAPCornerCoordinates");
    this->Corners->SetNumberOfComponents(8);
    for (int j = 0; j < np; ++j)
    {
      this->Add({ 0, this->Ring(1, j), this->Ring(1, j + 1) },
        { { 0, j + 0.5 }, { 1, j }, { 1, j + 1 } });
    }
    for (int i = 1; i < nt - 1; ++i)
    {
      for (int j = 0; j < np; ++j)
      {
        // Counter-clockwise seen from outside: down the meridian, then around.
        const vtkIdType q[4] = { this->Ring(i, j), this->Ring(i + 1, j),
          this->Ring(i + 1, j + 1), this->Ring(i, j + 1) };
        if (triangles)
        {
          this->Add({ q[0], q[1], q[2] }, { { i, j }, { i + 1, j }, { i + 1, j + 1 } });
          this->Add({ q[0], q[2], q[3] }, { { i, j }, { i + 1, j + 1 }, { i, j + 1 } });
        }
        else
        {
          this->Add({ q[0], q[1], q[2], q[3] },
            { { i, j }, { i + 1, j }, { i + 1, j + 1 }, { i, j + 1 } });
        }
      }
    }
    for (int j = 0; j < np; ++j)
    {
      this->Add({ numPoints - 1, this->Ring(nt - 1, j + 1), this->Ring(nt - 1, j) },
        { { nt, j + 0.5 }, { nt - 1, j + 1 }, { nt - 1, j } });
    }
  }
};
}

vtkRAPFlowerSource::vtkRAPFlowerSource()
  : NumberOfPetals(8)
  , PetalSharpness(1.0)
  , InnerRadius(0.55)
  , Height(0.4)
  , Curl(0.15)
  , ThetaResolution(64)
  , PhiResolution(128)
  , TilesAlong(16)
  , TilesAround(48)
  , OutputTriangles(false)
{
  this->SetNumberOfInputPorts(0);
}

int vtkRAPFlowerSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  const Flower flower{ this->NumberOfPetals, this->PetalSharpness, this->InnerRadius,
    this->Height, this->Curl };
  const int nt = this->ThetaResolution;
  const int np = this->PhiResolution;
  const vtkIdType numPoints = static_cast<vtkIdType>(nt - 1) * np + 2;

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(numPoints);
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(numPoints);
  vtkNew<vtkFloatArray> petalDirection;
  petalDirection->SetName("PetalDirection");
  petalDirection->SetNumberOfComponents(3);
  petalDirection->SetNumberOfTuples(numPoints);

  // Poles: 0 (top, +Z) and numPoints - 1 (bottom).
  double top[3], bottom[3];
  flower.Point(0.0, 0.0, top);
  flower.Point(vtkMath::Pi(), 0.0, bottom);
  points->SetPoint(0, top);
  points->SetPoint(numPoints - 1, bottom);
  normals->SetTuple3(0, 0, 0, 1);
  normals->SetTuple3(numPoints - 1, 0, 0, -1);
  petalDirection->SetTuple3(0, 1, 0, 0);
  petalDirection->SetTuple3(numPoints - 1, 1, 0, 0);

  for (int i = 1; i < nt; ++i)
  {
    const double theta = vtkMath::Pi() * i / nt;
    for (int j = 0; j < np; ++j)
    {
      const double phi = 2.0 * vtkMath::Pi() * j / np;
      const vtkIdType id = 1 + static_cast<vtkIdType>(i - 1) * np + j;
      double p[3], n[3], dTheta[3];
      flower.Frame(theta, phi, p, n, dTheta);
      points->SetPoint(id, p);
      normals->SetTuple(id, n);
      petalDirection->SetTuple(id, dTheta);
    }
  }

  // Per-corner RAP coordinates from (i, j) grid indices.
  FlowerCells cells{ nt, np, static_cast<double>(this->TilesAlong) / nt,
    static_cast<double>(this->TilesAround) / np };
  cells.Build(this->OutputTriangles);
  vtkCellArray* polys = cells.Polys;
  vtkFloatArray* corners = cells.Corners;

  output->SetPoints(points);
  output->SetPolys(polys);
  output->GetPointData()->SetNormals(normals);
  output->GetPointData()->AddArray(petalDirection);
  output->GetCellData()->AddArray(corners);
  return 1;
}

void vtkRAPFlowerSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfPetals: " << this->NumberOfPetals << "\n";
  os << indent << "PetalSharpness: " << this->PetalSharpness << "\n";
  os << indent << "InnerRadius: " << this->InnerRadius << "\n";
  os << indent << "Height: " << this->Height << "\n";
  os << indent << "Curl: " << this->Curl << "\n";
  os << indent << "ThetaResolution: " << this->ThetaResolution << "\n";
  os << indent << "PhiResolution: " << this->PhiResolution << "\n";
  os << indent << "TilesAlong: " << this->TilesAlong << "\n";
  os << indent << "TilesAround: " << this->TilesAround << "\n";
  os << indent << "OutputTriangles: " << this->OutputTriangles << "\n";
}
