// rap::CrestLines and vtkCrestLines: crest lines of analytic shapes (the
// ellipsoid's principal section, an elliptic cylinder, a rounded box, the
// flower), with noise, the feature-edge mode, structural invariants, editing
// with ordinary VTK filters, and bad input.
#include "rapMath.h"
#include "rapCrestLines.h"
#include "rapPolyData.h"
#include "rapPrincipalCurvatures.h"
#include "rapTestMeshes.h"
#include "rapTestMessages.h"
#include "rapTestPolyData.h"
#include "vtkCrestLines.h"
#include "vtkPrincipalCurvatures.h"
#include "vtkRAPFlowerSource.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkGeometryFilter.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkThreshold.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <set>
#include <string>

using namespace rap;
using namespace rap::test;

namespace
{
constexpr double kPi = rap::Pi;

struct Crests
{
  SurfaceMesh Mesh;
  PrincipalCurvatures Curvatures;
  CrestLines Lines;
};

void Extract(const MeshData& data, Crests& out, int smoothing, CrestLines::Options options = {})
{
  out.Mesh = data.Build();
  out.Curvatures.SetSmoothingIterations(smoothing);
  out.Curvatures.Compute(out.Mesh);
  out.Lines.Extract(out.Mesh, &out.Curvatures.Field(), options);
}

double TotalLength(const CrestLines& lines, CrestLines::LineType type)
{
  double length = 0.0;
  for (const CrestLines::Line& line : lines.Lines())
  {
    length += line.Type == type ? line.Length : 0.0;
  }
  return length;
}

// Largest distance(p) over the points of the lines of the given type.
double Farthest(const CrestLines& lines, CrestLines::LineType type,
  const std::function<double(const Vec3&)>& distance)
{
  double farthest = 0.0;
  for (const CrestLines::Line& line : lines.Lines())
  {
    if (line.Type == type)
    {
      for (int id : line.PointIds)
      {
        farthest = std::max(farthest, distance(lines.Points()[id]));
      }
    }
  }
  return farthest;
}

// Ramanujan's perimeter of an ellipse (error far below 1e-4 here).
double EllipsePerimeter(double a, double b)
{
  return kPi * (3.0 * (a + b) - std::sqrt((3.0 * a + b) * (a + 3.0 * b)));
}

// The mesh edge (or vertex) of a location, as a set of vertex ids.
std::set<int> Corners(const CrestLines::Location& where)
{
  return { where.A, where.B };
}

struct FilterRun
{
  vtkSmartPointer<vtkPolyData> Output;
  std::string Errors;
  std::string Warnings;
};

FilterRun RunCrestLines(vtkPolyData* input, const std::function<void(vtkCrestLines*)>& setup = {})
{
  vtkNew<vtkCrestLines> filter;
  MessageLog log(filter);
  filter->SetInputData(input);
  if (setup)
  {
    setup(filter);
  }
  filter->Update();
  return { filter->GetOutput(), log.Errors, log.Warnings };
}

vtkSmartPointer<vtkPolyData> Flower()
{
  vtkNew<vtkRAPFlowerSource> flower;
  flower->Update();
  return flower->GetOutput();
}

// The default flower as a mesh, and its principal curvatures (no smoothing).
struct FlowerCurvatures
{
  PolyDataMesh Converted;
  PrincipalCurvatures Curvatures;
};

void ComputeFlowerCurvatures(FlowerCurvatures& out)
{
  std::string error;
  ASSERT_TRUE(out.Converted.Build(Flower(), error)) << error;
  out.Curvatures.Compute(out.Converted.Mesh);
}
}

TEST(CrestLines, EllipsoidRidgeIsItsShortestAxisSection)
{
  // Semi-axes a > b > c: k_max is largest across the section z = 0 and has a
  // maximum there along its own direction, so that section is the one ridge
  // (the other principal sections are extrema of the wrong kind). A convex
  // surface has no valleys.
  const double a = 1.6, b = 1.2, c = 0.8;
  Crests crests;
  Extract(Ellipsoid(4, a, b, c), crests, 5);
  const CrestLines& lines = crests.Lines;
  ASSERT_FALSE(lines.Lines().empty());
  EXPECT_EQ(TotalLength(lines, CrestLines::Valley), 0.0);
  EXPECT_LT(Farthest(lines, CrestLines::Ridge, [](const Vec3& p) { return std::abs(p.z()); }),
    0.01);
  // One closed loop around the whole section.
  const CrestLines::Line& longest = lines.Lines()[0];
  EXPECT_TRUE(longest.Closed);
  EXPECT_NEAR(longest.Length, EllipsePerimeter(a, b), 0.01 * EllipsePerimeter(a, b));
  EXPECT_NEAR(TotalLength(lines, CrestLines::Ridge), EllipsePerimeter(a, b),
    0.02 * EllipsePerimeter(a, b));
  // Strength is the integral of k_max: between the extremes of a / c^2 and b / c^2.
  EXPECT_GT(longest.Strength, longest.Length * b / (c * c));
  EXPECT_LT(longest.Strength, longest.Length * a / (c * c));
}

TEST(CrestLines, ReversedOrientationSwapsRidgesAndValleys)
{
  MeshData data = Ellipsoid(4, 1.6, 1.2, 0.8);
  Crests outward, inward;
  Extract(data, outward, 5);
  FlipOrientation(data);
  Extract(data, inward, 5);
  EXPECT_EQ(TotalLength(inward.Lines, CrestLines::Ridge), 0.0);
  // The same lines up to round-off (flipped triangles give other face frames).
  EXPECT_NEAR(TotalLength(inward.Lines, CrestLines::Valley),
    TotalLength(outward.Lines, CrestLines::Ridge), 1e-4);
  EXPECT_LT(Farthest(inward.Lines, CrestLines::Valley, [](const Vec3& p) { return std::abs(p.z()); }),
    0.01);
}

