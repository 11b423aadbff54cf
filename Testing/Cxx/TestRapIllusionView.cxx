// The default picture of a mesh: the camera (rap::ChooseView, the axis views,
// the silhouette framing) and every field type through vtkRAPIllusion.
// Shapes are generated: a flat blade, a plate lying flat, an elongated
// animal-like body on legs, a statue-like figure with a clear up axis. The
// pictures are decoded (band classes, motion direction), not only counted.
#include "rapMath.h"
#include "rapItemBuffer.h"
#include "rapPatterns.h"
#include "rapTestImages.h"
#include "rapTestMeshes.h"
#include "rapTestPolyData.h"
#include "rapTestShapes.h"
#include "rapViewSelection.h"
#include "vtkRAPIllusion.h"
#include "vtkRAPMapper.h"
#include "vtkRAPPatternSource.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPlaneSource.h"
#include "vtkDoubleArray.h"
#include "vtkTriangleFilter.h"
#include "vtkSphereSource.h"
#include "vtkCellLocator.h"
#include "vtkPolyData.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

using namespace rap;
using namespace rap::test;

namespace
{
constexpr double kPi = rap::Pi;

struct Part
{
  Vec3 Centre;
  Vec3 Axes;
};

// Ellipsoids, one component each (a body on legs is several), apart from
// each other.
MeshData Parts(const std::vector<Part>& parts, int level = 3)
{
  MeshData mesh;
  for (const Part& part : parts)
  {
    MeshData e = Ellipsoid(level, part.Axes.x(), part.Axes.y(), part.Axes.z());
    const int offset = static_cast<int>(mesh.Points.size());
    for (const Vec3& p : e.Points)
    {
      mesh.Points.push_back(p + part.Centre);
    }
    for (Triangle t : e.Triangles)
    {
      for (int& v : t)
      {
        v += offset;
      }
      mesh.Triangles.push_back(t);
    }
  }
  return mesh;
}

// A thin blade standing in the YZ plane: seen along -Z it is a strip.
MeshData Blade()
{
  return Parts({ { Vec3(0, 0, 0), Vec3(0.04, 1.0, 0.35) } }, 4);
}
// A plate lying flat (thin along Y): only views from above show its face.
MeshData LyingPlate()
{
  return Parts({ { Vec3(0, 0, 0), Vec3(1.0, 0.04, 0.7) } }, 4);
}
// A four-legged body along Z with a head: seen along -Z it is end-on.
MeshData Animal()
{
  std::vector<Part> parts = { { Vec3(0, 0, 0), Vec3(0.4, 0.35, 1.2) },
    { Vec3(0, 0.35, 1.55), Vec3(0.22, 0.22, 0.3) } };
  for (double x : { -0.25, 0.25 })
  {
    for (double z : { -0.8, 0.8 })
    {
      parts.push_back({ Vec3(x, -0.8, z), Vec3(0.09, 0.4, 0.09) });
    }
  }
  return Parts(parts);
}
// A standing figure: body, head, a plinth; +Y up, wider than deep.
MeshData Statue()
{
  return Parts({ { Vec3(0, 0, 0), Vec3(0.45, 1.0, 0.25) }, { Vec3(0, 1.32, 0), Vec3(0.25, 0.28, 0.25) },
    { Vec3(0, -1.2, 0), Vec3(0.6, 0.15, 0.4) } });
}

ViewScene SceneOf(const MeshData& mesh)
{
  ViewScene scene;
  scene.Points.assign(mesh.Points.begin(), mesh.Points.end());
  for (const Triangle& t : mesh.Triangles)
  {
    scene.Triangles.push_back({ t[0], t[1], t[2] });
  }
  return scene;
}

// The mesh with every face's own points where its neighbour's normal parts
// from its own by more than 45 degrees (a box: one set of points per side),
// as a flat-shaded model with per-face normals comes in an OBJ or STL file.
MeshData SplitAtCreases(const MeshData& mesh)
{
  MeshData split;
  std::map<std::pair<int, std::array<long, 3>>, int> ids;
  for (const Triangle& t : mesh.Triangles)
  {
    const Vec3 n = (mesh.Points[t[1]] - mesh.Points[t[0]])
                     .cross(mesh.Points[t[2]] - mesh.Points[t[0]])
                     .normalized();
    // Normals within 45 degrees of one axis direction share points.
    int axis = 0;
    n.cwiseAbs().maxCoeff(&axis);
    std::array<long, 3> key = { 0, 0, 0 };
    key[axis] = n[axis] > 0.0 ? 1 : -1;
    Triangle u;
    for (int k = 0; k < 3; ++k)
    {
      auto it = ids.emplace(std::make_pair(t[k], key), static_cast<int>(split.Points.size()));
      if (it.second)
      {
        split.Points.push_back(mesh.Points[t[k]]);
      }
      u[k] = it.first->second;
    }
    split.Triangles.push_back(u);
  }
  return split;
}

// Dense candidates for the brute force: every 10 degrees of azimuth and elevation.
std::vector<ViewDirection> DenseCandidates()
{
  std::vector<ViewDirection> views;
  for (int e = 0; e <= 60; e += 10)
  {
    for (int a = 0; a < 360; a += 10)
    {
      views.push_back(TurnedView(a, e));
    }
  }
  return views;
}

// The illusion's picture settings for the decoding tests: no shading (band
// colours are exact), a plain grey background.
void PictureSettings(vtkRAPIllusion* illusion, int width, int height)
{
  illusion->SetImageSize(width, height);
  illusion->SetRAPSize(12.0);
  illusion->SetShadingMode(vtkRAPMapper::NONE);
  illusion->SetBackgroundFlow(false);
}

// The box of the pixels that show RAP bands, as shares of the width and height.
void BandBox(const RGBImage& image, double& width, double& height, double& covered)
{
  int x0 = image.Width, x1 = -1, y0 = image.Height, y1 = -1;
  size_t count = 0;
  const auto& colours = PatternStyle().Colours;
  for (int y = 0; y < image.Height; ++y)
  {
    for (int x = 0; x < image.Width; ++x)
    {
      if (ClassifyBand(image.At(x, y), colours, 60.0) >= 0)
      {
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
        ++count;
      }
    }
  }
  width = x1 >= x0 ? (x1 - x0 + 1.0) / image.Width : 0.0;
  height = y1 >= y0 ? (y1 - y0 + 1.0) / image.Height : 0.0;
  covered = static_cast<double>(count) / (static_cast<double>(image.Width) * image.Height);
}

// What the picture shows, pixel by pixel: the processed mesh rasterised
// with the illusion's camera.
struct PictureItems
{
  Eigen::Matrix4d Matrix;
  std::vector<Eigen::Vector3d> Points;
  std::vector<std::array<int, 3>> Triangles;
  std::vector<vtkIdType> CellOf;
  ItemBuffer Buffer;
};

void RasterizeProcessedMesh(vtkRAPIllusion* illusion, int w, int h, PictureItems& items)
{
  vtkPolyData* mesh = illusion->GetProcessedMesh();
  vtkMatrix4x4* composite =
    illusion->GetCamera()->GetCompositeProjectionTransformMatrix(static_cast<double>(w) / h, -1, 1);
  items.Matrix = ItemBuffer::Matrix(composite->GetData());
  items.Points.resize(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    mesh->GetPoint(i, items.Points[i].data());
  }
  vtkNew<vtkIdList> cell;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    mesh->GetCellPoints(c, cell);
    for (vtkIdType k = 2; k < cell->GetNumberOfIds(); ++k)
    {
      items.Triangles.push_back({ static_cast<int>(cell->GetId(0)),
        static_cast<int>(cell->GetId(k - 1)), static_cast<int>(cell->GetId(k)) });
      items.CellOf.push_back(c);
    }
  }
  items.Buffer.Rasterize(w, h, ItemBuffer::Project(items.Points, items.Matrix, w, h), items.Triangles);
}

