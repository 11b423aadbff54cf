#include "rapPolyData.h"

#include "rapArrayRanges.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>

namespace rap
{

// The triangles of the input's polygons and strips, with where each came from.
struct PolyDataMesh::Soup
{
  std::vector<Vec3> Points;
  std::vector<Triangle> Triangles;
  /** Input cell of each triangle; empty while Identity (every cell so far a triangle). */
  std::vector<vtkIdType> TriangleCell;
  /** Per triangle: from a four-point polygon (empty while Identity). */
  std::vector<char> TriangleInQuad;
  vtkIdType PolyOffset = 0;
  bool Identity = true;

  vtkIdType CellOf(int t) const
  {
    return this->Identity ? this->PolyOffset + t : this->TriangleCell[t];
  }
  // While every cell is a triangle (the common case), triangle t comes from
  // cell PolyOffset + t and TriangleCell stays empty; it is filled from the
  // first other cell on, and so is the quad flag.
  void StopIdentity()
  {
    if (this->Identity)
    {
      this->Identity = false;
      ReserveFresh(this->TriangleCell, this->Triangles.capacity());
      for (size_t t = 0; t < this->Triangles.size(); ++t)
      {
        this->TriangleCell.push_back(this->PolyOffset + static_cast<vtkIdType>(t));
      }
      this->TriangleInQuad.assign(this->Triangles.size(), 0);
    }
  }
  void Add(const Triangle& t, vtkIdType cell, bool quad)
  {
    this->Triangles.push_back(t);
    if (!this->Identity)
    {
      this->TriangleCell.push_back(cell);
      this->TriangleInQuad.push_back(quad ? 1 : 0);
    }
  }
};

namespace
{
void ReadPoints(vtkPolyData* input, std::vector<Vec3>& points)
{
  vtkPoints* vtkpts = input->GetPoints();
  const vtkIdType np = input->GetNumberOfPoints();
  ResizeFresh(points, static_cast<size_t>(np));
  static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");
  vtkDataArray* coordinates = vtkpts->GetData();
  if (vtkDoubleArray* doubles = vtkDoubleArray::FastDownCast(coordinates))
  {
    std::copy(doubles->GetPointer(0), doubles->GetPointer(0) + 3 * np, points.data()->data());
  }
  else if (vtkFloatArray* floats = vtkFloatArray::FastDownCast(coordinates))
  {
    std::copy(floats->GetPointer(0), floats->GetPointer(0) + 3 * np, points.data()->data());
  }
  else
  {
    for (vtkIdType i = 0; i < np; ++i)
    {
      vtkpts->GetPoint(i, points[i].data());
    }
  }
}

// Polygons as fans from their first point.
void ReadPolygons(vtkCellArray* polys, PolyDataMesh::Soup& soup)
{
  auto it = vtk::TakeSmartPointer(polys->NewIterator());
  vtkIdType index = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++index)
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    if (n != 3)
    {
      soup.StopIdentity();
    }
    for (vtkIdType k = 1; k + 1 < n; ++k)
    {
      soup.Add({ static_cast<int>(ids[0]), static_cast<int>(ids[k]), static_cast<int>(ids[k + 1]) },
        soup.PolyOffset + index, n == 4);
    }
  }
}

// Strips, whose triangles alternate orientation.
void ReadStrips(vtkCellArray* strips, vtkIdType firstCell, PolyDataMesh::Soup& soup)
{
  soup.StopIdentity();
  auto it = vtk::TakeSmartPointer(strips->NewIterator());
  vtkIdType index = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++index)
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    for (vtkIdType k = 0; k + 2 < n; ++k)
    {
      const int a = static_cast<int>(ids[k]), b = static_cast<int>(ids[k + 1]);
      const int c = static_cast<int>(ids[k + 2]);
      soup.Add(k % 2 == 0 ? Triangle{ a, b, c } : Triangle{ b, a, c }, firstCell + index, false);
    }
  }
}
}

