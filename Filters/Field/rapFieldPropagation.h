/**
 * @class   rap::FieldPropagation
 * @brief   Smooth N-direction fields (N = 1 vector, 2 line, 4 cross) on a
 *          triangle mesh from salient curves, masked data and soft guidance:
 *          the paper's Sect. 4.1, the core of vtkTensorFieldPropagate.
 *
 * The field is one complex z = r exp(i N phi) per vertex (the power form of
 * shared/docs/algorithms.md section 2, in the frames of rap::FieldConnection).
 * It minimises
 *
 *   E(z) = sum_edges w_ij |z_j - exp(i N rho_ij) z_i|^2
 *        + sum_guided lambda_i |z_i - q_i|^2,   lambda_i = A_i / (SmoothingWeight h^2)
 *
 * (w_ij cotangent weights, rho_ij transport angles, A_i vertex areas, h the
 * mean edge length) with z fixed at the hard constraints: the Dirichlet
 * problem K_FF z_F = lambda_F q_F - K_FC z_C, Hermitian positive definite
 * wherever every connected component has a constraint or guidance. The edges
 * are those of the intrinsic Delaunay triangulation of the mesh (see
 * rap::FieldConnection), whose weights are non-negative on any
 * triangulation, so that this holds on sliver-ridden meshes too.
 *
 * Inputs (all optional, in any mix):
 *  - curve samples (AddCurveSample): a vertex a curve passes and the curve's
 *    tangent there; a vertex's constraint is the mean power form of its
 *    samples' tangents projected to its tangent plane (|z| = 1 for a smooth
 *    curve, less where curves cross or turn). For even N the sign of a
 *    tangent does not matter; for N = 1 it gives the direction;
 *  - explicit constraints in power form (SetConstraint), which win over curves;
 *  - a data field (SetDataVectors: 3-vectors, or SetDataTensors: symmetric
 *    3x3, projected to the tangent plane as P S P; tensors need even N). Where
 *    SetDataMask marks a vertex, its datum is a hard constraint (curves win
 *    there); elsewhere it is soft guidance when Options::SoftGuidance is on.
 *    SmoothingWeight 0 reproduces the guidance exactly.
 *
 * Components with no constraint and no guidance (or only zero ones) use
 * Options::Unconstrained: None is an error (never a silent zero field);
 * Smoothest takes the smallest eigenvector of A z = mu M z (M the vertex
 * areas) by LOBPCG (rap::SmallestEigenvector) preconditioned by the
 * factorisation or by one multigrid V-cycle of A + eps M, the multilevel one
 * started from the coarsest level's eigenvector, so that it takes a few tens
 * of iterations (each one V-cycle and one product with A) at any size,
 * where inverse iteration with a CG solve per step took hundreds of CG
 * iterations; its phase (which turns the whole field) is that of a fixed
 * start's projection onto it, the limit of inverse iteration, so that both
 * solvers give the same field; scaled to area-weighted RMS magnitude 1;
 * Curvature guides the field (as above, same SmoothingWeight) by the
 * traceless normal-cycle curvature tensor (Cohen-Steiner & Morvan 2003:
 * sum over edges of dihedral angle x length x e e^T per vertex area) with its
 * eigenvalues swapped, so that the major direction is the maximum-curvature
 * direction; N must be even, and a component without curvature anisotropy
 * (a plane) falls back to Smoothest with a warning.
 *
 * Solvers (rap::SolverChoice, the rule the stripes use too): Direct (Eigen
 * SimplicialLDLT), Multilevel (rap::MultilevelSolver, warm-started from its
 * coarse solution) or Automatic (direct up to DirectMaximumSize unknowns,
 * where it is as fast and exact).
 */
#ifndef rapFieldPropagation_h
#define rapFieldPropagation_h

#include "rapFieldConnection.h"
#include "rapLinearSolver.h"
#include "rapSurfaceMesh.h"
#include "vtkRAPFiltersModule.h" // for export macro

#include <complex>
#include <functional>
#include <string>
#include <vector>

namespace rap
{

class VTKRAPFILTERS_EXPORT FieldPropagation
{
public:
  using Complex = std::complex<double>;

