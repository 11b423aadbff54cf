#include "vtkFlowAdjust.h"

#include "vtkRAPArrays.h"
#include "rapArrayRanges.h"
#include "rapFlowAdjust.h"
#include "rapHugePages.h"
#include "rapItemBuffer.h"
#include "rapMeshRepair.h"
#include "rapOpposition.h"
#include "rapPolyData.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <type_traits>
#include <string>
#include <unordered_map>
#include <vector>

vtkStandardNewMacro(vtkFlowAdjust);
vtkCxxSetObjectMacro(vtkFlowAdjust, Camera, vtkCamera);

namespace
{
using Vec3 = Eigen::Vector3d;
using Vec2 = Eigen::Vector2d;

// The surface's polygons and strips as triangles, each with its cell id (the
// point ids were checked by CheckPointIds).
void Triangulate(vtkPolyData* input, std::vector<std::array<int, 3>>& triangles,
  std::vector<vtkIdType>& triangleCell)
{
  vtkIdType cell = input->GetNumberOfVerts() + input->GetNumberOfLines();
  size_t count = 0; // n - 2 triangles per polygon or strip of n points
  for (vtkCellArray* cells : { input->GetPolys(), input->GetStrips() })
  {
    count += static_cast<size_t>(
      std::max<vtkIdType>(0, cells->GetNumberOfConnectivityIds() - 2 * cells->GetNumberOfCells()));
  }
  triangles.reserve(count);
  triangleCell.reserve(count);
  for (vtkCellArray* cells : { input->GetPolys(), input->GetStrips() })
  {
    const bool strips = cells == input->GetStrips();
    auto it = vtk::TakeSmartPointer(cells->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++cell)
    {
      vtkIdType n;
      const vtkIdType* ids;
      it->GetCurrentCell(n, ids);
      for (vtkIdType k = 2; k < n; ++k)
      {
        const int a = static_cast<int>(strips ? ids[k - 2] : ids[0]);
        const int b = static_cast<int>(ids[k - 1]), c = static_cast<int>(ids[k]);
        triangles.push_back(strips && k % 2 ? std::array<int, 3>{ b, a, c }
                                            : std::array<int, 3>{ a, b, c });
        triangleCell.push_back(cell);
      }
    }
  }
}

// Per cell, its motion turned by each of the turns, as a unit vector on
// screen (zero where the cell has no motion or it does not show).
struct ScreenMotions
{
  int Turns = 2;
  // cell * Turns + turn; huge-page memory: a fresh filter's first view
  // touches it first, at about half the cost of ordinary pages.
  rap::BigVector<Vec2> Values;

