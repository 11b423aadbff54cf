/**
 * @class   rap::PrincipalCurvatures
 * @brief   VTK-free per-vertex curvature tensor, principal curvatures and
 *          directions, and their derivatives along the principal directions.
 *
 * Rusinkiewicz 2004 ("Estimating curvatures and their derivatives on triangle
 * meshes", see shared/docs/algorithms.md section 4):
 *
 *  1. vertex normals with Max's weights (sin / (|e1| |e2|), exact for points on
 *     a sphere) and Meyer's mixed Voronoi corner areas;
 *  2. per face, the second fundamental form II = [[e, f], [f, g]] in the face
 *     frame (t along edge 0, b = n x t), least-squares fitted to the normal
 *     differences along the three edges: dn = II dp;
 *  3. per vertex, the face tensors rotated into the vertex tangent plane and
 *     averaged with corner-area weights (optionally smoothed over one-rings);
 *  4. the same fit one order up, on the differences of the vertex tensors
 *     along the edges, gives the symmetric cubic form C = (a, b, c, d) of the
 *     curvature derivatives; e_max = C(t_max, t_max, t_max), e_min likewise.
 *
 * Sign convention: with outward (counter-clockwise) orientation, curvature is
 * positive where the surface bends away from the outward normal (a sphere has
 * k = +1/R); MaxCurvature >= MinCurvature as signed numbers. Derivatives are
 * along the output directions, so a derivative flips sign with its direction.
 * Boundary vertices use the faces they have. Vertices used by no triangle get
 * zero curvature and zero directions.
 *
 * Loops run through an injected ParallelFor so that the VTK class can use
 * vtkSMPTools while this file stays free of VTK.
 */
#ifndef rapPrincipalCurvatures_h
#define rapPrincipalCurvatures_h

#include "rapParallelFor.h"
#include "rapSurfaceMesh.h"
#include "vtkRAPFiltersModule.h" // for export macro

#include <functional>
#include <vector>

namespace rap
{

/** Per-vertex principal curvatures, directions and derivatives (what crest lines need). */
struct VTKRAPFILTERS_EXPORT CurvatureField
{
  std::vector<double> MaxCurvature;
  std::vector<double> MinCurvature;
  std::vector<Vec3> MaxDirection;
  std::vector<Vec3> MinDirection;
  /** e_max: derivative of MaxCurvature along MaxDirection (and min likewise). */
  std::vector<double> MaxDerivative;
  std::vector<double> MinDerivative;

  void Resize(int n);
  int Size() const { return static_cast<int>(this->MaxCurvature.size()); }
};

/**
 * Caller-owned storage for the results of one Compute(), one tuple per mesh
 * vertex, contiguous: one double per vertex for curvatures and derivatives,
 * three for directions, nine (row-major, symmetric) for the tensor. The VTK
 * filter passes its output arrays' memory, which saves a second copy of every
 * result (big meshes pay for every fresh page). Tensor may be null; the
 * others are required.
 */
struct VTKRAPFILTERS_EXPORT CurvatureOutput
{
  double* MaxCurvature = nullptr;
  double* MinCurvature = nullptr;
  double* MaxDirection = nullptr;
  double* MinDirection = nullptr;
  double* Tensor = nullptr;
  double* MaxDerivative = nullptr;
  double* MinDerivative = nullptr;
};

class VTKRAPFILTERS_EXPORT PrincipalCurvatures
{
public:
  ///@{
  /** One-ring smoothing passes of the curvature tensor before diagonalising (default 0). */
  void SetSmoothingIterations(int n) { this->SmoothingIterations = n < 0 ? 0 : n; }
  int GetSmoothingIterations() const { return this->SmoothingIterations; }
  ///@}

  ///@{
  /** Also fit the derivative tensor (default true); without it derivatives are zero. */
  void SetComputeDerivatives(bool on) { this->ComputeDerivatives = on; }
  bool GetComputeDerivatives() const { return this->ComputeDerivatives; }
  ///@}

