/**
 * @class   rap::StripeParameterization
 * @brief   VTK-free field-aligned periodic (u, v) coordinates on a triangle
 *          mesh: stripe patterns (Knoeppel, Crane, Pinkall, Schroeder 2015).
 *
 * Input: per vertex a unit tangent direction X (the oriented field), per
 * half-edge the quarter turns q_h by which X of its start continues as X of its
 * end (0 where the field is continuous; 2 across a sign flip; odd across a
 * quarter-turn jump of a cross field), and a target spacing h.
 *
 * Each vertex carries two stripe phases, psi_u along X and psi_v along
 * Y = n x X (a "sheet" each). Along edge ij a phase should advance by
 * omega_ij = (2 pi / h) (<D_i, e_ij> + <D_j, e_ij>) / 2, D the sheet's direction at
 * each end; across a flip the far end's phase is conjugated and across a quarter
 * turn the u sheet continues as the v sheet. The phases minimise
 * sum_ij w_ij |psi_j - exp(i omega_ij) psi_i|^2 (w the cotangent weights, clamped
 * to a small positive floor, without the faces listed as skipped; edges along
 * which the field jumps, DirectionContinues false, keep only the floor, so
 * that the two sides of a jump do not bend each other's stripes) relative to
 * the lumped mass: the smallest eigenvector, found by inverse iteration per connected
 * set of sheets (a "problem": u and v separately unless quarter turns join them).
 * The iterates are normalised pointwise (|psi| = 1 at every vertex) after every
 * solve, the unit-modulus problem the eigenvector relaxes: on an icosphere with
 * latitude lines this keeps the spacing near the target everywhere, where the
 * plain eigenvector fades away from the equator. Inverse iteration starts from
 * the phase integrated along a breadth-first spanning tree of the couplings
 * (x_B = R x_A along each tree link), so a few iterations (Options::Iterations,
 * 4 by default) suffice.
 *
 * Solvers (Options::Method; Automatic picks by problem size):
 *  - direct, for problems of up to DirectMaximumSize complex unknowns: the
 *    energy as a real symmetric 2 x 2-block matrix (conjugation is only
 *    real-linear), factorised once (rap::LinearSolver, SimplicialLDLT);
 *  - multilevel, above: the same breadth-first tree labels every node
 *    conjugated or not, so that the tree's couplings become complex-linear in
 *    y = conj^label(psi). If then every coupling is (the flips are a
 *    coboundary, as for sign flips along salient curves) the problem is a
 *    complex Hermitian system on its nodes; otherwise (half-index
 *    singularities, cuts) its double cover, y and conj(y) as separate
 *    unknowns, is, and the conjugate-symmetric part of each solution is kept
 *    (its matrix is assembled as its first half of the rows only, for
 *    MultilevelSolver::SetupMirrored: the same bits, half the memory).
 *    Either has the entries -w exp(i theta) of a connection Laplacian, which
 *    rap::MultilevelSolver's transport-aware aggregation expects. Each solve
 *    runs at most SolverIterations (4) preconditioned CG iterations (or to
 *    Tolerance), warm-started from the last iterate divided by the Rayleigh
 *    estimate lambda from the previous solve: the phase matters, not the
 *    residual. The hierarchy is plain (unsmoothed) aggregation
 *    (Options::SmoothProlongation): a weaker preconditioner than smoothed
 *    aggregation, but its setup and V-cycles cost a fraction as much, which
 *    matters more for solves this loose. TestOrientation checks that the
 *    loose solves tile as well as the direct solution on a torus and on two
 *    icospheres (median alignment within 0.5 degree, 95th percentile within 1).
 * Independent problems (the u and v sheets of a line or vector field) are
 * solved through the ParallelFor given to Compute (rap::SMPFor from
 * vtkRAPOrient: VTK's one thread pool), or one after the other where their
 * estimated memory together exceeds Options::ParallelMemoryBudget (1 GiB:
 * meshes of about 900k vertices and more); each problem's result depends on
 * it alone, so the output does not depend on the scheduling.
 *
 * Coordinates: u = arg(psi_u) / 2 pi, v = arg(psi_v) / 2 pi, one tile per unit
 * square. Per face, the corners are put on one branch by adding to the reference
 * corner's value the phase difference closest to omega along each edge; a face
 * where these do not close up (the phase winds) is singular. Corners across a
 * jump of the field from the reference corner have the other side's phases:
 * where with them the face winds or its tile is stretched or squeezed by more
 * than 1.5 times, they take the reference's stripes continued over the face
 * instead, so the face is a whole piece of the reference corner's tiles. Vertices also get a
 * lifted value (unwrapped along continuous edges) so that a vertex has the same
 * coordinates in all its faces wherever no cut or winding intervenes.
 */