  const Vec2& Of(vtkIdType cell, int turn) const { return this->Values[cell * this->Turns + turn]; }
};

ScreenMotions ProjectMotions(const std::vector<Vec3>& points,
  const std::vector<char>& visible,
  const std::vector<std::array<int, 3>>& triangles,
  const std::vector<vtkIdType>& triangleCell,
  const std::vector<Vec3>* motion,
  const std::vector<Vec3>* directions,
  const Eigen::Matrix4d& matrix,
  const int size[2],
  int turns)
{
  const vtkIdType numCells = static_cast<vtkIdType>(visible.size());
  ScreenMotions result;
  result.Turns = turns;
  result.Values.assign(static_cast<size_t>(numCells) * turns, Vec2::Zero());
  // Triangles in parallel: each writes its own cell's values only.
  rap::SMPFor(static_cast<int>(triangles.size()), [&](int first, int last) {
    for (int t = first; t < last; ++t)
    {
      const vtkIdType c = triangleCell[t];
      if ((t > 0 && triangleCell[t - 1] == c) || !visible[c])
      {
        continue; // the cell's first triangle stands for it; unseen cells need none
      }
      const Vec3& a = points[triangles[t][0]];
      const Vec3& b = points[triangles[t][1]];
      const Vec3& d = points[triangles[t][2]];
      const Vec3 centre = (a + b + d) / 3.0;
      const Vec3 normal = (b - a).cross(d - a).normalized();
      Vec3 m = Vec3::Zero();
      if (motion)
      {
        m = (*motion)[c];
      }
      else
      {
        for (int k = 0; k < 3; ++k)
        {
          m += (*directions)[triangles[t][k]];
        }
      }
      // The projection's derivative at the centre, in pixels per unit: the
      // on-screen motion of every turn of the cell's RAPs (rap::ScreenMotion).
      Eigen::Matrix<double, 2, 3> jacobian;
      if (!(m.squaredNorm() > 0.0) || !m.allFinite() || !normal.allFinite() ||
        !rap::ProjectionJacobian(matrix, centre, size, jacobian))
      {
        continue;
      }
      m.normalize();
      // A half turn is the negated motion, on screen too (ScreenMotion is
      // linear before its normalisation): only turns below it are projected.
      const int half = std::max(1, turns / 2);
      for (int k = 0; k < half; ++k)
      {
        const Vec2 s = rap::ScreenMotion(jacobian, normal, rap::Turned(m, normal, k, turns));
        result.Values[c * turns + k] = s;
        if (turns > 1)
        {
          result.Values[c * turns + k + half] = -s;
        }
      }
    }
  });
  return result;
}

// The region adjacency graph of what the picture shows: pixels next to each
// other (right and up) in different regions make their boundary.
rap::RegionGraph BuildGraph(const rap::ItemBuffer& buffer,
  const std::vector<vtkIdType>& triangleCell, const std::vector<int>& cellRegion, int regions,
  const ScreenMotions& motions)
{
  const int L = motions.Turns;
  rap::RegionGraph graph;
  graph.Turns = L;
  graph.Area.assign(regions, 0.0);
  std::map<std::pair<int, int>, int> index;
  auto regionOf = [&](int x, int y, vtkIdType& cell) {
    const int item = buffer.Item(x, y);
    cell = item >= 0 ? triangleCell[item] : -1;
    return cell >= 0 ? cellRegion[cell] : -1;
  };
  for (int y = 0; y < buffer.Height(); ++y)
  {
    for (int x = 0; x < buffer.Width(); ++x)
    {
      vtkIdType cp;
      const int rp = regionOf(x, y, cp);
      if (rp < 0)
      {
        continue;
      }
      graph.Area[rp] += 1.0;
      for (int k = 0; k < 2; ++k)
      {
        const int qx = x + (k == 0), qy = y + (k == 1);
        vtkIdType cq;
        const int rq = qx < buffer.Width() && qy < buffer.Height() ? regionOf(qx, qy, cq) : -1;
        if (rq < 0 || rq == rp)
        {
          continue;
        }
        const bool swap = rp > rq;
        const std::pair<int, int> pair(std::min(rp, rq), std::max(rp, rq));
        auto it = index.find(pair);
        if (it == index.end())
        {
          it = index.emplace(pair, static_cast<int>(graph.Edges.size())).first;
          rap::RegionGraph::Edge e;
          e.A = pair.first;
          e.B = pair.second;
          e.Cosine.assign(static_cast<size_t>(L) * L, 0.0);
          e.Parallel.assign(static_cast<size_t>(L) * L, 0.0);
          graph.Edges.push_back(e);
        }
        rap::RegionGraph::Edge& e = graph.Edges[it->second];
        e.Length += 1.0;
        const vtkIdType ca = swap ? cq : cp, cb = swap ? cp : cq;
        for (int ta = 0; ta < L; ++ta)
        {
          for (int tb = 0; tb < L; ++tb)
          {
            const double c = motions.Of(ca, ta).dot(motions.Of(cb, tb));
            e.Cosine[ta * L + tb] += c;
            e.Parallel[ta * L + tb] += std::abs(c);
          }
        }
      }
    }
  }
  return graph;
}

// Per surface point the point it counts as: points at the place of a curve
// point (within the mesh repair's weld tolerance, as vtkRAPOrient welds)
// count as the smallest point id there, every other point as itself. A mesh
// saved with per-corner normals or texture coordinates (OBJ) has its own
// points in every face, and a curve uses one of them. Only the places of the
// curves' points matter (no other point is on a segment), so only those make
// the weld's grid (rap::WeldMap with nearby points).
std::vector<vtkIdType> SamePlace(vtkPolyData* curves, vtkPolyData* surface)
{
  const vtkIdType np = surface->GetNumberOfPoints();
  std::vector<rap::Vec3> coordinates;
  rap::ReadPoints(surface->GetPoints(), coordinates);
  std::vector<char> onCurve(static_cast<size_t>(np), 0);
  std::vector<int> places;
  auto lines = vtk::TakeSmartPointer(curves->GetLines()->NewIterator());
  for (lines->GoToFirstCell(); !lines->IsDoneWithTraversal(); lines->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    lines->GetCurrentCell(n, ids);
    for (vtkIdType k = 0; k < n; ++k)
    {
      if (ids[k] >= 0 && ids[k] < np && !onCurve[ids[k]])
      {
        onCurve[ids[k]] = 1;
        places.push_back(static_cast<int>(ids[k]));
      }
    }
  }
  double bounds[6];
  surface->GetPoints()->GetBounds(bounds);
  const double diagonal =
    rap::Vec3(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4]).norm();
  const std::vector<int> weld =
    rap::WeldMap(coordinates, places, rap::DefaultWeldTolerance * diagonal, true);
  return std::vector<vtkIdType>(weld.begin(), weld.end());
}