TEST(CrestLines, NoisyEllipsoidKeepsItsRidge)
{
  // Vertex noise of 3 % of the edge length wrecks third derivatives; with
  // smoothing the main ridge survives as one long line near the section.
  const double a = 1.6, b = 1.2, c = 0.8;
  MeshData data = Ellipsoid(4, a, b, c);
  AddNoise(data, 0.03 * data.Build().MeanEdgeLength(), 11);
  Crests crests;
  CrestLines::Options options;
  options.MinimumStrength = 1.0;
  Extract(data, crests, 10, options);
  const CrestLines& lines = crests.Lines;
  ASSERT_FALSE(lines.Lines().empty());
  EXPECT_GT(lines.Lines()[0].Length, 0.9 * EllipsePerimeter(a, b));
  EXPECT_LT(Farthest(lines, CrestLines::Ridge, [](const Vec3& p) { return std::abs(p.z()); }),
    0.05);
}

TEST(CrestLines, EllipticCylinderRidgesRunAlongTheMajorAxisEnds)
{
  // An open mesh: k_max (the ellipse's curvature) peaks at (+-a, 0).
  const double a = 1.5, b = 0.75;
  Crests crests;
  Extract(EllipticCylinder(128, 12, a, b, 2.0), crests, 0);
  const CrestLines& lines = crests.Lines;
  ASSERT_EQ(lines.Lines().size(), 2u);
  for (const CrestLines::Line& line : lines.Lines())
  {
    EXPECT_EQ(line.Type, CrestLines::Ridge);
    EXPECT_NEAR(line.Length, 2.0, 1e-9);
    EXPECT_NEAR(line.Strength, 2.0 * a / (b * b), 0.02 * 2.0 * a / (b * b));
    for (int id : line.PointIds)
    {
      const Vec3& p = lines.Points()[id];
      EXPECT_NEAR(std::abs(p.x()), a, 1e-9);
      EXPECT_NEAR(p.y(), 0.0, 1e-9);
    }
  }
}

TEST(CrestLines, ConstantAndFlatCurvatureHaveNoCrest)
{
  // A sphere is umbilic and a cylinder's curvature does not vary: their
  // derivatives are round-off, which counts as zero, so no crest. A plane
  // and a disk are flat: no regular vertex. All give empty output.
  for (const MeshData& data :
    { Icosphere(3), Cylinder(32, 8), PlaneGrid(8), Disk(6) })
  {
    Crests crests;
    CrestLines::Options options;
    options.FeatureEdges = true;
    options.FeatureAngle = 60.0;
    Extract(data, crests, 0, options);
    EXPECT_TRUE(crests.Lines.Lines().empty()) << crests.Lines.Lines().size() << " lines";
    EXPECT_TRUE(crests.Lines.Points().empty());
  }
}

namespace
{
// Distance of p from the diagonal planes |x| = |y| (measured in |x| - |y|).
double OffDiagonal(const Vec3& p)
{
  return std::abs(std::abs(p.x()) - std::abs(p.y()));
}

// Length of the ridges whose middle lies on the rounded edge of the
// quadrant (sx, sy), within |z| < height.
double RidgeAlongCorner(const CrestLines& lines, double sx, double sy, double height)
{
  double along = 0.0;
  for (const CrestLines::Line& line : lines.Lines())
  {
    const Vec3& p = lines.Points()[line.PointIds[line.PointIds.size() / 2]];
    if (line.Type == CrestLines::Ridge && p.x() * sx > 0.0 && p.y() * sy > 0.0 &&
      std::abs(p.z()) < height && OffDiagonal(p) < 0.05)
    {
      along += line.Length;
    }
  }
  return along;
}
}

TEST(CrestLines, RoundedBoxRidgesAndSharpFeatureEdges)
{
  // Vertical edges rounded (superellipse sections, curvature largest on the
  // diagonal planes |x| = |y|), cap edges sharp.
  const int n = 16;
  Crests crests;
  Extract(RoundedBox(n, 6.0), crests, 0);
  const CrestLines& lines = crests.Lines;
  const double edge = crests.Mesh.MeanEdgeLength();
  // Every ridge point is on a rounded edge or at a (sharp) cap edge.
  EXPECT_LT(Farthest(lines, CrestLines::Ridge,
              [&](const Vec3& p) { return std::min(OffDiagonal(p), 1.0 - std::abs(p.z())); }),
    0.04);
  EXPECT_EQ(TotalLength(lines, CrestLines::Valley), 0.0);
  // Each of the four rounded edges carries a ridge along most of its height.
  for (int corner = 0; corner < 4; ++corner)
  {
    EXPECT_GT(RidgeAlongCorner(lines, corner % 2 ? 1.0 : -1.0, corner / 2 ? 1.0 : -1.0, 1.0),
      2.0 - 4.0 * edge)
      << "corner " << corner;
  }

  // Feature-edge mode: exactly the eight sharp cap edges, two closed loops
  // on the caps' boundaries, nothing on the rounded walls.
  CrestLines features;
  CrestLines::Options options;
  options.Ridges = options.Valleys = false;
  options.FeatureEdges = true;
  features.Extract(crests.Mesh, nullptr, options);
  ASSERT_EQ(features.Lines().size(), 2u);
  for (const CrestLines::Line& line : features.Lines())
  {
    EXPECT_EQ(line.Type, CrestLines::FeatureEdge);
    EXPECT_TRUE(line.Closed);
    EXPECT_EQ(static_cast<int>(line.PointIds.size()), 4 * n + 1);
    for (int id : line.PointIds)
    {
      const Vec3& p = features.Points()[id];
      EXPECT_EQ(std::abs(p.z()), 1.0);
      // On the superellipse |x|^6 + |y|^6 = 1: the caps' rim.
      EXPECT_NEAR(std::pow(std::abs(p.x()), 6.0) + std::pow(std::abs(p.y()), 6.0), 1.0, 1e-9);
    }
  }

  // Both together: the creases are feature edges, and no crest crosses an
  // edge that touches them (the cap-edge ridge loops are gone).
  CrestLines both;
  options.Ridges = true;
  both.Extract(crests.Mesh, &crests.Curvatures.Field(), options);
  EXPECT_EQ(TotalLength(both, CrestLines::FeatureEdge), TotalLength(features, CrestLines::FeatureEdge));
  EXPECT_GT(TotalLength(both, CrestLines::Ridge), 4.0 * (2.0 - 4.0 * edge));
  EXPECT_LT(TotalLength(both, CrestLines::Ridge), TotalLength(lines, CrestLines::Ridge) - 10.0);
  for (const CrestLines::Line& line : both.Lines())
  {
    for (int id : line.PointIds)
    {
      if (line.Type == CrestLines::Ridge)
      {
        EXPECT_GT(1.0 - std::abs(both.Points()[id].z()), 0.5 * edge);
      }
    }
  }
}

