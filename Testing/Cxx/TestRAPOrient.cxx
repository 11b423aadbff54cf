// vtkRAPOrient as a VTK filter: field-aligned tiles on a sphere and a torus,
// opposite directions across a salient curve, one RAP per quad, cuts,
// float and double input, and every kind of bad input.
#include "rapMath.h"
#include "rapPolyData.h"
#include "rapTestMeshes.h"
#include "rapTestMessages.h"
#include "rapTestPolyData.h"
#include "rapTestShapes.h"
#include "rapTilingChecks.h"
#include "vtkCrestLines.h"
#include "vtkRAPFlowerSource.h"
#include "vtkRAPOrient.h"
#include "vtkTensorFieldPropagate.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkIdList.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

using namespace rap;
using namespace rap::test;

namespace
{
constexpr double kPi = rap::Pi;
using Field = std::function<Vec3(const Vec3&)>;

// Circles around an axis slightly off Z, so that no vertex sits on a zero.
const Field kLatitudes = [](const Vec3& p) { return Vec3(0.05, 0.03, 1.0).normalized().cross(p); };
const Field kTube = [](const Vec3& p) {
  const Vec3 ring = Vec3(p.x(), p.y(), 0.0).normalized();
  return Vec3(Vec3(-p.y(), p.x(), 0.0).normalized().cross(p - ring));
};

Vec3 PointOf(vtkPolyData* poly, vtkIdType id)
{
  Vec3 p;
  poly->GetPoint(id, p.data());
  return p;
}

// Per non-singular triangle: angle (degrees) between grad u and the cell's
// oriented direction, and the periods of u and v over the RAP size.
struct Measured
{
  std::vector<double> Angles, Sizes;
  int WrongSlices = 0;
  int Singular = 0;
};
Measured Measure(vtkPolyData* out, double rapSize)
{
  Measured m;
  vtkDataArray* corners = out->GetCellData()->GetArray("RAPCornerCoordinates");
  vtkDataArray* slice = out->GetCellData()->GetArray("RAPSlice");
  vtkDataArray* singular = out->GetCellData()->GetArray("RAPSingular");
  vtkDataArray* direction = out->GetPointData()->GetArray("RAPDirection");
  vtkDataArray* sign = out->GetPointData()->GetArray("RAPSign");
  EXPECT_TRUE(corners && slice && singular && direction && sign);
  if (!(corners && slice && singular && direction && sign))
  {
    return m;
  }
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    if (singular->GetComponent(c, 0) != 0.0)
    {
      ++m.Singular;
      continue;
    }
    out->GetCellPoints(c, ids);
    Eigen::Matrix<double, 3, 2> g;
    Vec3 p0 = PointOf(out, ids->GetId(0));
    g.col(0) = PointOf(out, ids->GetId(1)) - p0;
    g.col(1) = PointOf(out, ids->GetId(2)) - p0;
    const Eigen::Matrix2d gram = g.transpose() * g;
    auto gradient = [&](int comp) {
      const double a = corners->GetComponent(c, comp);
      const Eigen::Vector2d d(
        corners->GetComponent(c, 2 + comp) - a, corners->GetComponent(c, 4 + comp) - a);
      return Vec3(g * gram.ldlt().solve(d));
    };
    const Vec3 gu = gradient(0), gv = gradient(1);
    Vec3 d = Vec3::Zero();
    double signSum = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      Vec3 dk;
      direction->GetTuple(ids->GetId(k), dk.data());
      d += dk;
      signSum += sign->GetComponent(ids->GetId(k), 0);
    }
    m.Angles.push_back(std::atan2(gu.cross(d).norm(), gu.dot(d)) * 180.0 / kPi);
    m.Sizes.push_back(1.0 / (gu.norm() * rapSize));
    m.Sizes.push_back(1.0 / (gv.norm() * rapSize));
    // The motion the mapper draws: the slice, turned by half where the sign is negative.
    const int drawn = (static_cast<int>(slice->GetComponent(c, 0)) + (signSum < 0 ? 18 : 0)) % 36;
    m.WrongSlices += drawn != 0;
  }
  return m;
}

vtkSmartPointer<vtkPolyData> RunOrient(vtkRAPOrient* orient, vtkPolyData* input)
{
  orient->SetInputData(input);
  orient->Update();
  return orient->GetOutput();
}
}

TEST(RAPOrient, SphereLatitudesFromDirectionFallback)
{
  auto sphere = ToPolyData(Icosphere(5));
  // A line field with arbitrary signs, under the fallback name FieldDirection.
  std::mt19937 random(3);
  AddPointField(sphere, "FieldDirection", [&](const Vec3& p) {
    return Vec3((random() & 1 ? 1.0 : -1.0) * kLatitudes(p));
  });
  vtkNew<vtkRAPOrient> orient;
  auto out = RunOrient(orient, sphere);
  ASSERT_EQ(out->GetNumberOfPoints(), sphere->GetNumberOfPoints());
  EXPECT_NEAR(orient->GetUsedRAPSize(), 2.0 * std::sqrt(3.0) / 40.0, 0.01);
  EXPECT_EQ(orient->GetNumberOfRegions(), 1);
  EXPECT_FALSE(orient->GetUsedQuadCells());
  // The two +1 singularities (the poles of the circles) each fall on two
  // +1/2 faces joined by a cut a few edges long; no cut anywhere else.
  vtkPolyData* cuts = orient->GetOutput(1);
  EXPECT_LE(orient->GetNumberOfBranchFaces(), 8); // a few +-1/2 faces at each pole
  for (vtkIdType c = 0; c < cuts->GetNumberOfCells(); ++c)
  {
    vtkNew<vtkIdList> ends;
    cuts->GetCellPoints(c, ends);
    const Vec3 x = PointOf(cuts, ends->GetId(0));
    EXPECT_GT(std::abs(x.dot(Vec3(0.05, 0.03, 1.0).normalized())), 0.98) << "cut away from a pole";
  }
  const Measured m = Measure(out, orient->GetUsedRAPSize());
  EXPECT_LE(Quantile(m.Angles, 0.5), 5.0);
  EXPECT_LE(Quantile(m.Angles, 0.95), 15.0);
  EXPECT_NEAR(Quantile(m.Sizes, 0.5), 1.0, 0.15);
  EXPECT_EQ(m.WrongSlices, 0);
  EXPECT_LT(m.Singular, out->GetNumberOfCells() / 50);
  // RAPSign says whether RAPDirection is the input vector or its opposite.
  vtkDataArray* in = out->GetPointData()->GetArray("FieldDirection");
  vtkDataArray* dir = out->GetPointData()->GetArray("RAPDirection");
  vtkDataArray* sign = out->GetPointData()->GetArray("RAPSign");
  for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
  {
    Vec3 a, b;
    in->GetTuple(p, a.data());
    dir->GetTuple(p, b.data());
    ASSERT_GT(sign->GetComponent(p, 0) * a.dot(b), 0.99 * a.norm()) << p;
  }
  // Arrays pass through.
  EXPECT_NE(out->GetPointData()->GetArray("FieldDirection"), nullptr);
}

TEST(RAPOrient, TorusTubeFromTensors)
{
  auto torus = ToPolyData(Torus(160, 64));
  AddPointField(torus, "FieldTensor", kTube, 9);
  vtkNew<vtkRAPOrient> orient;
  orient->SetRAPSize(0.05);
  auto out = RunOrient(orient, torus);
  ASSERT_GT(out->GetNumberOfPoints(), 0);
  EXPECT_EQ(orient->GetNumberOfCutEdges(), 0);
  const Measured m = Measure(out, 0.05);
  EXPECT_LE(Quantile(m.Angles, 0.5), 5.0);
  EXPECT_LE(Quantile(m.Angles, 0.95), 15.0);
  EXPECT_NEAR(Quantile(m.Sizes, 0.5), 1.0, 0.15);
  EXPECT_EQ(m.WrongSlices, 0);
}

// The default chain on a surface: crest lines, the field propagated from
// them, and vtkRAPOrient (set up by the caller) on both.
void OrientByCrestLines(vtkRAPOrient* orient, vtkPolyData* input)
{
  vtkNew<vtkCrestLines> crests;
  crests->SetInputData(input);
  vtkNew<vtkTensorFieldPropagate> propagate;
  propagate->SetInputData(input);
  propagate->SetCurvesConnection(crests->GetOutputPort());
  orient->SetInputConnection(propagate->GetOutputPort());
  orient->SetCurvesConnection(crests->GetOutputPort());
  orient->Update();
}