// The curve lines' segments that are edges of the surface (the lines share
// the surface's points, as vtkRAPOrient's output port 2 does), each with the
// cells on its two sides: the curves' segments first (few), then one pass
// over the polygons' edges to find the two cells of each; point p counts as
// point same[p].
std::vector<rap::CurveEdge> CurveEdgesAs(
  vtkPolyData* curves, vtkPolyData* surface, const std::vector<vtkIdType>& same)
{
  std::vector<rap::CurveEdge> result;
  const vtkIdType np = surface->GetNumberOfPoints();
  std::unordered_map<long long, size_t> index;
  auto key = [np, &same](vtkIdType a, vtkIdType b) {
    a = same[a];
    b = same[b];
    return static_cast<long long>(std::min(a, b)) * np + std::max(a, b);
  };
  auto lines = vtk::TakeSmartPointer(curves->GetLines()->NewIterator());
  for (lines->GoToFirstCell(); !lines->IsDoneWithTraversal(); lines->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    lines->GetCurrentCell(n, ids);
    for (vtkIdType k = 0; k + 1 < n; ++k)
    {
      if (ids[k] >= 0 && ids[k] < np && ids[k + 1] >= 0 && ids[k + 1] < np &&
        index.emplace(key(ids[k], ids[k + 1]), result.size()).second)
      {
        result.push_back({ static_cast<int>(ids[k]), static_cast<int>(ids[k + 1]), -1, -1 });
      }
    }
  }
  std::vector<char> onCurve(np, 0);
  for (const rap::CurveEdge& e : result)
  {
    onCurve[same[e.A]] = onCurve[same[e.B]] = 1;
  }
  vtkIdType cell = surface->GetNumberOfVerts() + surface->GetNumberOfLines();
  auto it = vtk::TakeSmartPointer(surface->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++cell)
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    for (vtkIdType k = 0; k < n; ++k)
    {
      if (!onCurve[same[ids[k]]] || !onCurve[same[ids[(k + 1) % n]]])
      {
        continue;
      }
      auto found = index.find(key(ids[k], ids[(k + 1) % n]));
      if (found != index.end())
      {
        rap::CurveEdge& e = result[found->second];
        (e.Left < 0 ? e.Left : e.Right) = static_cast<int>(cell);
      }
    }
  }
  return result;
}

// CurveEdgesAs with points at one place as one point (SamePlace), as a mesh
// with seams needs. The weld's search visits every surface point, so it is
// made only where the points as they are leave a segment without a cell on
// each side (a seam, or the mesh boundary, along a curve): where every
// segment has its two cells, the curves run on a stretch of the mesh
// without seams, and the weld finds the same two.
std::vector<rap::CurveEdge> CurveEdges(vtkPolyData* curves, vtkPolyData* surface)
{
  if (!curves || !curves->GetLines() || curves->GetNumberOfLines() == 0)
  {
    return {};
  }
  std::vector<vtkIdType> same(surface->GetNumberOfPoints());
  std::iota(same.begin(), same.end(), vtkIdType(0));
  std::vector<rap::CurveEdge> result = CurveEdgesAs(curves, surface, same);
  if (std::any_of(result.begin(), result.end(),
        [](const rap::CurveEdge& e) { return e.Left < 0 || e.Right < 0; }))
  {
    result = CurveEdgesAs(curves, surface, SamePlace(curves, surface));
  }
  return result;
}

// Per cell, its on-screen motion with its region turned by turns[region]
// (zero without a pattern).
// patterned: per cell, whether it has a region and a pattern (PatternedCells).
std::vector<Vec2> CellMotions(const std::vector<int>& cellRegion,
  const std::vector<char>& patterned, const ScreenMotions& motions, const std::vector<int>& turns)
{
  std::vector<Vec2> result(cellRegion.size(), Vec2::Zero());
  for (size_t c = 0; c < cellRegion.size(); ++c)
  {
    if (patterned[c])
    {
      result[c] = motions.Of(static_cast<vtkIdType>(c), turns[cellRegion[c]]);
    }
  }
  return result;
}

// Per cell: in a region and with a pattern (no negative slice), read once
// for the three CellMotions calls.
std::vector<char> PatternedCells(const std::vector<int>& cellRegion,
  const std::vector<double>* slices)
{
  std::vector<char> result(cellRegion.size(), 0);
  for (size_t c = 0; c < cellRegion.size(); ++c)
  {
    result[c] = cellRegion[c] >= 0 && !(slices && (*slices)[c] < 0.0);
  }
  return result;
}

// One-component values as doubles (as GetComponent gives them), read
// through the array's own type.
std::vector<double> ReadScalars(vtkDataArray* array)
{
  std::vector<double> values(static_cast<size_t>(array->GetNumberOfTuples()));
  rap::DispatchArray(array, [&values](auto* typed) {
    const auto range = vtk::DataArrayValueRange<1>(typed);
    std::copy(range.cbegin(), range.cend(), values.begin());
  });
  return values;
}

// Three-component tuples as vectors, the same way.
std::vector<Vec3> ReadVectors(vtkDataArray* array)
{
  std::vector<Vec3> values(static_cast<size_t>(array->GetNumberOfTuples()));
  rap::DispatchArray(array, [&values](auto* typed) {
    size_t i = 0;
    for (const auto tuple : vtk::DataArrayTupleRange<3>(typed))
    {
      values[i++] = Vec3(static_cast<double>(tuple[0]),
        static_cast<double>(tuple[1]),
        static_cast<double>(tuple[2]));
    }
  });
  return values;
}

