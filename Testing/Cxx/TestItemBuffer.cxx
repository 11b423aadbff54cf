// rap::ItemBuffer against a brute-force rasteriser, and rap::MeasureOpposition
// on a scene whose answer is known.
#include "rapItemBuffer.h"
#include "rapOpposition.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

using namespace rap;

namespace
{
// Every pixel centre against every triangle: inside (barycentric weights all
// non-negative) and nearest.
void BruteForce(int w, int h, const std::vector<ItemBuffer::ScreenPoint>& points,
  const std::vector<std::array<int, 3>>& triangles, std::vector<int>& items, std::vector<float>& depths)
{
  items.assign(static_cast<size_t>(w) * h, -1);
  depths.assign(items.size(), std::numeric_limits<float>::infinity());
  for (size_t t = 0; t < triangles.size(); ++t)
  {
    const Eigen::Vector3d& a = points[triangles[t][0]].Position;
    const Eigen::Vector3d& b = points[triangles[t][1]].Position;
    const Eigen::Vector3d& c = points[triangles[t][2]].Position;
    const double area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
    for (int y = 0; y < h && std::abs(area) > 0.0; ++y)
    {
      for (int x = 0; x < w; ++x)
      {
        const double px = x + 0.5, py = y + 0.5;
        const double wa = ((b.x() - px) * (c.y() - py) - (b.y() - py) * (c.x() - px)) / area;
        const double wb = ((c.x() - px) * (a.y() - py) - (c.y() - py) * (a.x() - px)) / area;
        const double wc = 1.0 - wa - wb;
        if (wa < 0.0 || wb < 0.0 || wc < 0.0)
        {
          continue;
        }
        const float z = static_cast<float>(wa * a.z() + wb * b.z() + wc * c.z());
        const size_t p = static_cast<size_t>(y) * w + x;
        if (z < depths[p])
        {
          depths[p] = z;
          items[p] = static_cast<int>(t);
        }
      }
    }
  }
}
}

TEST(ItemBuffer, MatchesBruteForce)
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> xy(-10.0, 90.0), z(-1.0, 1.0);
  const int w = 80, h = 60;
  for (int trial = 0; trial < 5; ++trial)
  {
    std::vector<ItemBuffer::ScreenPoint> points(90);
    for (auto& p : points)
    {
      p.Position = Eigen::Vector3d(xy(rng), 0.75 * xy(rng), z(rng));
      p.Valid = true;
    }
    points[7].Valid = false; // a corner behind the eye: its triangles are skipped
    std::vector<std::array<int, 3>> triangles;
    for (int t = 0; t < 30; ++t)
    {
      triangles.push_back({ 3 * t, 3 * t + 1, 3 * t + 2 });
    }
    ItemBuffer buffer;
    buffer.Rasterize(w, h, points, triangles);
    points[7].Valid = true;
    std::vector<int> items;
    std::vector<float> depths;
    triangles[2] = { 0, 0, 0 }; // drop the skipped triangle from the reference (zero area)
    BruteForce(w, h, points, triangles, items, depths);
    int differ = 0, covered = 0;
    for (int y = 0; y < h; ++y)
    {
      for (int x = 0; x < w; ++x)
      {
        const size_t p = static_cast<size_t>(y) * w + x;
        covered += items[p] >= 0 ? 1 : 0;
        // Pixel centres exactly on an edge may go either way; depths decide the rest.
        if (buffer.Item(x, y) != items[p] &&
          !(buffer.Item(x, y) >= 0 && items[p] >= 0 && std::abs(buffer.Depth(x, y) - depths[p]) < 1e-5))
        {
          ++differ;
        }
      }
    }
    EXPECT_GT(covered, w * h / 4);
    EXPECT_LE(differ, 2) << "trial " << trial;
    EXPECT_EQ(buffer.CoveredPixels(), static_cast<size_t>(covered));
  }
}

