// Generated shapes that look like users' meshes (not analytic test
// surfaces): the set that bench-illusion renders and the opposition tests
// use. Each can be made at any size, about `vertices` vertices.
#ifndef rapTestShapes_h
#define rapTestShapes_h

#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkPolyData;

namespace rap
{
namespace test
{

enum class Shape
{
  Flower,       ///< vtkRAPFlowerSource, quads (the program's default model)
  RoundedBox,   ///< a box with rounded vertical edges and sharp caps, tilted
  BevelledPart, ///< a CAD-like block with chamfers, a hole and a groove (marching cubes), tilted
  TorusKnot,    ///< a tube around a (2, 3) torus knot
  Superquadric, ///< a boxy superellipsoid
  NoisyBlob,    ///< a bumpy sphere with scanner-like noise
  Organic,      ///< five merged blobs with necks and saddles (marching cubes)
  /**
   * The organic shape as a scan comes: built at a quarter of the vertices,
   * bumpy at several scales and noisy, then Loop-subdivided once (hundreds
   * of crest lines at every size)
   */
  ScannedOrganic
};

const std::vector<Shape>& AllShapes();
const char* ShapeName(Shape shape);
/** The shape with about this many vertices (the flower keeps its default below 20000). */
vtkSmartPointer<vtkPolyData> MakeShape(Shape shape, int vertices);

} // namespace test
} // namespace rap

#endif