// The input arrays vtkFlowAdjust reads (see the class description), and
// their values.
struct InputArrays
{
  vtkDataArray* Regions = nullptr;
  vtkDataArray* Motion = nullptr;
  vtkDataArray* Directions = nullptr;
  vtkDataArray* Slices = nullptr;
  std::vector<double> RegionValues;
  std::vector<double> SliceValues;
  std::vector<Vec3> MotionValues;
  std::vector<Vec3> DirectionValues;

  const std::vector<double>* SliceValuesOrNull() const
  {
    return this->Slices ? &this->SliceValues : nullptr;
  }
  const std::vector<Vec3>* MotionValuesOrNull() const
  {
    return this->Motion ? &this->MotionValues : nullptr;
  }
  const std::vector<Vec3>* DirectionValuesOrNull() const
  {
    return this->Directions ? &this->DirectionValues : nullptr;
  }
};

// The input arrays 0 to 3 (vtkRAPArrays::FindInput), checked; false with an
// error naming the first that is missing or of the wrong shape. Reads the
// values when read is set.
bool FindInputs(vtkFlowAdjust* self,
  vtkPolyData* input,
  bool read,
  InputArrays& a,
  std::string& error)
{
  using A = vtkRAPArrays;
  a.Regions = A::FindInput(self, vtkFlowAdjust::REGION_INPUT, input, A::REGION_ID, error);
  if (error.empty())
  {
    a.Motion = A::FindInput(self, vtkFlowAdjust::MOTION_INPUT, input, A::RAP_MOTION, error);
  }
  if (error.empty())
  {
    a.Directions =
      A::FindInput(self, vtkFlowAdjust::DIRECTION_INPUT, input, A::RAP_DIRECTION, error);
  }
  if (error.empty())
  {
    a.Slices = A::FindInput(self, vtkFlowAdjust::SLICE_INPUT, input, A::RAP_SLICE, error);
  }
  auto missing = [](const char* kind, const char* name) {
    return std::string("the surface has no ") + kind + " array '" + (name ? name : "(none)") + "'";
  };
  if (error.empty() && !a.Regions)
  {
    error = missing("cell", self->GetRegionArrayName());
  }
  if (error.empty() && !a.Motion && !a.Directions)
  {
    error = missing("point", self->GetDirectionArrayName());
  }
  if (!error.empty())
  {
    error += " (vtkRAPOrient's output has them all)";
    return false;
  }
  if (read)
  {
    a.RegionValues = ReadScalars(a.Regions);
    a.SliceValues = a.Slices ? ReadScalars(a.Slices) : std::vector<double>();
    a.MotionValues = a.Motion ? ReadVectors(a.Motion) : std::vector<Vec3>();
    // Directions average into the motion only without RAPMotion.
    a.DirectionValues = a.Directions && !a.Motion ? ReadVectors(a.Directions) : std::vector<Vec3>();
  }
  return true;
}

// Compact region indices (0 to the number of regions - 1) of the polygon
// cells, -1 for the others; returns the number of regions.
int CompactRegions(vtkPolyData* input,
  const std::vector<double>& regions,
  std::vector<int>& cellRegion)
{
  const vtkIdType numCells = input->GetNumberOfCells();
  std::unordered_map<long long, int> regionIndex;
  cellRegion.assign(numCells, -1);
  const vtkIdType polyOffset = input->GetNumberOfVerts() + input->GetNumberOfLines();
  long long lastKey = 0;
  int lastIndex = -1; // neighbouring cells mostly share a region: no hash for them
  for (vtkIdType c = polyOffset; c < numCells; ++c)
  {
    const double r = regions[c];
    if (std::isfinite(r))
    {
      const long long key = std::llround(r);
      if (lastIndex < 0 || key != lastKey)
      {
        lastIndex =
          regionIndex.emplace(key, static_cast<int>(regionIndex.size())).first->second;
        lastKey = key;
      }
      cellRegion[c] = lastIndex;
    }
  }
  return static_cast<int>(regionIndex.size());
}

// What the picture shows and which way each cell moves on screen, in a
// buffer of at most maximumBufferSize pixels on its long side (Scale: buffer
// pixels per picture pixel). Made in place: Scene points at Buffer.
struct Picture
{
  std::vector<std::array<int, 3>> Triangles;
  std::vector<vtkIdType> TriangleCell;
  rap::ItemBuffer Buffer;
  rap::ScreenScene Scene;
  ScreenMotions Motions;
  double Scale = 1.0;