// Share of the surface's pixels (two pixels in from its silhouette) that show
// the neutral grey of cells without a pattern (shading off: exact colours).
double GreyShare(vtkRAPIllusion* illusion, const RGBImage& image)
{
  PictureItems items;
  RasterizeProcessedMesh(illusion, image.Width, image.Height, items);
  size_t surface = 0, grey = 0;
  for (int y = 2; y + 2 < image.Height; ++y)
  {
    for (int x = 2; x + 2 < image.Width; ++x)
    {
      bool inside = true;
      for (int d = -2; d <= 2 && inside; ++d)
      {
        inside = items.Buffer.Item(x + d, y) >= 0 && items.Buffer.Item(x, y + d) >= 0;
      }
      if (!inside)
      {
        continue;
      }
      const std::uint8_t* p = image.At(x, y);
      ++surface;
      grey += std::abs(p[0] - 128) <= 3 && std::abs(p[1] - 128) <= 3 && std::abs(p[2] - 128) <= 3;
    }
  }
  return surface ? static_cast<double>(grey) / surface : 1.0;
}

// Decoded motion of the picture against the motion the processed mesh
// claims (cell RAPMotion, projected with the illusion's camera): the angle
// errors in degrees of every block that decodes clearly.
std::vector<double> MotionErrors(vtkRAPIllusion* illusion, const RGBImage& image, int block)
{
  vtkPolyData* mesh = illusion->GetProcessedMesh();
  vtkDataArray* motion = mesh->GetCellData()->GetArray("RAPMotion");
  std::vector<double> errors;
  if (!motion)
  {
    ADD_FAILURE() << "no RAPMotion";
    return errors;
  }
  const int w = image.Width, h = image.Height;
  PictureItems items;
  RasterizeProcessedMesh(illusion, w, h, items);
  const Eigen::Matrix4d& matrix = items.Matrix;
  const std::vector<Eigen::Vector3d>& points = items.Points;
  const std::vector<std::array<int, 3>>& triangles = items.Triangles;
  const std::vector<vtkIdType>& cellOf = items.CellOf;
  const ItemBuffer& buffer = items.Buffer;
  const double eps = 1e-3 * mesh->GetLength();
  for (int by = 0; by + block <= h; by += block)
  {
    for (int bx = 0; bx + block <= w; bx += block)
    {
      const Motion m = DecodeMotion(image, bx, by, bx + block, by + block, PatternStyle().Colours);
      const int item = buffer.Item(bx + block / 2, by + block / 2);
      if (m.Pairs < block * block / 2 || m.Strength < 0.02 || item < 0)
      {
        continue;
      }
      // The same cell all over the block's middle: no tile border, no curve.
      const vtkIdType c = cellOf[item];
      double d[3];
      motion->GetTuple(c, d);
      const Eigen::Vector3d p =
        (points[triangles[item][0]] + points[triangles[item][1]] + points[triangles[item][2]]) / 3.0;
      const auto a = ItemBuffer::ProjectPoint(p, matrix, w, h);
      const auto b = ItemBuffer::ProjectPoint(p + eps * Eigen::Vector3d(d[0], d[1], d[2]), matrix, w, h);
      const Eigen::Vector2d s = (b.Position - a.Position).head<2>();
      if (s.norm() < 0.3 * eps * w / mesh->GetLength())
      {
        continue; // the motion points at the viewer: nothing to decode
      }
      errors.push_back(AngleDifference(m.Angle, std::atan2(s.y(), s.x())) * 180.0 / kPi);
    }
  }
  return errors;
}
}

TEST(ViewSelection, AxisViewsLookAlongTheirAxisWithTheirUp)
{
  struct Expected
  {
    const char* Name;
    Eigen::Vector3d Direction, Up;
  };
  const Expected expected[] = { { "-z", { 0, 0, -1 }, { 0, 1, 0 } }, { "+z", { 0, 0, 1 }, { 0, 1, 0 } },
    { "-x", { -1, 0, 0 }, { 0, 1, 0 } }, { "+x", { 1, 0, 0 }, { 0, 1, 0 } },
    { "-y", { 0, -1, 0 }, { 0, 0, 1 } }, { "+y", { 0, 1, 0 }, { 0, 0, -1 } } };
  for (const Expected& e : expected)
  {
    ViewAxis axis;
    ASSERT_TRUE(ParseViewAxis(e.Name, axis)) << e.Name;
    EXPECT_STREQ(ViewAxisName(axis), e.Name);
    const ViewDirection view = AxisView(axis);
    EXPECT_EQ(view.Direction, e.Direction) << e.Name;
    EXPECT_EQ(view.Up, e.Up) << e.Name;
  }
  ViewAxis axis;
  EXPECT_TRUE(ParseViewAxis("AUTO", axis));
  EXPECT_EQ(axis, ViewAxis::Auto);
  EXPECT_FALSE(ParseViewAxis("z", axis));
  EXPECT_FALSE(ParseViewAxis("top", axis));
}

