#include "rapPolyData.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>

namespace rap
{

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

bool CheckArrayLength(vtkDataArray* array, vtkPolyData* mesh, int association, std::string& error)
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

bool PolyDataMesh::Build(vtkPolyData* input, std::string& error, SurfaceMesh::BuildLevel level)
{
  this->FaceCell.clear();
  this->NumberOfPolygonCells = 0;
  if (!input || input->GetNumberOfPoints() == 0)
  {
    error = "the mesh is empty (no points)";
    return false;
  }
  if (!CheckPointIds(input, error))
  {
    return false;
  }
  vtkPoints* vtkpts = input->GetPoints();
  const vtkIdType np = input->GetNumberOfPoints();
  std::vector<Vec3> points;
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

  std::vector<Triangle> triangles;
  std::vector<vtkIdType> triangleCell;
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
  ReserveFresh(triangles, static_cast<size_t>(std::max<vtkIdType>(expected, 0)));
  const vtkIdType polyOffset = input->GetNumberOfVerts() + input->GetNumberOfLines();
  // While every cell is a triangle (the common case), triangle t comes from
  // cell polyOffset + t and triangleCell stays empty; it is filled from the
  // first other cell on.
  bool identity = true;
  auto stopIdentity = [&]() {
    if (identity)
    {
      identity = false;
      ReserveFresh(triangleCell, triangles.capacity());
      for (size_t t = 0; t < triangles.size(); ++t)
      {
        triangleCell.push_back(polyOffset + static_cast<vtkIdType>(t));
      }
    }
  };
  vtkCellArray* polys = input->GetPolys();
  if (polys && polys->GetNumberOfCells() > 0)
  {
    this->NumberOfPolygonCells += polys->GetNumberOfCells();
    auto it = vtk::TakeSmartPointer(polys->NewIterator());
    vtkIdType index = 0;
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++index)
    {
      vtkIdType n;
      const vtkIdType* ids;
      it->GetCurrentCell(n, ids);
      if (n != 3)
      {
        stopIdentity();
      }
      for (vtkIdType k = 1; k + 1 < n; ++k)
      {
        triangles.push_back({ static_cast<int>(ids[0]), static_cast<int>(ids[k]),
          static_cast<int>(ids[k + 1]) });
        if (!identity)
        {
          triangleCell.push_back(polyOffset + index);
        }
      }
    }
  }
  vtkCellArray* strips = input->GetStrips();
  if (strips && strips->GetNumberOfCells() > 0)
  {
    const vtkIdType stripOffset = polyOffset + (polys ? polys->GetNumberOfCells() : 0);
    this->NumberOfPolygonCells += strips->GetNumberOfCells();
    stopIdentity();
    auto it = vtk::TakeSmartPointer(strips->NewIterator());
    vtkIdType index = 0;
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++index)
    {
      vtkIdType n;
      const vtkIdType* ids;
      it->GetCurrentCell(n, ids);
      for (vtkIdType k = 0; k + 2 < n; ++k)
      {
        // Strips alternate orientation.
        if (k % 2 == 0)
        {
          triangles.push_back({ static_cast<int>(ids[k]), static_cast<int>(ids[k + 1]),
            static_cast<int>(ids[k + 2]) });
        }
        else
        {
          triangles.push_back({ static_cast<int>(ids[k + 1]), static_cast<int>(ids[k]),
            static_cast<int>(ids[k + 2]) });
        }
        triangleCell.push_back(stripOffset + index);
      }
    }
  }
  if (triangles.empty())
  {
    error = "the mesh has no polygons (" + std::to_string(input->GetNumberOfCells()) +
      " cells, none of them triangles, quads or polygons)";
    return false;
  }
  IgnoreUnusedNonFinitePoints(points, triangles);
  if (!this->Mesh.Build(std::move(points), std::move(triangles), error, level))
  {
    return false;
  }
  ResizeFresh(this->FaceCell, static_cast<size_t>(this->Mesh.NumberOfFaces()));
  for (int f = 0; f < this->Mesh.NumberOfFaces(); ++f)
  {
    const int t = this->Mesh.OriginalTriangle(f);
    this->FaceCell[f] = identity ? polyOffset + t : triangleCell[t];
  }
  return true;
}

void SMPFor(int count, const std::function<void(int, int)>& body)
{
  vtkSMPTools::For(0, static_cast<vtkIdType>(count),
    [&](vtkIdType begin, vtkIdType end) { body(static_cast<int>(begin), static_cast<int>(end)); });
}

std::string PolyDataMesh::Warnings() const
{
  std::string w;
  if (this->Mesh.DroppedTriangles() > 0)
  {
    w += std::to_string(this->Mesh.DroppedTriangles()) + " zero-area triangles were ignored";
  }
  if (this->Mesh.FlippedTriangles() > 0)
  {
    w += (w.empty() ? "" : "; ") + std::to_string(this->Mesh.FlippedTriangles()) +
      " triangles were reoriented to match their neighbours";
  }
  return w;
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
  for (vtkIdType i = 0; i < n; ++i)
  {
    array->GetTuple(i, values[i].data());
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
  double t[9];
  for (vtkIdType i = 0; i < n; ++i)
  {
    array->GetTuple(i, t);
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
    if (!m.allFinite())
    {
      error = "array '" + name + "' has a NaN or infinite value at tuple " + std::to_string(i);
      values.clear();
      return false;
    }
  }
  return true;
}

} // namespace rap
