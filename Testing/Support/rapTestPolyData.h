// vtkPolyData versions of the procedural test meshes, with point fields.
#ifndef rapTestPolyData_h
#define rapTestPolyData_h

#include "rapTestMeshes.h"

#include "vtkSmartPointer.h"

#include <functional>

class vtkDataArray;
class vtkPolyData;

namespace rap
{
namespace test
{

/** Triangles of mesh as vtkPolyData (double points, or float ones). */
vtkSmartPointer<vtkPolyData> ToPolyData(const MeshData& mesh, bool floatPoints = false);

/**
 * Add a point array name of 3 (vectors) or 9 (tensors d d^T, major
 * eigenvector d) components from field(p); float or double.
 */
vtkDataArray* AddPointField(vtkPolyData* poly, const char* name,
  const std::function<Vec3(const Vec3&)>& field, int components = 3, bool useFloat = false);

} // namespace test
} // namespace rap

#endif