  void Make(vtkPolyData* input, vtkCamera* camera, const int imageSize[2], int maximumBufferSize,
    const std::vector<int>& cellRegion, const InputArrays& arrays, int symmetry)
  {
    const vtkIdType numCells = input->GetNumberOfCells();
    Triangulate(input, this->Triangles, this->TriangleCell);
    this->Scale = std::min(
      1.0, static_cast<double>(maximumBufferSize) / std::max(imageSize[0], imageSize[1]));
    const int size[2] = { std::max(1, static_cast<int>(std::lround(this->Scale * imageSize[0]))),
      std::max(1, static_cast<int>(std::lround(this->Scale * imageSize[1]))) };
    vtkMatrix4x4* composite = camera->GetCompositeProjectionTransformMatrix(
      static_cast<double>(imageSize[0]) / imageSize[1], -1, 1);
    const Eigen::Matrix4d matrix = rap::ItemBuffer::Matrix(composite->GetData());
    std::vector<Vec3> points;
    rap::ReadPoints(input->GetPoints(), points);
    rap::ScreenScene& scene = this->Scene;
    scene.Buffer = &this->Buffer;
    scene.Points = rap::ItemBuffer::Project(points, matrix, size[0], size[1]);
    this->Buffer.Rasterize(size[0], size[1], scene.Points, this->Triangles, rap::SMPFor);
    scene.Depths = rap::DepthRange(this->Buffer);
    scene.ItemCell.assign(this->TriangleCell.begin(), this->TriangleCell.end());
    scene.CellRegion = cellRegion;
    std::vector<char> visible(numCells, 0);
    for (int item : this->Buffer.Items())
    {
      if (item >= 0)
      {
        visible[this->TriangleCell[item]] = 1;
      }
    }
    // A cell's centre on screen: its first triangle's (inside the cell).
    scene.CellCentre.resize(numCells);
    for (size_t t = 0; t < this->Triangles.size(); ++t)
    {
      const vtkIdType cell = this->TriangleCell[t];
      if ((t == 0 || cell != this->TriangleCell[t - 1]) && visible[cell])
      {
        const std::array<int, 3>& tri = this->Triangles[t];
        const Vec3 centre = (points[tri[0]] + points[tri[1]] + points[tri[2]]) / 3.0;
        scene.CellCentre[cell] = rap::ItemBuffer::ProjectPoint(centre, matrix, size[0], size[1]);
      }
    }
    this->Motions = ProjectMotions(points,
      visible,
      this->Triangles,
      this->TriangleCell,
      arrays.MotionValuesOrNull(),
      arrays.DirectionValuesOrNull(),
      matrix,
      size,
      symmetry);
  }
};

// A new cell array of output named name, all zero.
vtkUnsignedCharArray* AddZeroCellArray(vtkPolyData* output, const char* name)
{
  vtkNew<vtkUnsignedCharArray> array;
  array->SetName(name);
  array->SetNumberOfTuples(output->GetNumberOfCells());
  array->Fill(0);
  output->GetCellData()->AddArray(array);
  return array;
}

// What in the settings cannot work, as one line ("" when they can).
std::string SettingsError(int symmetry, const int imageSize[2])
{
  if (symmetry != 1 && symmetry != 2 && symmetry != 4)
  {
    return "symmetry must be 1, 2 or 4, not " + std::to_string(symmetry);
  }
  if (imageSize[0] < 1 || imageSize[1] < 1)
  {
    return "the image size must be positive, not " + std::to_string(imageSize[0]) + " x " +
      std::to_string(imageSize[1]);
  }
  return std::string();
}

// The measure along curveEdges with the regions turned by turns, and with
// none; the turns are kept only if they do not lower it (then Turns is
// all zero again and After the same as Before).
struct Measured
{
  rap::OppositionResult Before, After;
  std::vector<int> Turns;
  std::vector<double> Angles; // per curve edge, with the kept turns
  std::vector<char> Patterned;

  Measured(const Picture& picture, const std::vector<rap::CurveEdge>& curveEdges,
    const std::vector<int>& cellRegion, const InputArrays& arrays, std::vector<int> turns,
    double sideOffset)
    : Turns(std::move(turns))
    , Patterned(PatternedCells(cellRegion, arrays.SliceValuesOrNull()))
  {
    rap::OppositionOptions measure;
    measure.SideOffset = std::max(1.0, picture.Scale * sideOffset);
    const std::vector<int> none(this->Turns.size(), 0);
    auto motion = [&](const std::vector<int>& t) {
      return CellMotions(cellRegion, this->Patterned, picture.Motions, t);
    };
    // No turns (one region, or none chosen) measure what none do: one
    // measure then, as when the turns are dropped.
    std::vector<double> unturned;
    this->Before =
      rap::MeasureOpposition(picture.Scene, motion(none), curveEdges, measure, &unturned);
    if (this->Turns != none)
    {
      this->After = rap::MeasureOpposition(
        picture.Scene, motion(this->Turns), curveEdges, measure, &this->Angles);
    }
    if (this->Turns == none || this->After.OppositeShare() < this->Before.OppositeShare())
    {
      this->Turns = none;
      this->After = this->Before;
      this->Angles = std::move(unturned);
    }
  }
};

}