// Tiles broken into fragments: the share of patterned cells whose tile is
// stretched or squeezed by more than 1.5 times the RAP size along u or v
// (Measure's Sizes, two per cell).
double BrokenTileShare(const Measured& m)
{
  size_t broken = 0;
  for (size_t k = 0; k + 1 < m.Sizes.size(); k += 2)
  {
    auto off = [](double r) { return !(r > 1.0 / 1.5 && r < 1.5); };
    broken += off(m.Sizes[k]) || off(m.Sizes[k + 1]) ? 1 : 0;
  }
  return m.Sizes.empty() ? 1.0 : 2.0 * broken / m.Sizes.size();
}

// The default chain on a creased box (sharp right-angled edges, as a CAD
// export comes; tilted), clean and with noise: the field propagated from
// the crest lines jumps by a quarter turn along the lines where the nearest
// crease changes. The stripes must not couple across those jumps, or the
// tiles near them break into stretched fragments (a band along every jump:
// 6 to 7 % of the cells before); each side tiles cleanly up to the jump.
TEST(RAPOrient, TilesStayWholeOnACreasedBox)
{
  for (double noise : { 0.0, 0.03 })
  {
    MeshData box = CreasedBox(32);
    if (noise > 0.0)
    {
      AddNoise(box, noise * box.Build().MeanEdgeLength(), 7);
    }
    vtkSmartPointer<vtkPolyData> input = ToPolyData(box);
    vtkNew<vtkRAPOrient> orient;
    orient->SetRAPSize(0.15);
    OrientByCrestLines(orient, input);
    vtkPolyData* out = orient->GetOutput();
    ASSERT_EQ(out->GetNumberOfCells(), static_cast<vtkIdType>(box.Triangles.size()));
    const Measured m = Measure(out, 0.15);
    const double broken = BrokenTileShare(m);
    const double singular = static_cast<double>(m.Singular) / out->GetNumberOfCells();
    std::printf("creased box, noise %.2f edges: broken tiles %.4f, singular cells %.4f\n",
      noise,
      broken,
      singular);
    EXPECT_LT(broken, 0.02) << "noise " << noise;
    EXPECT_LT(singular, 0.01) << "noise " << noise;
    EXPECT_NEAR(Quantile(m.Sizes, 0.5), 1.0, 0.1) << "noise " << noise;
  }
}

// A coarse all-quad box (n x n quads a side, as a CAD export or a subdivided
// cube comes), tilted, as vtkPolyData quads; corners: per point, 1 at the
// box's eight corners.
vtkSmartPointer<vtkPolyData> QuadBox(int n, std::vector<char>& corners)
{
  std::map<std::array<int, 3>, vtkIdType> ids;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> quads;
  const Eigen::Matrix3d tilt = (Eigen::AngleAxisd(-30.0 * kPi / 180.0, Vec3::UnitY()) *
                                Eigen::AngleAxisd(35.0 * kPi / 180.0, Vec3::UnitX()))
                                 .toRotationMatrix();
  auto id = [&](const std::array<int, 3>& ijk) {
    auto it = ids.find(ijk);
    if (it != ids.end())
    {
      return it->second;
    }
    const Vec3 p = tilt * Vec3(1.0 * (2.0 * ijk[0] / n - 1.0),
                            0.7 * (2.0 * ijk[1] / n - 1.0),
                            0.8 * (2.0 * ijk[2] / n - 1.0));
    const vtkIdType newId = points->InsertNextPoint(p.data());
    corners.push_back((ijk[0] % n == 0 && ijk[1] % n == 0 && ijk[2] % n == 0) ? 1 : 0);
    return ids[ijk] = newId;
  };
  for (int axis = 0; axis < 3; ++axis)
  {
    const int b = (axis + 1) % 3, c = (axis + 2) % 3;
    for (int side : { 0, n })
    {
      for (int i = 0; i < n; ++i)
      {
        for (int j = 0; j < n; ++j)
        {
          auto at = [&](int ii, int jj) {
            std::array<int, 3> ijk;
            ijk[axis] = side;
            ijk[b] = ii;
            ijk[c] = jj;
            return id(ijk);
          };
          vtkIdType q[4] = { at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1) };
          if (side == 0)
          {
            std::swap(q[1], q[3]);
          }
          quads->InsertNextCell(4, q);
        }
      }
    }
  }
  vtkNew<vtkPolyData> box;
  box->SetPoints(points);
  box->SetPolys(quads);
  return box;
}

// A coarse all-quad box through the default chain, tiled along the field
// (its quads are several RAPs wide): the quads holding singularities of the
// field (at the box's corners and where the crease-parallel lines of a side
// meet) stay without a pattern, the rest must not. A quad whose two
// triangles' tiles do not meet on its diagonal (a seam of the stripes, a jump
// of the field) continues its first triangle's tiles, and stripe windings
// next to a crease continue their neighbours' tiles; before, such quads went
// grey too (the program's picture of the 3 x 3 box: 25 of 54 quads grey, 13
// after). A stripe winding continues the neighbour that moves as it does
// (before, only one whose neighbours all moved alike: 11 of 54 and 15 of 96
// grey here, now 9 and 4).
TEST(RAPOrient, CoarseQuadBoxHasPatternsAwayFromSingularities)
{
  for (int n : { 3, 4 })
  {
    std::vector<char> corners;
    vtkSmartPointer<vtkPolyData> input = QuadBox(n, corners);
    vtkNew<vtkRAPOrient> orient;
    orient->SetTilingModeToFieldAligned();
    orient->SetRAPSize(0.4 / n);
    OrientByCrestLines(orient, input);
    vtkPolyData* out = orient->GetOutput();
    ASSERT_EQ(out->GetNumberOfCells(), 6 * n * n);
    vtkDataArray* singular = out->GetCellData()->GetArray("RAPSingular");
    ASSERT_NE(singular, nullptr);
    int grey = 0, greyAwayFromCorners = 0;
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
    {
      if (singular->GetComponent(c, 0) == 0.0)
      {
        continue;
      }
      ++grey;
      out->GetCellPoints(c, ids);
      bool corner = false;
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      {
        corner = corner || corners[ids->GetId(k)];
      }
      greyAwayFromCorners += corner ? 0 : 1;
    }
    std::printf("quad box %d x %d a side: %d of %d quads grey, %d away from the corners\n",
      n,
      n,
      grey,
      6 * n * n,
      greyAwayFromCorners);
    EXPECT_LE(grey, 0.18 * 6 * n * n) << n;
  }
}