TEST(ViewSelection, TurnedViewsAreVTKsAzimuthAndElevation)
{
  for (double azimuth : { 0.0, 30.0, 135.0, -60.0 })
  {
    for (double elevation : { 0.0, 20.0, 60.0 })
    {
      vtkNew<vtkCamera> camera;
      camera->SetPosition(0, 0, 1);
      camera->SetFocalPoint(0, 0, 0);
      camera->SetViewUp(0, 1, 0);
      camera->Azimuth(azimuth);
      camera->Elevation(elevation);
      camera->OrthogonalizeViewUp();
      const ViewDirection view = TurnedView(azimuth, elevation);
      Eigen::Vector3d d, up;
      camera->GetDirectionOfProjection(d.data());
      camera->GetViewUp(up.data());
      EXPECT_LT((view.Direction - d).norm(), 1e-9) << azimuth << " " << elevation;
      EXPECT_LT((view.Up - up).norm(), 1e-9) << azimuth << " " << elevation;
    }
  }
}

TEST(ViewSelection, FramingFillsTheLimitingDimension)
{
  for (const MeshData& mesh : { Blade(), Animal(), Statue(), LyingPlate() })
  {
    const std::vector<Eigen::Vector3d> points(mesh.Points.begin(), mesh.Points.end());
    for (const ViewDirection& view :
      { AxisView(ViewAxis::MinusZ), AxisView(ViewAxis::PlusX), TurnedView(40, 20),
        AxisView(ViewAxis::MinusY) })
    {
      for (double aspect : { 16.0 / 9.0, 1.0, 0.6 })
      {
        const ViewFrame frame = FrameSilhouette(points, view, 30.0, aspect, 0.85);
        EXPECT_NEAR(frame.Fill, 0.85, 1e-4);
        EXPECT_NEAR((frame.FocalPoint - frame.Position).norm(), frame.Distance, 1e-9);
        // The projection, independently: centred, 85 % of the limiting side.
        const Eigen::Matrix4d matrix =
          ViewMatrix(frame.Position, view, 30.0, aspect, points.front(), 10.0);
        double lo[2] = { 1e9, 1e9 }, hi[2] = { -1e9, -1e9 };
        for (const Eigen::Vector3d& p : points)
        {
          const ItemBuffer::ScreenPoint s = ItemBuffer::ProjectPoint(p, matrix, 2, 2);
          ASSERT_TRUE(s.Valid);
          for (int k = 0; k < 2; ++k)
          {
            lo[k] = std::min(lo[k], s.Position[k] - 1.0);
            hi[k] = std::max(hi[k], s.Position[k] - 1.0);
          }
        }
        EXPECT_NEAR(lo[0] + hi[0], 0.0, 1e-3);
        EXPECT_NEAR(lo[1] + hi[1], 0.0, 1e-3);
        EXPECT_NEAR(std::max(hi[0] - lo[0], hi[1] - lo[1]) / 2.0, 0.85, 1e-3);
      }
    }
  }
}

TEST(ViewSelection, AutomaticViewIsNearTheBruteForceBest)
{
  ViewOptions fine;
  fine.Resolution = 320;
  const struct
  {
    const char* Name;
    MeshData Mesh;
  } shapes[] = { { "blade", Blade() }, { "plate", LyingPlate() }, { "animal", Animal() },
    { "statue", Statue() } };
  for (const auto& shape : shapes)
  {
    const ViewScene scene = SceneOf(shape.Mesh);
    const ViewScore chosen = ChooseView(scene, AutomaticViewCandidates());
    std::vector<ViewScore> all;
    ChooseView(scene, DenseCandidates(), fine, SequentialFor, &all);
    double best = 0.0;
    for (const ViewScore& s : all)
    {
      best = std::max(best, s.Score);
    }
    const double score = ScoreView(scene, chosen.View, fine).Score;
    EXPECT_GE(score, 0.95 * best) << shape.Name;
    const Eigen::Vector3d& d = chosen.View.Direction;
    if (std::string(shape.Name) == "blade")
    {
      EXPECT_GT(std::abs(d.x()), 0.85) << "the blade's face, not its edge";
    }
    else if (std::string(shape.Name) == "plate")
    {
      EXPECT_EQ(chosen.View.Elevation, 60.0) << "from above, where the face shows";
    }
    else if (std::string(shape.Name) == "animal")
    {
      EXPECT_GT(std::abs(d.x()), 0.7) << "from the side, not end-on";
    }
    else
    {
      EXPECT_LE(chosen.View.Elevation, 20.0) << "a standing figure seen standing";
      EXPECT_GT(std::abs(d.z()), 0.8) << "from the front or the back, not the side";
    }
    // The model's up axis stays up on screen.
    EXPECT_GT(chosen.View.Up.y(), 0.49) << shape.Name;
  }
}

TEST(ViewSelection, SalientCurvesDecideBetweenFrontAndBack)
{
  // A sphere: every direction shows the same area. A ring of curves on its
  // +Z side makes the view from +Z (looking along -Z) the best; on its -Z
  // side, the view from -Z.
  for (double side : { 1.0, -1.0 })
  {
    ViewScene scene = SceneOf(Icosphere(3));
    for (int k = 0; k < 32; ++k)
    {
      const double a = 2 * kPi * k / 32, b = 2 * kPi * (k + 1) / 32;
      const double r = 0.6, z = side * std::sqrt(1 - r * r);
      scene.Curves.push_back({ Eigen::Vector3d(r * std::cos(a), r * std::sin(a), z),
        Eigen::Vector3d(r * std::cos(b), r * std::sin(b), z) });
    }
    std::vector<ViewScore> all;
    const ViewScore chosen = ChooseView(scene, AutomaticViewCandidates(), ViewOptions(), SequentialFor, &all);
    EXPECT_LT(chosen.View.Direction.z() * side, -0.9) << side;
    EXPECT_GT(chosen.Curves, 0.7);
    // The opposite view sees none of the ring.
    EXPECT_LT(ScoreView(scene, AxisView(side > 0 ? ViewAxis::PlusZ : ViewAxis::MinusZ)).Curves, 0.05);
  }
}