vtkFlowAdjust::vtkFlowAdjust()
  : Camera(nullptr)
  , Symmetry(2)
  , Adjust(true)
  , Alpha(1.0)
  , Beta(0.0)
  , CollapseThreshold(0.02)
  , NumberOfDirections(36)
  , SideOffset(2.0)
  , MaximumBufferSize(1024)
  , ReversedArrayName(nullptr)
  , NumberOfRegions(0)
  , NumberOfReversedRegions(0)
  , InitialEnergy(0.0)
  , FinalEnergy(0.0)
  , OppositeShare(0.0)
  , AlignedShare(0.0)
  , UnadjustedOppositeShare(0.0)
  , VisibleCurveLength(0.0)
  , NeutralShare(0.0)
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
  this->ImageSize[0] = this->ImageSize[1] = 1000;
  vtkRAPArrays::SetInputArray(this, REGION_INPUT, 0, vtkRAPArrays::REGION_ID);
  vtkRAPArrays::SetInputArray(this, MOTION_INPUT, 0, vtkRAPArrays::RAP_MOTION);
  vtkRAPArrays::SetInputArray(this, DIRECTION_INPUT, 0, vtkRAPArrays::RAP_DIRECTION);
  vtkRAPArrays::SetInputArray(this, SLICE_INPUT, 0, vtkRAPArrays::RAP_SLICE);
  this->SetReversedArrayName(vtkRAPArrays::GetName(vtkRAPArrays::FLOW_REVERSED));
}

vtkFlowAdjust::~vtkFlowAdjust()
{
  this->SetCamera(nullptr);
  this->SetReversedArrayName(nullptr);
}

void vtkFlowAdjust::SetRegionArrayName(const char* name)
{
  vtkRAPArrays::SetInputArray(this, REGION_INPUT, 0, vtkRAPArrays::REGION_ID, name ? name : "");
}

const char* vtkFlowAdjust::GetRegionArrayName()
{
  return vtkRAPArrays::GetInputArrayName(this, REGION_INPUT);
}

void vtkFlowAdjust::SetMotionArrayName(const char* name)
{
  vtkRAPArrays::SetInputArray(this, MOTION_INPUT, 0, vtkRAPArrays::RAP_MOTION, name ? name : "");
}

const char* vtkFlowAdjust::GetMotionArrayName()
{
  return vtkRAPArrays::GetInputArrayName(this, MOTION_INPUT);
}

void vtkFlowAdjust::SetDirectionArrayName(const char* name)
{
  vtkRAPArrays::SetInputArray(
    this, DIRECTION_INPUT, 0, vtkRAPArrays::RAP_DIRECTION, name ? name : "");
}

const char* vtkFlowAdjust::GetDirectionArrayName()
{
  return vtkRAPArrays::GetInputArrayName(this, DIRECTION_INPUT);
}

void vtkFlowAdjust::SetSliceArrayName(const char* name)
{
  vtkRAPArrays::SetInputArray(this, SLICE_INPUT, 0, vtkRAPArrays::RAP_SLICE, name ? name : "");
}

const char* vtkFlowAdjust::GetSliceArrayName()
{
  return vtkRAPArrays::GetInputArrayName(this, SLICE_INPUT);
}

int vtkFlowAdjust::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

vtkMTimeType vtkFlowAdjust::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->Camera)
  {
    t = std::max(t, this->Camera->GetMTime());
  }
  return t;
}

int vtkFlowAdjust::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* curves = vtkPolyData::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  vtkPolyData::GetData(outputVector, 1)->Initialize();
  this->NumberOfRegions = this->NumberOfReversedRegions = 0;
  this->InitialEnergy = this->FinalEnergy = 0.0;
  this->OppositeShare = this->AlignedShare = this->UnadjustedOppositeShare = 0.0;
  this->VisibleCurveLength = this->NeutralShare = 0.0;
  output->ShallowCopy(input);
  if (input->GetNumberOfPoints() == 0)
  {
    return 1;
  }
  auto fail = [&](const std::string& message) {
    vtkErrorMacro("vtkFlowAdjust: " << message);
    output->Initialize();
    return 0;
  };
  InputArrays arrays;
  std::string error;
  // The loops below index points by the cells' point ids.
  if (!FindInputs(this, input, true, arrays, error) || !rap::CheckPointIds(input, error) ||
    !(error = SettingsError(this->Symmetry, this->ImageSize)).empty())
  {
    return fail(error);
  }
  std::vector<int> cellRegion;
  const int nr = CompactRegions(input, arrays.RegionValues, cellRegion);
  this->NumberOfRegions = nr;
  vtkUnsignedCharArray* reversed = AddZeroCellArray(output, this->ReversedArrayName);
  if (!this->Camera || nr == 0)
  {
    return 1;
  }
  Picture picture;
  picture.Make(input, this->Camera, this->ImageSize, this->MaximumBufferSize, cellRegion, arrays,
    this->Symmetry);
  std::vector<int> turns(nr, 0);
  if (this->Adjust && this->Symmetry > 1 && nr > 1)
  {
    const rap::RegionGraph graph =
      BuildGraph(picture.Buffer, picture.TriangleCell, cellRegion, nr, picture.Motions);
    rap::FlowAdjustOptions options;
    options.Alpha = this->Alpha;
    options.Beta = this->Beta;
    options.CollapseThreshold = this->CollapseThreshold;
    const rap::FlowAdjustResult result = rap::ChooseRegionTurns(graph, options);
    this->InitialEnergy = result.InitialEnergy;
    this->FinalEnergy = result.FinalEnergy;
    turns = result.Turns;
  }

  // The measure, with and without the turns; keep the turns only if they do
  // not lower it.
  const std::vector<rap::CurveEdge> curveEdges = CurveEdges(curves, input);
  const Measured measured(picture, curveEdges, cellRegion, arrays, turns, this->SideOffset);
  if (measured.Turns != turns)
  {
    this->FinalEnergy = this->InitialEnergy;
  }
  turns = measured.Turns;
  this->WriteMeasuredCurves(
    input, curveEdges, measured.Angles, vtkPolyData::GetData(outputVector, 1));
  this->UnadjustedOppositeShare = measured.Before.OppositeShare();
  this->OppositeShare = measured.After.OppositeShare();
  this->AlignedShare = measured.After.AlignedShare();
  this->VisibleCurveLength = measured.After.VisibleLength / picture.Scale;
  this->NeutralShare = rap::NeutralShare(picture.Scene, measured.Patterned);
  for (int t : turns)
  {
    this->NumberOfReversedRegions += t != 0 ? 1 : 0;
  }
  if (this->NumberOfReversedRegions > 0)
  {
    this->ApplyTurns(input, output, cellRegion, turns, reversed);
  }
  return 1;
}