TEST(RAPOrient, OppositeDirectionsAcrossASalientCurve)
{
  auto sphere = ToPolyData(Icosphere(5));
  AddPointField(sphere, "FieldDirection", kLatitudes);
  // The equator as a user polyline (not on the mesh edges: it gets snapped).
  vtkSmartPointer<vtkPolyData> curve =
    ClosedPolyline(300, [](double a) { return Vec3(std::cos(a), std::sin(a), 0.0); });
  vtkNew<vtkRAPOrient> orient;
  orient->SetCurvesData(curve);
  auto out = RunOrient(orient, sphere);
  ASSERT_GT(out->GetNumberOfPoints(), 0);
  EXPECT_EQ(orient->GetNumberOfRegions(), 2);
  EXPECT_DOUBLE_EQ(orient->GetBoundaryAgreement(), 1.0);

  // Pairs of points facing each other across a curve edge (neither on the curve).
  vtkDataArray* region = out->GetCellData()->GetArray("RegionId");
  vtkDataArray* dir = out->GetPointData()->GetArray("RAPDirection");
  out->BuildLinks();
  std::vector<char> onCurve(out->GetNumberOfPoints(), 0);
  vtkNew<vtkIdList> cells, pts;
  std::vector<std::pair<vtkIdType, vtkIdType>> pairs;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    out->GetCellPoints(c, pts);
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType a = pts->GetId(k), b = pts->GetId((k + 1) % 3);
      out->GetCellEdgeNeighbors(c, a, b, cells);
      if (cells->GetNumberOfIds() == 1 &&
        region->GetComponent(cells->GetId(0), 0) != region->GetComponent(c, 0))
      {
        onCurve[a] = onCurve[b] = 1;
        vtkNew<vtkIdList> other;
        out->GetCellPoints(cells->GetId(0), other);
        vtkIdType d = -1;
        for (int j = 0; j < 3; ++j)
        {
          d = other->GetId(j) != a && other->GetId(j) != b ? other->GetId(j) : d;
        }
        pairs.emplace_back(pts->GetId((k + 2) % 3), d);
      }
    }
  }
  int checked = 0, opposite = 0;
  for (const auto& pr : pairs)
  {
    if (onCurve[pr.first] || onCurve[pr.second])
    {
      continue;
    }
    Vec3 a, b;
    dir->GetTuple(pr.first, a.data());
    dir->GetTuple(pr.second, b.data());
    ++checked;
    opposite += a.dot(b) < -0.9 ? 1 : 0;
  }
  EXPECT_GT(checked, 50);
  EXPECT_GE(opposite, 0.95 * checked) << opposite << " of " << checked;
  // Inside each region the direction is consistent: neighbours agree except
  // across the reported cuts (short ones at the circles' poles).
  std::set<std::pair<vtkIdType, vtkIdType>> cutEdges;
  vtkPolyData* cuts = orient->GetOutput(1);
  for (vtkIdType c = 0; c < cuts->GetNumberOfCells(); ++c)
  {
    cuts->GetCellPoints(c, pts);
    cutEdges.insert(std::minmax(pts->GetId(0), pts->GetId(1)));
  }
  EXPECT_LT(orient->GetCutLength(), 0.2);
  // Inside each region the motion is continuous: the cells on both sides of
  // every edge off the curve and the cuts move the same way, and so do the
  // points at its ends where every cell around them has a pattern (singular
  // cells at the circles' poles have none).
  vtkDataArray* motion = out->GetCellData()->GetArray("RAPMotion");
  vtkDataArray* singular = out->GetCellData()->GetArray("RAPSingular");
  ASSERT_TRUE(motion && singular);
  std::vector<char> patterned(out->GetNumberOfPoints(), 1);
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    out->GetCellPoints(c, pts);
    for (int k = 0; k < 3 && singular->GetComponent(c, 0) != 0.0; ++k)
    {
      patterned[pts->GetId(k)] = 0;
    }
  }
  int agree = 0, total = 0, cellsAgree = 0, cellPairs = 0;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    out->GetCellPoints(c, pts);
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType a = pts->GetId(k), b = pts->GetId((k + 1) % 3);
      if (onCurve[a] || onCurve[b] || cutEdges.count(std::minmax(a, b)))
      {
        continue;
      }
      out->GetCellEdgeNeighbors(c, a, b, cells);
      const vtkIdType other = cells->GetNumberOfIds() == 1 ? cells->GetId(0) : -1;
      if (other >= 0 && singular->GetComponent(c, 0) == 0.0 &&
        singular->GetComponent(other, 0) == 0.0)
      {
        Vec3 mc, mo;
        motion->GetTuple(c, mc.data());
        motion->GetTuple(other, mo.data());
        ++cellPairs;
        cellsAgree += mc.dot(mo) > 0.0 ? 1 : 0;
      }
      if (!patterned[a] || !patterned[b])
      {
        continue;
      }
      Vec3 da, db;
      dir->GetTuple(a, da.data());
      dir->GetTuple(b, db.data());
      ++total;
      agree += da.dot(db) > 0.0 ? 1 : 0;
    }
  }
  EXPECT_GT(cellPairs, 50000);
  EXPECT_EQ(cellsAgree, cellPairs);
  EXPECT_GT(total, 50000);
  EXPECT_EQ(agree, total);
}

TEST(RAPOrient, QuadGridSliceFollowsTheField)
{
  // 12 x 12 unit quads, a uniform line field at 47 degrees with random signs.
  vtkNew<vtkPolyData> grid;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> quads;
  const int n = 12;
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      points->InsertNextPoint(i, j, 0.0);
    }
  }
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const vtkIdType q[4] = { j * (n + 1) + i, j * (n + 1) + i + 1, (j + 1) * (n + 1) + i + 1,
        (j + 1) * (n + 1) + i };
      quads->InsertNextCell(4, q);
    }
  }
  grid->SetPoints(points);
  grid->SetPolys(quads);
  for (double degrees : { 47.0, 100.0 })
  {
    const double a = degrees * kPi / 180.0;
    std::mt19937 random(5);
    grid->GetPointData()->RemoveArray("FieldDirection");
    AddPointField(grid, "FieldDirection", [&](const Vec3&) {
      return Vec3((random() & 1 ? 1.0 : -1.0) * Vec3(std::cos(a), std::sin(a), 0.0));
    });
    vtkNew<vtkRAPOrient> orient;
    auto out = RunOrient(orient, grid);
    ASSERT_TRUE(orient->GetUsedQuadCells());
    vtkDataArray* corners = out->GetCellData()->GetArray("RAPCornerCoordinates");
    vtkDataArray* slice = out->GetCellData()->GetArray("RAPSlice");
    vtkDataArray* sign = out->GetPointData()->GetArray("RAPSign");
    ASSERT_EQ(corners->GetNumberOfComponents(), 8);
    vtkNew<vtkIdList> ids;
    int first = -1;
    for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
    {
      EXPECT_EQ(corners->GetComponent(c, 4), 1.0);
      EXPECT_EQ(corners->GetComponent(c, 5), 1.0);
      out->GetCellPoints(c, ids);
      double s = 0.0;
      for (int k = 0; k < 4; ++k)
      {
        s += sign->GetComponent(ids->GetId(k), 0);
      }
      const int drawn = (static_cast<int>(slice->GetComponent(c, 0)) + (s < 0 ? 18 : 0)) % 36;
      // The quad's (s, t) frame is the grid's (x, y): the drawn slice angle is
      // the field's, up to the line field's sign, and the same in every quad.
      const double error = std::fmod(std::abs(drawn * 10.0 - degrees), 180.0);
      EXPECT_LE(std::min(error, 180.0 - error), 5.0) << "cell " << c;
      first = first < 0 ? drawn : first;
      EXPECT_EQ(drawn, first);
    }
  }
}

// CurveTolerance is a share of the surface's bounding-box diagonal in both
// stages that snap curves (vtkTensorFieldPropagate and vtkRAPOrient): a curve
// lifted off a plane is taken or refused by both alike, and the same at any
// scale of the scene.
TEST(RAPOrient, CurveToleranceIsAShareOfTheDiagonalAsInPropagate)
{
  for (double scale : { 1.0, 1000.0 })
  {
    // Diagonal sqrt(2) scale: 0.004 scale is 0.003 of it, 0.03 scale 0.021.
    for (double lift : { 0.004, 0.03 })
    {
      MeshData grid = PlaneGrid(20, 1.0);
      for (Vec3& p : grid.Points)
      {
        p *= scale;
      }
      auto plane = ToPolyData(grid);
      AddPointField(plane, "Guide", [](const Vec3&) { return Vec3(1.0, 0.2, 0.0); });
      vtkNew<vtkPolyData> curve;
      vtkNew<vtkPoints> points;
      points->InsertNextPoint(0.5 * scale, 0.1 * scale, lift * scale);
      points->InsertNextPoint(0.5 * scale, 0.9 * scale, lift * scale);
      vtkNew<vtkCellArray> line;
      const vtkIdType ids[2] = { 0, 1 };
      line->InsertNextCell(2, ids);
      curve->SetPoints(points);
      curve->SetLines(line);
      vtkNew<vtkTensorFieldPropagate> propagate;
      propagate->SetInputData(plane);
      propagate->SetCurvesData(curve);
      propagate->SetInputArrayToProcess(
        0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Guide");
      rap::test::MessageLog propagateLog(propagate);
      propagate->Update();
      vtkNew<vtkRAPOrient> orient;
      orient->SetCurvesData(curve);
      rap::test::MessageLog orientLog(orient);
      vtkNew<vtkPolyData> field;
      field->ShallowCopy(plane);
      field->GetPointData()->AddArray(plane->GetPointData()->GetArray("Guide"));
      orient->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Guide");
      auto out = RunOrient(orient, field);
      const bool taken = lift < 0.01;
      EXPECT_EQ(propagate->GetOutput()->GetNumberOfPoints() > 0, taken)
        << "scale " << scale << " lift " << lift << ": " << propagateLog.Errors;
      EXPECT_EQ(out->GetNumberOfPoints() > 0, taken)
        << "scale " << scale << " lift " << lift << ": " << orientLog.Errors;
      // One wording in both stages: the distance, the share and the limit.
      EXPECT_EQ(orientLog.HasError("farther than the tolerance"), !taken) << orientLog.Errors;
      EXPECT_EQ(orientLog.HasError("(CurveTolerance 0.01 of the bounding-box diagonal)"), !taken)
        << orientLog.Errors;
      EXPECT_EQ(propagateLog.HasError("farther than the tolerance"), !taken)
        << propagateLog.Errors;
    }
  }
  // The setters clamp: no negative tolerance, symmetry within 1-4.
  vtkNew<vtkRAPOrient> orient;
  orient->SetCurveTolerance(-1.0);
  EXPECT_EQ(orient->GetCurveTolerance(), 0.0);
  orient->SetSymmetry(9);
  EXPECT_EQ(orient->GetSymmetry(), 4);
  vtkNew<vtkTensorFieldPropagate> propagate;
  propagate->SetSymmetryOrder(1); // the earlier name still works
  EXPECT_EQ(propagate->GetSymmetry(), 1);
  propagate->SetSymmetry(0);
  EXPECT_EQ(propagate->GetSymmetry(), 1);
}

TEST(RAPOrient, CrossFieldTurnsAQuarterAcrossTheCurve)
{
  auto plane = ToPolyData(PlaneGrid(40, 1.0));
  AddPointField(plane, "FieldDirection", [](const Vec3&) { return Vec3(1.0, 0.2, 0.0); });
  vtkNew<vtkPolyData> curve;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0.5, -0.01, 0.0);
  points->InsertNextPoint(0.5, 1.01, 0.0);
  vtkNew<vtkCellArray> line;
  const vtkIdType ids[2] = { 0, 1 };
  line->InsertNextCell(2, ids);
  curve->SetPoints(points);
  curve->SetLines(line);
  vtkNew<vtkRAPOrient> orient;
  orient->SetSymmetry(4);
  orient->SetBoundaryTurn(90.0);
  orient->SetCurvesData(curve);
  orient->SetCurveTolerance(0.05);
  auto out = RunOrient(orient, plane);
  ASSERT_EQ(orient->GetNumberOfRegions(), 2);
  EXPECT_DOUBLE_EQ(orient->GetBoundaryAgreement(), 1.0);
  // Left and right of x = 0.5: the higher region's direction is the lower's turned by +90.
  vtkDataArray* dir = out->GetPointData()->GetArray("RAPDirection");
  vtkDataArray* region = out->GetCellData()->GetArray("RegionId");
  Vec3 side[2];
  int regionOf[2];
  const double xs[2] = { 0.25, 0.75 };
  for (int s = 0; s < 2; ++s)
  {
    for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
    {
      const Vec3 x = PointOf(out, p);
      if (std::abs(x.x() - xs[s]) < 1e-9 && std::abs(x.y() - 0.5) < 1e-9)
      {
        dir->GetTuple(p, side[s].data());
      }
    }
    vtkNew<vtkIdList> cells;
    out->BuildLinks();
    for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
    {
      vtkNew<vtkIdList> pts;
      out->GetCellPoints(c, pts);
      const Vec3 x = PointOf(out, pts->GetId(0));
      if (std::abs(x.x() - xs[s]) < 0.03 && std::abs(x.y() - 0.5) < 0.03)
      {
        regionOf[s] = static_cast<int>(region->GetComponent(c, 0));
      }
    }
  }
  ASSERT_NE(regionOf[0], regionOf[1]);
  const Vec3 low = regionOf[0] < regionOf[1] ? side[0] : side[1];
  const Vec3 high = regionOf[0] < regionOf[1] ? side[1] : side[0];
  EXPECT_NEAR(Vec3::UnitZ().cross(low).dot(high), 1.0, 1e-6);
}