// A crease reads as opposite flows only where the two faces' bands, across
// the crease on the surface (the field runs along it), meet it at about the
// same angle on screen; a view that shows one face skewed makes chevrons,
// the two sides' motions part by under 120 degrees, and the view choice
// must not count that length. A box's edge between its +Y and +Z faces,
// seen square-on between the faces (from +Y+Z) and from a corner view that
// skews both faces (as a 3/4 view of a box does).
TEST(ViewSelection, CreasesCountWhereTheirSidesReadOpposite)
{
  ViewScene scene = SceneOf(Cube(8));
  for (int k = 0; k < 16; ++k)
  {
    scene.Curves.push_back({ Eigen::Vector3d(-1.0 + k / 8.0, 1.0, 1.0),
      Eigen::Vector3d(-1.0 + (k + 1) / 8.0, 1.0, 1.0) });
  }
  ViewScene creased = scene;
  creased.CurveSides.assign(
    creased.Curves.size(), { Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ() });
  const ViewDirection between = TurnedView(0.0, 45.0);
  const ViewDirection corner = TurnedView(-60.0, 15.0);
  // Both views show the edge (the plain criterion counts it)...
  EXPECT_GT(ScoreView(scene, between).Curves, 0.4);
  EXPECT_GT(ScoreView(scene, corner).Curves, 0.3);
  // ...but only the first shows it with the faces' bands continuing across.
  EXPECT_NEAR(ScoreView(creased, between).Curves, ScoreView(scene, between).Curves, 1e-12);
  EXPECT_EQ(ScoreView(creased, corner).Curves, 0.0);
  // Sides that agree (a curve inside a smooth face) always read.
  ViewScene flat = scene;
  flat.CurveSides.assign(
    flat.Curves.size(), { Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ() });
  EXPECT_NEAR(ScoreView(flat, corner).Curves, ScoreView(scene, corner).Curves, 1e-12);
}

// The prediction of the opposite share counts what the measure counts: a
// curve only where the picture shows both of its sides next to it. A cube's
// twelve edges seen from a corner direction: three run between faces that
// both show, six along the silhouette (one face turned away: the measure does
// not count them, and the prediction counted them as unread, 0.33 of its
// visible length instead of 1), three are hidden.
TEST(ViewSelection, PredictionCountsOnlyCurvesWithBothSidesShown)
{
  const ViewScene cube = SceneOf(Cube(8));
  ViewScene all = cube, inside = cube;
  const double s[2] = { -1.0, 1.0 };
  for (int axis = 0; axis < 3; ++axis)
  {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (double su : s)
    {
      for (double sv : s)
      {
        // The edge along axis at (su, sv) on the other two axes, between
        // the faces with normals su e_u and sv e_v.
        const Eigen::Vector3d nu = su * Eigen::Vector3d::Unit(u),
                              nv = sv * Eigen::Vector3d::Unit(v);
        const bool front = su > 0.0 && sv > 0.0;
        for (int k = 0; k < 16; ++k)
        {
          Eigen::Vector3d a = nu + nv, b = nu + nv;
          a[axis] = -1.0 + k / 8.0;
          b[axis] = -1.0 + (k + 1) / 8.0;
          all.Curves.push_back({ a, b });
          all.CurveSides.push_back({ nu, nv });
          if (front)
          {
            inside.Curves.push_back({ a, b });
            inside.CurveSides.push_back({ nu, nv });
          }
        }
      }
    }
  }
  // Looking from (+x, +y, +z): the +X, +Y and +Z faces show.
  for (const ViewDirection& view : { TurnedView(15.0, 30.0),
         TurnedView(20.0, 10.0),
         TurnedView(30.0, 20.0),
         TurnedView(50.0, 20.0),
         TurnedView(60.0, 30.0) })
  {
    const ViewScore a = ScoreView(all, view), b = ScoreView(inside, view);
    // Some of the inner edges read and some do not (chevrons where a face
    // is seen skewed): a share strictly inside (0, 1) to compare.
    ASSERT_GT(b.Opposite, 0.2) << view.Azimuth;
    ASSERT_LT(b.Opposite, 0.9) << view.Azimuth;
    // The silhouette edges and the hidden ones add nothing to the share
    // (within the coarse buffer's pixels at the corners).
    EXPECT_NEAR(a.Opposite, b.Opposite, 0.03) << view.Azimuth;
    // What the score counts (the curves' length that shows and reads,
    // silhouettes included) is not changed by it.
    EXPECT_GE(a.Curves * all.Curves.size(), b.Curves * inside.Curves.size() - 1e-9);
  }
}

// The sides of a crease are its two faces also where each face has its own
// points along it (the crease's vertices are several points at one place).
TEST(ViewSelection, CreaseSidesAreFoundWhereFacesHaveTheirOwnPoints)
{
  const MeshData welded = Cube(8);
  const MeshData split = SplitAtCreases(welded);
  ASSERT_GT(split.Points.size(), welded.Points.size() + 40);
  for (const MeshData* mesh : { &welded, &split })
  {
    ViewScene scene = SceneOf(*mesh);
    // The edge between the +Y and +Z faces (away from its corners, where
    // a third face meets), each segment with the points at its ends (the
    // first point at each place), and one segment inside the +Z face.
    auto pointAt = [&](const Vec3& p) {
      for (size_t i = 0; i < mesh->Points.size(); ++i)
      {
        if ((mesh->Points[i] - p).norm() < 1e-12)
        {
          return static_cast<int>(i);
        }
      }
      return -1;
    };
    std::vector<std::array<int, 4>> near;
    for (int k = 1; k < 7; ++k)
    {
      const Vec3 a(-1.0 + k / 4.0, 1.0, 1.0), b(-1.0 + (k + 1) / 4.0, 1.0, 1.0);
      scene.Curves.push_back({ a, b });
      near.push_back({ pointAt(a), pointAt(a), pointAt(b), pointAt(b) });
    }
    const Vec3 a(-0.5, 0.0, 1.0), b(-0.25, 0.0, 1.0);
    scene.Curves.push_back({ a, b });
    near.push_back({ pointAt(a), pointAt(a), pointAt(b), pointAt(b) });
    const std::vector<std::array<Eigen::Vector3d, 2>> sides = CurveSideNormals(scene, near);
    ASSERT_EQ(sides.size(), scene.Curves.size());
    for (size_t k = 0; k + 1 < sides.size(); ++k)
    {
      // The +Y and +Z faces' normals, in either order.
      const Vec3 lo = sides[k][0].cwiseMin(sides[k][1]), hi = sides[k][0].cwiseMax(sides[k][1]);
      EXPECT_NEAR(sides[k][0].dot(sides[k][1]), 0.0, 1e-9) << k;
      EXPECT_NEAR((hi - Vec3(0.0, 1.0, 1.0)).norm(), 0.0, 1e-9) << k;
      EXPECT_NEAR(lo.norm(), 0.0, 1e-9) << k;
    }
    EXPECT_NEAR(sides.back()[0].dot(sides.back()[1]), 1.0, 1e-9);
  }
}

