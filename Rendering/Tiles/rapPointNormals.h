/**
 * @brief   The surface's point normals as the rendering stages read them: the
 *          mesh's own, or smooth ones that vtkPolyDataNormals computes on its
 *          topology.
 *
 * vtkRAPMapper shades with them, vtkRAPIllusion's motion pass projects the
 * field's directions with them and its field check measures the field's
 * normal part against them: one rule for all three. Computed normals are
 * vtkPolyDataNormals' with no splitting and no reordering (every point keeps
 * its id and every cell its corner order) and no consistency pass (the
 * normal's sign does not matter to the shading, the projection or the check),
 * from the polygons and strips only.
 */
#ifndef rapPointNormals_h
#define rapPointNormals_h

#include "vtkRAPRenderingModule.h" // for export macro
#include "vtkSmartPointer.h"

#include <Eigen/Core>

#include <vector>

class vtkDataArray;
class vtkPolyData;

namespace rap
{
/**
 * The mesh's point normals (3 components, one tuple per point) when
 * useGiven and it has them, else computed ones, which owner keeps alive.
 * Null for a mesh without points, or when vtkPolyDataNormals gives no
 * normal per point.
 */
VTKRAPRENDERING_EXPORT vtkDataArray* PointNormals(
  vtkPolyData* mesh, vtkSmartPointer<vtkPolyData>& owner, bool useGiven = true);

/**
 * PointNormals' normals as unit vectors (zero where a point has no normal:
 * no polygon uses it, or its normal is not finite).
 */
VTKRAPRENDERING_EXPORT std::vector<Eigen::Vector3d> UnitPointNormals(
  vtkPolyData* mesh, bool useGiven = true);
}

#endif