TEST(CrestLines, CubeFeatureEdgesAreItsTwelveEdges)
{
  // Lines break where three feature edges meet: 12 lines of length 2.
  Crests crests;
  CrestLines::Options options;
  options.Ridges = options.Valleys = false;
  options.FeatureEdges = true;
  Extract(Cube(6), crests, 0, options);
  const CrestLines& lines = crests.Lines;
  ASSERT_EQ(lines.Lines().size(), 12u);
  for (const CrestLines::Line& line : lines.Lines())
  {
    EXPECT_NEAR(line.Length, 2.0, 1e-12);
    EXPECT_FALSE(line.Closed);
    // Dihedral 90 degrees along length 2, over the mean edge length.
    EXPECT_NEAR(line.Strength, 0.5 * kPi * 2.0 / crests.Mesh.MeanEdgeLength(), 1e-9);
    for (int id : line.PointIds)
    {
      const Vec3& p = lines.Points()[id];
      const int onFaces = (std::abs(p.x()) == 1.0) + (std::abs(p.y()) == 1.0) + (std::abs(p.z()) == 1.0);
      EXPECT_GE(onFaces, 2);
    }
  }
  EXPECT_EQ(lines.Points().size(), 8u + 12u * 5u);
}

TEST(CrestLines, NoisyRoundedBoxKeepsItsLines)
{
  // Noise of 3 % of the edge length. The feature angle sits between the
  // rounded edges' turn per mesh edge (under 20 degrees) and the sharp 90.
  const int n = 16;
  CrestLines::Options options;
  options.FeatureEdges = true;
  options.FeatureAngle = 40.0;
  options.MinimumStrength = 1.0;
  Crests clean, noisy;
  MeshData data = RoundedBox(n, 6.0);
  Extract(data, clean, 2, options);
  AddNoise(data, 0.03 * 2.0 / n, 5);
  Extract(data, noisy, 2, options);
  const CrestLines& lines = noisy.Lines;
  // The sharp edges as feature edges, the rounded ones as ridges.
  EXPECT_NEAR(TotalLength(lines, CrestLines::FeatureEdge),
    TotalLength(clean.Lines, CrestLines::FeatureEdge),
    0.05 * TotalLength(clean.Lines, CrestLines::FeatureEdge));
  EXPECT_LT(Farthest(lines, CrestLines::FeatureEdge,
              [](const Vec3& p) { return 1.0 - std::abs(p.z()); }),
    0.05);
  // Ridges on the diagonals, except where they meet the caps' creases.
  EXPECT_LT(Farthest(lines, CrestLines::Ridge,
              [](const Vec3& p) { return std::abs(p.z()) > 0.75 ? 0.0 : OffDiagonal(p); }),
    0.05);
  for (int corner = 0; corner < 4; ++corner)
  {
    EXPECT_GT(RidgeAlongCorner(lines, corner % 2 ? 1.0 : -1.0, corner / 2 ? 1.0 : -1.0, 0.75),
      0.6)
      << "corner " << corner;
  }
  EXPECT_EQ(TotalLength(lines, CrestLines::Valley), 0.0);
}

