#include "rapOrientArrays.h"

#include "rapArrayRanges.h"
#include "rapCurveSnap.h"
#include "rapTileFrame.h"
#include "vtkRAPArrays.h"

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
#include <memory>
#include <chrono>
#include <cmath>
#include <numeric>
#include <queue>

namespace rap
{

namespace
{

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
  const std::vector<rap::Vec3>& Points; // the input's, read once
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
        p[k] = this->Points[ids->GetId(k)];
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
        this->Slices[c] = bad ? -1 : vtkRAPArrays::UnsignedSlice(s, signSum, this->Directions);
      }
      else
      {
        bad = this->FieldAlignedCell(ids, faces, p, q, set, pointKey, bad);
        this->Slices[c] = bad ? -1 : vtkRAPArrays::UnsignedSlice(0, signSum, this->Directions);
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
} // namespace

namespace
{
// The tangential part of the vectors at the mesh's vertices: direction and
// length (zero where none).
bool TangentVectors(const rap::PolyDataMesh& pmesh, vtkDataArray* array,
  std::vector<rap::Vec3>& directions, std::vector<double>& magnitude, std::string& error)
{
  const rap::SurfaceMesh& mesh = pmesh.Mesh;
  std::vector<rap::Vec3> vectors;
  if (!rap::ReadVectors(array, vectors, error))
  {
    return false;
  }
  vectors = pmesh.ToVertices(std::move(vectors));
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    const rap::Vec3& n = mesh.VertexNormal(v);
    const rap::Vec3 tangent = vectors[v] - vectors[v].dot(n) * n;
    if (mesh.IsUsedVertex(v) && tangent.norm() > 1e-12 * vectors[v].norm())
    {
      magnitude[v] = tangent.norm();
      directions[v] = tangent / magnitude[v];
    }
  }
  return true;
}

// The major direction of the tangent-projected symmetric tensors at the
// mesh's vertices and their anisotropy (zero where isotropic).
bool TangentTensorDirections(const rap::PolyDataMesh& pmesh, vtkDataArray* array,
  std::vector<rap::Vec3>& directions, std::vector<double>& magnitude, std::string& error)
{
  const rap::SurfaceMesh& mesh = pmesh.Mesh;
  std::vector<Eigen::Matrix3d> tensors;
  if (!rap::ReadSymmetricTensors(array, tensors, error))
  {
    return false;
  }
  tensors = pmesh.ToVertices(std::move(tensors));
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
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
  return true;
}

// Vertices not known (where the field vanishes) take the mean direction of
// their known neighbours (power form in their tangent plane), layer by
// layer from the known ones; filled counts them.
void FillVanished(const rap::SurfaceMesh& mesh, int symmetry, std::vector<char>& known,
  std::vector<rap::Vec3>& directions, vtkIdType& filled)
{
  std::queue<int> queue;
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    if (known[v])
    {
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
}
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
  // Other shapes than 3, 6 or 9 components are ReadSymmetricTensors' error.
  const bool vectors = array->GetNumberOfComponents() == 3;
  if (vectors ? !TangentVectors(pmesh, array, directions, magnitude, error)
              : !TangentTensorDirections(pmesh, array, directions, magnitude, error))
  {
    return false;
  }
  if (!vectors && symmetry == 1)
  {
    error = "point array '" + name +
      "' holds tensors, whose lines have no sign: use symmetry 2 (lines) or 4 (crosses)";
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
  for (int v = 0; v < nv; ++v)
  {
    known[v] = magnitude[v] > 1e-9 * largest;
  }
  FillVanished(mesh, symmetry, known, directions, filled);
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

// The curves as the mesh edges they run along: see the header.
bool SnapCurves(const rap::PolyDataMesh& pmesh,
  vtkPolyData* curves,
  double curveTolerance,
  const char* edgeArray,
  const char* weightArray,
  std::vector<signed char>& curveEdges,
  int& gaps,
  std::string& error,
  const rap::CurveSnap* snap,
  const std::vector<char>* quadDiagonals)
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
  std::unique_ptr<rap::CurveSnap> ownSnap;
  if (!snap)
  {
    ownSnap.reset(new rap::CurveSnap(mesh));
    snap = ownSnap.get();
  }
  // Diagonals inside quad cells are no edges of the surface.
  rap::CurveEdges follow(
    *snap, quadDiagonals ? *quadDiagonals : pmesh.QuadDiagonals(), curveTolerance);
  const std::vector<rap::MeshLocation> locations =
    rap::ReadCurveLocations(curves, pmesh, edgeArray, weightArray);
  // The curves' points, read once through their array's own type.
  std::vector<rap::Vec3> curvePoints;
  rap::ReadPoints(curves->GetPoints(), curvePoints);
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
      points[k] = curvePoints[ids[k]];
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

// The point arrays (oriented direction, sign) and the cell arrays (region,
// tile corners, slice, singular flag, motion) of the tiling, written into
// huge-page memory in parallel and added to output; returns the number of
// singular cells.
int WriteTilingArrays(const PolyDataMesh& pmesh, const OrientedTiling& tiling, int n,
  bool quadCells, int directionCount, int maxCorners, const OrientArrayNames& names,
  vtkPolyData* input, vtkPolyData* output)
{
  const CellFaces cellFaces = FacesOfCells(pmesh, input->GetNumberOfCells());
  // The cell structure that GetCellPoints reads, built here before the
  // parallel loops below read it (CountQuads may not have run on this
  // object: vtkRAPOrient keeps its count with the mesh, ReuseMesh).
  if (input->NeedToBuildCells())
  {
    input->BuildCells();
  }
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
  // built above, so reading it is thread safe).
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

  std::vector<rap::Vec3> points;
  rap::ReadPoints(input->GetPoints(), points);
  const CellTiling cells{ input,
    pmesh,
    tiling,
    orient,
    flow,
    cellFaces,
    points,
    signs,
    quadCells,
    directionCount,
    cornerValues,
    regions,
    motions,
    cornerCoordinates,
    slices,
    singulars };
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
void WriteCurveEdges(const rap::PolyDataMesh& pmesh, const std::vector<signed char>& curveEdges,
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

} // namespace rap
