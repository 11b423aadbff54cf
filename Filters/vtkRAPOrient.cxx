#include "vtkRAPOrient.h"

#include "vtkRAPArrays.h"
#include "rapCurveSnap.h"
#include "rapOrientedTiling.h"
#include "rapPolyData.h"
#include "rapTileFrame.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"
#include "vtkPolyData.h"
#include "vtkSignedCharArray.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <Eigen/Dense>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <numeric>
#include <queue>

vtkStandardNewMacro(vtkRAPOrient);

namespace
{

const char* const kStepNames[] = { "mesh",
  "field",
  "curves",
  "orientation",
  "stripes",
  "coordinates",
  "flow regions",
  "arrays" };
constexpr int kSteps = static_cast<int>(sizeof(kStepNames) / sizeof(kStepNames[0]));

double SecondsSince(std::chrono::steady_clock::time_point& start)
{
  const auto now = std::chrono::steady_clock::now();
  const double seconds = std::chrono::duration<double>(now - start).count();
  start = now;
  return seconds;
}

// Representative unit tangent directions of the field; false with an error on
// bad values. Points where the field vanishes (or is normal to the surface, or
// an isotropic tensor) take the mean direction of their neighbours (power form
// in their tangent plane), layer by layer.
bool ReadField(const rap::PolyDataMesh& pmesh, vtkDataArray* array, int symmetry,
  std::vector<rap::Vec3>& directions, vtkIdType& filled, std::string& error)
{
  const rap::SurfaceMesh& mesh = pmesh.Mesh;
  const int nv = mesh.NumberOfVertices();
  const std::string name = array->GetName() ? array->GetName() : "(unnamed)";
  std::vector<double> magnitude(nv, 0.0);
  directions.assign(nv, rap::Vec3::Zero());
  const int comps = array->GetNumberOfComponents();
  if (comps == 3)
  {
    std::vector<rap::Vec3> vectors;
    if (!rap::ReadVectors(array, vectors, error))
    {
      return false;
    }
    vectors = pmesh.ToVertices(std::move(vectors));
    for (int v = 0; v < nv; ++v)
    {
      const rap::Vec3& n = mesh.VertexNormal(v);
      const rap::Vec3 tangent = vectors[v] - vectors[v].dot(n) * n;
      if (mesh.IsUsedVertex(v) && tangent.norm() > 1e-12 * vectors[v].norm())
      {
        magnitude[v] = tangent.norm();
        directions[v] = tangent / magnitude[v];
      }
    }
  }
  else if (comps == 6 || comps == 9)
  {
    if (symmetry == 1)
    {
      error = "point array '" + name +
        "' holds tensors, whose lines have no sign: use symmetry 2 (lines) or 4 (crosses)";
      return false;
    }
    std::vector<Eigen::Matrix3d> tensors;
    if (!rap::ReadSymmetricTensors(array, tensors, error))
    {
      return false;
    }
    tensors = pmesh.ToVertices(std::move(tensors));
    for (int v = 0; v < nv; ++v)
    {
      if (!mesh.IsUsedVertex(v))
      {
        continue;
      }
      rap::Vec3 b1, b2;
      mesh.TangentBasis(v, b1, b2);
      // The tangent-projected tensor in (b1, b2): its major direction.
      const double t11 = b1.dot(tensors[v] * b1), t22 = b2.dot(tensors[v] * b2);
      const double t12 = b1.dot(tensors[v] * b2);
      // The representative: the eigenvector at angle (-90, 90] from b1.
      const double t = 0.5 * std::atan2(2.0 * t12, t11 - t22);
      directions[v] = std::cos(t) * b1 + std::sin(t) * b2;
      magnitude[v] = std::hypot(0.5 * (t11 - t22), t12);
    }
  }
  else
  {
    error = "point array '" + name + "' has " + std::to_string(comps) +
      " components; the field needs 3 (vectors), 6 or 9 (symmetric tensors)";
    return false;
  }

  const double largest = *std::max_element(magnitude.begin(), magnitude.end());
  if (!(largest > 0.0))
  {
    error = "the field '" + name +
      "' is zero (or normal to the surface, or isotropic) at every point";
    return false;
  }
  std::vector<char> known(nv, 0);
  std::queue<int> queue;
  for (int v = 0; v < nv; ++v)
  {
    if (magnitude[v] > 1e-9 * largest)
    {
      known[v] = 1;
      queue.push(v);
    }
  }
  filled = 0;
  while (!queue.empty())
  {
    const int i = queue.front();
    queue.pop();
    for (int k = 0; k < mesh.NumberOfSpokes(i); ++k)
    {
      const int j = mesh.Spoke(i, k);
      if (known[j])
      {
        continue;
      }
      // Average the directions of j's known neighbours in j's tangent plane.
      rap::Vec3 b1, b2;
      mesh.TangentBasis(j, b1, b2);
      std::complex<double> sum(0.0, 0.0);
      for (int m = 0; m < mesh.NumberOfSpokes(j); ++m)
      {
        const int w = mesh.Spoke(j, m);
        if (known[w])
        {
          const rap::Vec3& d = directions[w];
          sum += std::polar(1.0, symmetry * std::atan2(d.dot(b2), d.dot(b1)));
        }
      }
      const double t = std::abs(sum) > 0.0 ? std::arg(sum) / symmetry : 0.0;
      directions[j] = std::cos(t) * b1 + std::sin(t) * b2;
      known[j] = 1;
      ++filled;
      queue.push(j);
    }
  }
  for (int v = 0; v < nv; ++v)
  {
    if (mesh.IsUsedVertex(v) && !known[v])
    {
      error = "the field '" + name +
        "' is zero at every point of a connected part of the surface (point " +
        std::to_string(v) + ")";
      return false;
    }
  }
  return true;
}

// The curves as the mesh edges they run along (rap::CurveEdges):
// curveEdges[e] is +1 where a curve runs along edge e's half-edge
// mesh.EdgeHalfEdgeOf(e), -1 where it runs against it; gaps counts where a
// curve was split. False with an error for curves too far from the surface.
bool SnapCurves(const rap::PolyDataMesh& pmesh, vtkPolyData* curves, double tolerance,
  const char* edgeArray, const char* weightArray, std::vector<signed char>& curveEdges, int& gaps,
  std::string& error)
{
  const rap::SurfaceMesh& mesh = pmesh.Mesh;
  curveEdges.assign(mesh.NumberOfEdges(), 0);
  gaps = 0;
  if (!curves || !curves->GetLines() || curves->GetLines()->GetNumberOfCells() == 0)
  {
    return true;
  }
  if (!rap::CheckPointIds(curves, error))
  {
    error = "the salient curves: " + error;
    return false;
  }
  const rap::CurveSnap snap(mesh);
  // Diagonals inside quad cells are no edges of the surface.
  rap::CurveEdges follow(snap, pmesh.QuadDiagonals(), tolerance);
  const std::vector<rap::MeshLocation> locations =
    rap::ReadCurveLocations(curves, pmesh, edgeArray, weightArray);
  auto it = vtk::TakeSmartPointer(curves->GetLines()->NewIterator());
  std::vector<rap::Vec3> points;
  std::vector<rap::MeshLocation> where;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    points.resize(static_cast<size_t>(n));
    where.clear();
    for (vtkIdType k = 0; k < n; ++k)
    {
      curves->GetPoint(ids[k], points[k].data());
      if (!locations.empty())
      {
        where.push_back(locations[ids[k]]);
      }
    }
    if (!follow.AddPolyline(points, where, error))
    {
      return false;
    }
  }
  curveEdges = follow.GetEdges();
  gaps = follow.NumberOfGaps();
  return true;
}