namespace
{
// A point that no triangle uses may hold NaN (files carry such points); the
// mesh refuses NaN anywhere, so give it a used point's coordinates, which
// changes neither the bounds nor any triangle.
void IgnoreUnusedNonFinitePoints(std::vector<Vec3>& points, const std::vector<Triangle>& triangles)
{
  std::vector<char> used;
  for (size_t v = 0; v < points.size(); ++v)
  {
    if (points[v].allFinite())
    {
      continue;
    }
    if (used.empty())
    {
      used.assign(points.size(), 0);
      for (const Triangle& t : triangles)
      {
        used[t[0]] = used[t[1]] = used[t[2]] = 1;
      }
    }
    if (!used[v] && !triangles.empty())
    {
      points[v] = points[triangles[0][0]];
    }
  }
}

std::string ArrayLabel(vtkDataArray* array, const char* association)
{
  return std::string(association) + " array '" +
    (array->GetName() ? array->GetName() : "(unnamed)") + "'";
}
}

bool CheckPointIds(vtkPolyData* mesh, std::string& error)
{
  const vtkIdType np = mesh->GetNumberOfPoints();
  vtkIdType cellId = 0;
  const char* const kinds[4] = { "vertex", "line", "polygon", "strip" };
  vtkCellArray* const arrays[4] = { mesh->GetVerts(), mesh->GetLines(), mesh->GetPolys(),
    mesh->GetStrips() };
  for (int kind = 0; kind < 4; ++kind)
  {
    if (!arrays[kind])
    {
      continue;
    }
    auto it = vtk::TakeSmartPointer(arrays[kind]->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++cellId)
    {
      vtkIdType n;
      const vtkIdType* ids;
      it->GetCurrentCell(n, ids);
      for (vtkIdType k = 0; k < n; ++k)
      {
        if (ids[k] < 0 || ids[k] >= np)
        {
          error = std::string("cell ") + std::to_string(cellId) + " (a " + kinds[kind] +
            ") refers to point " + std::to_string(ids[k]) + ", but the mesh has " +
            std::to_string(np) + " points";
          return false;
        }
      }
    }
  }
  return true;
}

bool CheckArrayLength(vtkDataArray* array, vtkDataSet* mesh, int association, std::string& error)
{
  const bool points = association == vtkDataObject::POINT;
  const vtkIdType expected = points ? mesh->GetNumberOfPoints() : mesh->GetNumberOfCells();
  if (array->GetNumberOfTuples() == expected)
  {
    return true;
  }
  error = ArrayLabel(array, points ? "point" : "cell") + " has " +
    std::to_string(array->GetNumberOfTuples()) + " tuples for " + std::to_string(expected) +
    (points ? " points" : " cells") + "; it needs one per " + (points ? "point" : "cell");
  return false;
}

std::vector<char> SurfacePoints(vtkPolyData* mesh)
{
  std::vector<char> used(static_cast<size_t>(mesh->GetNumberOfPoints()), 0);
  for (vtkCellArray* cells : { mesh->GetPolys(), mesh->GetStrips() })
  {
    if (!cells)
    {
      continue;
    }
    auto it = vtk::TakeSmartPointer(cells->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType n;
      const vtkIdType* ids;
      it->GetCurrentCell(n, ids);
      for (vtkIdType k = 0; k < n; ++k)
      {
        used[ids[k]] = 1;
      }
    }
  }
  return used;
}

vtkIdType FirstNonFiniteSurfacePoint(vtkPolyData* mesh)
{
  vtkPoints* points = mesh->GetPoints();
  if (!points)
  {
    return -1;
  }
  std::vector<char> used;
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))
    {
      continue;
    }
    if (used.empty())
    {
      used = SurfacePoints(mesh);
    }
    if (used[i])
    {
      return i;
    }
  }
  return -1;
}