TEST(CrestLines, PointsLieOnMeshEdgesAndSegmentsInTriangles)
{
  FlowerCurvatures flower;
  ASSERT_NO_FATAL_FAILURE(ComputeFlowerCurvatures(flower));
  CrestLines::Options options;
  options.FeatureEdges = true;
  options.FeatureAngle = 30.0;
  CrestLines lines;
  lines.Extract(flower.Converted.Mesh, &flower.Curvatures.Field(), options);
  const SurfaceMesh& mesh = flower.Converted.Mesh;
  ASSERT_GT(lines.Lines().size(), 8u);
  for (size_t i = 0; i < lines.Points().size(); ++i)
  {
    const CrestLines::Location& where = lines.Locations()[i];
    ASSERT_TRUE(where.A == where.B || mesh.FindHalfEdge(where.A, where.B) >= 0 ||
      mesh.FindHalfEdge(where.B, where.A) >= 0);
    const Vec3 p = (1.0 - where.Weight) * mesh.Point(where.A) + where.Weight * mesh.Point(where.B);
    ASSERT_LT((p - lines.Points()[i]).norm(), 1e-12);
    ASSERT_NEAR(lines.Tangents()[i].norm(), 1.0, 1e-12);
  }
  double previous = std::numeric_limits<double>::infinity();
  for (const CrestLines::Line& line : lines.Lines())
  {
    // Sorted by strength, lengths add up, closed lines end where they start.
    EXPECT_LE(line.Strength, previous);
    previous = line.Strength;
    EXPECT_EQ(line.Closed, line.PointIds.front() == line.PointIds.back());
    double length = 0.0;
    for (size_t k = 1; k < line.PointIds.size(); ++k)
    {
      const int p = line.PointIds[k - 1], q = line.PointIds[k];
      length += (lines.Points()[q] - lines.Points()[p]).norm();
      // Consecutive points share a triangle: their edges (or vertices) have
      // all their corners in one face.
      std::set<int> corners = Corners(lines.Locations()[p]);
      for (int v : Corners(lines.Locations()[q]))
      {
        corners.insert(v);
      }
      if (line.Type == CrestLines::FeatureEdge)
      {
        ASSERT_EQ(corners.size(), 2u);
        continue;
      }
      bool inFace = false;
      for (int f = 0; f < mesh.NumberOfFaces() && !inFace; ++f)
      {
        const Triangle& t = mesh.Face(f);
        inFace = std::all_of(corners.begin(), corners.end(),
          [&](int v) { return v == t[0] || v == t[1] || v == t[2]; });
      }
      ASSERT_TRUE(inFace) << "segment " << k << " of a line of type " << line.Type;
    }
    EXPECT_NEAR(length, line.Length, 1e-9);
  }
}

TEST(CrestLines, FlowerPetalsAreRidgesAndGapsAreValleys)
{
  // vtkRAPFlowerSource puts its petal tips at azimuths k pi / 4 and creased
  // gaps at pi / 8 + k pi / 4. The eight strongest ridges each reach out to
  // a different petal tip; the eight strongest valleys run along the gaps.
  FlowerCurvatures flower;
  ASSERT_NO_FATAL_FAILURE(ComputeFlowerCurvatures(flower));
  CrestLines lines;
  CrestLines::Options options;
  options.MinimumStrength = 1.0;
  lines.Extract(flower.Converted.Mesh, &flower.Curvatures.Field(), options);
  auto sector = [](const Vec3& p, double offset, double& deviation) {
    const double q = (std::atan2(p.y(), p.x()) - offset) / (kPi / 4.0);
    deviation = std::abs(q - std::round(q)) * 45.0;
    return (static_cast<int>(std::lround(q)) % 8 + 8) % 8;
  };
  std::set<int> petals, gaps;
  for (const CrestLines::Line& line : lines.Lines())
  {
    if (line.Type == CrestLines::Ridge && petals.size() < 8)
    {
      const Vec3* tip = &lines.Points()[line.PointIds[0]];
      for (int id : line.PointIds)
      {
        const Vec3& p = lines.Points()[id];
        tip = std::hypot(p.x(), p.y()) > std::hypot(tip->x(), tip->y()) ? &p : tip;
      }
      double deviation;
      petals.insert(sector(*tip, 0.0, deviation));
      EXPECT_LT(deviation, 2.0);
      EXPECT_GT(std::hypot(tip->x(), tip->y()), 0.95);
    }
    else if (line.Type == CrestLines::Valley && gaps.size() < 8)
    {
      int gap = -1;
      for (int id : line.PointIds)
      {
        const Vec3& p = lines.Points()[id];
        double deviation;
        if (std::hypot(p.x(), p.y()) > 0.1)
        {
          gap = sector(p, kPi / 8.0, deviation);
          EXPECT_LT(deviation, 3.0); // the mesh has a column every 2.8 degrees
        }
      }
      gaps.insert(gap);
      EXPECT_GT(line.Length, 0.8);
    }
  }
  EXPECT_EQ(petals.size(), 8u);
  EXPECT_EQ(gaps.size(), 8u);
}

TEST(CrestLines, ThresholdsDropWeakAndShortLines)
{
  FlowerCurvatures flower;
  ASSERT_NO_FATAL_FAILURE(ComputeFlowerCurvatures(flower));
  const SurfaceMesh& mesh = flower.Converted.Mesh;
  const PrincipalCurvatures& curvatures = flower.Curvatures;
  CrestLines all, strong, longOnes;
  CrestLines::Options options;
  all.Extract(mesh, &curvatures.Field(), options);
  options.MinimumStrength = 10.0;
  strong.Extract(mesh, &curvatures.Field(), options);
  options.MinimumStrength = 0.0;
  options.MinimumLength = 1.0;
  longOnes.Extract(mesh, &curvatures.Field(), options);
  size_t strongCount = 0, longCount = 0;
  for (const CrestLines::Line& line : all.Lines())
  {
    strongCount += line.Strength >= 10.0 ? 1 : 0;
    longCount += line.Length >= 1.0 ? 1 : 0;
  }
  EXPECT_EQ(strong.Lines().size(), strongCount);
  EXPECT_EQ(longOnes.Lines().size(), longCount);
  EXPECT_LT(strongCount, all.Lines().size());
  EXPECT_LT(longCount, all.Lines().size());
  for (const CrestLines::Line& line : strong.Lines())
  {
    EXPECT_GE(line.Strength, 10.0);
  }
  options.Ridges = false;
  CrestLines valleys;
  valleys.Extract(mesh, &curvatures.Field(), options);
  for (const CrestLines::Line& line : valleys.Lines())
  {
    EXPECT_EQ(line.Type, CrestLines::Valley);
  }
  EXPECT_FALSE(valleys.Lines().empty());
}