TEST(RAPOrient, HalfIndexSingularitiesGetShortCuts)
{
  // Lines of the tangent-projected tensor diag(3, 1, -2): four +1/2
  // singularities where the projection is isotropic.
  auto sphere = ToPolyData(Icosphere(4));
  vtkNew<vtkDoubleArray> tensor;
  tensor->SetName("FieldTensor");
  tensor->SetNumberOfComponents(6);
  for (vtkIdType p = 0; p < sphere->GetNumberOfPoints(); ++p)
  {
    tensor->InsertNextTuple6(3.0, 1.0, -2.0, 0.0, 0.0, 0.0);
  }
  sphere->GetPointData()->AddArray(tensor);
  vtkNew<vtkRAPOrient> orient;
  auto out = RunOrient(orient, sphere);
  ASSERT_GT(out->GetNumberOfPoints(), 0);
  EXPECT_EQ(orient->GetNumberOfBranchFaces(), 4);
  EXPECT_GT(orient->GetNumberOfCutEdges(), 0);
  // The singularities are at (+-sqrt(2/5), 0, +-sqrt(3/5)) (where the
  // tangent plane's two eigenvalues meet): the best pairing joins the two of
  // equal z, acos(1/5) apart each.
  const double best = 2.0 * std::acos(0.2);
  // Dual paths on the mesh are not geodesics; 1.35 x best measured.
  EXPECT_LT(orient->GetCutLength(), 1.5 * best) << orient->GetCutLength();
  vtkPolyData* cuts = orient->GetOutput(1);
  EXPECT_EQ(cuts->GetNumberOfLines(), orient->GetNumberOfCutEdges());
  EXPECT_EQ(cuts->GetCellData()->GetArray("CutTurn")->GetComponent(0, 0), 180.0);
}

TEST(RAPOrient, FloatAndDoubleInputGiveTheSameResult)
{
  const Field field = [](const Vec3& p) { return Vec3(kTube(p) + Vec3(0.1 * p.z(), 0.05, 0.0)); };
  auto run = [](vtkPolyData* torus) {
    vtkNew<vtkRAPOrient> orient;
    orient->SetRAPSize(0.1);
    orient->SetInputData(torus);
    orient->Update();
    auto out = vtkSmartPointer<vtkPolyData>::New();
    out->DeepCopy(orient->GetOutput());
    return out;
  };
  auto floats = ToPolyData(Torus(80, 32));
  vtkDataArray* floatField = AddPointField(floats, "FieldDirection", field, 3, true);
  // The same float values held as doubles: exactly the same result.
  auto exact = ToPolyData(Torus(80, 32));
  vtkNew<vtkDoubleArray> exactField;
  exactField->DeepCopy(floatField);
  exact->GetPointData()->AddArray(exactField);
  auto doubles = ToPolyData(Torus(80, 32));
  AddPointField(doubles, "FieldDirection", field, 3, false);
  auto f = run(floats), dExact = run(exact), d = run(doubles);
  ASSERT_GT(f->GetNumberOfCells(), 0);
  for (const char* name : { "RAPCornerCoordinates", "RAPSlice", "RAPSingular", "RegionId" })
  {
    vtkDataArray* a = f->GetCellData()->GetArray(name);
    vtkDataArray* b = dExact->GetCellData()->GetArray(name);
    for (vtkIdType c = 0; c < a->GetNumberOfTuples(); ++c)
    {
      for (int k = 0; k < a->GetNumberOfComponents(); ++k)
      {
        ASSERT_EQ(a->GetComponent(c, k), b->GetComponent(c, k)) << name << " " << c;
      }
    }
  }
  // Double values that float cannot hold: the same tiles up to rounding.
  vtkDataArray* a = f->GetCellData()->GetArray("RAPCornerCoordinates");
  vtkDataArray* b = d->GetCellData()->GetArray("RAPCornerCoordinates");
  vtkDataArray* sa = f->GetPointData()->GetArray("RAPSign");
  vtkDataArray* sb = d->GetPointData()->GetArray("RAPSign");
  int close = 0;
  for (vtkIdType c = 0; c < a->GetNumberOfTuples(); ++c)
  {
    double diff = 0.0;
    for (int k = 0; k < 6; ++k)
    {
      diff = std::max(diff, std::abs(a->GetComponent(c, k) - b->GetComponent(c, k)));
    }
    close += diff < 1e-3 ? 1 : 0;
  }
  EXPECT_GE(close, 0.99 * a->GetNumberOfTuples());
  for (vtkIdType p = 0; p < sa->GetNumberOfTuples(); ++p)
  {
    ASSERT_EQ(sa->GetComponent(p, 0), sb->GetComponent(p, 0));
  }
}