bool PolyDataMesh::ReadSoup(vtkPolyData* input, Soup& soup, std::string& error)
{
  ReadPoints(input, soup.Points);
  // n - 2 triangles per polygon or strip of n points: reserve them all at
  // once rather than regrow (big meshes pay for every page they touch).
  vtkIdType expected = 0;
  for (vtkCellArray* cells : { input->GetPolys(), input->GetStrips() })
  {
    if (cells)
    {
      expected += cells->GetNumberOfConnectivityIds() - 2 * cells->GetNumberOfCells();
    }
  }
  ReserveFresh(soup.Triangles, static_cast<size_t>(std::max<vtkIdType>(expected, 0)));
  soup.PolyOffset = input->GetNumberOfVerts() + input->GetNumberOfLines();
  this->NumberOfPolygonCells = 0;
  vtkCellArray* polys = input->GetPolys();
  if (polys && polys->GetNumberOfCells() > 0)
  {
    this->NumberOfPolygonCells += polys->GetNumberOfCells();
    ReadPolygons(polys, soup);
  }
  vtkCellArray* strips = input->GetStrips();
  if (strips && strips->GetNumberOfCells() > 0)
  {
    this->NumberOfPolygonCells += strips->GetNumberOfCells();
    ReadStrips(strips, soup.PolyOffset + (polys ? polys->GetNumberOfCells() : 0), soup);
  }
  if (soup.Triangles.empty())
  {
    error = "the mesh has no polygons (" + std::to_string(input->GetNumberOfCells()) +
      " cells, none of them triangles, quads or polygons)";
    return false;
  }
  IgnoreUnusedNonFinitePoints(soup.Points, soup.Triangles);
  return true;
}

bool PolyDataMesh::Build(
  vtkPolyData* input, std::string& error, SurfaceMesh::BuildLevel level, Repair repair)
{
  this->FaceCell.clear();
  this->NumberOfPolygonCells = 0;
  this->Repairs = RepairReport();
  this->PointVertex.clear();
  this->VertexPoint.clear();
  this->QuadFace.clear();
  this->InputPoints = input ? input->GetNumberOfPoints() : 0;
  this->InputPointData = input ? input->GetPoints() : nullptr;
  if (!input || input->GetNumberOfPoints() == 0)
  {
    error = "the mesh is empty (no points)";
    return false;
  }
  if (!CheckPointIds(input, error))
  {
    return false;
  }
  Soup soup;
  if (!this->ReadSoup(input, soup, error))
  {
    return false;
  }
  // The mesh as it is first (the common case, at no extra cost); the
  // Topology build is enough to tell whether it needs a repair.
  const bool built = this->Mesh.Build(std::move(soup.Points), std::move(soup.Triangles), error,
    repair == Repair::None ? level : SurfaceMesh::BuildLevel::Topology);
  if (repair == Repair::None || (built && !this->NeedsRepair()))
  {
    if (!built)
    {
      return false;
    }
    if (level == SurfaceMesh::BuildLevel::Full)
    {
      this->Mesh.CompleteGeometry();
    }
    this->SetFaceCells(soup, nullptr);
    return true;
  }
  return this->BuildRepaired(input, level, error);
}

bool PolyDataMesh::NeedsRepair() const
{
  // A clean build can still hide seams (coincident boundary points, which
  // only welding joins), duplicated lone triangles (a flat pillow) and
  // points that only zero-area faces use (perhaps copies of a used one).
  if (HasPillowFaces(this->Mesh) ||
    (this->Mesh.DroppedTriangles() > 0 && this->Mesh.IsolatedVertices() > 0))
  {
    return true;
  }
  if (this->Mesh.NumberOfBoundaryEdges() == 0)
  {
    return false;
  }
  std::vector<int> boundary;
  for (int v = 0; v < this->Mesh.NumberOfVertices(); ++v)
  {
    if (this->Mesh.IsUsedVertex(v) && this->Mesh.IsBoundaryVertex(v))
    {
      boundary.push_back(v);
    }
  }
  return HasCoincidentPoints(
    this->Mesh.GetPoints(), boundary, DefaultWeldTolerance * this->Mesh.BoundsDiagonal());
}