void vtkFlowAdjust::WriteMeasuredCurves(vtkPolyData* input,
  const std::vector<rap::CurveEdge>& edges, const std::vector<double>& angles, vtkPolyData* output)
{
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkFloatArray> angle;
  angle->SetName(vtkRAPArrays::GetName(vtkRAPArrays::OPPOSITION_ANGLE));
  vtkNew<vtkUnsignedCharArray> kind;
  kind->SetName(vtkRAPArrays::GetName(vtkRAPArrays::OPPOSITION));
  for (size_t k = 0; k < edges.size(); ++k)
  {
    const vtkIdType line[2] = { edges[k].A, edges[k].B };
    lines->InsertNextCell(2, line);
    angle->InsertNextValue(static_cast<float>(angles[k]));
    kind->InsertNextValue(static_cast<unsigned char>(angles[k] == -1.0 ? 0
        : angles[k] > 120.0                                           ? 1
        : angles[k] >= 0.0 && angles[k] < 60.0                        ? 2
                                                                      : 3));
  }
  output->SetPoints(input->GetPoints());
  output->SetLines(lines);
  output->GetCellData()->AddArray(angle);
  output->GetCellData()->AddArray(kind);
}

namespace
{
// Where ApplyTurns turns motions and directions: about their cell's normal,
// a point about its first cell's (the turn of that cell's region).
struct TurnFrames
{
  std::vector<Vec3> CellNormal, PointNormal;
  std::vector<int> CellTurn, PointTurn; // 0 (or -1: a point of no region's cell) for none

  TurnFrames(vtkPolyData* input, const std::vector<int>& cellRegion, const std::vector<int>& turns)
  {
    const vtkIdType numCells = input->GetNumberOfCells();
    this->CellNormal.assign(numCells, Vec3::Zero());
    this->CellTurn.assign(numCells, 0);
    this->PointTurn.assign(input->GetNumberOfPoints(), -1);
    this->PointNormal.assign(input->GetNumberOfPoints(), Vec3::Zero());
    std::vector<Vec3> points;
    rap::ReadPoints(input->GetPoints(), points);
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < numCells; ++c)
    {
      input->GetCellPoints(c, ids);
      this->CellTurn[c] = cellRegion[c] >= 0 ? turns[cellRegion[c]] : 0;
      if (ids->GetNumberOfIds() >= 3)
      {
        const Vec3& p0 = points[ids->GetId(0)];
        this->CellNormal[c] =
          (points[ids->GetId(1)] - p0).cross(points[ids->GetId(2)] - p0).normalized();
      }
      for (vtkIdType k = 0; k < ids->GetNumberOfIds() && cellRegion[c] >= 0; ++k)
      {
        if (this->PointTurn[ids->GetId(k)] < 0)
        {
          this->PointTurn[ids->GetId(k)] = this->CellTurn[c];
          this->PointNormal[ids->GetId(k)] = this->CellNormal[c];
        }
      }
    }
  }