// A mesh saved with per-corner normals or texture coordinates (OBJ, many
// exporters) has its own points for each face: the filter welds them into
// one surface, and every output array must be the welded mesh's, point by
// point and cell by cell (a cell's corners are other point ids of the same
// vertices), with and without a salient curve.
TEST(RAPOrient, PointsOfEachFaceGiveTheTilesOfTheWeldedMesh)
{
  auto welded = ToPolyData(Torus(80, 32));
  AddPointField(welded, "FieldDirection", kTube);
  // The soup: three fresh points per triangle, in reverse order so that no
  // point id of the soup is its welded vertex's id; the field copied along.
  auto soup = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkDoubleArray> field;
  field->SetName("FieldDirection");
  field->SetNumberOfComponents(3);
  std::vector<vtkIdType> weldedPoint;
  vtkDataArray* weldedField = welded->GetPointData()->GetArray("FieldDirection");
  const vtkIdType nc = welded->GetNumberOfCells();
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < nc; ++c)
  {
    welded->GetCellPoints(c, ids);
    vtkIdType corners[3];
    for (int k = 0; k < 3; ++k)
    {
      corners[k] = 3 * (nc - 1 - c) + k;
    }
    cells->InsertNextCell(3, corners);
  }
  points->SetNumberOfPoints(3 * nc);
  field->SetNumberOfTuples(3 * nc);
  weldedPoint.resize(3 * nc);
  for (vtkIdType c = 0; c < nc; ++c)
  {
    welded->GetCellPoints(c, ids);
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType q = 3 * (nc - 1 - c) + k;
      weldedPoint[q] = ids->GetId(k);
      points->SetPoint(q, welded->GetPoint(ids->GetId(k)));
      field->SetTuple(q, weldedField->GetTuple(ids->GetId(k)));
    }
  }
  soup->SetPoints(points);
  soup->SetPolys(cells);
  soup->GetPointData()->AddArray(field);
  // A salient curve round the outer equator, as points between vertices.
  vtkSmartPointer<vtkPolyData> curve =
    ClosedPolyline(200, [](double a) { return Vec3(1.35 * std::cos(a), 1.35 * std::sin(a), 0.0); });
  for (bool withCurve : { false, true })
  {
    SCOPED_TRACE(withCurve ? "with a curve" : "no curve");
    auto run = [&](vtkPolyData* input) {
      vtkNew<vtkRAPOrient> orient;
      orient->SetRAPSize(0.1);
      if (withCurve)
      {
        orient->SetCurvesData(curve);
      }
      orient->SetInputData(input);
      orient->Update();
      auto out = vtkSmartPointer<vtkPolyData>::New();
      out->DeepCopy(orient->GetOutput());
      return out;
    };
    auto a = run(welded), b = run(soup);
    ASSERT_EQ(b->GetNumberOfCells(), nc);
    ASSERT_GT(a->GetNumberOfCells(), 0);
    // Welding numbers the vertices its own way, so the stripes' phases may
    // differ; the tiles' quality may not: as good as the welded mesh's.
    const Measured ma = Measure(a, 0.1), mb = Measure(b, 0.1);
    EXPECT_LT(mb.Singular, nc / 50);
    // Stripe windings continue a neighbour's tiles (rap::OrientedTiling), so
    // only a few cells stay singular, and which depends on the numbering.
    EXPECT_LE(std::abs(mb.Singular - ma.Singular), 4 + ma.Singular / 10)
      << "welded " << ma.Singular << ", soup " << mb.Singular;
    EXPECT_EQ(mb.WrongSlices, 0);
    EXPECT_LE(Quantile(mb.Angles, 0.5), 5.0);
    EXPECT_NEAR(Quantile(mb.Sizes, 0.5), 1.0, 0.15);
    // The copies of one vertex carry one direction and one sign.
    std::vector<vtkIdType> first(welded->GetNumberOfPoints(), -1);
    for (const char* name : { "RAPDirection", "RAPSign" })
    {
      vtkDataArray* y = b->GetPointData()->GetArray(name);
      ASSERT_NE(y, nullptr) << name;
      for (vtkIdType q = 0; q < 3 * nc; ++q)
      {
        vtkIdType& f = first[weldedPoint[q]];
        f = f < 0 ? q : f;
        for (int k = 0; k < y->GetNumberOfComponents(); ++k)
        {
          ASSERT_EQ(y->GetComponent(f, k), y->GetComponent(q, k)) << name << " " << q;
        }
      }
    }
    // Opposite motion across the curve, as on the welded mesh: the share of
    // cells just above the equator whose mirror cell below moves against them.
    auto oppositeShare = [](vtkPolyData* out) {
      vtkDataArray* motion = out->GetCellData()->GetArray("RAPMotion");
      const vtkIdType cells = out->GetNumberOfCells();
      std::vector<Vec3> centres(cells, Vec3::Zero());
      vtkNew<vtkIdList> corners;
      for (vtkIdType c = 0; c < cells; ++c)
      {
        out->GetCellPoints(c, corners);
        for (vtkIdType k = 0; k < corners->GetNumberOfIds(); ++k)
        {
          centres[c] += PointOf(out, corners->GetId(k)) / 3.0;
        }
      }
      int opposite = 0, pairs = 0;
      for (vtkIdType c = 0; c < cells; ++c)
      {
        const Vec3& x = centres[c];
        if (x.z() <= 0.0 || x.z() >= 0.05 || Vec3(x.x(), x.y(), 0).norm() < 1.2)
        {
          continue;
        }
        vtkIdType mirror = 0;
        for (vtkIdType d = 0; d < cells; ++d)
        {
          const Vec3 target(x.x(), x.y(), -x.z());
          mirror = (centres[d] - target).norm() < (centres[mirror] - target).norm() ? d : mirror;
        }
        Vec3 a, b;
        motion->GetTuple(c, a.data());
        motion->GetTuple(mirror, b.data());
        ++pairs;
        opposite += a.dot(b) < -0.5;
      }
      return pairs > 20 ? double(opposite) / pairs : -1.0;
    };
    if (withCurve)
    {
      const double share = oppositeShare(a);
      EXPECT_GE(share, 0.8);
      EXPECT_GE(oppositeShare(b), share - 0.05);
    }
  }
}

TEST(RAPOrient, FlowerPetalDirection)
{
  vtkNew<vtkRAPFlowerSource> flower;
  flower->OutputTrianglesOn();
  flower->Update();
  auto input = vtkSmartPointer<vtkPolyData>::New();
  input->ShallowCopy(flower->GetOutput());
  input->GetCellData()->RemoveArray("RAPCornerCoordinates");
  vtkNew<vtkRAPOrient> orient;
  orient->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "PetalDirection");
  auto out = RunOrient(orient, input);
  ASSERT_GT(out->GetNumberOfPoints(), 0);
  const Measured m = Measure(out, orient->GetUsedRAPSize());
  EXPECT_LE(Quantile(m.Angles, 0.5), 5.0);
  EXPECT_NEAR(Quantile(m.Sizes, 0.5), 1.0, 0.15);
  EXPECT_EQ(m.WrongSlices, 0);
}

// Bad input: one clear error each, an empty output, no crash.
class RAPOrientBadInput : public ::testing::Test
{
protected:
  void Expect(vtkPolyData* input, const std::string& message,
    const std::function<void(vtkRAPOrient*)>& setup = nullptr)
  {
    vtkNew<vtkRAPOrient> orient;
    MessageLog log(orient);
    if (setup)
    {
      setup(orient);
    }
    orient->SetInputData(input);
    orient->Update();
    EXPECT_TRUE(log.HasError(message)) << "wanted '" << message << "', got errors: '"
                                       << log.Errors << "' warnings: '" << log.Warnings << "'";
    EXPECT_EQ(orient->GetOutput()->GetNumberOfPoints(), 0);
  }
  vtkSmartPointer<vtkPolyData> Sphere()
  {
    auto s = ToPolyData(Icosphere(2));
    AddPointField(s, "FieldDirection", kLatitudes);
    return s;
  }
};

TEST_F(RAPOrientBadInput, MissingArray)
{
  auto s = ToPolyData(Icosphere(2));
  Expect(s, "no point field array 'FieldTensor' (nor 'FieldDirection')");
  auto named = Sphere();
  Expect(named, "no point field array 'Velocity'", [](vtkRAPOrient* o) {
    o->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Velocity");
  });
}

TEST_F(RAPOrientBadInput, WrongComponents)
{
  auto s = ToPolyData(Icosphere(2));
  vtkNew<vtkDoubleArray> two;
  two->SetName("FieldDirection");
  two->SetNumberOfComponents(2);
  two->SetNumberOfTuples(s->GetNumberOfPoints());
  two->Fill(1.0);
  s->GetPointData()->AddArray(two);
  Expect(s, "has 2 components; the field needs 3 (vectors), 6 or 9");
}

TEST_F(RAPOrientBadInput, NaNField)
{
  auto s = Sphere();
  s->GetPointData()->GetArray("FieldDirection")->SetComponent(5, 1, NAN);
  Expect(s, "NaN or infinite value at tuple 5");
}