bool PolyDataMesh::BuildRepaired(
  vtkPolyData* input, SurfaceMesh::BuildLevel level, std::string& error)
{
  Soup soup; // read again: the first build took the arrays
  if (!this->ReadSoup(input, soup, error))
  {
    return false;
  }
  RepairedTriangles repaired;
  if (!RepairTriangles(soup.Points, soup.Triangles, repaired, error, DefaultWeldTolerance))
  {
    return false;
  }
  if (!this->Mesh.Build(std::move(repaired.Points), std::move(repaired.Triangles), error, level))
  {
    error = "the mesh could not be repaired: " + error;
    return false;
  }
  this->Repairs = repaired.Report;
  if (repaired.Report.WeldedPoints > 0 || repaired.Report.SplitPoints > 0)
  {
    this->PointVertex = std::move(repaired.VertexOfPoint);
    this->VertexPoint.assign(repaired.PointOfVertex.begin(), repaired.PointOfVertex.end());
  }
  this->SetFaceCells(soup, &repaired.Origin);
  return true;
}

void PolyDataMesh::SetFaceCells(const Soup& soup, const std::vector<int>* origin)
{
  const int nf = this->Mesh.NumberOfFaces();
  ResizeFresh(this->FaceCell, static_cast<size_t>(nf));
  if (!soup.TriangleInQuad.empty())
  {
    this->QuadFace.resize(nf);
  }
  for (int f = 0; f < nf; ++f)
  {
    int t = this->Mesh.OriginalTriangle(f);
    t = origin ? (*origin)[t] : t;
    this->FaceCell[f] = soup.CellOf(t);
    if (!this->QuadFace.empty())
    {
      this->QuadFace[f] = soup.TriangleInQuad[t];
    }
  }
}

std::vector<char> PolyDataMesh::QuadDiagonals() const
{
  std::vector<char> diagonal(this->Mesh.NumberOfEdges(), 0);
  if (this->QuadFace.empty())
  {
    return diagonal;
  }
  for (int e = 0; e < this->Mesh.NumberOfEdges(); ++e)
  {
    const int h = this->Mesh.EdgeHalfEdgeOf(e);
    const int t = this->Mesh.Twin(h);
    if (t >= 0)
    {
      const int f = SurfaceMesh::FaceOf(h), g = SurfaceMesh::FaceOf(t);
      diagonal[e] = this->QuadFace[f] && this->FaceCell[f] == this->FaceCell[g] ? 1 : 0;
    }
  }
  return diagonal;
}

vtkSmartPointer<vtkPolyData> PolyDataMesh::NewTrianglePolyData() const
{
  // Raw arrays in huge-page memory (fresh pages are what big meshes pay
  // for), and the input's own points when the vertices are those points.
  const int nv = this->Mesh.NumberOfVertices();
  const vtkIdType nf = this->Mesh.NumberOfFaces();
  vtkSmartPointer<vtkPoints> points = this->KeepsPointIds() ? this->InputPointData : nullptr;
  if (!points)
  {
    auto coordinates = NewHugeArray<vtkDoubleArray>("Points", 3, nv);
    const double* from = this->Mesh.GetPoints().data()->data();
    std::copy(from, from + 3 * static_cast<size_t>(nv), coordinates->GetPointer(0));
    points = vtkSmartPointer<vtkPoints>::New();
    points->SetData(coordinates);
  }
  auto offsets = NewHugeArray<vtkIdTypeArray>("Offsets", 1, nf + 1);
  auto connectivity = NewHugeArray<vtkIdTypeArray>("Connectivity", 1, 3 * nf);
  vtkIdType* offset = offsets->GetPointer(0);
  vtkIdType* corner = connectivity->GetPointer(0);
  for (vtkIdType f = 0; f <= nf; ++f)
  {
    offset[f] = 3 * f;
  }
  for (vtkIdType f = 0; f < nf; ++f)
  {
    const Triangle& t = this->Mesh.Face(static_cast<int>(f));
    std::copy(t.begin(), t.end(), corner + 3 * f);
  }
  vtkNew<vtkCellArray> triangles;
  triangles->SetData(offsets, connectivity);
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(points);
  surface->SetPolys(triangles);
  return surface;
}