// The triangles of one cell.
struct FaceRange
{
  const int* First;
  const int* Last;
  const int* begin() const { return this->First; }
  const int* end() const { return this->Last; }
  bool empty() const { return this->First == this->Last; }
  int operator[](size_t k) const { return this->First[k]; }
};

// Slice (0..slices-1) of world direction w in a cell whose corners p have RAP
// coordinates q, by the rule vtkRAPMapper uses too (rapTileFrame); -1 if it
// is undefined.
int SliceOf(const std::vector<rap::Vec3>& p, const std::vector<Eigen::Vector2d>& q,
  const rap::Vec3& w, int slices)
{
  rap::TileFrame frame;
  return rap::FitTileFrame(p.data(), q.data(), p.size(), frame)
    ? rap::SliceOfDirection(frame, w, slices)
    : -1;
}

// The triangles of each cell, as compressed rows (one allocation, not one per cell).
struct CellFaces
{
  std::vector<int> Start;
  std::vector<int> List;
  FaceRange Of(vtkIdType c) const
  {
    return FaceRange{ this->List.data() + this->Start[c], this->List.data() + this->Start[c + 1] };
  }
};

CellFaces FacesOfCells(const rap::PolyDataMesh& pmesh, vtkIdType numCells)
{
  const rap::SurfaceMesh& mesh = pmesh.Mesh;
  CellFaces cells;
  cells.Start.assign(static_cast<size_t>(numCells) + 1, 0);
  cells.List.resize(mesh.NumberOfFaces());
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    ++cells.Start[pmesh.FaceCell[f] + 1];
  }
  std::partial_sum(cells.Start.begin(), cells.Start.end(), cells.Start.begin());
  std::vector<int> fill(cells.Start.begin(), cells.Start.end() - 1);
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    cells.List[fill[pmesh.FaceCell[f]]++] = f;
  }
  return cells;
}

// The input's polygons: how many, how many are quads (not strips of four
// points) and their mean side length, and the most corners of a cell.
struct QuadCount
{
  vtkIdType Quads = 0;
  vtkIdType Polygons = 0;
  double MeanSide = 0.0;
  int MaxCorners = 3;
};

QuadCount CountQuads(vtkPolyData* input, vtkIdType polyOffset, vtkIdType numCells)
{
  QuadCount count;
  double quadSides = 0.0; // sum of the quads' mean side lengths
  for (vtkIdType c = polyOffset; c < numCells; ++c)
  {
    vtkIdType npts = 0;
    const vtkIdType* pts = nullptr;
    input->GetCellPoints(c, npts, pts);
    count.MaxCorners = std::max(count.MaxCorners, static_cast<int>(npts));
    count.Polygons += 1;
    if (npts == 4 && input->GetCellType(c) != VTK_TRIANGLE_STRIP)
    {
      count.Quads += 1;
      for (int k = 0; k < 4; ++k)
      {
        double a[3], b[3];
        input->GetPoint(pts[k], a);
        input->GetPoint(pts[(k + 1) % 4], b);
        quadSides += 0.25 * std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
      }
    }
  }
  count.MeanSide = count.Quads > 0 ? quadSides / static_cast<double>(count.Quads) : 0.0;
  return count;
}