TEST(vtkCrestLines, OutputArraysAndReuseOfCurvatureArrays)
{
  vtkSmartPointer<vtkPolyData> flower = Flower();
  vtkNew<vtkCrestLines> direct;
  direct->SetInputData(flower);
  direct->Update();
  EXPECT_TRUE(direct->GetComputedCurvatures());
  vtkPolyData* out = direct->GetOutput();
  ASSERT_GT(out->GetNumberOfLines(), 8);
  EXPECT_EQ(out->GetNumberOfPolys() + out->GetNumberOfVerts() + out->GetNumberOfStrips(), 0);
  vtkCellData* cd = out->GetCellData();
  for (const char* name : { "CrestType", "CrestStrength", "CrestLength", "CurveId" })
  {
    ASSERT_NE(cd->GetArray(name), nullptr) << name;
    EXPECT_EQ(cd->GetArray(name)->GetNumberOfTuples(), out->GetNumberOfLines());
  }
  EXPECT_NE(vtkIntArray::SafeDownCast(cd->GetArray("CrestType")), nullptr);
  for (const char* name : { "CrestTangent", "SurfaceEdge", "SurfaceEdgeWeight" })
  {
    ASSERT_NE(out->GetPointData()->GetArray(name), nullptr) << name;
  }
  vtkDataArray* ids = cd->GetArray("CurveId");
  vtkDataArray* strength = cd->GetArray("CrestStrength");
  for (vtkIdType c = 0; c < out->GetNumberOfLines(); ++c)
  {
    EXPECT_EQ(ids->GetTuple1(c), c);
    EXPECT_GE(strength->GetTuple1(c), direct->GetMinimumStrength());
  }

  // With vtkPrincipalCurvatures upstream (same smoothing) its arrays are
  // used, and the lines are the same.
  vtkNew<vtkPrincipalCurvatures> curvatures;
  curvatures->SetInputData(flower);
  curvatures->SetSmoothingIterations(direct->GetSmoothingIterations());
  vtkNew<vtkCrestLines> reuse;
  reuse->SetInputConnection(curvatures->GetOutputPort());
  reuse->Update();
  EXPECT_FALSE(reuse->GetComputedCurvatures());
  ASSERT_EQ(reuse->GetOutput()->GetNumberOfLines(), out->GetNumberOfLines());
  auto sameLines = [&]() {
    ASSERT_EQ(reuse->GetOutput()->GetNumberOfPoints(), out->GetNumberOfPoints());
    for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
    {
      double a[3], b[3];
      out->GetPoint(p, a);
      reuse->GetOutput()->GetPoint(p, b);
      ASSERT_LT(std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]), 1e-12);
    }
  };
  sameLines();

  // Renamed arrays are found through SetInputArrayToProcess, and renamed
  // outputs are written.
  curvatures->SetMaxDerivativeArrayName("EMax");
  reuse->SetInputArrayToProcess(4, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "EMax");
  reuse->SetTypeArrayName("Kind");
  reuse->Update();
  EXPECT_FALSE(reuse->GetComputedCurvatures());
  EXPECT_NE(reuse->GetOutput()->GetCellData()->GetArray("Kind"), nullptr);
  // ... and give exactly the same lines.
  sameLines();

  // A curvature array of another shape than the contract's is an error
  // naming the stage, the array and its input index, with an empty output.
  curvatures->Update();
  vtkNew<vtkPolyData> misshapen;
  misshapen->ShallowCopy(curvatures->GetOutput());
  vtkNew<vtkDoubleArray> two;
  two->SetName("EMax");
  two->SetNumberOfComponents(2);
  two->SetNumberOfTuples(misshapen->GetNumberOfPoints());
  two->Fill(0.0);
  misshapen->GetPointData()->AddArray(two);
  vtkNew<vtkCrestLines> bad;
  MessageLog log(bad);
  bad->SetInputData(misshapen);
  bad->SetInputArrayToProcess(4, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "EMax");
  bad->Update();
  EXPECT_TRUE(log.HasError("vtkCrestLines: point array 'EMax' has 2 components; expected 1 "
                           "(input array 4, MaxCurvatureDerivative)"))
    << log.Errors;
  EXPECT_EQ(bad->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(vtkCrestLines, EditingWithThresholdAndAppend)
{
  vtkNew<vtkRAPFlowerSource> flower;
  vtkNew<vtkCrestLines> crests;
  crests->SetInputConnection(flower->GetOutputPort());
  crests->Update();
  vtkPolyData* all = crests->GetOutput();
  const vtkIdType total = all->GetNumberOfLines();
  vtkDataArray* types = all->GetCellData()->GetArray("CrestType");
  vtkIdType ridges = 0;
  for (vtkIdType c = 0; c < total; ++c)
  {
    ridges += types->GetTuple1(c) == vtkCrestLines::RIDGE ? 1 : 0;
  }
  ASSERT_GT(ridges, 0);
  ASSERT_LT(ridges, total);

  // Remove curve 0 (the strongest) by id.
  vtkNew<vtkThreshold> byId;
  byId->SetInputConnection(crests->GetOutputPort());
  byId->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "CurveId");
  byId->SetLowerThreshold(0);
  byId->SetUpperThreshold(0);
  byId->SetThresholdFunction(vtkThreshold::THRESHOLD_BETWEEN);
  byId->InvertOn();
  // Keep ridges only.
  vtkNew<vtkThreshold> byType;
  byType->SetInputConnection(byId->GetOutputPort());
  byType->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "CrestType");
  byType->SetLowerThreshold(vtkCrestLines::RIDGE);
  byType->SetUpperThreshold(vtkCrestLines::RIDGE);
  byType->SetThresholdFunction(vtkThreshold::THRESHOLD_BETWEEN);
  vtkNew<vtkGeometryFilter> back;
  back->SetInputConnection(byType->GetOutputPort());
  back->Update();
  vtkPolyData* edited = back->GetOutput();
  EXPECT_EQ(edited->GetNumberOfLines(), ridges - 1);
  vtkDataArray* editedIds = edited->GetCellData()->GetArray("CurveId");
  ASSERT_NE(editedIds, nullptr);
  for (vtkIdType c = 0; c < edited->GetNumberOfLines(); ++c)
  {
    EXPECT_NE(editedIds->GetTuple1(c), 0.0);
    EXPECT_EQ(edited->GetCellData()->GetArray("CrestType")->GetTuple1(c), vtkCrestLines::RIDGE);
  }

  // Add the user's own polyline, with the same cell arrays so that append keeps them.
  vtkNew<vtkPolyData> user;
  vtkNew<vtkPoints> points;
  for (int k = 0; k <= 10; ++k)
  {
    points->InsertNextPoint(0.9 * std::cos(0.1 * k), 0.9 * std::sin(0.1 * k), 0.0);
  }
  vtkNew<vtkCellArray> line;
  line->InsertNextCell(11);
  for (int k = 0; k <= 10; ++k)
  {
    line->InsertCellPoint(k);
  }
  user->SetPoints(points);
  user->SetLines(line);
  const std::pair<const char*, double> values[] = { { "CrestType", vtkCrestLines::USER_CURVE },
    { "CrestStrength", 0.0 }, { "CrestLength", 0.9 }, { "CurveId", 1000.0 } };
  for (const auto& [name, value] : values)
  {
    vtkSmartPointer<vtkDataArray> array;
    array.TakeReference(edited->GetCellData()->GetArray(name)->NewInstance());
    array->SetName(name);
    array->InsertNextTuple1(value);
    user->GetCellData()->AddArray(array);
  }
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(edited);
  append->AddInputData(user);
  append->Update();
  vtkPolyData* combined = append->GetOutput();
  EXPECT_EQ(combined->GetNumberOfLines(), ridges);
  vtkDataArray* combinedTypes = combined->GetCellData()->GetArray("CrestType");
  ASSERT_NE(combinedTypes, nullptr);
  EXPECT_EQ(combinedTypes->GetTuple1(combined->GetNumberOfLines() - 1), vtkCrestLines::USER_CURVE);
}