std::vector<MeshLocation> ReadCurveLocations(vtkPolyData* curves, const PolyDataMesh& mesh,
  const char* edgeArray, const char* weightArray)
{
  std::vector<MeshLocation> locations;
  if (!curves || !edgeArray || !weightArray)
  {
    return locations;
  }
  vtkDataArray* edges = curves->GetPointData()->GetArray(edgeArray);
  vtkDataArray* weights = curves->GetPointData()->GetArray(weightArray);
  const vtkIdType n = curves->GetNumberOfPoints();
  if (!edges || !weights || edges->GetNumberOfComponents() != 2 ||
    weights->GetNumberOfComponents() != 1 || edges->GetNumberOfTuples() != n ||
    weights->GetNumberOfTuples() != n)
  {
    return locations;
  }
  locations.resize(static_cast<size_t>(n));
  const double tolerance = 1e-4 * mesh.Mesh.MeanEdgeLength();
  const vtkIdType inputPoints = mesh.NumberOfInputPoints();
  // The ends' ids and the weights as doubles (as GetComponent gives them),
  // read through the arrays' own types.
  std::vector<double> ends(2 * static_cast<size_t>(n)), weight(static_cast<size_t>(n));
  DispatchArray(edges, [&](auto* typed) {
    const auto values = vtk::DataArrayValueRange<2>(typed);
    std::copy(values.cbegin(), values.cend(), ends.begin());
  });
  DispatchArray(weights, [&](auto* typed) {
    const auto values = vtk::DataArrayValueRange<1>(typed);
    std::copy(values.cbegin(), values.cend(), weight.begin());
  });
  vtkSMPTools::For(0, n, [&](vtkIdType first, vtkIdType last) {
    for (vtkIdType i = first; i < last; ++i)
    {
      const double p0 = ends[2 * i], p1 = ends[2 * i + 1];
      const double w = weight[i];
      if (!(p0 >= 0.0 && p0 < inputPoints && p1 >= 0.0 && p1 < inputPoints && w >= 0.0 &&
            w <= 1.0))
      {
        continue;
      }
      MeshLocation l;
      l.A = mesh.VertexOfPoint(static_cast<vtkIdType>(p0));
      l.B = mesh.VertexOfPoint(static_cast<vtkIdType>(p1));
      l.Weight = l.A == l.B ? 0.0 : w;
      if (l.A < 0 || l.B < 0)
      {
        continue;
      }
      Vec3 x;
      curves->GetPoint(i, x.data());
      const Vec3 located =
        (1.0 - l.Weight) * mesh.Mesh.Point(l.A) + l.Weight * mesh.Mesh.Point(l.B);
      if ((located - x).norm() <= tolerance)
      {
        locations[i] = l;
      }
    }
  });
  return locations;
}

void SMPFor(int count, const std::function<void(int, int)>& body)
{
  vtkSMPTools::For(0, static_cast<vtkIdType>(count),
    [&](vtkIdType begin, vtkIdType end) { body(static_cast<int>(begin), static_cast<int>(end)); });
}

bool PolyDataMesh::BuildTopologyFor(vtkPolyData* input,
  const std::vector<const char*>& outputNames,
  const char* task,
  std::string& error)
{
  for (const char* name : outputNames)
  {
    if (!name || !*name)
    {
      error = "every output array needs a name";
      return false;
    }
  }
  if (!this->Build(input, error, SurfaceMesh::BuildLevel::Topology, Repair::Full))
  {
    error = std::string("cannot ") + task + ": " + error;
    return false;
  }
  return true;
}