// The cell arrays from the tiling of the mesh: each input cell's region,
// tile corner coordinates, slice, singular flag and motion. Cells are
// independent, so Fill may run on any split of the cells.
struct CellTiling
{
  vtkPolyData* Input;
  const rap::PolyDataMesh& PMesh;
  const rap::OrientedTiling& Tiling;
  const rap::Orientation& Orient;
  const rap::FlowRegions& Flow;
  const CellFaces& Faces;
  const signed char* Signs;
  bool QuadCells;
  int Directions;
  int CornerValues;
  int* Regions;
  float* Motions;
  float* Corners;
  int* Slices;
  unsigned char* Singulars;

  // A cell's corners are input points, a face's corners mesh vertices: they
  // match by the vertex's input point. A welded seam point counts as its
  // vertex's point (welded copies are other point ids of the same vertex), a
  // split vertex's copy as the point it was split from.
  vtkIdType KeyOf(vtkIdType point) const
  {
    const int v = this->PMesh.VertexOfPoint(point);
    return v >= 0 ? this->PMesh.PointOfVertex(v) : point;
  }

  // A quad cell: one RAP on the unit square, its direction the mean of its
  // corners' oriented directions (each corner in the cell's region, from a
  // fan triangle that holds it). Returns the slice, or -1.
  int QuadCell(vtkIdList* ids, FaceRange faces, const std::vector<rap::Vec3>& p,
    std::vector<Eigen::Vector2d>& q, rap::Vec3& cellMotion) const
  {
    const rap::SurfaceMesh& mesh = this->PMesh.Mesh;
    const vtkIdType npts = ids->GetNumberOfIds();
    q = { { 0.0, 0.0 }, { 1.0, 0.0 }, { 1.0, 1.0 }, { 0.0, 1.0 } };
    rap::Vec3 w = rap::Vec3::Zero(), first = rap::Vec3::Zero();
    for (vtkIdType k = 0; k < npts; ++k)
    {
      const vtkIdType pointKey = this->KeyOf(ids->GetId(k));
      for (int f : faces)
      {
        const rap::Triangle& t = mesh.Face(f);
        int j = -1;
        for (int c = 0; c < 3; ++c)
        {
          j = pointKey == this->PMesh.PointOfVertex(t[c]) ? c : j;
        }
        if (j >= 0)
        {
          const rap::Vec3 d =
            this->Orient.Direction(mesh, t[j], this->Tiling.MotionBranch(f, j));
          w += d;
          first = k == 0 ? d : first;
          break;
        }
      }
    }
    if (w.norm() < 0.5)
    {
      w = first;
    }
    cellMotion = w.normalized();
    return SliceOf(p, q, w, this->Directions);
  }

  // A field-aligned cell: the fan triangles' tile coordinates chained onto
  // the first one's branch. Returns whether the cell gets no pattern.
  bool FieldAlignedCell(vtkIdList* ids, FaceRange faces, const std::vector<rap::Vec3>& p,
    std::vector<Eigen::Vector2d>& q, std::vector<char>& set, std::vector<vtkIdType>& pointKey,
    bool singularFace) const
  {
    const rap::SurfaceMesh& mesh = this->PMesh.Mesh;
    const vtkIdType npts = ids->GetNumberOfIds();
    bool bad = singularFace;
    bool have = false;
    set.assign(npts, 0);
    pointKey.resize(npts);
    for (vtkIdType k = 0; k < npts; ++k)
    {
      pointKey[k] = this->KeyOf(ids->GetId(k));
    }
    for (int f : faces)
    {
      const auto& uv = this->Tiling.FaceCoordinates(f);
      Eigen::Vector2d shift = Eigen::Vector2d::Zero();
      bool shifted = false;
      for (int j = 0; j < 3 && have; ++j)
      {
        for (vtkIdType k = 0; k < npts; ++k)
        {
          if (pointKey[k] == this->PMesh.PointOfVertex(mesh.Face(f)[j]) && set[k] && !shifted)
          {
            shift = (q[k] - uv[j]).array().round().matrix();
            shifted = true;
          }
        }
      }
      for (int j = 0; j < 3; ++j)
      {
        for (vtkIdType k = 0; k < npts; ++k)
        {
          if (pointKey[k] != this->PMesh.PointOfVertex(mesh.Face(f)[j]))
          {
            continue;
          }
          const Eigen::Vector2d value = uv[j] + shift;
          if (set[k] && (value - q[k]).norm() > 1e-6)
          {
            bad = true;
          }
          q[k] = value;
          set[k] = 1;
        }
      }
      have = true;
    }
    for (vtkIdType k = 0; k < npts; ++k)
    {
      bad = bad || !set[k];
    }
    if (bad && !singularFace && npts > 3)
    {
      // A polygon whose triangles' tiles do not meet on its diagonals (a
      // seam of the stripes, a jump of the field or a cut runs through
      // it), none singular: the first triangle's tiles continued over
      // the whole polygon (its affine map at every corner), rather than
      // a pattern-free polygon.
      const int f = faces[0];
      const rap::Triangle& t = mesh.Face(f);
      const auto& uv = this->Tiling.FaceCoordinates(f);
      Eigen::Matrix<double, 3, 2> g;
      g.col(0) = mesh.Point(t[1]) - mesh.Point(t[0]);
      g.col(1) = mesh.Point(t[2]) - mesh.Point(t[0]);
      Eigen::Matrix2d d;
      d.col(0) = uv[1] - uv[0];
      d.col(1) = uv[2] - uv[0];
      const Eigen::Matrix2d gram = g.transpose() * g;
      if (std::abs(gram.determinant()) > 1e-24 * gram.squaredNorm())
      {
        const Eigen::Matrix<double, 2, 3> map = d * gram.inverse() * g.transpose();
        for (vtkIdType k = 0; k < npts; ++k)
        {
          q[k] = uv[0] + map * (p[k] - mesh.Point(t[0]));
        }
        bad = false;
      }
    }
    return bad;
  }