#ifndef rapStripeParameterization_h
#define rapStripeParameterization_h

#include "rapHugePages.h" // for BigVector
#include "rapLinearSolver.h"
#include "rapParallelFor.h"
#include "rapSurfaceMesh.h"
#include "vtkRAPFiltersModule.h" // for export macro

#include <array>
#include <complex>
#include <string>
#include <vector>

namespace rap
{
class MultilevelSolver;

/**
 * Tangent vector b of a plane with unit normal `from` turned into the plane
 * with unit normal `to` by the smallest rotation (b itself for parallel
 * normals): a direction compared across a crease.
 */
VTKRAPFILTERS_EXPORT Vec3 TurnIntoPlane(const Vec3& b, const Vec3& from, const Vec3& to);

/**
 * Whether direction b at vertex j continues direction a at vertex i (both
 * tangent, not necessarily unit): within 60 degrees once b is turned into i's
 * tangent plane by the smallest rotation, so that a crease between them is no
 * turn. A field that turns further along one edge jumps there (zero vectors
 * never continue): the stripes do not couple across it, and a face on it
 * continues its reference corner's stripes (FaceCoordinates).
 */
VTKRAPFILTERS_EXPORT bool DirectionContinues(const SurfaceMesh& mesh,
  int i,
  const Vec3& a,
  int j,
  const Vec3& b);

class VTKRAPFILTERS_EXPORT StripeParameterization
{
public:
  using Complex = std::complex<double>;

  /**
   * With the solver choice of rap::SolverChoice (Method, DirectMaximumSize:
   * Automatic takes the direct solver for problems of up to DirectMaximumSize
   * complex unknowns, the multilevel one above), the rule the field
   * propagation uses too.
   */
  struct Options : SolverChoice
  {
    using Solver = SolverMethod;
    /** Object-space length of one period (one tile). */
    double Spacing = 1.0;
    /** Inverse iterations, each followed by pointwise normalisation. */
    int Iterations = 4;
    /** Multilevel solves stop at this relative residual or after SolverIterations. */
    double Tolerance = 1e-2;
    int SolverIterations = 4;
    /**
     * The multilevel hierarchy's prolongation (MultilevelSolver::Options::
     * SmoothProlongation). Off by default: these capped solves only steer
     * inverse iteration, and plain aggregation makes setup and V-cycles much
     * cheaper for the same tiling quality (see the class description).
     */
    bool SmoothProlongation = false;
    /**
     * Estimated memory, in bytes, up to which the multilevel problems (the
     * u and v sheets) are solved side by side through Compute's ParallelFor;
     * above it they are solved one after the other, so that only one
     * problem's matrices, hierarchy and vectors are alive at a time (at 1M
     * vertices each sheet, a double cover of about 1.9M complex unknowns,
     * takes about 550 MB, its level-0 matrix stored as half). The result is
     * the same either way.
     */
    double ParallelMemoryBudget = 1024.0 * 1024.0 * 1024.0;
    /** The direct solver; empty means NewDirectSolver(). */
    LinearSolverFactory DirectSolver;
  };

  /**
   * directions: one unit tangent vector per vertex. quarterTurns: one per half-edge
   * (3 f + k), 0 to 3. skipFaces: per face, non-zero to leave its cotangent
   * weights out (branch faces of the field), or empty. The three are taken
   * by value and freed once read, before the solves (move them in: on big
   * meshes the solves are the peak of memory). The independent
   * problems (such as the u and v sheets) are solved through parallelFor,
   * largest first; the result does not depend on it.
   */
  bool Compute(const SurfaceMesh& mesh,
    std::vector<Vec3> directions,
    std::vector<int> quarterTurns,
    std::vector<char> skipFaces,
    const Options& options,
    std::string& error,
    const ParallelFor& parallelFor = SequentialFor);

  /** Stripe phase of vertex v along its direction turned by q quarter turns. */
  std::complex<double> Phase(int v, int q) const;

  /**
   * Per-corner (u, v) of face f, in tile units, on one branch, for the motion
   * direction of corner `reference` turned by q quarter turns (u along it, v
   * across it). Returns false where the phase winds around the face (singular).
   * continueAcrossJumps: corners across a jump of the field from the
   * reference may continue the reference's stripes (see the class
   * description); false next to a singularity of the field.
   */
  bool FaceCoordinates(const SurfaceMesh& mesh,
    int f,
    int reference,
    int q,
    std::array<Eigen::Vector2d, 3>& uv,
    bool continueAcrossJumps = true) const;