// The default chain on box-like models with right-angled creases (a rounded
// box with sharp caps, as bench-illusion makes it, and a creased box, both
// tilted): the field runs along the creases and the motion turns across
// them, but from the views a plain criterion picks, the faces' bands make
// chevrons at the rims and the picture showed opposite flows along 46 % and
// 25 % of the visible curves. The automatic view now counts only the crease
// length that reads as opposite. The same box with each side's own points
// along the creases (a flat-shaded model) showed 10 % from a view that
// skewed its creases: the view choice did not find the creases' two faces
// there.
TEST(IllusionView, CreasedModelsShowOppositeFlowsAlongTheirCreases)
{
  MeshData box = CreasedBox(24);
  const struct
  {
    const char* Name;
    vtkSmartPointer<vtkPolyData> Mesh;
  } shapes[] = { { "rounded box", MakeShape(Shape::RoundedBox, 8000) },
    { "creased box", ToPolyData(box) },
    { "creased box, faces with their own points", ToPolyData(SplitAtCreases(box)) } };
  for (const auto& shape : shapes)
  {
    vtkNew<vtkRAPIllusion> illusion;
    illusion->SetInputData(shape.Mesh);
    illusion->SetImageSize(640, 360);
    illusion->Update();
    ASSERT_STREQ(illusion->GetFailedStage(), "") << illusion->GetLastErrorText();
    std::printf("%s: opposite %.3f (unadjusted %.3f), aligned %.3f, grey %.4f\n",
      shape.Name,
      illusion->GetOppositeShare(),
      illusion->GetUnadjustedOppositeShare(),
      illusion->GetAlignedShare(),
      illusion->GetNeutralShare());
    EXPECT_GT(illusion->GetVisibleCurveLength(), 100.0) << shape.Name;
    EXPECT_GE(illusion->GetOppositeShare(), 0.8) << shape.Name;
    EXPECT_GE(illusion->GetOppositeShare(), illusion->GetUnadjustedOppositeShare()) << shape.Name;
    EXPECT_LT(illusion->GetNeutralShare(), 0.02) << shape.Name;
  }
}

TEST(IllusionView, ScannedSurfacesGetCrestLinesAtThePatternsScale)
{
  // A scanned-looking surface (bumps and texture at every scale): its crest
  // lines at the mesh's own scale are many and short, closer together than a
  // pattern, and the picture cannot show their sides moving apart; at the
  // default CrestScale they follow the forms, and the picture shows it.
  vtkSmartPointer<vtkPolyData> scan = MakeShape(Shape::ScannedOrganic, 20000);
  EXPECT_EQ(vtkNew<vtkRAPIllusion>()->GetCrestScale(), 1.5); // the default
  double share[2], curves[2];
  for (int run = 0; run < 2; ++run)
  {
    vtkNew<vtkRAPIllusion> illusion;
    illusion->SetInputData(scan);
    illusion->SetImageSize(640, 360);
    illusion->SetCrestScale(run == 0 ? 0.0 : 1.5);
    illusion->SetShadingMode(vtkRAPMapper::NONE); // pure bands, for the decode
    illusion->Update();
    ASSERT_STREQ(illusion->GetFailedStage(), "") << illusion->GetLastErrorText();
    share[run] = illusion->GetOppositeShare();
    curves[run] = static_cast<double>(illusion->GetNumberOfCurves());
    std::printf("crest scale %.1f: %lld curves, opposite %.3f, aligned %.3f, grey %.4f\n",
      illusion->GetCrestScale(), static_cast<long long>(illusion->GetNumberOfCurves()),
      share[run], illusion->GetAlignedShare(), illusion->GetNeutralShare());
    EXPECT_GT(illusion->GetVisibleCurveLength(), 100.0);
    EXPECT_LT(illusion->GetNeutralShare(), 0.02);
    const RGBImage image = FromImageData(illusion->GetOutput());
    // Blocks of half a RAP (48 pixels here).
    const std::vector<double> errors = MotionErrors(illusion, image, 24);
    std::printf("  motion error median %.1f of %zu\n", Median(errors), errors.size());
    if (run == 1)
    {
      EXPECT_GE(errors.size(), 30u);
      EXPECT_LT(Median(errors), 20.0);
    }
  }
  EXPECT_GE(share[1], 0.8);
  EXPECT_GT(share[1], share[0] + 0.05);
  EXPECT_LT(2.0 * curves[1], curves[0]);
}

// A low-poly sphere (18 x 10 facets) with its points moved in and out by up
// to 1.5% of the radius, as a coarse scanned or modelled mesh.
vtkSmartPointer<vtkPolyData> CoarseNoisySphere()
{
  vtkNew<vtkSphereSource> source;
  source->SetThetaResolution(18);
  source->SetPhiResolution(10);
  source->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->DeepCopy(source->GetOutput());
  mesh->GetPointData()->Initialize(); // no normals: the chain's own
  std::mt19937 random(1u);
  std::uniform_real_distribution<double> jitter(-0.015, 0.015);
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    const double f = 1.0 + jitter(random);
    mesh->GetPoints()->SetPoint(i, p[0] * f, p[1] * f, p[2] * f);
  }
  return mesh;
}