  // Cells [firstCell, lastCell); returns how many of them are singular.
  int Fill(vtkIdType firstCell, vtkIdType lastCell) const
  {
    const rap::SurfaceMesh& mesh = this->PMesh.Mesh;
    vtkNew<vtkIdList> ids;
    std::vector<rap::Vec3> p;
    std::vector<Eigen::Vector2d> q;
    std::vector<char> set;
    std::vector<vtkIdType> pointKey;
    int badCells = 0;
    for (vtkIdType c = firstCell; c < lastCell; ++c)
    {
      float* cq = this->Corners + c * this->CornerValues;
      std::fill(cq, cq + this->CornerValues, 0.0f);
      const FaceRange faces = this->Faces.Of(c);
      this->Regions[c] =
        faces.empty() ? -1 : this->Flow.FaceRegion(this->Tiling.PatternFace(faces[0]));
      this->Slices[c] = -1;
      this->Singulars[c] = 1;
      std::fill(this->Motions + 3 * c, this->Motions + 3 * c + 3, 0.0f);
      if (faces.empty())
      {
        continue;
      }
      rap::Vec3 cellMotion = this->Tiling.FaceDirection(mesh, faces[0]);
      this->Input->GetCellPoints(c, ids);
      const vtkIdType npts = ids->GetNumberOfIds();
      p.resize(npts);
      q.assign(npts, Eigen::Vector2d::Zero());
      int signSum = 0;
      for (vtkIdType k = 0; k < npts; ++k)
      {
        this->Input->GetPoint(ids->GetId(k), p[k].data());
        signSum += this->Signs[ids->GetId(k)];
      }
      bool bad = false;
      for (int f : faces)
      {
        bad = bad || this->Tiling.IsSingular(f) ||
          (this->QuadCells && this->Tiling.FaceIndex(f) != 0);
      }
      if (this->QuadCells)
      {
        if (npts != 4 || this->Input->GetCellType(c) == VTK_TRIANGLE_STRIP)
        {
          continue;
        }
        const int s = this->QuadCell(ids, faces, p, q, cellMotion);
        bad = bad || s < 0;
        this->Slices[c] = bad ? -1 : vtkRAPArrays::SignedSlice(s, signSum, this->Directions);
      }
      else
      {
        bad = this->FieldAlignedCell(ids, faces, p, q, set, pointKey, bad);
        this->Slices[c] = bad ? -1 : vtkRAPArrays::SignedSlice(0, signSum, this->Directions);
      }
      this->Singulars[c] = bad ? 1 : 0;
      for (int k = 0; k < 3 && cellMotion.allFinite(); ++k)
      {
        this->Motions[3 * c + k] = static_cast<float>(cellMotion[k]);
      }
      for (vtkIdType k = 0; k < npts && 2 * k + 1 < this->CornerValues; ++k)
      {
        cq[2 * k] = static_cast<float>(q[k].x());
        cq[2 * k + 1] = static_cast<float>(q[k].y());
      }
      badCells += bad ? 1 : 0;
    }
    return badCells;
  }
};

// The tiling's options from the filter's settings (after UsedRAPSize is set).
rap::OrientedTiling::Options TilingOptions(
  vtkRAPOrient* self, int n, double turnUnits, bool quadCells, double meanEdgeLength)
{
  rap::OrientedTiling::Options options;
  options.Orient.Symmetry = n;
  options.Flow.BoundaryTurn = static_cast<int>(std::lround(turnUnits));
  // Regions and cuts at the scale of the tiles (defaults: no region smaller
  // than a tile or narrower than a third of one); cuts kept 1.5 tiles off the
  // curves, continuations traced for up to 60 tiles.
  const double tile = quadCells ? 2.0 * meanEdgeLength : self->GetUsedRAPSize();
  options.Flow.MinimumRegionArea = self->GetMinimumRegionArea() * tile * tile;
  options.Flow.MinimumRegionWidth = self->GetMinimumRegionWidth() * tile;
  options.Flow.CurveClearance = 1.5 * tile;
  options.Flow.NearCurveCost = 8.0;
  options.Flow.ContinuationLength = 60.0 * tile;
  options.FieldAligned = !quadCells;
  options.Stripes.Spacing = self->GetUsedRAPSize();
  options.Stripes.Iterations = self->GetStripeIterations();
  return options;
}

// The output arrays' names, as vtkRAPOrient's settings give them.
struct ArrayNames
{
  const char* Direction;
  const char* Sign;
  const char* Region;
  const char* Corners;
  const char* Slice;
  const char* Singular;
  const char* Motion;
};