TEST(vtkCrestLines, FeatureEdgeMode)
{
  vtkSmartPointer<vtkPolyData> box = ToPolyData(RoundedBox(16, 6.0));
  const FilterRun run = RunCrestLines(box, [](vtkCrestLines* f) { f->SetModeToFeatureEdges(); });
  EXPECT_TRUE(run.Errors.empty()) << run.Errors;
  ASSERT_EQ(run.Output->GetNumberOfLines(), 2);
  vtkDataArray* types = run.Output->GetCellData()->GetArray("CrestType");
  EXPECT_EQ(types->GetTuple1(0), vtkCrestLines::FEATURE_EDGE);
  EXPECT_EQ(types->GetTuple1(1), vtkCrestLines::FEATURE_EDGE);
  // Feature points are surface vertices: both edge ids equal, weight 0.
  vtkDataArray* edges = run.Output->GetPointData()->GetArray("SurfaceEdge");
  for (vtkIdType p = 0; p < run.Output->GetNumberOfPoints(); ++p)
  {
    EXPECT_EQ(edges->GetComponent(p, 0), edges->GetComponent(p, 1));
    double x[3], y[3];
    run.Output->GetPoint(p, x);
    box->GetPoint(static_cast<vtkIdType>(edges->GetComponent(p, 0)), y);
    EXPECT_EQ(x[2], y[2]);
  }
}

namespace
{
// The length of a vtkCrestLines output's ridge segments that run along
// each rounded edge of RoundedBox (on the quadrant's diagonal, |z| < 0.75),
// and of all its other segments.
struct BoxRidges
{
  double Corner[4] = { 0.0, 0.0, 0.0, 0.0 };
  double Elsewhere = 0.0;
  vtkIdType Lines = 0;
};

BoxRidges MeasureBoxRidges(vtkPolyData* out)
{
  BoxRidges ridges;
  ridges.Lines = out->GetNumberOfLines();
  vtkDataArray* types = out->GetCellData()->GetArray("CrestType");
  vtkNew<vtkIdList> ids;
  for (vtkIdType l = 0; l < ridges.Lines; ++l)
  {
    out->GetCellPoints(l, ids);
    for (vtkIdType i = 1; i < ids->GetNumberOfIds(); ++i)
    {
      const Vec3 a(out->GetPoint(ids->GetId(i - 1))), b(out->GetPoint(ids->GetId(i)));
      const Vec3 p = 0.5 * (a + b);
      const int corner = (p.x() > 0.0 ? 1 : 0) + (p.y() > 0.0 ? 2 : 0);
      if (types->GetTuple1(l) == vtkCrestLines::RIDGE && std::abs(p.z()) < 0.75 &&
        OffDiagonal(p) < 0.1)
      {
        ridges.Corner[corner] += (b - a).norm();
      }
      else
      {
        ridges.Elsewhere += (b - a).norm();
      }
    }
  }
  return ridges;
}
}

