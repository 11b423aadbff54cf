// Measurements of a field-aligned RAP tiling (rap::OrientedTiling) shared by the
// orientation tests: how well the gradient of u follows the field, the tile
// size, and the continuity of (u, v) across edges.
#ifndef rapTilingChecks_h
#define rapTilingChecks_h

#include "rapOrientedTiling.h"

#include <functional>
#include <vector>

namespace rap
{
namespace test
{

struct TilingQuality
{
  std::vector<double> AngleErrors; ///< degrees, angle between grad u and the face's direction
  std::vector<double> SizeRatios;  ///< period of u and of v along their gradients / target
  int CheckedEdges = 0;            ///< interior edges between two non-singular faces, same frame
  int DiscontinuousEdges = 0;      ///< of those, where u or v differ by more than 1e-3 mod 1
  int SingularFaces = 0;
  /** Faces that continue a neighbour's stripes over a winding (not singular). */
  int FilledFaces = 0;
};

/** Gradient (in the face plane) of values given at the corners of face f. */
Vec3 FaceGradient(const SurfaceMesh& mesh, int f, const double values[3]);

/**
 * Measure the tiling against the wanted direction (unit, tangent; sign as the
 * tiling should follow; nullptr: the tiling's own face direction).
 */
TilingQuality MeasureTiling(const SurfaceMesh& mesh, const OrientedTiling& tiling, double spacing,
  const std::function<Vec3(const Vec3&)>& wanted = nullptr);

/** q-quantile (0..1) of values (copy). */
double Quantile(std::vector<double> values, double q);

} // namespace test
} // namespace rap

#endif
