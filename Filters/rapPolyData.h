/**
 * @file    rapPolyData.h
 * @brief   Conversions between vtkPolyData and the VTK-free rap::SurfaceMesh.
 *
 * The only place where vtkRAP filters turn VTK cells into triangles: polygons
 * (triangles, quads, larger polygons) are fan-triangulated, triangle strips
 * are split, vertices and lines are ignored. Each mesh face remembers the
 * input cell it came from so that cell arrays can be mapped back.
 */
#ifndef rapPolyData_h
#define rapPolyData_h

#include "rapHugePages.h"
#include "rapParallelFor.h"
#include "rapSurfaceMesh.h"
#include "vtkAbstractArray.h"    // for VTK_DATA_ARRAY_FREE
#include "vtkRAPFiltersModule.h" // for export macro
#include "vtkSmartPointer.h"     // for NewHugeArray
#include "vtkType.h"             // for vtkIdType

#include <string>
#include <vector>

class vtkDataArray;
class vtkPolyData;

namespace rap
{

struct VTKRAPFILTERS_EXPORT PolyDataMesh
{
  SurfaceMesh Mesh;
  /** Input cell id of each mesh face. */
  std::vector<vtkIdType> FaceCell;
  /** Number of polygon cells (not lines or vertices) in the input. */
  vtkIdType NumberOfPolygonCells = 0;

  /**
   * Build from the input's points and polygon cells. Returns false with a
   * one-line error (empty input, no polygons, a cell that refers to a point
   * that does not exist, NaN points, non-manifold, ...). Points no polygon
   * uses may hold anything (NaN included): they are ignored.
   * level is passed on to SurfaceMesh::Build (filters that need no vertex
   * frames ask for the lighter Topology build).
   */
  bool Build(vtkPolyData* input, std::string& error,
    SurfaceMesh::BuildLevel level = SurfaceMesh::BuildLevel::Full);

  /** Warnings worth reporting after a successful Build (dropped / flipped triangles). */
  std::string Warnings() const;
};

/**
 * Input checks shared by the filters and the program, so that a damaged
 * vtkPolyData gets one clear line instead of a read out of bounds.
 *
 * CheckPointIds: every cell (vertices, lines, polygons, strips) refers only
 * to points that exist. CheckArrayLength: array has exactly one tuple per
 * point (association vtkDataObject::POINT) or per cell (vtkDataObject::CELL)
 * of mesh. Both return false with a one-line error naming the first fault.
 */
VTKRAPFILTERS_EXPORT bool CheckPointIds(vtkPolyData* mesh, std::string& error);
VTKRAPFILTERS_EXPORT bool CheckArrayLength(
  vtkDataArray* array, vtkPolyData* mesh, int association, std::string& error);

/**
 * Which points the surface cells (polygons and strips) use: 1 per used point.
 * The point ids must be valid (CheckPointIds).
 */
VTKRAPFILTERS_EXPORT std::vector<char> SurfacePoints(vtkPolyData* mesh);

/**
 * The first point that a surface cell uses and whose coordinates are NaN or
 * infinite, or -1 when there is none. Points no cell uses do not matter: a
 * file may carry them, and every filter ignores them. The point ids must be
 * valid (CheckPointIds).
 */
VTKRAPFILTERS_EXPORT vtkIdType FirstNonFiniteSurfacePoint(vtkPolyData* mesh);

/**
 * Read a point array as 3-vectors (3 components) or symmetric 3x3 tensors
 * (6 components in VTK's order XX, YY, ZZ, XY, YZ, XZ, or 9 row-major).
 * Returns false with an error when the number of components is wrong or a
 * value is NaN; values then holds nothing.
 */
VTKRAPFILTERS_EXPORT bool ReadVectors(
  vtkDataArray* array, std::vector<Vec3>& values, std::string& error);
VTKRAPFILTERS_EXPORT bool ReadSymmetricTensors(
  vtkDataArray* array, std::vector<Eigen::Matrix3d>& values, std::string& error);

/** A ParallelFor (rapParallelFor.h) on vtkSMPTools, for the VTK classes to hand their cores. */
VTKRAPFILTERS_EXPORT void SMPFor(int count, const std::function<void(int, int)>& body);

/**
 * A new output array of tuples x components values in huge-page memory
 * (AllocateHuge), owned by the array and not initialised: for outputs that a
 * filter writes completely, whose first touch is then cheap on big meshes.
 * ArrayType is a vtkAOSDataArrayTemplate such as vtkDoubleArray.
 */
template <class ArrayType>
vtkSmartPointer<ArrayType> NewHugeArray(const char* name, int components, vtkIdType tuples)
{
  using Value = typename ArrayType::ValueType;
  auto array = vtkSmartPointer<ArrayType>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  const vtkIdType values = components * tuples;
  array->SetArray(static_cast<Value*>(AllocateHuge(sizeof(Value) * values)), values, 0,
    vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  return array;
}

} // namespace rap

#endif
