/**
 * @class   rap::CrestLines
 * @brief   VTK-free ridge, valley and feature-edge polylines on a SurfaceMesh.
 *
 * Crest lines (Ohtake, Belyaev, Seidel 2004; Yoshizawa, Belyaev, Seidel 2005;
 * shared/docs/algorithms.md section 4), from a CurvatureField:
 *
 *  - a vertex is ridge-regular where k_max > |k_min| (valley: k_min < -|k_max|);
 *  - on an edge (a, b) of two regular vertices, t(b) is flipped to agree with
 *    t(a) (and e(b) with it); a crest crosses the edge where e changes sign,
 *    at p = (|e(b)| a + |e(a)| b) / (|e(a)| + |e(b)|);
 *  - a triangle with two crossings joins them by a segment when the linear
 *    interpolant of the (consistently oriented) e decreases along t across it
 *    (a ridge: k has a maximum) or increases (a valley: a minimum); testing
 *    this per triangle rather than per edge stays right where an edge runs
 *    along the crest. Triangles with three crossings have directions too
 *    twisted to orient (umbilics) and are skipped;
 *  - segments are chained into polylines through the crossings they share;
 *    crossings exactly at a vertex (a derivative at round-off level, as on
 *    symmetric meshes, counts as zero) are one node shared by its edges.
 *
 * Feature edges: edges whose dihedral angle (between the two face normals)
 * exceeds FeatureAngle, chained through mesh vertices; chains break where
 * more than two feature edges meet. When feature edges are extracted with
 * crests, crossings on edges touching a feature vertex are skipped: the crease
 * is already there, and curvature estimates across it are meaningless.
 *
 * Every line has a type, a length and a strength: for crests the integral of
 * |k| (k_max for ridges, k_min for valleys) along the line (trapezoidal, a
 * dimensionless number); for feature edges the integral of the dihedral angle
 * divided by the mean edge length (the curvature of the crease as the mesh
 * resolves it). Lines under MinimumStrength or MinimumLength are dropped; the
 * rest are sorted by decreasing strength. Every output point lies on a mesh
 * edge (Location: the edge's two vertices and the weight of the second) or on
 * a vertex (both ids the same, weight 0). Closed lines repeat their first
 * point index at the end.
 */
#ifndef rapCrestLines_h
#define rapCrestLines_h

#include "rapPrincipalCurvatures.h"
#include "rapSurfaceMesh.h"
#include "vtkRAPFiltersModule.h" // for export macro

#include <vector>

namespace rap
{

class VTKRAPFILTERS_EXPORT CrestLines
{
public:
  enum LineType
  {
    Ridge = 1,
    Valley = 2,
    FeatureEdge = 3
  };

  struct Options
  {
    bool Ridges = true;
    bool Valleys = true;
    bool FeatureEdges = false;
    /** Degrees. */
    double FeatureAngle = 30.0;
    double MinimumStrength = 0.0;
    double MinimumLength = 0.0;
  };

  /** Where an output point lies: (1 - Weight) A + Weight B, vertices of one edge. */
  struct Location
  {
    int A;
    int B;
    double Weight;
  };

  struct Line
  {
    LineType Type;
    double Strength;
    double Length;
    bool Closed;
    /** Indices into Points(); a closed line ends with its first index again. */
    std::vector<int> PointIds;
  };

  /**
   * Extract the lines. field may be null when only feature edges are asked
   * for; otherwise it must hold one value per mesh vertex.
   *
   * crestGeometry, when given, is mesh with its vertices moved (a smoothed
   * copy: SurfaceMesh::MovePoints), and field is its curvature: the crests
   * are found there, at the scale the smoothing left, and then laid on mesh
   * itself at the same edge locations (same edges, same weights), where
   * lengths, tangents and MinimumLength are measured. Feature edges are
   * always mesh's own (a smoothed crease has no dihedral angle left).
   */
  void Extract(const SurfaceMesh& mesh, const CurvatureField* field, const Options& options,
    const SurfaceMesh* crestGeometry = nullptr);

  const std::vector<Vec3>& Points() const { return this->OutPoints; }
  const std::vector<Location>& Locations() const { return this->OutLocations; }
  /** Unit tangent of the line at each point (central differences). */
  const std::vector<Vec3>& Tangents() const { return this->OutTangents; }
  const std::vector<Line>& Lines() const { return this->OutLines; }

private:
  // A crest crossing or a feature vertex.
  struct Node
  {
    Vec3 Point;
    Location Where;
  };
  // A piece of line between two nodes, with its share of the strength.
  struct Segment
  {
    int A;
    int B;
    double Strength;
  };
  void ExtractCrests(const SurfaceMesh& mesh, const CurvatureField& field, LineType type,
    const std::vector<char>& skipVertex);
  void ExtractFeatureEdges(
    const SurfaceMesh& mesh, double featureAngle, std::vector<char>& featureVertex);
  // Chains segments into lines of the given type, breaking at nodes that do
  // not have exactly two segments; appends points and lines.
  void Chain(const std::vector<Node>& nodes, const std::vector<Segment>& segments, LineType type);
  // Points and line lengths of the lines found so far, from their locations
  // on mesh (the crests of a smoothed copy, laid back on the mesh).
  void PlaceOn(const SurfaceMesh& mesh);
  // Thresholds, sorting, and the points and tangents the kept lines use.
  void Finish(const Options& options);

  std::vector<Vec3> OutPoints;
  std::vector<Location> OutLocations;
  std::vector<Vec3> OutTangents;
  std::vector<Line> OutLines;
};

} // namespace rap

#endif
