// Procedural test meshes (VTK-free) with known geometry and topology, shared
// by the tests of every stage. All are consistently oriented, outward normals.
#ifndef rapTestMeshes_h
#define rapTestMeshes_h

#include "rapSurfaceMesh.h"

#include <string>
#include <vector>

namespace rap
{
namespace test
{

struct MeshData
{
  std::vector<Vec3> Points;
  std::vector<Triangle> Triangles;
  /** Build a SurfaceMesh, failing the current test on error. */
  SurfaceMesh Build() const;
};

/** n x n grid of squares on [0, size]^2 in the z = 0 plane, each split in two. */
MeshData PlaneGrid(int n, double size = 1.0);
/** Icosphere of the given radius, subdivided `level` times (20 * 4^level faces). */
MeshData Icosphere(int level, double radius = 1.0);
/** Torus with major radius R, minor r, nu x nv samples (triangulated grid). */
MeshData Torus(int nu, int nv, double R = 1.0, double r = 0.35);
/** Disk of radius 1 in z = 0: `rings` rings, triangles of about equal size. */
MeshData Disk(int rings);
/** Open cylinder of radius R along Z, height h, nu around x nv along. */
MeshData Cylinder(int nu, int nv, double R = 1.0, double h = 2.0);
/** Ellipsoid with semi-axes a, b, c (a deformed icosphere). */
MeshData Ellipsoid(int level, double a, double b, double c);

/** Elliptic cylinder x = a cos u, y = b sin u along Z (open), nu around x nv along. */
MeshData EllipticCylinder(int nu, int nv, double a, double b, double h = 2.0);
/** Surface of the cube [-1, 1]^3 with n x n squares per face, each split in two: sharp edges. */
MeshData Cube(int n);
/**
 * Cube(n) with its four edges parallel to Z rounded: every horizontal section
 * is the superellipse |x|^p + |y|^p = 1 (p = exponent > 2), so the rounded
 * edges have their largest curvature on the diagonal planes |x| = |y|; the
 * eight edges around the flat caps z = +-1 stay sharp (90 degrees).
 */
MeshData RoundedBox(int n, double exponent = 6.0);
/**
 * The creased box of the tests: Cube(n) squashed to 1.6 x 1.0 x 1.2 and
 * tilted (-30 degrees about Y, then 35 about X), so that no face is seen
 * square-on along an axis.
 */
MeshData CreasedBox(int n);

/** n x n grid on [0, 1]^2 lifted to the bumps z = amplitude sin(2 pi x) sin(2 pi y). */
MeshData BumpyGrid(int n, double amplitude = 0.1);
/**
 * The same piecewise-flat surface re-triangulated with needles, like a
 * scanned mesh: every `every`-th triangle (a, b, c) becomes (a, b, p),
 * (b, c, p), (c, a, p), with p in its plane, moved from the midpoint of ab
 * towards c by `offset` times the way, so that (a, b, p) has an angle of
 * nearly 180 degrees at p (179.6 degrees for offset 0.002 on an equilateral
 * triangle). With lift > 0 the part (p, b, c) is split once more at its
 * centroid q, raised by lift times |ab| along the face normal: a spike that
 * makes p's fan wavy (angle sum above 2 pi), as noise does in scans; the
 * needle's large negative weight then meets a large holonomy and the mesh's
 * own connection Laplacian becomes indefinite. Points keep their ids; the
 * new ones follow.
 */
MeshData Slivers(const MeshData& mesh, double offset = 0.002, int every = 1, double lift = 0.0);

/**
 * Icosphere(level) with a fin: a flat square standing on one of its edges,
 * along the normal (three faces on that edge: a non-manifold edge). The fin's
 * two new points and two triangles come last.
 */
MeshData SphereWithFin(int level = 2);
/**
 * Two closed cones (height 1, base radius 0.5, `sides` sides, capped by a
 * fan) along +z and -z that share their tip, point 0: a non-manifold point.
 */
MeshData ConesTouchingAtTheTip(int sides = 24);
/** A Moebius band of nu x 1 squares (non-orientable), radius 1, width 0.4. */
MeshData MoebiusBand(int nu = 24);

/** Rotate-then-translate all points (for invariance tests). */
void Transform(MeshData& mesh, const Eigen::Matrix3d& rotation, const Vec3& translation);
/** Move every point by Gaussian noise of standard deviation sigma per coordinate. */
void AddNoise(MeshData& mesh, double sigma, unsigned seed = 1);
/** Reverse every triangle (outward normals become inward). */
void FlipOrientation(MeshData& mesh);

/** The vertex of mesh nearest to p (the first of equally near ones), by brute
 * force. */
int NearestVertex(const SurfaceMesh& mesh, const Vec3& p);

} // namespace test
} // namespace rap

#endif