TEST(IllusionView, CoarseMeshesAreRefinedForTheFieldAndTheTiles)
{
  vtkSmartPointer<vtkPolyData> coarse = CoarseNoisySphere();
  vtkNew<vtkRAPIllusion> plain, refined;
  plain->SetRefineEdgeLength(0.0);
  double grey[2] = { 0.0, 0.0 };
  int k = 0;
  for (vtkRAPIllusion* illusion : { plain.GetPointer(), refined.GetPointer() })
  {
    illusion->SetInputData(coarse);
    PictureSettings(illusion, 480, 270);
    illusion->Update();
    ASSERT_STREQ(illusion->GetFailedStage(), "") << illusion->GetLastErrorText();
    grey[k++] = GreyShare(illusion, FromImageData(illusion->GetOutput()));
    std::printf("refine %g: %lld triangles tiled, %lld curves, opposite %.3f, grey %.4f "
                "(picture %.4f)\n",
      illusion->GetRefineEdgeLength(), static_cast<long long>(illusion->GetNumberOfRefinedTriangles()),
      static_cast<long long>(illusion->GetNumberOfCurves()), illusion->GetOppositeShare(),
      illusion->GetNeutralShare(), grey[k - 1]);
  }
  EXPECT_EQ(plain->GetNumberOfRefinedTriangles(), 0);
  EXPECT_EQ(std::string(plain->GetWarningText()).find("refine"), std::string::npos);
  // Edges of about 10% of the diagonal split to 1.25%: over 60 triangles each.
  EXPECT_GT(refined->GetNumberOfRefinedTriangles(), 60 * coarse->GetNumberOfPolys());
  EXPECT_NE(std::string(refined->GetWarningText()).find("refine: the mesh is coarse"),
    std::string::npos)
    << refined->GetWarningText();
  // The crest lines are the given facets' own.
  EXPECT_EQ(refined->GetNumberOfCurves(), plain->GetNumberOfCurves());
  // The refined copy is the same surface, in the input's coordinates.
  vtkPolyData* processed = refined->GetProcessedMesh();
  EXPECT_EQ(processed->GetNumberOfPolys(), refined->GetNumberOfRefinedTriangles());
  vtkNew<vtkCellLocator> locator;
  locator->SetDataSet(coarse);
  locator->BuildLocator();
  double farthest = 0.0;
  for (vtkIdType i = 0; i < processed->GetNumberOfPoints(); ++i)
  {
    double p[3], closest[3], d2;
    vtkIdType cell;
    int sub;
    processed->GetPoint(i, p);
    locator->FindClosestPoint(p, closest, cell, sub, d2);
    farthest = std::max(farthest, std::sqrt(d2));
  }
  EXPECT_LT(farthest, 1e-9 * coarse->GetLength());
  // Facets at singularities are grey slabs (those where only the stripes
  // wind continue a neighbour's); split, they are specks. And the regions
  // follow the curves, not the facets.
  EXPECT_LT(grey[1], grey[0]);
  EXPECT_LT(grey[1], 0.01);
  EXPECT_GE(refined->GetOppositeShare(), 0.8);
  EXPECT_GT(refined->GetOppositeShare(), plain->GetOppositeShare());
  // The picture moves along the claimed motion of the refined cells.
  const std::vector<double> errors = MotionErrors(refined, FromImageData(refined->GetOutput()), 12);
  EXPECT_GE(errors.size(), 20u);
  EXPECT_LT(Median(errors), 15.0);
  // A camera change keeps the refined copy (and the field made on it).
  refined->SetAzimuth(40.0);
  refined->Update();
  for (int i = 0; i < refined->GetNumberOfStages(); ++i)
  {
    const std::string stage = refined->GetStageName(i);
    if (stage == "refine" || stage == "propagate")
    {
      EXPECT_FALSE(refined->GetStageExecuted(i)) << stage;
    }
  }
  EXPECT_GT(refined->GetNumberOfRefinedTriangles(), 0);
}

TEST(IllusionView, DefaultPictureFramesEachShape)
{
  const struct
  {
    const char* Name;
    MeshData Mesh;
  } shapes[] = { { "blade", Blade() }, { "animal", Animal() }, { "statue", Statue() } };
  for (const auto& shape : shapes)
  {
    vtkNew<vtkRAPIllusion> illusion;
    illusion->SetInputData(ToPolyData(shape.Mesh));
    PictureSettings(illusion, 320, 180);
    illusion->Update();
    ASSERT_STREQ(illusion->GetFailedStage(), "") << illusion->GetLastErrorText();
    const RGBImage image = FromImageData(illusion->GetOutput());
    double width, height, covered;
    BandBox(image, width, height, covered);
    const double limiting = std::max(width, height);
    EXPECT_GE(limiting, 0.80) << shape.Name;
    EXPECT_LE(limiting, 0.90) << shape.Name;
    // The bands are all there and the picture moves along the claimed motion.
    const std::array<double, 5> bands = BandFractions(image, PatternStyle().Colours);
    for (int b = 0; b < 4; ++b)
    {
      EXPECT_GT(bands[b], 0.005) << shape.Name << " band " << b;
    }
    const std::vector<double> errors = MotionErrors(illusion, image, 12);
    EXPECT_GE(errors.size(), 10u) << shape.Name;
    EXPECT_LT(Median(errors), 25.0) << shape.Name;

    // Zoom stays a factor on top of the framing.
    illusion->SetZoom(0.5);
    illusion->Update();
    double zoomedWidth, zoomedHeight;
    BandBox(FromImageData(illusion->GetOutput()), zoomedWidth, zoomedHeight, covered);
    EXPECT_NEAR(std::max(zoomedWidth, zoomedHeight), 0.5 * limiting, 0.05) << shape.Name;
  }
}

TEST(IllusionView, TheBladeShowsItsFaceAndAxisViewsStay)
{
  vtkNew<vtkRAPIllusion> illusion;
  illusion->SetInputData(ToPolyData(Blade()));
  PictureSettings(illusion, 320, 180);
  illusion->Update();
  ASSERT_STREQ(illusion->GetFailedStage(), "") << illusion->GetLastErrorText();
  double w, h, faceCovered, edgeCovered;
  BandBox(FromImageData(illusion->GetOutput()), w, h, faceCovered);
  EXPECT_GT(std::abs(illusion->GetViewDirection()[0]), 0.85);
  // The camera travels with the processed mesh.
  vtkDataArray* record = illusion->GetProcessedMesh()->GetFieldData()->GetArray("RAPCamera");
  ASSERT_NE(record, nullptr);
  EXPECT_EQ(record->GetNumberOfValues(), 10);

  ASSERT_TRUE(illusion->SetViewByName("-z"));
  EXPECT_FALSE(illusion->SetViewByName("sideways"));
  illusion->Update();
  ASSERT_STREQ(illusion->GetFailedStage(), "") << illusion->GetLastErrorText();
  BandBox(FromImageData(illusion->GetOutput()), w, h, edgeCovered);
  EXPECT_DOUBLE_EQ(illusion->GetViewDirection()[2], -1.0);
  EXPECT_DOUBLE_EQ(illusion->GetViewUp()[1], 1.0);
  EXPECT_GT(faceCovered, 4.0 * edgeCovered) << "the face, not the edge";
  // Framed anyway: the strip spans 85 % of the height.
  EXPECT_NEAR(h, 0.85, 0.05);

  // Roll on top: a quarter turn lays the strip along the width.
  illusion->SetRoll(90.0);
  illusion->Update();
  BandBox(FromImageData(illusion->GetOutput()), w, h, edgeCovered);
  EXPECT_GT(w, 3.0 * h);
}