// The point arrays (oriented direction, sign) and the cell arrays (region,
// tile corners, slice, singular flag, motion) of the tiling, written into
// huge-page memory in parallel and added to output; returns the number of
// singular cells.
int WriteArrays(const rap::PolyDataMesh& pmesh, const rap::OrientedTiling& tiling, int n,
  const CellFaces& cellFaces, bool quadCells, int directionCount, int maxCorners,
  const ArrayNames& names, vtkPolyData* input, vtkPolyData* output)
{
  const rap::SurfaceMesh& mesh = pmesh.Mesh;
  const rap::Orientation& orient = tiling.GetOrientation();
  const rap::FlowRegions& flow = tiling.GetFlowRegions();
  // Point arrays, written directly into huge-page memory, points in parallel.
  const vtkIdType np = input->GetNumberOfPoints();
  auto direction = rap::NewHugeArray<vtkDoubleArray>(names.Direction, 3, np);
  auto sign = rap::NewHugeArray<vtkSignedCharArray>(names.Sign, 1, np);
  double* directions = direction->GetPointer(0);
  signed char* signs = sign->GetPointer(0);
  vtkSMPTools::For(0, np, [&](vtkIdType first, vtkIdType last) {
    for (vtkIdType p = first; p < last; ++p)
    {
      const int v = pmesh.VertexOfPoint(p);
      rap::Vec3 d = rap::Vec3::Zero();
      int s = 1;
      if (v >= 0)
      {
        d = orient.Direction(mesh, v, tiling.VertexMotionBranch(v));
        s = (tiling.VertexMotionBranch(v) * (4 / n)) % 4 < 2 ? 1 : -1;
      }
      std::copy(d.data(), d.data() + 3, directions + 3 * p);
      signs[p] = static_cast<signed char>(s);
    }
  });

  // Cell arrays, the same way (cells are independent; the cell structure is
  // built by the first GetCellPoints above, so reading it is thread safe).
  const vtkIdType numCells = input->GetNumberOfCells();
  const int cornerValues = 2 * maxCorners;
  auto region = rap::NewHugeArray<vtkIntArray>(names.Region, 1, numCells);
  auto corners =
    rap::NewHugeArray<vtkFloatArray>(names.Corners, cornerValues, numCells);
  auto slice = rap::NewHugeArray<vtkIntArray>(names.Slice, 1, numCells);
  auto singular = rap::NewHugeArray<vtkUnsignedCharArray>(names.Singular, 1, numCells);
  auto motion = rap::NewHugeArray<vtkFloatArray>(names.Motion, 3, numCells);
  int* regions = region->GetPointer(0);
  float* motions = motion->GetPointer(0);
  float* cornerCoordinates = corners->GetPointer(0);
  int* slices = slice->GetPointer(0);
  unsigned char* singulars = singular->GetPointer(0);

  const CellTiling cells{ input, pmesh, tiling, orient, flow, cellFaces, signs, quadCells,
    directionCount, cornerValues, regions, motions, cornerCoordinates, slices, singulars };
  std::atomic<int> singularCells(0);
  vtkSMPTools::For(0, numCells, [&](vtkIdType firstCell, vtkIdType lastCell) {
    singularCells += cells.Fill(firstCell, lastCell);
  });
  output->GetPointData()->AddArray(direction);
  output->GetPointData()->AddArray(sign);
  output->GetCellData()->AddArray(region);
  output->GetCellData()->AddArray(corners);
  output->GetCellData()->AddArray(slice);
  output->GetCellData()->AddArray(singular);
  output->GetCellData()->AddArray(motion);
  return singularCells;
}

// The cuts (where the motion turns away from the curves) as lines of the
// input's points, with their turn in degrees and whether each continues a
// curve; returns the continuations' length.
double WriteCuts(const rap::FlowRegions& flow, const rap::PolyDataMesh& pmesh, int n,
  vtkPolyData* input, vtkPolyData* cutOutput)
{
  const rap::SurfaceMesh& mesh = pmesh.Mesh;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkFloatArray> turns;
  turns->SetName(vtkRAPArrays::GetName(vtkRAPArrays::CUT_TURN));
  vtkNew<vtkUnsignedCharArray> continues;
  continues->SetName(vtkRAPArrays::GetName(vtkRAPArrays::CONTINUES_CURVE));
  double continuation = 0.0;
  for (size_t k = 0; k < flow.CutEdges().size(); ++k)
  {
    const int h = mesh.EdgeHalfEdgeOf(flow.CutEdges()[k]);
    const vtkIdType line[2] = { pmesh.PointOfVertex(mesh.From(h)), pmesh.PointOfVertex(mesh.To(h)) };
    lines->InsertNextCell(2, line);
    turns->InsertNextValue(static_cast<float>(flow.CutTurns()[k] * 360.0 / n));
    continues->InsertNextValue(flow.CutContinuesCurve()[k]);
    continuation +=
      flow.CutContinuesCurve()[k] ? (mesh.Point(mesh.To(h)) - mesh.Point(mesh.From(h))).norm() : 0.0;
  }
  cutOutput->SetPoints(input->GetPoints());
  cutOutput->SetLines(lines);
  cutOutput->GetCellData()->AddArray(turns);
  cutOutput->GetCellData()->AddArray(continues);
  return continuation;
}