TEST_F(RAPOrientBadInput, ZeroField)
{
  auto s = ToPolyData(Icosphere(2));
  AddPointField(s, "FieldDirection", [](const Vec3&) { return Vec3::Zero(); });
  Expect(s, "is zero (or normal to the surface, or isotropic) at every point");
  // Zero on one of two separate spheres: that part has no direction at all.
  MeshData two = Icosphere(2);
  const MeshData other = Icosphere(2);
  const int offset = static_cast<int>(two.Points.size());
  for (const Vec3& p : other.Points)
  {
    two.Points.push_back(p + Vec3(3.0, 0.0, 0.0));
  }
  for (const Triangle& t : other.Triangles)
  {
    two.Triangles.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
  }
  auto pair = ToPolyData(two);
  AddPointField(pair, "FieldDirection",
    [](const Vec3& p) { return p.x() > 1.5 ? Vec3(Vec3::Zero()) : kLatitudes(p); });
  Expect(pair, "is zero at every point of a connected part of the surface");
}

TEST(RAPOrient, ZeroFieldPointsTakeTheirNeighboursDirection)
{
  auto s = ToPolyData(Icosphere(3));
  vtkDataArray* field = AddPointField(s, "FieldDirection", kLatitudes);
  for (vtkIdType p : { 10, 20, 30 })
  {
    field->SetTuple3(p, 0.0, 0.0, 0.0);
  }
  vtkNew<vtkRAPOrient> orient;
  auto out = RunOrient(orient, s);
  ASSERT_GT(out->GetNumberOfPoints(), 0);
  EXPECT_EQ(orient->GetNumberOfFilledPoints(), 3);
  vtkDataArray* dir = out->GetPointData()->GetArray("RAPDirection");
  for (vtkIdType p : { 10, 20, 30 })
  {
    Vec3 d;
    dir->GetTuple(p, d.data());
    const Vec3 want = kLatitudes(PointOf(out, p)).normalized();
    EXPECT_GT(std::abs(d.dot(want)), 0.95) << p;
  }
}

// Two square sheets a fiftieth of an edge apart, the lower one shifted by
// half an edge along x, so that the vertex nearest to the middle of an upper
// edge along x lies on the lower sheet (as where a mesh's lips or eyelids
// nearly touch). A curve along the upper sheet's row y = 0.5, with or
// without the mesh location of its points (as vtkCrestLines writes them).
struct TwoSheets
{
  static constexpr int N = 10;
  vtkSmartPointer<vtkPolyData> Surface;
  vtkSmartPointer<vtkPolyData> Curve;

  static int Upper(int i, int j) { return j * (N + 1) + i; }

  explicit TwoSheets(bool located)
  {
    MeshData m;
    const double h = 1.0 / N;
    for (int sheet = 0; sheet < 2; ++sheet)
    {
      const int first = static_cast<int>(m.Points.size());
      for (int j = 0; j <= N; ++j)
      {
        for (int i = 0; i <= N; ++i)
        {
          m.Points.emplace_back(h * (i + 0.5 * sheet), h * j, -0.02 * h * sheet);
        }
      }
      auto id = [first](int i, int j) { return first + j * (N + 1) + i; };
      for (int j = 0; j < N; ++j)
      {
        for (int i = 0; i < N; ++i)
        {
          m.Triangles.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
          m.Triangles.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
        }
      }
    }
    this->Surface = ToPolyData(m);
    AddPointField(this->Surface, "FieldDirection", [](const Vec3&) { return Vec3(0, 1, 0); });

    // Points on the upper sheet's vertices (1, 5) ... (9, 5) and halfway
    // between them.
    this->Curve = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> points;
    vtkNew<vtkIdTypeArray> edge;
    edge->SetName("SurfaceEdge");
    edge->SetNumberOfComponents(2);
    vtkNew<vtkDoubleArray> weight;
    weight->SetName("SurfaceEdgeWeight");
    vtkNew<vtkCellArray> line;
    line->InsertNextCell(2 * (N - 2) + 1);
    for (int k = 0; k <= 2 * (N - 2); ++k)
    {
      const int i = 1 + k / 2;
      const bool middle = k % 2 == 1;
      points->InsertNextPoint(h * (i + (middle ? 0.5 : 0.0)), 0.5, 0.0);
      const vtkIdType ends[2] = { Upper(i, N / 2), Upper(middle ? i + 1 : i, N / 2) };
      edge->InsertNextTypedTuple(ends);
      weight->InsertNextValue(middle ? 0.5 : 0.0);
      line->InsertCellPoint(k);
    }
    this->Curve->SetPoints(points);
    this->Curve->SetLines(line);
    if (located)
    {
      this->Curve->GetPointData()->AddArray(edge);
      this->Curve->GetPointData()->AddArray(weight);
    }
  }

  // orient with curve (the sheets' own by default), RAP size 0.1, run on the sheets.
  vtkSmartPointer<vtkPolyData> Orient(vtkRAPOrient* orient, vtkPolyData* curve = nullptr) const
  {
    orient->SetCurvesData(curve ? curve : this->Curve.GetPointer());
    orient->SetRAPSize(0.1);
    return RunOrient(orient, this->Surface);
  }
};

TEST(RAPOrient, CurvesThatCarryTheirMeshLocationStayOnTheirSheet)
{
  TwoSheets sheets(true);
  vtkNew<vtkRAPOrient> orient;
  MessageLog log(orient);
  auto out = sheets.Orient(orient);
  ASSERT_TRUE(log.Errors.empty()) << log.Errors;
  EXPECT_EQ(log.Warnings, "");
  EXPECT_EQ(orient->GetNumberOfCurveGaps(), 0);
  ASSERT_GT(out->GetNumberOfPoints(), 0);
  // The curve as the upper sheet's edges from (1, 5) to (9, 5), each once.
  vtkPolyData* edges = orient->GetOutput(2);
  std::set<std::pair<vtkIdType, vtkIdType>> want, got;
  for (int i = 1; i < TwoSheets::N - 1; ++i)
  {
    want.emplace(TwoSheets::Upper(i, TwoSheets::N / 2), TwoSheets::Upper(i + 1, TwoSheets::N / 2));
  }
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < edges->GetNumberOfCells(); ++c)
  {
    edges->GetCellPoints(c, ids);
    ASSERT_EQ(ids->GetNumberOfIds(), 2);
    got.emplace(std::min(ids->GetId(0), ids->GetId(1)), std::max(ids->GetId(0), ids->GetId(1)));
  }
  EXPECT_EQ(got, want);
  EXPECT_EQ(edges->GetNumberOfCells(), static_cast<vtkIdType>(want.size()));
}

TEST(RAPOrient, ACurveThatJumpsBetweenSheetsIsSplitWithOneWarning)
{
  // Without its locations every second sample of the curve snaps to the
  // lower sheet, which no edge joins to the upper one: the curve is split at
  // each jump, and the filter says how often instead of failing.
  TwoSheets sheets(false);
  vtkNew<vtkRAPOrient> orient;
  MessageLog log(orient);
  auto out = sheets.Orient(orient);
  ASSERT_TRUE(log.Errors.empty()) << log.Errors;
  ASSERT_EQ(out->GetNumberOfPoints(), sheets.Surface->GetNumberOfPoints());
  const int gaps = orient->GetNumberOfCurveGaps();
  EXPECT_GE(gaps, TwoSheets::N - 2);
  EXPECT_TRUE(log.HasWarning("at " + std::to_string(gaps) + " places")) << log.Warnings;
  const std::string said = "could not be followed";
  const size_t first = log.Warnings.find(said);
  EXPECT_EQ(log.Warnings.find(said, first + 1), std::string::npos) << "one warning: " << log.Warnings;
  // Whatever stays of the curve runs along mesh edges of one sheet at a time.
  vtkPolyData* edges = orient->GetOutput(2);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < edges->GetNumberOfCells(); ++c)
  {
    edges->GetCellPoints(c, ids);
    EXPECT_EQ(ids->GetId(0) <= TwoSheets::Upper(TwoSheets::N, TwoSheets::N),
      ids->GetId(1) <= TwoSheets::Upper(TwoSheets::N, TwoSheets::N));
  }

  // Locations that do not fit the surface (a curve moved off it) are
  // ignored: the same result as without them.
  TwoSheets moved(true);
  vtkDataArray* edge = moved.Curve->GetPointData()->GetArray("SurfaceEdge");
  for (vtkIdType p = 0; p < edge->GetNumberOfTuples(); ++p)
  {
    edge->SetComponent(p, 0, edge->GetComponent(p, 0) + 1);
    edge->SetComponent(p, 1, edge->GetComponent(p, 1) + 1);
  }
  vtkNew<vtkRAPOrient> again;
  MessageLog log2(again);
  sheets.Orient(again, moved.Curve);
  EXPECT_TRUE(log2.Errors.empty()) << log2.Errors;
  EXPECT_EQ(again->GetNumberOfCurveGaps(), gaps);
}