TEST(ItemBuffer, SameResultForAnySplitOfTheRows)
{
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> xy(0.0, 200.0), z(-1.0, 1.0);
  std::vector<ItemBuffer::ScreenPoint> points(300);
  for (auto& p : points)
  {
    p.Position = Eigen::Vector3d(xy(rng), xy(rng), z(rng));
    p.Valid = true;
  }
  std::vector<std::array<int, 3>> triangles;
  for (int t = 0; t < 100; ++t)
  {
    triangles.push_back({ 3 * t, 3 * t + 1, 3 * t + 2 });
  }
  ItemBuffer one, split;
  one.Rasterize(200, 200, points, triangles);
  split.Rasterize(200, 200, points, triangles, [](int count, const std::function<void(int, int)>& body) {
    for (int first = count - 1; first >= 0; --first)
    {
      body(first, first + 1); // one band at a time, last first
    }
  });
  EXPECT_EQ(one.Items(), split.Items());
}

TEST(Opposition, TwoFacingSheetsAndAHiddenCurve)
{
  // Two triangles side by side across the vertical curve x = 50 (cells 0 and
  // 1), moving up and down: opposite along all of it. A third, nearer
  // triangle over the upper half hides that half of the curve.
  std::vector<ItemBuffer::ScreenPoint> points(7);
  const double xyz[7][3] = { { 0, 0, 0 }, { 50, 0, 0 }, { 50, 100, 0 }, { 100, 100, 0 }, { 100, 0, 0 },
    { 0, 60, -0.5 }, { 100, 60, -0.5 } };
  for (int k = 0; k < 7; ++k)
  {
    points[k].Position = Eigen::Vector3d(xyz[k][0], xyz[k][1], xyz[k][2]);
    points[k].Valid = true;
  }
  std::vector<ItemBuffer::ScreenPoint> cover = points;
  cover.push_back(points[0]);
  cover.back().Position = Eigen::Vector3d(50, 200, -0.5);
  const std::vector<std::array<int, 3>> triangles = { { 0, 1, 2 }, { 1, 4, 3 }, { 1, 3, 2 } };
  // Cells: 0 = triangle 0 (left), 1 = triangles 1 and 2 (right).
  ScreenScene scene;
  ItemBuffer buffer;
  buffer.Rasterize(100, 100, points, triangles);
  scene.Buffer = &buffer;
  scene.ItemCell = { 0, 1, 1 };
  scene.CellRegion = { 0, 1 };
  scene.Points = points;
  scene.CellCentre = { ItemBuffer::ScreenPoint{ Eigen::Vector3d(33, 33, 0), true },
    ItemBuffer::ScreenPoint{ Eigen::Vector3d(80, 40, 0), true } };
  const std::vector<CurveEdge> curve = { { 1, 2, 0, 1 } };
  const std::vector<Eigen::Vector2d> opposite = { Eigen::Vector2d(0, 1), Eigen::Vector2d(0, -1) };
  const std::vector<Eigen::Vector2d> same = { Eigen::Vector2d(0, 1), Eigen::Vector2d(0.2, 1) };
  std::vector<double> angles;
  OppositionResult r = MeasureOpposition(scene, opposite, curve, OppositionOptions(), &angles);
  EXPECT_NEAR(r.VisibleLength, 100.0, 1e-9);
  EXPECT_DOUBLE_EQ(r.OppositeShare(), 1.0);
  EXPECT_NEAR(angles[0], 180.0, 1e-9);
  r = MeasureOpposition(scene, same, curve);
  EXPECT_DOUBLE_EQ(r.AlignedShare(), 1.0);
  EXPECT_DOUBLE_EQ(r.OppositeShare(), 0.0);
  // A side without a pattern counts as visible, neither opposite nor aligned.
  r = MeasureOpposition(scene, { Eigen::Vector2d(0, 1), Eigen::Vector2d::Zero() }, curve, OppositionOptions(), &angles);
  EXPECT_NEAR(r.VisibleLength, 100.0, 1e-9);
  EXPECT_EQ(r.OppositeLength + r.AlignedLength, 0.0);
  EXPECT_EQ(angles[0], -2.0);
  // Cell 1 covers two thirds of the covered pixels.
  EXPECT_NEAR(NeutralShare(scene, { 1, 0 }), 2.0 / 3.0, 0.02);

  // The nearer third triangle (cell 2) over y > 60 hides the curve's upper part.
  ItemBuffer covered;
  std::vector<std::array<int, 3>> withCover = triangles;
  withCover.push_back({ 5, 6, 7 });
  covered.Rasterize(100, 100, cover, withCover);
  scene.Buffer = &covered;
  scene.ItemCell = { 0, 1, 1, 2 };
  scene.CellRegion = { 0, 1, 2 };
  r = MeasureOpposition(scene, { opposite[0], opposite[1], Eigen::Vector2d(1, 0) }, curve);
  // One edge counts whole or not at all, by its middle (y = 50, uncovered).
  EXPECT_NEAR(r.VisibleLength, 100.0, 1e-9);
  // In pieces of 10 pixels, only those below the cover count.
  scene.Points = cover;
  scene.Points.push_back(ItemBuffer::ScreenPoint{ Eigen::Vector3d(50, 50, 0), true });
  std::vector<CurveEdge> pieces;
  for (int k = 0; k < 10; ++k)
  {
    scene.Points.push_back(ItemBuffer::ScreenPoint{ Eigen::Vector3d(50, 10.0 * k, 0), true });
  }
  for (int k = 0; k + 1 < 10; ++k)
  {
    pieces.push_back({ 9 + k, 10 + k, 0, 1 });
  }
  r = MeasureOpposition(scene, { opposite[0], opposite[1], Eigen::Vector2d(1, 0) }, pieces);
  EXPECT_NEAR(r.VisibleLength, 60.0, 1e-9); // y from 0 to 60 in 10-pixel pieces
  EXPECT_DOUBLE_EQ(r.OppositeShare(), 1.0);
}

