// vtkPolyData versions of the procedural test meshes, with point fields.
#ifndef rapTestPolyData_h
#define rapTestPolyData_h

#include "rapTestMeshes.h"

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <functional>
#include <string>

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

/**
 * A closed polyline (as a user draws a salient curve) through the n points
 * point(2 pi k / n), k = 0 .. n - 1, in float: one line cell of n + 1 ids,
 * the last the first again.
 */
vtkSmartPointer<vtkPolyData> ClosedPolyline(int n, const std::function<Vec3(double)>& point);

/** Every edge of every polygon of poly, in cell order (a shared edge twice). */
void ForEachCellEdge(vtkPolyData* poly, const std::function<void(vtkIdType, vtkIdType)>& edge);

/**
 * Meshes like users' data, made by VTK's own sources (any VTK viewer shows
 * them; before the repair the vtkRAP filters refused them):
 *  - ParametricSurface("Ellipsoid" | "Torus" | "Boy" | "SuperEllipsoid"):
 *    vtkParametricFunctionSource with its defaults: seams stored twice, pole
 *    rows collapsed into zero-area triangles, Boy's surface non-orientable;
 *  - ArrowSurface(): vtkArrowSource (quads, triangles and hexagons, seams);
 *  - CappedCylinder(resolution): vtkCylinderSource with capping: quads around
 *    and two resolution-gon caps on points of their own (fanned into
 *    needles);
 *  - StrippedSphere(): vtkSphereSource through vtkStripper (triangle strips);
 *  - LineOnly(): two points and a line between them, no polygon: what no
 *    surface stage can build a mesh from.
 */
vtkSmartPointer<vtkPolyData> ParametricSurface(const std::string& name);
vtkSmartPointer<vtkPolyData> ArrowSurface();
vtkSmartPointer<vtkPolyData> CappedCylinder(int resolution = 40);
vtkSmartPointer<vtkPolyData> StrippedSphere();
vtkSmartPointer<vtkPolyData> LineOnly();

/**
 * Expect a and b the same bit for bit (gtest failures naming what): the
 * points, the cells and the bytes of every point and cell array (b has each
 * of a's arrays, of the same type, under the same name).
 */
void ExpectSameBits(vtkPolyData* a, vtkPolyData* b, const std::string& what);

/**
 * The curves without their first line, as a curve edit that removes it
 * gives them: the same points, the other lines, and the point arrays too
 * when keepPointData (off: the points alone, without their mesh locations).
 */
vtkSmartPointer<vtkPolyData> WithoutFirstLine(vtkPolyData* curves, bool keepPointData);

} // namespace test
} // namespace rap

#endif