// The curves as the mesh edges they were snapped to, in their direction.
void WriteCurves(const rap::PolyDataMesh& pmesh, const std::vector<signed char>& curveEdges,
  vtkPolyData* input, vtkPolyData* curveOutput)
{
  const rap::SurfaceMesh& mesh = pmesh.Mesh;
  vtkNew<vtkCellArray> curveLines;
  for (int e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    if (curveEdges[e])
    {
      const int h = mesh.EdgeHalfEdgeOf(e);
      const int a = curveEdges[e] > 0 ? mesh.From(h) : mesh.To(h);
      const int b = curveEdges[e] > 0 ? mesh.To(h) : mesh.From(h);
      const vtkIdType line[2] = { pmesh.PointOfVertex(a), pmesh.PointOfVertex(b) };
      curveLines->InsertNextCell(2, line);
    }
  }
  curveOutput->SetPoints(input->GetPoints());
  curveOutput->SetLines(curveLines);
}
}

vtkRAPOrient::vtkRAPOrient()
  : Symmetry(2)
  , BoundaryTurn(180.0)
  , TilingMode(AUTOMATIC)
  , RAPSize(0.0)
  , UsedRAPSize(0.0)
  , CurveTolerance(0.01)
  , NumberOfDirections(36)
  , StripeIterations(4)
  , MinimumRegionArea(1.0)
  , MinimumRegionWidth(0.3)
  , DirectionArrayName(nullptr)
  , SignArrayName(nullptr)
  , RegionArrayName(nullptr)
  , CornerCoordinatesArrayName(nullptr)
  , SliceArrayName(nullptr)
  , SingularArrayName(nullptr)
  , MotionArrayName(nullptr)
  , SurfaceEdgeArrayName(nullptr)
  , SurfaceEdgeWeightArrayName(nullptr)
  , NumberOfRegions(0)
  , NumberOfCutEdges(0)
  , CutLength(0.0)
  , ContinuationLength(0.0)
  , NumberOfMergedRegions(0)
  , NumberOfBranchFaces(0)
  , NumberOfSingularCells(0)
  , NumberOfFilledPoints(0)
  , BoundaryAgreement(1.0)
  , UsedQuadCells(false)
  , NumberOfCurveGaps(0)
  , StepSeconds{}
  , Tiling(new rap::OrientedTiling)
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(3);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkRAPArrays::GetName(vtkRAPArrays::FIELD_TENSOR));
  this->SetDirectionArrayName(vtkRAPArrays::GetName(vtkRAPArrays::RAP_DIRECTION));
  this->SetSignArrayName(vtkRAPArrays::GetName(vtkRAPArrays::RAP_SIGN));
  this->SetRegionArrayName(vtkRAPArrays::GetName(vtkRAPArrays::REGION_ID));
  this->SetCornerCoordinatesArrayName(vtkRAPArrays::GetName(vtkRAPArrays::RAP_CORNER_COORDINATES));
  this->SetSliceArrayName(vtkRAPArrays::GetName(vtkRAPArrays::RAP_SLICE));
  this->SetSingularArrayName(vtkRAPArrays::GetName(vtkRAPArrays::RAP_SINGULAR));
  this->SetMotionArrayName(vtkRAPArrays::GetName(vtkRAPArrays::RAP_MOTION));
  this->SetSurfaceEdgeArrayName(vtkRAPArrays::GetName(vtkRAPArrays::SURFACE_EDGE));
  this->SetSurfaceEdgeWeightArrayName(vtkRAPArrays::GetName(vtkRAPArrays::SURFACE_EDGE_WEIGHT));
}

vtkRAPOrient::~vtkRAPOrient()
{
  this->SetDirectionArrayName(nullptr);
  this->SetSignArrayName(nullptr);
  this->SetRegionArrayName(nullptr);
  this->SetCornerCoordinatesArrayName(nullptr);
  this->SetSliceArrayName(nullptr);
  this->SetSingularArrayName(nullptr);
  this->SetMotionArrayName(nullptr);
  this->SetSurfaceEdgeArrayName(nullptr);
  this->SetSurfaceEdgeWeightArrayName(nullptr);
}

int vtkRAPOrient::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

vtkDataArray* vtkRAPOrient::FindField(vtkPolyData* input, vtkInformationVector** inputVector)
{
  vtkDataArray* field = this->GetInputArrayToProcess(0, inputVector);
  vtkInformation* fieldInfo = this->GetInputArrayInformation(0);
  const char* fieldName = fieldInfo && fieldInfo->Has(vtkDataObject::FIELD_NAME())
    ? fieldInfo->Get(vtkDataObject::FIELD_NAME())
    : nullptr;
  const std::string tensorName = vtkRAPArrays::GetName(vtkRAPArrays::FIELD_TENSOR);
  const char* directionName = vtkRAPArrays::GetName(vtkRAPArrays::FIELD_DIRECTION);
  const bool defaultField = fieldName && fieldName == tensorName;
  if (!field && defaultField)
  {
    field = input->GetPointData()->GetArray(directionName);
  }
  if (!field || input->GetPointData()->GetArray(field->GetName()) != field)
  {
    std::string available;
    for (int i = 0; i < input->GetPointData()->GetNumberOfArrays(); ++i)
    {
      const char* name = input->GetPointData()->GetArrayName(i);
      available += std::string(available.empty() ? "" : ", ") + (name ? name : "(unnamed)");
    }
    vtkErrorMacro("vtkRAPOrient: the surface has no point field array '"
      << (fieldName ? fieldName : "(none)")
      << (defaultField ? "' (nor '" + std::string(directionName) + "')" : std::string("'"))
      << "; point arrays: " << (available.empty() ? "none" : available));
    return nullptr;
  }
  return field;
}