  enum class Fallback
  {
    None,
    Smoothest,
    Curvature
  };
  using Solver = SolverMethod;

  /** With the solver choice of rap::SolverChoice (Method, DirectMaximumSize). */
  struct Options : SolverChoice
  {
    int Symmetry = 2;
    Fallback Unconstrained = Fallback::Smoothest;
    /** Data at unmasked vertices guides the field softly. */
    bool SoftGuidance = true;
    /** Smoothness against guidance (see the energy); 0 reproduces the guidance. */
    double SmoothingWeight = 1.0;
    /** Multilevel: relative residual at which CG stops, and its iteration limit. */
    double Tolerance = 1e-5;
    int MaximumIterations = 500;
    /** Smoothest fallback: the block size of its eigen-solver (rap::SmallestEigenvector). */
    int SmoothestBlockSize = 1;
    /**
     * Lines and crosses from curves: turn the field continuously across its
     * zero lines instead of jumping there (see ResolveZeroLines below; off by
     * default: a continuous field, but its turns bend the tiles).
     */
    bool ResolveZeroLines = false;
    /** Jump edges a zero line needs before it is resolved (fewer: singular points). */
    int ZeroLineMinimumEdges = 12;
  };

  struct Statistics
  {
    int Unknowns = 0;
    int ConstrainedVertices = 0;
    /** Edges flipped to make the operator's triangulation intrinsic Delaunay. */
    int IntrinsicFlips = 0;
    int FallbackComponents = 0;
    /**
     * Zero lines turned continuous (see ResolveZeroLines), counted in pieces
     * (a line's part between constraints: one per face of a creased box), and
     * the vertices changed.
     */
    int ZeroLines = 0;
    int ZeroLineVertices = 0;
    bool UsedMultilevel = false;
    int Levels = 0;
    /** CG iterations, plus the eigen-solver's for smoothest components (direct ones too). */
    int Iterations = 0;
    double RelativeResidual = 0.0;
    double AssemblySeconds = 0.0; ///< system matrices and right-hand sides
    double SetupSeconds = 0.0;    ///< factorisation or multigrid hierarchy
    double SolveSeconds = 0.0;    ///< back-substitution or iterations
  };

  /** The mesh must outlive this object. */
  explicit FieldPropagation(const SurfaceMesh& mesh);
  FieldPropagation(SurfaceMesh&&) = delete;

  Options& GetOptions() { return this->Settings; }
  const FieldConnection& Connection() const { return this->Frames; }

  ///@{
  /** Inputs (see the class comment). Vertex ids are mesh vertex ids. */
  void ClearInputs();
  void AddCurveSample(int vertex, const Vec3& tangent);
  void SetConstraint(int vertex, Complex z);
  void SetDataVectors(std::vector<Vec3> vectors);
  void SetDataTensors(std::vector<Eigen::Matrix3d> tensors);
  void SetDataMask(std::vector<char> hard);
  ///@}

  /** Compute the field. Returns false with a one-line error. */
  bool Solve(std::string& error);

  /** Called with the fraction done (0 to 1) during Solve. */
  std::function<void(double)> Progress;

  ///@{
  /** Results of the last successful Solve. */
  const std::vector<Complex>& Field() const { return this->Z; }
  bool IsConstrained(int v) const { return this->Hard[v] != 0; }
  /** Unit tangent: one of the N directions (for N = 1 the vector's). */
  Vec3 Direction(int v) const;
  /** z read as a traceless tangential tensor |z| (u u^T - w w^T), u = DirectionFromPower(z, 2). */
  Eigen::Matrix3d Tensor(int v) const;
  /** Direction(v) and Tensor(v) together (one decoding for N = 2). */
  void Decode(int v, Vec3& direction, Eigen::Matrix3d& tensor) const;
  double Magnitude(int v) const { return std::abs(this->Z[v]); }
  /** Index of face f in units of 1/N. */
  int FaceIndex(int f) const;
  /** Things worth a warning (empty when none). */
  const std::string& Warnings() const { return this->WarningText; }
  const Statistics& GetStatistics() const { return this->Stats; }
  ///@}

private:
  /** The smoothest field's problem on one component: A z = mu M z, and A + Shift M. */
  struct SmoothestProblem;