// The field and the curves' mesh locations chosen with
// SetInputArrayToProcess under other names give exactly the output of the
// defaults (the locations matter here: without them the curve jumps sheets).
TEST(RAPOrient, RenamedInputArraysGiveTheSameOutput)
{
  TwoSheets sheets(true);
  vtkNew<vtkRAPOrient> byDefault;
  auto expected = sheets.Orient(byDefault);
  ASSERT_GT(expected->GetNumberOfPoints(), 0);
  ASSERT_EQ(byDefault->GetNumberOfCurveGaps(), 0);

  vtkNew<vtkPolyData> surface;
  surface->CopyStructure(sheets.Surface);
  vtkNew<vtkDoubleArray> flow;
  flow->DeepCopy(sheets.Surface->GetPointData()->GetArray("FieldDirection"));
  flow->SetName("Flow");
  surface->GetPointData()->AddArray(flow);
  vtkNew<vtkPolyData> curve;
  curve->CopyStructure(sheets.Curve);
  for (const char* name : { "SurfaceEdge", "SurfaceEdgeWeight" })
  {
    vtkSmartPointer<vtkDataArray> copy =
      vtk::TakeSmartPointer(sheets.Curve->GetPointData()->GetArray(name)->NewInstance());
    copy->DeepCopy(sheets.Curve->GetPointData()->GetArray(name));
    copy->SetName(std::string(name) == "SurfaceEdge" ? "Where" : "How far");
    curve->GetPointData()->AddArray(copy);
  }
  auto run = [&](const std::function<void(vtkRAPOrient*)>& names) {
    vtkNew<vtkRAPOrient> orient;
    MessageLog log(orient);
    orient->SetCurvesData(curve);
    orient->SetRAPSize(0.1);
    orient->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Flow");
    names(orient);
    vtkSmartPointer<vtkPolyData> out = RunOrient(orient, surface);
    EXPECT_TRUE(log.Errors.empty()) << log.Errors;
    return std::make_pair(out, orient->GetNumberOfCurveGaps());
  };
  const auto byName = run([](vtkRAPOrient* o) {
    o->SetInputArrayToProcess(1, 1, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Where");
    o->SetSurfaceEdgeWeightArrayName("How far"); // forwards to input array 2
    EXPECT_STREQ(o->GetSurfaceEdgeArrayName(), "Where");
  });
  ASSERT_EQ(byName.second, 0);
  vtkPolyData* out = byName.first;
  for (vtkDataSetAttributes* a : { static_cast<vtkDataSetAttributes*>(expected->GetPointData()),
         static_cast<vtkDataSetAttributes*>(expected->GetCellData()) })
  {
    vtkDataSetAttributes* b = a == expected->GetPointData()
                                ? static_cast<vtkDataSetAttributes*>(out->GetPointData())
                                : out->GetCellData();
    for (const char* name : { "RAPDirection",
           "RAPSign",
           "RegionId",
           "RAPCornerCoordinates",
           "RAPSlice",
           "RAPSingular",
           "RAPMotion" })
    {
      vtkDataArray* x = a->GetArray(name);
      if (!x)
      {
        continue;
      }
      vtkDataArray* y = b->GetArray(name);
      ASSERT_NE(y, nullptr) << name;
      ASSERT_EQ(x->GetNumberOfValues(), y->GetNumberOfValues()) << name;
      for (vtkIdType i = 0; i < x->GetNumberOfValues(); ++i)
      {
        ASSERT_EQ(x->GetVariantValue(i), y->GetVariantValue(i)) << name << " " << i;
      }
    }
  }
  // The default names find no locations on these curves: they jump sheets.
  EXPECT_GT(run([](vtkRAPOrient*) {}).second, 0);
}

// A curve location array of the wrong shape is one error line naming the
// stage, the array and its input index.
TEST_F(RAPOrientBadInput, MisshapenCurveLocations)
{
  TwoSheets sheets(true);
  vtkNew<vtkDoubleArray> three;
  three->SetName("SurfaceEdge");
  three->SetNumberOfComponents(3);
  three->SetNumberOfTuples(sheets.Curve->GetNumberOfPoints());
  three->Fill(0.0);
  sheets.Curve->GetPointData()->AddArray(three); // replaces the 2-component one
  Expect(sheets.Surface,
    "vtkRAPOrient: the salient curves' point array 'SurfaceEdge' has 3 components; expected 2 "
    "(input array 1, SurfaceEdge)",
    [&](vtkRAPOrient* o) { o->SetCurvesData(sheets.Curve); });
}

TEST(RAPOrient, NonManifoldEdgeIsSplitAndTiled)
{
  // A fin: a third triangle on the interior edge (1, 4) of a plane. Any
  // viewer shows it; the orientation splits the edge into two sheets, says
  // so, and tiles both, with one output tuple per input point and cell.
  auto s = ToPolyData(PlaneGrid(2));
  vtkPoints* points = s->GetPoints();
  const vtkIdType extra = points->InsertNextPoint(0.5, 0.5, 1.0);
  const vtkIdType fin[3] = { 1, 4, extra };
  s->GetPolys()->InsertNextCell(3, fin);
  // Along y: tangent to the plane and to the fin (in x = 0.5).
  AddPointField(s, "FieldDirection", [](const Vec3&) { return Vec3(0, 1, 0); });
  vtkNew<vtkRAPOrient> orient;
  MessageLog log(orient);
  orient->SetRAPSize(0.25);
  auto out = RunOrient(orient, s);
  EXPECT_TRUE(log.Errors.empty()) << log.Errors;
  EXPECT_TRUE(log.HasWarning("non-manifold edge")) << log.Warnings;
  ASSERT_EQ(out->GetNumberOfPoints(), s->GetNumberOfPoints());
  ASSERT_EQ(out->GetNumberOfCells(), s->GetNumberOfCells());
  vtkDataArray* motion = out->GetCellData()->GetArray("RAPMotion");
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    Vec3 m;
    motion->GetTuple(c, m.data());
    EXPECT_NEAR(std::abs(m.y()), 1.0, 1e-6) << c; // every cell, the fin too, moves along y
  }
}

TEST_F(RAPOrientBadInput, BadParameters)
{
  Expect(Sphere(), "symmetry must be 1, 2 or 4, not 3", [](vtkRAPOrient* o) { o->SetSymmetry(3); });
  Expect(Sphere(), "boundary turn 90 degrees is not a multiple of 180",
    [](vtkRAPOrient* o) { o->SetBoundaryTurn(90.0); });
  auto tensors = ToPolyData(Icosphere(2));
  AddPointField(tensors, "FieldTensor", kLatitudes, 9);
  Expect(tensors, "holds tensors, whose lines have no sign", [](vtkRAPOrient* o) { o->SetSymmetry(1); });
  Expect(Sphere(), "quad-cell tiling was asked for, but the surface has no quads",
    [](vtkRAPOrient* o) { o->SetTilingModeToQuadCells(); });
}

TEST_F(RAPOrientBadInput, CurveFarFromTheSurface)
{
  vtkNew<vtkPolyData> curve;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0.0, 0.0, 1.0);
  points->InsertNextPoint(0.0, 0.0, 3.0);
  vtkNew<vtkCellArray> line;
  const vtkIdType ids[2] = { 0, 1 };
  line->InsertNextCell(2, ids);
  curve->SetPoints(points);
  curve->SetLines(line);
  // The distance, the limit and the share, as vtkTensorFieldPropagate says it.
  for (const char* said : { "from the surface, farther than the tolerance ",
         " (CurveTolerance 0.02 of the bounding-box diagonal)" })
  {
    Expect(Sphere(), said, [&](vtkRAPOrient* o) {
      o->SetCurvesData(curve);
      o->SetCurveTolerance(0.02);
    });
  }
}

TEST_F(RAPOrientBadInput, EmptyMesh)
{
  vtkNew<vtkPolyData> empty;
  Expect(empty, "the mesh is empty");
}