  // A copy of array (3 components per cell, or per point) with its turned
  // tuples turned by their turn in units of a 1/symmetry turn, read and
  // written through the array's own type.
  vtkSmartPointer<vtkDataArray> Turned(vtkDataArray* array, bool perCell, int symmetry) const
  {
    vtkSmartPointer<vtkDataArray> copy = vtk::TakeSmartPointer(array->NewInstance());
    copy->DeepCopy(array);
    const std::vector<int>& turn = perCell ? this->CellTurn : this->PointTurn;
    const std::vector<Vec3>& normal = perCell ? this->CellNormal : this->PointNormal;
    rap::DispatchArray(copy, [&](auto* typed) {
      using T = vtk::GetAPIType<std::remove_pointer_t<decltype(typed)>>;
      auto tuples = vtk::DataArrayTupleRange<3>(typed);
      for (vtkIdType i = 0; i < tuples.size(); ++i)
      {
        if (turn[i] > 0)
        {
          auto tuple = tuples[i];
          const Vec3 v(static_cast<double>(tuple[0]),
            static_cast<double>(tuple[1]),
            static_cast<double>(tuple[2]));
          const Vec3 w = rap::Turned(v, normal[i], turn[i], symmetry);
          for (int k = 0; k < 3; ++k)
          {
            tuple[k] = static_cast<T>(w[k]);
          }
        }
      }
    });
    return copy;
  }
};
}

void vtkFlowAdjust::ApplyTurns(vtkPolyData* input, vtkPolyData* output,
  const std::vector<int>& cellRegion, const std::vector<int>& turns,
  vtkUnsignedCharArray* reversed)
{
  // Slices turn by NumberOfDirections / Symmetry per turn; motions and
  // directions turn about their cell's normal (TurnFrames).
  const int n = this->Symmetry;
  const vtkIdType numCells = input->GetNumberOfCells();
  const TurnFrames frames(input, cellRegion, turns);
  InputArrays arrays;
  std::string error;
  FindInputs(this, input, false, arrays, error);
  if (arrays.Directions)
  {
    output->GetPointData()->AddArray(frames.Turned(arrays.Directions, false, n));
  }
  if (arrays.Motion)
  {
    output->GetCellData()->AddArray(frames.Turned(arrays.Motion, true, n));
  }
  const int step = this->NumberOfDirections / n;
  for (vtkIdType c = 0; c < numCells; ++c)
  {
    reversed->SetValue(c, static_cast<unsigned char>(frames.CellTurn[c]));
  }
  if (arrays.Slices)
  {
    vtkSmartPointer<vtkDataArray> newSlices = vtk::TakeSmartPointer(arrays.Slices->NewInstance());
    newSlices->DeepCopy(arrays.Slices);
    output->GetCellData()->AddArray(newSlices);
    rap::DispatchArray(newSlices, [&](auto* typed) {
      using T = vtk::GetAPIType<std::remove_pointer_t<decltype(typed)>>;
      auto slices = vtk::DataArrayValueRange<1>(typed);
      for (vtkIdType c = 0; c < numCells; ++c)
      {
        const int t = frames.CellTurn[c];
        const double slice = static_cast<double>(slices[c]);
        if (t > 0 && slice >= 0.0)
        {
          slices[c] = static_cast<T>(
            std::fmod(std::round(slice) + t * step, static_cast<double>(this->NumberOfDirections)));
        }
      }
    });
  }
}

void vtkFlowAdjust::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto name = [](const char* s) { return s ? s : "(none)"; };
  os << indent << "Camera: " << this->Camera << "\n";
  os << indent << "ImageSize: " << this->ImageSize[0] << " x " << this->ImageSize[1] << "\n";
  os << indent << "Symmetry: " << this->Symmetry << "\n";
  os << indent << "Adjust: " << this->Adjust << "\n";
  os << indent << "Alpha: " << this->Alpha << "\n";
  os << indent << "Beta: " << this->Beta << "\n";
  os << indent << "CollapseThreshold: " << this->CollapseThreshold << "\n";
  os << indent << "NumberOfDirections: " << this->NumberOfDirections << "\n";
  os << indent << "SideOffset: " << this->SideOffset << "\n";
  os << indent << "MaximumBufferSize: " << this->MaximumBufferSize << "\n";
  os << indent << "RegionArrayName: " << name(this->GetRegionArrayName()) << "\n";
  os << indent << "DirectionArrayName: " << name(this->GetDirectionArrayName()) << "\n";
  os << indent << "SliceArrayName: " << name(this->GetSliceArrayName()) << "\n";
  os << indent << "MotionArrayName: " << name(this->GetMotionArrayName()) << "\n";
  os << indent << "ReversedArrayName: " << name(this->ReversedArrayName) << "\n";
  os << indent << "NumberOfRegions: " << this->NumberOfRegions << "\n";
  os << indent << "NumberOfReversedRegions: " << this->NumberOfReversedRegions << "\n";
  os << indent << "InitialEnergy: " << this->InitialEnergy << "\n";
  os << indent << "FinalEnergy: " << this->FinalEnergy << "\n";
  os << indent << "OppositeShare: " << this->OppositeShare << "\n";
  os << indent << "AlignedShare: " << this->AlignedShare << "\n";
  os << indent << "UnadjustedOppositeShare: " << this->UnadjustedOppositeShare << "\n";
  os << indent << "VisibleCurveLength: " << this->VisibleCurveLength << "\n";
  os << indent << "NeutralShare: " << this->NeutralShare << "\n";
}