void vtkRAPOrient::ClearResults()
{
  this->NumberOfRegions = this->NumberOfCutEdges = this->NumberOfBranchFaces = 0;
  this->NumberOfSingularCells = this->NumberOfFilledPoints = 0;
  this->CutLength = this->ContinuationLength = 0.0;
  this->NumberOfMergedRegions = 0;
  this->BoundaryAgreement = 1.0;
  this->UsedRAPSize = 0.0;
  this->UsedQuadCells = false;
  this->NumberOfCurveGaps = 0;
  std::fill(this->StepSeconds, this->StepSeconds + kSteps, 0.0);
}

int vtkRAPOrient::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* curves = vtkPolyData::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* cutOutput = vtkPolyData::GetData(outputVector, 1);
  vtkPolyData* curveOutput = vtkPolyData::GetData(outputVector, 2);
  output->Initialize();
  cutOutput->Initialize();
  curveOutput->Initialize();
  this->ClearResults();
  auto clock = std::chrono::steady_clock::now();

  const int n = this->Symmetry;
  if (n != 1 && n != 2 && n != 4)
  {
    vtkErrorMacro("vtkRAPOrient: symmetry must be 1, 2 or 4, not " << n);
    return 0;
  }
  // A vector field has no sign to choose: the turn only matters for lines and crosses.
  const double turnUnits = n == 1 ? 0.0 : this->BoundaryTurn * n / 360.0;
  if (!(std::abs(turnUnits - std::round(turnUnits)) < 1e-6))
  {
    vtkErrorMacro("vtkRAPOrient: the boundary turn " << this->BoundaryTurn
                                                     << " degrees is not a multiple of "
                                                     << 360.0 / n << " (symmetry " << n << ")");
    return 0;
  }

  this->SetProgressText("mesh");
  this->UpdateProgress(0.0);
  rap::PolyDataMesh pmesh;
  std::string error;
  if (!input ||
    !pmesh.Build(input, error, rap::SurfaceMesh::BuildLevel::Full, rap::PolyDataMesh::Repair::Full))
  {
    vtkErrorMacro("vtkRAPOrient: " << (input ? error : std::string("no input")));
    return 0;
  }
  const rap::SurfaceMesh& mesh = pmesh.Mesh;
  this->StepSeconds[0] = SecondsSince(clock);

  // The field.
  vtkDataArray* field = this->FindField(input, inputVector);
  if (!field)
  {
    return 0;
  }
  std::vector<rap::Vec3> representatives;
  if (!rap::CheckArray(field, 1, 9, input->GetNumberOfPoints(), "point", field->GetName(), error) ||
    !ReadField(pmesh, field, n, representatives, this->NumberOfFilledPoints, error))
  {
    vtkErrorMacro("vtkRAPOrient: " << error);
    return 0;
  }

  this->StepSeconds[1] = SecondsSince(clock);

  // The curves.
  this->SetProgressText("curves");
  this->UpdateProgress(0.1);
  std::vector<signed char> curveEdges;
  const double tolerance = this->CurveTolerance * mesh.BoundsDiagonal();
  if (!SnapCurves(pmesh, curves, tolerance, this->SurfaceEdgeArrayName,
        this->SurfaceEdgeWeightArrayName, curveEdges, this->NumberOfCurveGaps, error))
  {
    vtkErrorMacro("vtkRAPOrient: " << error);
    return 0;
  }
  if (this->NumberOfCurveGaps > 0)
  {
    vtkWarningMacro("vtkRAPOrient: the salient curves could not be followed along the mesh "
                    "edges at "
      << this->NumberOfCurveGaps << (this->NumberOfCurveGaps == 1 ? " place" : " places")
      << " (they jump between parts of the surface); they were split there");
  }

  this->StepSeconds[2] = SecondsSince(clock);

  // Quads or field-aligned.
  const vtkIdType numCells = input->GetNumberOfCells();
  const vtkIdType polyOffset = input->GetNumberOfVerts() + input->GetNumberOfLines();
  const CellFaces cellFaces = FacesOfCells(pmesh, numCells);
  const QuadCount count = CountQuads(input, polyOffset, numCells);
  const vtkIdType quads = count.Quads, polygons = count.Polygons;
  const double quadSide = count.MeanSide;
  const bool quadsAreRAPSized = this->RAPSize <= 0.0 ||
    (quadSide > this->RAPSize / 1.6 && quadSide < this->RAPSize * 1.6);
  bool quadCells = this->TilingMode == QUAD_CELLS ||
    (this->TilingMode == AUTOMATIC && quads == polygons && quads > 0 && quadsAreRAPSized);
  if (quadCells && quads == 0)
  {
    vtkErrorMacro("vtkRAPOrient: quad-cell tiling was asked for, but the surface has no quads");
    return 0;
  }
  this->UsedQuadCells = quadCells;
  this->UsedRAPSize = this->RAPSize > 0.0 ? this->RAPSize : mesh.BoundsDiagonal() / 40.0;

  this->SetProgressText("orient");
  this->UpdateProgress(0.2);
  const rap::OrientedTiling::Options options =
    TilingOptions(this, n, turnUnits, quadCells, mesh.MeanEdgeLength());
  rap::OrientedTiling& tiling = *this->Tiling;
  if (!tiling.Compute(mesh, representatives, curveEdges, options, error, rap::SMPFor))
  {
    vtkErrorMacro("vtkRAPOrient: " << error);
    return 0;
  }
  SecondsSince(clock);
  this->StepSeconds[3] = tiling.OrientSeconds;
  this->StepSeconds[4] = tiling.StripeSeconds;
  this->StepSeconds[5] = tiling.CoordinateSeconds;
  this->StepSeconds[6] = tiling.FlowSeconds;
  this->SetProgressText("arrays");
  this->UpdateProgress(0.9);
  const rap::Orientation& orient = tiling.GetOrientation();
  const rap::FlowRegions& flow = tiling.GetFlowRegions();

  output->ShallowCopy(input);
  this->NumberOfSingularCells = WriteArrays(pmesh, tiling, n, cellFaces, quadCells,
    this->NumberOfDirections, count.MaxCorners,
    { this->DirectionArrayName, this->SignArrayName, this->RegionArrayName,
      this->CornerCoordinatesArrayName, this->SliceArrayName, this->SingularArrayName,
      this->MotionArrayName },
    input, output);

  this->ContinuationLength = WriteCuts(flow, pmesh, n, input, cutOutput);
  WriteCurves(pmesh, curveEdges, input, curveOutput);

  this->NumberOfRegions = flow.NumberOfRegions();
  this->NumberOfCutEdges = static_cast<int>(flow.CutEdges().size());
  this->CutLength = flow.CutLength();
  this->NumberOfBranchFaces = orient.NumberOfBranchFaces();
  this->BoundaryAgreement = flow.CurveAgreement();
  this->NumberOfMergedRegions = flow.NumberOfMergedRegions();
  const std::string warnings = pmesh.Warnings();
  if (!warnings.empty())
  {
    vtkWarningMacro("vtkRAPOrient: " << warnings);
  }
  this->StepSeconds[7] = SecondsSince(clock);
  this->UpdateProgress(1.0);
  return 1;
}