// ReuseMesh (on here): on a scanned-looking surface with hundreds of crest lines, an
// update after the curves and the field changed (a crest line removed, the
// rest without their mesh locations, so snapped through the kept index, and
// the field propagated again: a new vtkPolyData on the same points and
// cells) reuses the kept mesh and gives bit for bit what a fresh filter
// gives; a change of the points or ReuseMesh off builds it again.
TEST(RAPOrient, ReusedMeshGivesAFreshFiltersOutput)
{
  vtkSmartPointer<vtkPolyData> input = MakeShape(Shape::ScannedOrganic, 6000);
  vtkNew<vtkCrestLines> crests;
  crests->SetInputData(input);
  crests->Update();
  vtkNew<vtkPolyData> curvesA;
  curvesA->DeepCopy(crests->GetOutput());
  ASSERT_GT(curvesA->GetNumberOfLines(), 20);
  // Curves B: all lines but the first, without their mesh locations.
  vtkSmartPointer<vtkPolyData> curvesB = WithoutFirstLine(curvesA, false);
  auto field = [&](vtkPolyData* curves) {
    vtkNew<vtkTensorFieldPropagate> propagate;
    propagate->SetInputData(input);
    propagate->SetCurvesData(curves);
    propagate->Update();
    vtkSmartPointer<vtkPolyData> out = vtkSmartPointer<vtkPolyData>::New();
    out->ShallowCopy(propagate->GetOutput());
    return out;
  };
  vtkSmartPointer<vtkPolyData> fieldA = field(curvesA), fieldB = field(curvesB);
  ASSERT_EQ(fieldA->GetPoints(), input->GetPoints());
  auto run = [&](vtkRAPOrient* orient, vtkPolyData* surface, vtkPolyData* curves) {
    MessageLog log(orient);
    orient->SetInputData(surface);
    orient->SetCurvesData(curves);
    orient->SetRAPSize(0.05);
    orient->Modified(); // runs even where nothing changed (after ReleaseCache)
    orient->Update();
    EXPECT_TRUE(log.Errors.empty()) << log.Errors;
    vtkSmartPointer<vtkPolyData> out[3];
    for (int port = 0; port < 3; ++port)
    {
      out[port] = vtkSmartPointer<vtkPolyData>::New();
      out[port]->DeepCopy(orient->GetOutput(port));
    }
    return std::vector<vtkSmartPointer<vtkPolyData>>(out, out + 3);
  };
  auto fresh = [&](vtkPolyData* surface, vtkPolyData* curves) {
    vtkNew<vtkRAPOrient> orient;
    return run(orient, surface, curves);
  };
  auto expectFresh = [&](const std::vector<vtkSmartPointer<vtkPolyData>>& got,
                       vtkPolyData* surface,
                       vtkPolyData* curves,
                       const std::string& what) {
    const std::vector<vtkSmartPointer<vtkPolyData>> want = fresh(surface, curves);
    for (int port = 0; port < 3; ++port)
    {
      ExpectSameBits(got[port], want[port], what + ", port " + std::to_string(port));
    }
  };
  vtkNew<vtkRAPOrient> kept;
  EXPECT_FALSE(kept->GetReuseMesh()); // off by default (the kept mesh's memory)
  kept->ReuseMeshOn();
  const auto a = run(kept, fieldA, curvesA);
  EXPECT_FALSE(kept->GetMeshReused());
  ASSERT_GT(a[0]->GetNumberOfCells(), 0);
  ASSERT_GT(kept->GetNumberOfRegions(), 1);
  const auto b = run(kept, fieldB, curvesB);
  EXPECT_TRUE(kept->GetMeshReused());
  expectFresh(b, fieldB, curvesB, "curve edit");
  const auto again = run(kept, fieldA, curvesA);
  EXPECT_TRUE(kept->GetMeshReused());
  for (int port = 0; port < 3; ++port)
  {
    ExpectSameBits(again[port], a[port], "back to the first curves, port " + std::to_string(port));
  }
  // The points move (the same object, modified): built again.
  vtkPoints* points = input->GetPoints();
  double p[3];
  points->GetPoint(0, p);
  p[0] += 1e-3;
  points->SetPoint(0, p);
  points->Modified();
  const auto moved = run(kept, fieldA, curvesA);
  EXPECT_FALSE(kept->GetMeshReused());
  expectFresh(moved, fieldA, curvesA, "moved point");
  kept->SetReuseMesh(false);
  run(kept, fieldA, curvesA);
  EXPECT_FALSE(kept->GetMeshReused());
  run(kept, fieldA, curvesA);
  EXPECT_FALSE(kept->GetMeshReused());
  // On again: the first update builds, the next reuses; ReleaseCache forgets.
  kept->SetReuseMesh(true);
  run(kept, fieldA, curvesA);
  EXPECT_FALSE(kept->GetMeshReused());
  run(kept, fieldB, curvesB);
  EXPECT_TRUE(kept->GetMeshReused());
  kept->ReleaseCache();
  const auto released = run(kept, fieldB, curvesB);
  EXPECT_FALSE(kept->GetMeshReused());
  expectFresh(released, fieldB, curvesB, "after ReleaseCache");
}

namespace
{
// Per region of the output's RegionId: its area and its perimeter (the length
// of the mesh edges it shares with other regions), over the output's faces.
void MeasureOutputRegions(
  vtkPolyData* out, std::vector<double>& area, std::vector<double>& perimeter)
{
  vtkDataArray* ids = out->GetCellData()->GetArray("RegionId");
  ASSERT_NE(ids, nullptr);
  PolyDataMesh built;
  std::string error;
  ASSERT_TRUE(built.Build(out, error)) << error;
  const SurfaceMesh& mesh = built.Mesh;
  auto region = [&](int f) { return static_cast<int>(ids->GetComponent(built.FaceCell[f], 0)); };
  area.assign(static_cast<int>(ids->GetRange()[1]) + 1, 0.0);
  perimeter.assign(area.size(), 0.0);
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    area[region(f)] += mesh.FaceArea(f);
    for (int k = 0; k < 3; ++k)
    {
      const int h = 3 * f + k;
      const int t = mesh.Twin(h);
      if (t >= 0 && region(SurfaceMesh::FaceOf(t)) != region(f))
      {
        perimeter[region(f)] += (mesh.Point(mesh.To(h)) - mesh.Point(mesh.From(h))).norm();
      }
    }
  }
}
}

// On a scanned-looking surface (bumpy, noisy, subdivided, hundreds of crest
// lines, tiles ten edges long as in a 1080p picture), cuts from the many close
// curve ends leave pockets of a few cells between a curve and a cut, which the
// joins of small regions keep where joining them takes the curve's turn away.
// No region is left smaller than a quarter of the minimum area or narrower
// than a third of the minimum width (the sizes below which a region cannot
// show a pattern, joined whatever that costs; 120 of 137 regions were, before
// that rule), while without any joins such regions are there, and most of
// the curve length keeps its turn.
TEST(RAPOrient, NoRegionIsTooSmallToShowAPatternOnAScannedSurface)
{
  vtkSmartPointer<vtkPolyData> input = MakeShape(Shape::ScannedOrganic, 20000);
  vtkNew<vtkCrestLines> crests;
  crests->SetInputData(input);
  vtkNew<vtkTensorFieldPropagate> propagate;
  propagate->SetInputData(input);
  propagate->SetCurvesConnection(crests->GetOutputPort());
  propagate->Update();
  ASSERT_GT(crests->GetOutput()->GetNumberOfLines(), 100);
  // Tiles ten mean edges long.
  PolyDataMesh surface;
  std::string error;
  ASSERT_TRUE(surface.Build(input, error)) << error;
  const double tile = 10.0 * surface.Mesh.MeanEdgeLength();
  auto run = [&](double minimumArea, double minimumWidth, std::vector<double>& area,
               std::vector<double>& perimeter) {
    vtkNew<vtkRAPOrient> orient;
    orient->SetInputConnection(propagate->GetOutputPort());
    orient->SetCurvesConnection(crests->GetOutputPort());
    orient->SetRAPSize(tile);
    orient->SetMinimumRegionArea(minimumArea);
    orient->SetMinimumRegionWidth(minimumWidth);
    orient->Update();
    MeasureOutputRegions(orient->GetOutput(), area, perimeter);
    EXPECT_EQ(static_cast<int>(area.size()), orient->GetNumberOfRegions());
    return orient->GetBoundaryAgreement();
  };
  auto tooSmall = [&](const std::vector<double>& area, const std::vector<double>& perimeter) {
    int count = 0;
    for (size_t r = 0; r < area.size(); ++r)
    {
      const double width = perimeter[r] > 0.0 ? 2.0 * area[r] / perimeter[r] : HUGE_VAL;
      count += area[r] > 0.0 && (area[r] < 0.25 * tile * tile || width < 0.1 * tile);
    }
    return count;
  };
  std::vector<double> area, perimeter;
  run(0.0, 0.0, area, perimeter);
  const int unjoined = tooSmall(area, perimeter);
  EXPECT_GT(unjoined, 10);
  // The defaults: one tile, 0.3 tiles.
  const double agreement = run(1.0, 0.3, area, perimeter);
  EXPECT_EQ(tooSmall(area, perimeter), 0) << "of " << area.size() << " regions; without joins "
                                          << unjoined;
  // Measured: 0.82 (0.96 with the pockets kept as regions of their own:
  // their curve edges are a seventh of the curve length here).
  EXPECT_GE(agreement, 0.75);
}