std::string PolyDataMesh::Warnings() const
{
  // One line for everything: the repair's changes and SurfaceMesh's own drops and flips.
  RepairReport report = this->Repairs;
  report.ZeroAreaFaces += this->Mesh.DroppedTriangles();
  report.ReorientedFaces += this->Mesh.FlippedTriangles();
  return report.Describe();
}

bool ReadVectors(vtkDataArray* array, std::vector<Vec3>& values, std::string& error)
{
  values.clear();
  if (!array)
  {
    error = "no array";
    return false;
  }
  if (array->GetNumberOfComponents() != 3)
  {
    error = "array '" + std::string(array->GetName() ? array->GetName() : "") + "' has " +
      std::to_string(array->GetNumberOfComponents()) + " components; vectors need 3";
    return false;
  }
  const vtkIdType n = array->GetNumberOfTuples();
  values.resize(static_cast<size_t>(n));
  DispatchArray(array, [&](auto* typed) {
    const auto tuples = vtk::DataArrayTupleRange<3>(typed);
    vtkIdType i = 0;
    for (const auto tuple : tuples)
    {
      values[i++] = Vec3(static_cast<double>(tuple[0]),
        static_cast<double>(tuple[1]),
        static_cast<double>(tuple[2]));
    }
  });
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (!values[i].allFinite())
    {
      error = "array '" + std::string(array->GetName() ? array->GetName() : "") +
        "' has a NaN or infinite value at tuple " + std::to_string(i);
      values.clear();
      return false;
    }
  }
  return true;
}

bool ReadSymmetricTensors(
  vtkDataArray* array, std::vector<Eigen::Matrix3d>& values, std::string& error)
{
  values.clear();
  if (!array)
  {
    error = "no array";
    return false;
  }
  const int comps = array->GetNumberOfComponents();
  const std::string name = array->GetName() ? array->GetName() : "";
  if (comps != 6 && comps != 9)
  {
    error = "array '" + name + "' has " + std::to_string(comps) +
      " components; symmetric tensors need 6 (XX YY ZZ XY YZ XZ) or 9";
    return false;
  }
  const vtkIdType n = array->GetNumberOfTuples();
  values.resize(static_cast<size_t>(n));
  // Read through the array's own type.
  DispatchArray(array, [&](auto* typed) {
    const auto tuples = vtk::DataArrayTupleRange(typed);
    double t[9];
    for (vtkIdType i = 0; i < n; ++i)
    {
      const auto tuple = tuples[i];
      for (int k = 0; k < comps; ++k)
      {
        t[k] = static_cast<double>(tuple[k]);
      }
      Eigen::Matrix3d& m = values[i];
      if (comps == 6)
      {
        m << t[0], t[3], t[5], t[3], t[1], t[4], t[5], t[4], t[2];
      }
      else
      {
        m << t[0], t[1], t[2], t[3], t[4], t[5], t[6], t[7], t[8];
        m = 0.5 * (m + m.transpose()).eval();
      }
    }
  });
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (!values[i].allFinite())
    {
      error = "array '" + name + "' has a NaN or infinite value at tuple " + std::to_string(i);
      values.clear();
      return false;
    }
  }
  return true;
}

SurfaceKey::SurfaceKey(vtkPolyData* input)
  : Points(input->GetNumberOfPoints())
  , Cells(input->GetNumberOfCells())
{
  vtkObject* parts[5] = { input->GetPoints(),
    input->GetVerts(),
    input->GetLines(),
    input->GetPolys(),
    input->GetStrips() };
  for (int k = 0; k < 5; ++k)
  {
    this->Parts[k] = { parts[k], parts[k] ? parts[k]->GetMTime() : 0 };
  }
}

bool SurfaceKey::operator==(const SurfaceKey& other) const
{
  for (int k = 0; k < 5; ++k)
  {
    if (this->Parts[k].Object != other.Parts[k].Object ||
      this->Parts[k].Time != other.Parts[k].Time)
    {
      return false;
    }
  }
  return this->Points == other.Points && this->Cells == other.Cells;
}

} // namespace rap