int vtkRAPOrient::GetNumberOfSteps()
{
  return kSteps;
}

const char* vtkRAPOrient::GetStepName(int i)
{
  return i >= 0 && i < kSteps ? kStepNames[i] : nullptr;
}

double vtkRAPOrient::GetStepSeconds(int i) const
{
  return i >= 0 && i < kSteps ? this->StepSeconds[i] : 0.0;
}

void vtkRAPOrient::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto name = [](const char* s) { return s ? s : "(none)"; };
  static const char* const modes[] = { "AUTOMATIC", "QUAD_CELLS", "FIELD_ALIGNED" };
  os << indent << "Symmetry: " << this->Symmetry << "\n";
  os << indent << "BoundaryTurn: " << this->BoundaryTurn << " degrees\n";
  os << indent << "TilingMode: " << modes[this->TilingMode] << "\n";
  os << indent << "RAPSize: " << this->RAPSize << " (used " << this->UsedRAPSize << ")\n";
  os << indent << "CurveTolerance: " << this->CurveTolerance << "\n";
  os << indent << "NumberOfDirections: " << this->NumberOfDirections << "\n";
  os << indent << "StripeIterations: " << this->StripeIterations << "\n";
  os << indent << "MinimumRegionArea: " << this->MinimumRegionArea << " tiles\n";
  os << indent << "MinimumRegionWidth: " << this->MinimumRegionWidth << " tiles\n";
  os << indent << "DirectionArrayName: " << name(this->DirectionArrayName) << "\n";
  os << indent << "SignArrayName: " << name(this->SignArrayName) << "\n";
  os << indent << "RegionArrayName: " << name(this->RegionArrayName) << "\n";
  os << indent << "CornerCoordinatesArrayName: " << name(this->CornerCoordinatesArrayName) << "\n";
  os << indent << "SliceArrayName: " << name(this->SliceArrayName) << "\n";
  os << indent << "SingularArrayName: " << name(this->SingularArrayName) << "\n";
  os << indent << "MotionArrayName: " << name(this->MotionArrayName) << "\n";
  os << indent << "SurfaceEdgeArrayName: " << name(this->SurfaceEdgeArrayName) << "\n";
  os << indent << "SurfaceEdgeWeightArrayName: " << name(this->SurfaceEdgeWeightArrayName)
     << "\n";
  os << indent << "NumberOfRegions: " << this->NumberOfRegions << "\n";
  os << indent << "NumberOfCutEdges: " << this->NumberOfCutEdges << "\n";
  os << indent << "CutLength: " << this->CutLength << "\n";
  os << indent << "ContinuationLength: " << this->ContinuationLength << "\n";
  os << indent << "NumberOfMergedRegions: " << this->NumberOfMergedRegions << "\n";
  os << indent << "NumberOfBranchFaces: " << this->NumberOfBranchFaces << "\n";
  os << indent << "NumberOfSingularCells: " << this->NumberOfSingularCells << "\n";
  os << indent << "NumberOfFilledPoints: " << this->NumberOfFilledPoints << "\n";
  os << indent << "BoundaryAgreement: " << this->BoundaryAgreement << "\n";
  os << indent << "UsedQuadCells: " << this->UsedQuadCells << "\n";
  os << indent << "NumberOfCurveGaps: " << this->NumberOfCurveGaps << "\n";
}