TEST(vtkCrestLines, ScaleFindsTheCrestsOfTheFormUnderScanTexture)
{
  // The rounded box with vertex noise of 0.3 of its edge length: a scan's
  // texture. At the mesh's own scale its crest lines follow the texture, in
  // pieces; at the scale of the form (Scale: a quarter of the box) the four
  // rounded edges are whole ridges again (1.5 long each where |z| < 0.75, as
  // on the clean box), and the lines lie on the input's own edges.
  MeshData data = RoundedBox(24, 6.0);
  const double h = data.Build().MeanEdgeLength();
  AddNoise(data, 0.3 * h, 7);
  vtkSmartPointer<vtkPolyData> surface = ToPolyData(data);
  const FilterRun fine = RunCrestLines(surface);
  vtkNew<vtkCrestLines> filter;
  filter->SetInputData(surface);
  filter->SetScale(0.5);
  filter->Update();
  vtkPolyData* out = filter->GetOutput();
  EXPECT_TRUE(filter->GetSmoothed());
  const BoxRidges textured = MeasureBoxRidges(fine.Output), formed = MeasureBoxRidges(out);
  for (int corner = 0; corner < 4; ++corner)
  {
    std::printf("corner %d: ridges %.3f at the mesh's scale, %.3f at the form's\n", corner,
      textured.Corner[corner], formed.Corner[corner]);
  }
  std::printf("mean edge %.4f; elsewhere %.3f in %lld lines, then %.3f in %lld\n", h,
    textured.Elsewhere, static_cast<long long>(textured.Lines), formed.Elsewhere,
    static_cast<long long>(formed.Lines));
  double weakest = 1.5;
  for (int corner = 0; corner < 4; ++corner)
  {
    EXPECT_GT(formed.Corner[corner], 0.9 * 1.5) << "corner " << corner;
    weakest = std::min(weakest, textured.Corner[corner]);
  }
  EXPECT_LT(weakest, 0.5 * 1.5) << "the texture should break a rounded edge's ridge";
  EXPECT_LT(2 * formed.Lines, textured.Lines);

  // Every point is where its edge location says on the input (not on the
  // smoothed copy), the tangents are unit and the lengths are the input's.
  vtkDataArray* edges = out->GetPointData()->GetArray("SurfaceEdge");
  vtkDataArray* weights = out->GetPointData()->GetArray("SurfaceEdgeWeight");
  vtkDataArray* tangents = out->GetPointData()->GetArray("CrestTangent");
  for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
  {
    const double w = weights->GetTuple1(p);
    const Vec3 at =
      (1.0 - w) * Vec3(surface->GetPoint(static_cast<vtkIdType>(edges->GetComponent(p, 0)))) +
      w * Vec3(surface->GetPoint(static_cast<vtkIdType>(edges->GetComponent(p, 1))));
    EXPECT_LT((at - Vec3(out->GetPoint(p))).norm(), 1e-12);
    EXPECT_NEAR(Vec3(tangents->GetTuple3(p)).norm(), 1.0, 1e-9);
  }
  vtkDataArray* lengths = out->GetCellData()->GetArray("CrestLength");
  vtkNew<vtkIdList> ids;
  for (vtkIdType l = 0; l < out->GetNumberOfLines(); ++l)
  {
    out->GetCellPoints(l, ids);
    double length = 0.0;
    for (vtkIdType i = 1; i < ids->GetNumberOfIds(); ++i)
    {
      length +=
        (Vec3(out->GetPoint(ids->GetId(i))) - Vec3(out->GetPoint(ids->GetId(i - 1)))).norm();
    }
    EXPECT_NEAR(lengths->GetTuple1(l), length, 1e-9 * length);
  }

  // A scale under two mean edges changes nothing.
  const FilterRun small = RunCrestLines(surface, [h](vtkCrestLines* f) { f->SetScale(1.5 * h); });
  ASSERT_EQ(small.Output->GetNumberOfPoints(), fine.Output->GetNumberOfPoints());
  for (vtkIdType p = 0; p < small.Output->GetNumberOfPoints(); ++p)
  {
    EXPECT_EQ(Vec3(small.Output->GetPoint(p)), Vec3(fine.Output->GetPoint(p)));
  }
}

TEST(vtkCrestLines, ScaleKeepsTheInputsFeatureEdges)
{
  // Feature edges come from the input's dihedral angles, which a smoothed
  // copy no longer has: with a large Scale the box's sharp edges are all
  // still there, as vertex chains of the input.
  vtkSmartPointer<vtkPolyData> box = ToPolyData(RoundedBox(16, 6.0));
  auto featureLength = [](vtkPolyData* out) {
    double length = 0.0;
    vtkDataArray* types = out->GetCellData()->GetArray("CrestType");
    vtkDataArray* lengths = out->GetCellData()->GetArray("CrestLength");
    for (vtkIdType l = 0; l < out->GetNumberOfLines(); ++l)
    {
      length += types->GetTuple1(l) == vtkCrestLines::FEATURE_EDGE ? lengths->GetTuple1(l) : 0.0;
    }
    return length;
  };
  const FilterRun plain = RunCrestLines(box, [](vtkCrestLines* f) {
    f->ExtractFeatureEdgesOn();
    f->SetFeatureAngle(40.0);
  });
  vtkNew<vtkCrestLines> scaled;
  scaled->SetInputData(box);
  scaled->ExtractFeatureEdgesOn();
  scaled->SetFeatureAngle(40.0);
  scaled->SetScale(0.5);
  scaled->Update();
  EXPECT_TRUE(scaled->GetSmoothed());
  ASSERT_GT(featureLength(plain.Output), 0.0);
  EXPECT_NEAR(featureLength(scaled->GetOutput()), featureLength(plain.Output), 1e-12);
}

TEST(vtkCrestLines, FlatRegionGivesEmptyOutputWithoutError)
{
  const FilterRun run = RunCrestLines(ToPolyData(PlaneGrid(10, 3.0)),
    [](vtkCrestLines* f) { f->SetExtractFeatureEdges(true); });
  EXPECT_TRUE(run.Errors.empty()) << run.Errors;
  EXPECT_EQ(run.Output->GetNumberOfPoints(), 0);
  EXPECT_EQ(run.Output->GetNumberOfLines(), 0);
  // The arrays are still there, empty, for downstream filters.
  EXPECT_NE(run.Output->GetCellData()->GetArray("CrestType"), nullptr);
}