TEST(IllusionView, EveryFieldTypeRendersOrSaysWhyNot)
{
  // An ellipsoid with a vector field turning about Z and the same as
  // tensors; crest lines, curvature and the user's curves (a loop around it).
  vtkSmartPointer<vtkPolyData> mesh = ToPolyData(Ellipsoid(4, 1.0, 0.7, 0.5));
  const auto turning = [](const Vec3& p) { return Vec3(-p.y(), p.x(), 0.0); };
  AddPointField(mesh, "v", turning, 3);
  AddPointField(mesh, "t", turning, 9);
  vtkSmartPointer<vtkPolyData> loop =
    ClosedPolyline(64, [](double a) { return Vec3(1.0 * std::cos(a), 0.7 * std::sin(a), 0.0); });

  const int sources[] = { vtkRAPIllusion::FIELD_VECTORS, vtkRAPIllusion::FIELD_TENSORS,
    vtkRAPIllusion::FIELD_CREST, vtkRAPIllusion::FIELD_CURVATURE, vtkRAPIllusion::FIELD_CURVES };
  for (int source : sources)
  {
    for (int symmetry : { 0, 1, 2, 4 })
    {
      vtkNew<vtkRAPIllusion> illusion;
      illusion->SetInputData(mesh);
      illusion->SetFieldSource(source);
      illusion->SetFieldArrayName(source == vtkRAPIllusion::FIELD_TENSORS ? "t" : "v");
      illusion->SetCurvesData(loop);
      illusion->SetSymmetry(symmetry);
      PictureSettings(illusion, 240, 160);
      illusion->SetView(vtkRAPIllusion::VIEW_MINUS_Z);
      const std::string label = "source " + std::to_string(source) + " symmetry " +
        std::to_string(symmetry);
      const bool signless =
        source == vtkRAPIllusion::FIELD_TENSORS || source == vtkRAPIllusion::FIELD_CURVATURE;
      illusion->Update();
      if (symmetry == 1 && signless)
      {
        // One clear reason, from the stage that knows it.
        EXPECT_STREQ(illusion->GetFailedStage(), "orient") << label;
        EXPECT_NE(std::string(illusion->GetLastErrorText()).find("no sign"), std::string::npos)
          << label << ": " << illusion->GetLastErrorText();
        continue;
      }
      ASSERT_STREQ(illusion->GetFailedStage(), "") << label << ": " << illusion->GetLastErrorText();
      const int used = illusion->GetUsedSymmetry();
      EXPECT_EQ(used, symmetry ? symmetry : (source == vtkRAPIllusion::FIELD_VECTORS ? 1 : 2));
      EXPECT_EQ(illusion->GetUsedPatternType(),
        used == 4 ? vtkRAPPatternSource::DIAMOND : vtkRAPPatternSource::QUAD);
      const RGBImage image = FromImageData(illusion->GetOutput());
      const std::vector<double> errors = MotionErrors(illusion, image, 12);
      EXPECT_GE(errors.size(), 8u) << label;
      EXPECT_LT(Median(errors), 30.0) << label;
      const double grey = GreyShare(illusion, image);
      std::printf("%s: grey share %.4f\n", label.c_str(), grey);
      // Under 1 % (measured 0.03 % to 0.7 %; 0.8 % to 2.9 % before stripe
      // windings continued their neighbours' tiles).
      EXPECT_LT(grey, 0.01) << label;

      // The motion follows the field: one of its symmetry's directions.
      vtkPolyData* out = illusion->GetProcessedMesh();
      vtkDataArray* motion = out->GetCellData()->GetArray("RAPMotion");
      ASSERT_NE(motion, nullptr);
      if (source == vtkRAPIllusion::FIELD_VECTORS && used == 1)
      {
        int along = 0, counted = 0;
        vtkNew<vtkIdList> cell;
        for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
        {
          double m[3], p[3], centre[3] = { 0, 0, 0 };
          motion->GetTuple(c, m);
          out->GetCellPoints(c, cell);
          for (vtkIdType k = 0; k < cell->GetNumberOfIds(); ++k)
          {
            out->GetPoint(cell->GetId(k), p);
            for (int i = 0; i < 3; ++i)
            {
              centre[i] += p[i] / cell->GetNumberOfIds();
            }
          }
          const Vec3 f = turning(Vec3(centre[0], centre[1], centre[2]));
          if (Vec3(m[0], m[1], m[2]).norm() > 0.5 && std::hypot(centre[0], centre[1]) > 0.3)
          {
            ++counted;
            along += f.normalized().dot(Vec3(m[0], m[1], m[2])) > 0.7 ? 1 : 0;
          }
        }
        EXPECT_GT(along, 0.95 * counted) << "vectors keep their sign";
      }
    }
  }
}

// The RAP elements of a picture (the connected black, dark and white pixels
// on the light surround, away from the border), each measured in the frame of
// its own decoded motion: the share of its box along and across the motion
// that it fills, 1 for a square with sides along and across the motion (the
// quad RAP), 1/2 for a diamond with vertices along and across it. Median.
double MedianElementFill(const RGBImage& image, int& elements)
{
  const int w = image.Width, h = image.Height;
  const auto colours = PatternStyle().Colours;
  std::vector<int> label(static_cast<size_t>(w) * h, -1);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const int band = ClassifyBand(image.At(x, y), colours, 60.0);
      label[static_cast<size_t>(y) * w + x] = band >= 0 && band <= 2 ? 0 : -1;
    }
  }
  std::vector<double> fills;
  int next = 1;
  for (size_t start = 0; start < label.size(); ++start)
  {
    if (label[start] != 0)
    {
      continue;
    }
    std::vector<size_t> pixels{ start };
    label[start] = next;
    bool border = false;
    for (size_t i = 0; i < pixels.size(); ++i)
    {
      const int x = static_cast<int>(pixels[i] % w), y = static_cast<int>(pixels[i] / w);
      border = border || x == 0 || y == 0 || x == w - 1 || y == h - 1;
      const int nx[4] = { x + 1, x - 1, x, x }, ny[4] = { y, y, y + 1, y - 1 };
      for (int k = 0; k < 4; ++k)
      {
        if (nx[k] >= 0 && ny[k] >= 0 && nx[k] < w && ny[k] < h)
        {
          const size_t j = static_cast<size_t>(ny[k]) * w + nx[k];
          if (label[j] == 0)
          {
            label[j] = next;
            pixels.push_back(j);
          }
        }
      }
    }
    ++next;
    if (border || pixels.size() < 40 || pixels.size() > 4000)
    {
      continue;
    }
    int x0 = w, y0 = h, x1 = 0, y1 = 0;
    for (size_t p : pixels)
    {
      x0 = std::min(x0, static_cast<int>(p % w));
      x1 = std::max(x1, static_cast<int>(p % w) + 1);
      y0 = std::min(y0, static_cast<int>(p / w));
      y1 = std::max(y1, static_cast<int>(p / w) + 1);
    }
    const Motion m = DecodeMotion(image, x0, y0, x1, y1, colours);
    if (m.Pairs < 20)
    {
      continue;
    }
    const Eigen::Vector2d along(std::cos(m.Angle), std::sin(m.Angle));
    const Eigen::Vector2d across(-along.y(), along.x());
    double lo[2] = { 1e30, 1e30 }, hi[2] = { -1e30, -1e30 };
    for (size_t p : pixels)
    {
      const Eigen::Vector2d q(static_cast<double>(p % w), static_cast<double>(p / w));
      const double c[2] = { q.dot(along), q.dot(across) };
      for (int k = 0; k < 2; ++k)
      {
        lo[k] = std::min(lo[k], c[k]);
        hi[k] = std::max(hi[k], c[k]);
      }
    }
    fills.push_back(pixels.size() / ((hi[0] - lo[0] + 1.0) * (hi[1] - lo[1] + 1.0)));
  }
  elements = static_cast<int>(fills.size());
  return Median(fills);
}