  /** Number of eigen-problems solved (connected sets of sheets). */
  int NumberOfProblems() const { return this->Problems; }
  /** How many of them went to the multilevel solver, and of those how many as the double cover. */
  int NumberOfMultilevelProblems() const { return this->MultilevelProblems; }
  int NumberOfDoubledProblems() const { return this->DoubledProblems; }
  /** Conjugate-gradient iterations of the last Compute, all problems together. */
  int NumberOfSolverIterations() const { return this->SolverIterations; }
  /**
   * Whether the last Compute solved its problems one after the other
   * (their estimated memory over Options::ParallelMemoryBudget) rather than
   * through the ParallelFor.
   */
  bool SolvedOneAfterAnother() const { return this->OneAfterAnother; }

private:
  struct Link;
  struct Couplings;
  /** Link k = 2 e + s: the s sheet of edge e's first end to the other end. */
  Link MakeLink(const SurfaceMesh& mesh, const BigVector<double>& weight, int k) const;
  // Compute's steps, in order: the unit frames X, Y and the turns per
  // half-edge; the edges' cotangent weights (floored, jumps at the floor);
  // the edges at each vertex; the problems (breadth first over the links:
  // membership, labels, starts, double cover or not); each problem's links;
  // the solves.
  void SetFrames(const SurfaceMesh& mesh,
    const std::vector<Vec3>& directions,
    const std::vector<int>& quarterTurns);
  void EdgeWeights(const SurfaceMesh& mesh,
    const std::vector<char>& skipFaces,
    BigVector<double>& weight) const;
  static void VertexEdgeLists(const SurfaceMesh& mesh, Couplings& c);
  void FindProblems(Couplings& c) const;
  /** One breadth-first step of FindProblems: the links at node a of problem p. */
  void VisitLinks(Couplings& c, int p, int a, BigVector<int>& queue) const;
  static void GroupLinks(Couplings& c);
  bool SolveProblems(const Couplings& c, const ParallelFor& parallelFor, std::string& error);
  /** Estimated peak memory of problem p's multilevel solve, bytes. */
  static double MultilevelBytes(const Couplings& c, int p);
  /** The direct path: the energy as a real 2 x 2-block matrix (lower triangle) and the masses. */
  void AssembleDirect(const Couplings& c,
    int p,
    LinearSolver::Matrix& matrix,
    Eigen::VectorXd& mass) const;
  bool SolveDirect(const Couplings& c, int p, std::string& error);
  // The multilevel path: the couplings in the complex unknowns (labelled,
  // doubled or not), the Hermitian matrix's diagonal, masses and row
  // lengths, the matrix itself, and inverse iteration with its hierarchy.
  template<class Visit>
  void ForEachCoupling(const Couplings& c, int p, bool doubled, Visit&& visit) const;
  static void MultilevelDiagonal(const Couplings& c,
    int p,
    bool doubled,
    Eigen::VectorXd& diagonal,
    Eigen::VectorXd& mass,
    BigVector<int>& count);
  void AssembleMultilevel(const Couplings& c,
    int p,
    bool doubled,
    Eigen::SparseMatrix<std::complex<double>, Eigen::RowMajor, int>& matrix,
    Eigen::VectorXd& mass) const;
  bool SolveMultilevel(const Couplings& c,
    int p,
    bool doubled,
    int& iterations,
    std::string& error);
  bool IterateMultilevel(const Couplings& c,
    int p,
    bool doubled,
    const Eigen::VectorXd& mass,
    MultilevelSolver& solver,
    int& iterations,
    std::string& error);
  /** Direction of vertex v turned by q quarter turns (X, Y = n x X, -X, -Y). */
  Vec3 Direction(int v, int q) const;
  double Increment(const SurfaceMesh& mesh, int i, int qi, int j, int qj) const;
  /** Quarter turns from corner `from` to corner `to` of face f. */
  int Turn(int f, int from, int to) const;
  void Lift(const SurfaceMesh& mesh);

  double Frequency = 1.0;
  int Problems = 0;
  int MultilevelProblems = 0;
  int DoubledProblems = 0;
  int SolverIterations = 0;
  bool OneAfterAnother = false;
  // Per vertex or half-edge: huge-page memory, whose first touch is cheap.
  BigVector<Vec3> X;
  BigVector<Vec3> Y;
  BigVector<int> Turns;
  BigVector<std::complex<double>> Psi; // 2 per vertex: u sheet, v sheet
  BigVector<double> Lifted;            // 2 per vertex, NaN where not lifted
};

} // namespace rap

#endif