  /** The data field's and the mask's sizes against the mesh and the symmetry order. */
  bool CheckData(std::string& error) const;
  /** Curve samples become hard constraints: the mean power form of their unit tangents. */
  bool CurveConstraints(std::vector<Complex>& hardValue, std::string& error);
  /** Whether the fallback can handle the undetermined components; false with error if not. */
  bool CheckFallback(int undetermined, int components, std::string& error) const;
  /** Per undetermined component: curvature guidance, else the smoothest field (its vertices). */
  std::vector<std::vector<int>> ApplyFallback(bool curvature,
    const std::vector<std::vector<int>>& loose, std::vector<char>& determined,
    std::vector<Complex>& guide, std::vector<double>& guideWeight);
  /** Assembles the smoothest field's operator, mass and shift on the given vertices. */
  SmoothestProblem AssembleSmoothest(const std::vector<int>& vertices);
  bool CollectConstraints(std::vector<Complex>& hardValue, std::vector<Complex>& guide,
    std::vector<double>& guideWeight, std::string& error);
  /** Undetermined components (with their vertices in loose); returns their count. */
  int ClassifyComponents(std::vector<Complex>& guide, std::vector<double>& guideWeight,
    std::vector<int>& component, std::vector<char>& determined,
    std::vector<std::vector<int>>& loose);
  /** Curvature guidance for one component; false when it has no anisotropy. */
  bool CurvatureGuidance(const std::vector<int>& vertices,
    const std::vector<Eigen::Matrix3d>& curvature, std::vector<Complex>& guide,
    std::vector<double>& guideWeight);
  bool SolveLinear(const std::vector<char>& unknown, const std::vector<Complex>& guide,
    const std::vector<double>& guideWeight, std::string& error);
  bool SolveSmoothest(const std::vector<int>& vertices, std::string& error);
  /**
   * Zero lines. Where every constraint is the same real value up to
   * transport (a flat face between perpendicular curves: a CAD part's face
   * with crease lines on its sides), the Dirichlet solution is real too, and
   * its zero set is a line, not isolated points: across it z changes sign, so
   * the direction jumps by pi / N (90 degrees for lines) and the tiles break
   * along a ragged seam. A line of at least ZeroLineMinimumEdges such jumps
   * (transported neighbours more than 120 degrees apart in power form, or an
   * unknown at zero) is resolved in its band: the unknowns within half the
   * line's extent whose magnitude is below 0.9 of the constraints' (the
   * field is undecided there; the band stops at constraints and at decided
   * vertices, so it does not leak over a rim or around a box's corner).
   * There the field's own axis ref is followed continuously (z = x ref, x
   * real, through the real-like vertices: within 30 degrees of +-ref after
   * transport), and z gets the lift i t (m^2 - |z|^2) / m ref, m = 0.9 of the
   * constraints' magnitude and t a cosine taper from 1 on the line to 0 at
   * the end of its reach: the direction turns through the middle direction
   * continuously, and the lift vanishes where the band ends. Do no harm: a
   * vertex whose lift would make an edge at it jump clearly more than it did
   * (where the axis turned around a loop, a line that ends inside the
   * surface, or beside a corner where the field turns quickly) is peeled
   * off, one by one, and keeps its value. Only for even N without data: a
   * vector field's reversal is meaningful, and a data field's zero line is
   * the data's. Returns the unknowns changed.
   */
  int ResolveZeroLines(const std::vector<char>& unknown);
  void Warn(const std::string& text);
  void Report(double fraction) const;

  const SurfaceMesh& Mesh;
  FieldConnection Frames;
  Options Settings;

  std::vector<std::pair<int, Vec3>> CurveSamples;
  std::vector<std::pair<int, Complex>> Explicit;
  std::vector<Vec3> DataVectors;
  std::vector<Eigen::Matrix3d> DataTensors;
  std::vector<char> DataMask;

  std::vector<Complex> Z;
  std::vector<char> Hard;
  std::string WarningText;
  Statistics Stats;
};

} // namespace rap

#endif