  /**
   * Compute everything for mesh. progress(fraction) is called between stages
   * when given. Faces whose fit is singular (slivers) are left out of the
   * averages; the result is always finite. The mesh may be a
   * SurfaceMesh::BuildLevel::Topology build: nothing here needs vertex frames.
   */
  void Compute(const SurfaceMesh& mesh, const ParallelFor& parallelFor = SequentialFor,
    const std::function<void(double)>& progress = nullptr);
  /**
   * The same, but the results go to output (same values) instead of Field(),
   * which is then left empty, as is Tensor().
   */
  void Compute(const SurfaceMesh& mesh, const CurvatureOutput& output,
    const ParallelFor& parallelFor = SequentialFor,
    const std::function<void(double)>& progress = nullptr);

  const CurvatureField& Field() const { return this->Result; }
  /** Unit vertex normal the tensors are tangent to (Max's weights). */
  const Vec3& Normal(int v) const { return this->Normals[v]; }
  /** The 3x3 tangential shape operator k_max t_max t_max^T + k_min t_min t_min^T. */
  Eigen::Matrix3d Tensor(int v) const;

private:
  void ComputeNormalsAndAreas(const SurfaceMesh& mesh, const ParallelFor& parallelFor);
  void FitFaceTensors(const SurfaceMesh& mesh, const ParallelFor& parallelFor);
  void GatherVertexTensors(const SurfaceMesh& mesh, const ParallelFor& parallelFor);
  void SmoothVertexTensors(const SurfaceMesh& mesh, const ParallelFor& parallelFor);
  void Run(const SurfaceMesh& mesh, const ParallelFor& parallelFor,
    const std::function<void(double)>& progress);
  void Diagonalise(const ParallelFor& parallelFor);
  void FitFaceDerivatives(const SurfaceMesh& mesh, const ParallelFor& parallelFor);
  void GatherVertexDerivatives(const SurfaceMesh& mesh, const ParallelFor& parallelFor);
  // The area-weighted sum, over the valid faces around v, of the faces' fits
  // read as Form (the tensor's three coefficients or the cubic's four), each
  // turned into v's tangent basis; the weights' sum in weight. What the
  // tensors and the derivatives both gather.
  template <typename Form>
  Form SumOfFaceFits(const SurfaceMesh& mesh, int v, double& weight) const;

  int SmoothingIterations = 0;
  bool ComputeDerivatives = true;

  // Per vertex: normal, tangent basis (U, n x U), area and tensor (e, f, g)
  // in that basis. Kept as members so that a second run on a mesh of the
  // same size reuses the memory (first-touch page faults are a large part of
  // the cost on big meshes).
  BigVector<Vec3> Normals;
  BigVector<Vec3> BasisU;
  BigVector<double> PointAreas;
  BigVector<Eigen::Vector3d> VertexTensors;
  BigVector<Eigen::Vector3d> SmoothedTensors; // the other buffer of a smoothing pass
  // Per face: corner areas (weights: float is plenty), and the fit in the
  // face frame (t = edge 0 direction, b = n x t): II (e, f, g) in the first
  // three entries, later replaced by the cubic form (a, b, c, d).
  // FaceValid is false for slivers whose fit is singular.
  BigVector<Eigen::Vector3f> CornerAreas;
  BigVector<Eigen::Vector4d> FaceFits;
  BigVector<char> FaceValid;
  // Per corner 3 f + k: the coordinates (alpha, beta) of its vertex's basis
  // vector U rotated into the face frame (see RotatedCoordinates in the
  // .cxx), shared by the tensor gather, the derivative fit and its gather.
  BigVector<Eigen::Vector2d> CornerRotations;
  CurvatureField Result;
  // Where the running Compute() writes: Result's vectors or the caller's.
  CurvatureOutput Out;
};

} // namespace rap

#endif