TEST(IllusionView, CrossFieldsShowDiamondRAPs)
{
  // A plate facing the camera with a uniform cross field (arms along
  // (1, 0.3) and across it), the program's default pattern for symmetry 4.
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(60, 60);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(plane->GetOutputPort());
  triangles->Update();
  auto plate = vtkSmartPointer<vtkPolyData>::New();
  plate->DeepCopy(triangles->GetOutput());
  vtkNew<vtkDoubleArray> field;
  field->SetName("V");
  field->SetNumberOfComponents(3);
  field->SetNumberOfTuples(plate->GetNumberOfPoints());
  for (vtkIdType i = 0; i < plate->GetNumberOfPoints(); ++i)
  {
    field->SetTuple3(i, 1.0, 0.3, 0.0);
  }
  plate->GetPointData()->AddArray(field);
  double fill[2] = { 0.0, 0.0 };
  for (int k = 0; k < 2; ++k)
  {
    vtkNew<vtkRAPIllusion> illusion;
    illusion->SetInputData(plate);
    illusion->SetFieldSource(vtkRAPIllusion::FIELD_VECTORS);
    illusion->SetFieldArrayName("V");
    illusion->SetSymmetry(4);
    illusion->SetView(vtkRAPIllusion::VIEW_MINUS_Z);
    PictureSettings(illusion, 480, 480);
    illusion->SetRAPSize(28.0);
    if (k == 1)
    {
      illusion->SetPatternType(vtkRAPPatternSource::QUAD); // the same field with quads, for contrast
    }
    illusion->Update();
    ASSERT_STREQ(illusion->GetFailedStage(), "") << illusion->GetLastErrorText();
    EXPECT_EQ(illusion->GetUsedPatternType(),
      k == 0 ? vtkRAPPatternSource::DIAMOND : vtkRAPPatternSource::QUAD);
    int elements = 0;
    fill[k] = MedianElementFill(FromImageData(illusion->GetOutput()), elements);
    std::printf("%s: %d elements, median fill of their motion-aligned box %.3f\n",
      k == 0 ? "diamond (default)" : "quad", elements, fill[k]);
    EXPECT_GE(elements, 40) << k;
  }
  EXPECT_LT(fill[0], 0.6); // a diamond fills half its box (measured 0.49)
  EXPECT_GT(fill[1], 0.7); // a square all of it, less its anti-aliased rim (0.77)
}

TEST(IllusionView, QuadsTileByTheirSizeAndPatternsKeepTheirSizeUnderZoom)
{
  // A plane of quads with a field along +x, seen face on (480 x 270, the
  // plane 2 x 1 framed to 85 % of the width: 204 pixels per unit).
  const auto plane = [](int nx, int ny) {
    vtkNew<vtkPlaneSource> source;
    source->SetOrigin(-1, -0.5, 0);
    source->SetPoint1(1, -0.5, 0);
    source->SetPoint2(-1, 0.5, 0);
    source->SetResolution(nx, ny);
    source->Update();
    auto mesh = vtkSmartPointer<vtkPolyData>::New();
    mesh->DeepCopy(source->GetOutput());
    AddPointField(mesh, "v", [](const Vec3&) { return Vec3(1, 0, 0); }, 3);
    return mesh;
  };
  const auto render = [](vtkPolyData* mesh, double zoom, int tiling, double& period) {
    vtkNew<vtkRAPIllusion> illusion;
    illusion->SetInputData(mesh);
    illusion->SetFieldSource(vtkRAPIllusion::FIELD_VECTORS);
    illusion->SetFieldArrayName("v");
    illusion->SetView(vtkRAPIllusion::VIEW_MINUS_Z);
    PictureSettings(illusion, 480, 270);
    illusion->SetRAPSize(24.0);
    illusion->SetZoom(zoom);
    illusion->SetTilingMode(tiling);
    illusion->Update();
    EXPECT_STREQ(illusion->GetFailedStage(), "") << illusion->GetLastErrorText();
    const RGBImage image = FromImageData(illusion->GetOutput());
    period = MeasurePeriod(image, 0.0, PatternStyle().Colours);
    std::printf("quads %d, zoom %g, tiling %d: RAP period %.1f pixels\n",
      static_cast<int>(mesh->GetNumberOfCells()), zoom, tiling, period);
  };
  double period = 0.0;
  // A fine simulation grid (160 x 80 quads of 2.5 pixels): field-aligned
  // tiles of the RAP size, not one RAP per quad.
  vtkSmartPointer<vtkPolyData> fine = plane(160, 80);
  render(fine, 1.0, 0, period);
  EXPECT_NEAR(period, 24.0, 0.2 * 24.0) << "fine grid";
  // Asked for, one RAP per quad is what it gives.
  render(fine, 1.0, 1, period);
  EXPECT_LT(period, 8.0) << "one RAP per quad";
  // Quads of about the RAP size (20 pixels) keep one RAP per quad.
  render(plane(20, 10), 1.0, 0, period);
  EXPECT_NEAR(period, 20.4, 0.2 * 20.4) << "RAP-sized quads";
  // Zooming keeps the patterns' size on screen (a factor 1.5 of the target).
  for (double zoom : { 0.25, 4.0 })
  {
    render(fine, zoom, 0, period);
    EXPECT_GT(period, 24.0 / 1.5) << "zoom " << zoom;
    EXPECT_LT(period, 24.0 * 1.5) << "zoom " << zoom;
  }
}