TEST(vtkCrestLines, OpenMeshesWork)
{
  const FilterRun run = RunCrestLines(ToPolyData(EllipticCylinder(48, 8, 1.5, 0.75, 2.0)));
  EXPECT_TRUE(run.Errors.empty()) << run.Errors;
  EXPECT_EQ(run.Output->GetNumberOfLines(), 2);
}

TEST(vtkCrestLines, BadInputIsAnErrorWithEmptyOutput)
{
  // Non-manifold: a fin on an edge of a curved surface is split off (a
  // sheet of its own) with a warning, and the cylinder keeps its two ridges.
  MeshData fin = EllipticCylinder(48, 8, 1.5, 0.75, 2.0);
  fin.Points.emplace_back(3.0, 0.0, 0.0);
  fin.Triangles.push_back({ fin.Triangles[0][0], fin.Triangles[0][2],
    static_cast<int>(fin.Points.size()) - 1 });
  FilterRun run = RunCrestLines(ToPolyData(fin));
  EXPECT_TRUE(run.Errors.empty()) << run.Errors;
  EXPECT_NE(run.Warnings.find("split 1 non-manifold edge"), std::string::npos) << run.Warnings;
  EXPECT_EQ(run.Output->GetNumberOfLines(), 2);

  // NaN coordinates.
  MeshData nan = Ellipsoid(2, 1.6, 1.2, 0.8);
  nan.Points[5].x() = std::numeric_limits<double>::quiet_NaN();
  run = RunCrestLines(ToPolyData(nan));
  EXPECT_NE(run.Errors.find("NaN"), std::string::npos) << run.Errors;
  EXPECT_EQ(run.Output->GetNumberOfPoints(), 0);

  // NaN in a given curvature array.
  vtkNew<vtkPrincipalCurvatures> curvatures;
  curvatures->SetInputData(ToPolyData(Ellipsoid(2, 1.6, 1.2, 0.8)));
  curvatures->Update();
  vtkNew<vtkPolyData> poisoned;
  poisoned->DeepCopy(curvatures->GetOutput());
  poisoned->GetPointData()->GetArray("MaxCurvatureDerivative")->SetTuple1(
    7, std::numeric_limits<double>::quiet_NaN());
  run = RunCrestLines(poisoned);
  EXPECT_NE(run.Errors.find("NaN"), std::string::npos) << run.Errors;
  EXPECT_EQ(run.Output->GetNumberOfPoints(), 0);

  // No polygons at all.
  vtkNew<vtkPolyData> points;
  vtkNew<vtkPoints> p;
  p->InsertNextPoint(0, 0, 0);
  points->SetPoints(p);
  run = RunCrestLines(points);
  EXPECT_NE(run.Errors.find("no polygons"), std::string::npos) << run.Errors;

  // Nothing at all: empty, no error.
  vtkNew<vtkPolyData> empty;
  run = RunCrestLines(empty);
  EXPECT_TRUE(run.Errors.empty()) << run.Errors;
  EXPECT_EQ(run.Output->GetNumberOfPoints(), 0);
}

TEST(vtkCrestLines, DegenerateTrianglesAreSkipped)
{
  MeshData data = EllipticCylinder(48, 8, 1.5, 0.75, 2.0);
  data.Triangles.push_back({ 3, 3, 4 });
  data.Triangles.push_back({ 5, 6, 5 });
  const FilterRun run = RunCrestLines(ToPolyData(data));
  EXPECT_TRUE(run.Errors.empty()) << run.Errors;
  EXPECT_EQ(run.Output->GetNumberOfLines(), 2);
}

// The two topology-only filters start the same way (rap::PolyDataMesh::
// BuildTopologyFor): an unnamed output array, or a surface no repair can
// build, is an error that says which, with an empty output.
TEST(vtkCrestLines, UnnamedOutputsAndUnbuildableSurfacesAreClearErrors)
{
  vtkSmartPointer<vtkPolyData> flower = Flower();
  FilterRun unnamed = RunCrestLines(flower, [](vtkCrestLines* f) { f->SetTangentArrayName(""); });
  EXPECT_NE(unnamed.Errors.find("every output array needs a name"), std::string::npos)
    << unnamed.Errors;
  EXPECT_EQ(unnamed.Output->GetNumberOfPoints(), 0);

  vtkSmartPointer<vtkPolyData> noPolygons = LineOnly(); // nothing to build a surface from
  FilterRun empty = RunCrestLines(noPolygons);
  EXPECT_NE(empty.Errors.find("cannot extract crest lines: "), std::string::npos) << empty.Errors;
  EXPECT_EQ(empty.Output->GetNumberOfPoints(), 0);

  vtkNew<vtkPrincipalCurvatures> curvatures;
  MessageLog log(curvatures);
  curvatures->SetInputData(noPolygons);
  curvatures->Update();
  EXPECT_NE(log.Errors.find("cannot compute curvatures: "), std::string::npos) << log.Errors;
  EXPECT_EQ(curvatures->GetOutput()->GetNumberOfPoints(), 0);
  log.Errors.clear();
  curvatures->SetInputData(flower);
  curvatures->SetMinDirectionArrayName(nullptr);
  curvatures->Update();
  EXPECT_NE(log.Errors.find("every output array needs a name"), std::string::npos) << log.Errors;
  EXPECT_EQ(curvatures->GetOutput()->GetNumberOfPoints(), 0);
}
