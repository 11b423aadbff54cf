/**
 * @class   rap::FieldConnection
 * @brief   The discrete connection that field propagation smooths with:
 *          vertex frames, per-spoke cotangent weights and transport angles,
 *          and the conversions between 3D directions or tensors and the
 *          power form z = r exp(i N phi) of an N-direction field.
 *
 * Frames are rap::SurfaceMesh's intrinsic vertex frames with one change at
 * the boundary: boundary vertices keep their true angles (scale 1: the fan
 * spans the angle sum Theta and the outside of the surface the rest of the
 * circle) instead of being straightened to a half turn. Why: a straightened
 * frame stretches a flat square's 90 degree corner to 180 degrees, so a
 * uniform field is no longer parallel there and a straight constraint does not
 * propagate to a uniform field. With true angles, transport on a flat domain
 * is exact and a uniform field costs no energy (the paper's Laplace equation
 * with natural boundary conditions). Boundary vertices with Theta > 3 pi / 2
 * (very wavy boundaries only) are scaled to 3 pi / 2 so that the outside keeps
 * at least a quarter turn. Interior vertices use the mesh's frames unchanged:
 * on a closed surface every quantity here equals rap::SurfaceMesh's.
 *
 * The operator's edges are those of the intrinsic Delaunay triangulation of
 * the mesh (rap::IntrinsicTriangulation): the mesh's own edges where it is
 * Delaunay already (then every spoke is the mesh's, in its order), flipped
 * edges elsewhere, so that the cotangent weights are non-negative and the
 * connection Laplacian is positive semi-definite on any triangulation (a
 * 179-degree sliver included). Where the triangulation split a boundary edge
 * (a needle along the boundary), the inserted vertex F is eliminated exactly
 * (derived: the Schur complement of its row, the star-mesh transform): every
 * two of its neighbours i, j get an edge of weight w_iF w_jF / sum_k w_kF
 * and transport rho_iF + rho_Fj, which is the energy minimised over z_F,
 * so the operator stays a connection Laplacian on the mesh's vertices with
 * non-negative weights, for any symmetry N. Weights the refinement's cap
 * leaves negative are clamped at zero. Per spoke of vertex v (an edge vw): its weight and the
 * transport angle rho_vw = theta_w(wv) + pi - theta_v(vw), theta the edge's
 * direction in the frames below, so that a frame angle phi at v corresponds
 * to phi + rho_vw at w.
 *
 * Power form. PowerFromVector averages exp(i N phi) over the N directions of
 * the symmetric set {R_k d} (d rotated by 2 pi k / N about the vertex normal),
 * so the result does not depend on which of the N directions is given, also
 * where the frame map is not exactly rotation-equivariant (curved vertices).
 * DirectionFromPower inverts exactly that map (a few secant steps), so a
 * direction goes through z and back unchanged.
 */
#ifndef rapFieldConnection_h
#define rapFieldConnection_h

#include "rapIntrinsicTriangulation.h"
#include "rapSurfaceMesh.h"
#include "vtkRAPFiltersModule.h" // for export macro

#include <complex>
#include <vector>

namespace rap
{

class VTKRAPFILTERS_EXPORT FieldConnection
{
public:
  using Complex = std::complex<double>;

  /** Precompute frames, weights and transports (the mesh must outlive this). */
  explicit FieldConnection(const SurfaceMesh& mesh);
  FieldConnection(SurfaceMesh&&) = delete;

  const SurfaceMesh& Mesh() const { return *this->Surface; }

  ///@{
  /**
   * The operator's edges at v (see the class comment), each with its other
   * end, weight and transport. Spoke ids run from SpokeBegin(v) to
   * SpokeBegin(v + 1); a neighbour can appear twice (two intrinsic edges).
   */
  int SpokeBegin(int v) const { return this->Begin[v]; }
  int Neighbour(int spoke) const { return this->Neighbours[spoke]; }
  double Weight(int spoke) const { return this->Weights[spoke]; }
  double Transport(int spoke) const { return this->Transports[spoke]; }
  ///@}

  /** Edge flips that made the operator's triangulation Delaunay (0: the mesh's own). */
  int NumberOfIntrinsicFlips() const { return this->Intrinsic.NumberOfFlips(); }
  /** The operator's triangulation (IsMesh(): the mesh's own). */
  const IntrinsicTriangulation& Triangulation() const { return this->Intrinsic; }

  /** Frame scale: 2 pi / Theta inside, 1 (at most 3 pi / (2 Theta)) on the boundary. */
  double AngleScale(int v) const { return this->Scales[v]; }

  ///@{
  /**
   * 3D tangent direction <-> frame angle (radians, [0, 2 pi)). DirectionAngle
   * returns false when the tangential part of the direction vanishes; the two
   * maps are exact inverses.
   */
  bool DirectionAngle(int v, const Vec3& direction, double& angle) const;
  Vec3 DirectionVector(int v, double angle) const;
  ///@}

  ///@{
  /**
   * Power form <-> 3D. PowerFromVector: |tangential part| times the symmetric
   * average described above (0 when the tangential part vanishes).
   * PowerFromTensor: the tangential traceless part of a symmetric 3x3 tensor,
   * P S P with P = I - n n^T, as a line (N = 2) or cross (N = 4) field of
   * magnitude (lambda1 - lambda2) / 2 along its major eigenvector; N must be
   * even (a tensor has no sign). DirectionFromPower: a unit tangent d with
   * arg PowerFromVector(d) = arg z (one of the N directions).
   */
  Complex PowerFromVector(int v, const Vec3& vector, int symmetry) const;
  Complex PowerFromTensor(int v, const Eigen::Matrix3d& tensor, int symmetry) const;
  Vec3 DirectionFromPower(int v, Complex z, int symmetry) const;
  ///@}

  /**
   * Index of the field z around face f in units of 1/N: the wrapped jumps of
   * z after transport plus N times the face holonomy, over 2 pi. Exact integer;
   * equals SurfaceMesh::FaceIndex where no corner is a boundary vertex.
   */
  int FaceIndex(int f, const std::vector<Complex>& z, int symmetry) const;

private:
  struct BoundaryFan
  {
    std::vector<double> Psi;   // spoke angles in the tangent plane, increasing from 0
    std::vector<double> Theta; // their frame angles
  };
  void GetBoundaryFan(int v, BoundaryFan& fan) const;
  double SpokeFrameAngle(int v, int k) const;
  void SpokesFromMesh();
  void SpokesFromIntrinsicEdges();

  const SurfaceMesh* Surface;
  IntrinsicTriangulation Intrinsic;
  std::vector<int> Begin;
  std::vector<int> Neighbours;
  std::vector<double> Weights;
  std::vector<double> Transports;
  std::vector<double> Scales;
  /** Frame scale relative to the mesh's (1 inside). */
  std::vector<double> ScaleRatios;
};

} // namespace rap

#endif