TEST(Opposition, ASideThinnerThanAPixelStillShows)
{
  // A horizontal curve at y = 50.6 between a face below (cell 0, region 0)
  // and a face seen foreshortened above (region 1): its cell on the curve
  // (cell 1) is 0.4 pixels tall, so no pixel centre lies in it, and the
  // pixel at its centre (y = 50.73) is the face below's. The picture shows
  // region 1 two pixels above the curve (cell 2): both sides show.
  const double xyz[8][3] = { { 0, 0, 0 }, { 100, 0, 0 }, { 100, 50.6, 0 }, { 0, 50.6, 0 },
    { 50, 51.0, 0 }, { 0, 100, 0 }, { 100, 100, 0 }, { 50, 50.6, 0 } };
  std::vector<ItemBuffer::ScreenPoint> points(8);
  for (int k = 0; k < 8; ++k)
  {
    points[k].Position = Eigen::Vector3d(xyz[k][0], xyz[k][1], xyz[k][2]);
    points[k].Valid = true;
  }
  const std::vector<std::array<int, 3>> triangles = { { 0, 1, 2 }, { 0, 2, 3 }, { 3, 2, 4 },
    { 3, 4, 5 }, { 4, 2, 6 }, { 5, 4, 6 } };
  ItemBuffer buffer;
  buffer.Rasterize(100, 100, points, triangles);
  ScreenScene scene;
  scene.Buffer = &buffer;
  scene.ItemCell = { 0, 0, 1, 2, 2, 2 };
  scene.CellRegion = { 0, 1, 1 };
  scene.Points = points;
  scene.CellCentre = { ItemBuffer::ScreenPoint{ Eigen::Vector3d(50, 25, 0), true },
    ItemBuffer::ScreenPoint{ Eigen::Vector3d(50, 50.6 + 0.4 / 3.0, 0), true },
    ItemBuffer::ScreenPoint{ Eigen::Vector3d(50, 80, 0), true } };
  // No pixel shows cell 1; the one at its centre shows cell 0.
  for (int item : buffer.Items())
  {
    ASSERT_NE(item, 2);
  }
  ASSERT_EQ(scene.ItemCell[buffer.Item(50, 50)], 0);
  // Two edges along the curve, cell 1 on their left (above), cell 0 below.
  const std::vector<CurveEdge> curve = { { 3, 7, 1, 0 }, { 7, 2, 1, 0 } };
  const std::vector<Eigen::Vector2d> motion = { Eigen::Vector2d(-1, 0), Eigen::Vector2d(1, 0),
    Eigen::Vector2d(1, 0) };
  std::vector<double> angles;
  const OppositionResult r = MeasureOpposition(scene, motion, curve, OppositionOptions(), &angles);
  EXPECT_NEAR(r.VisibleLength, 100.0, 1e-9);
  EXPECT_DOUBLE_EQ(r.OppositeShare(), 1.0);
  EXPECT_NEAR(angles[0], 180.0, 1e-9);
  EXPECT_NEAR(angles[1], 180.0, 1e-9);
}
