/**
 * @class   rap::MultilevelSolver
 * @brief   Conjugate gradients preconditioned by smoothed-aggregation
 *          multigrid, for complex Hermitian positive definite sparse systems
 *          such as the connection Laplacian of field propagation and the
 *          stripe energy of rap::StripeParameterization.
 *
 * Why: a sparse Cholesky factorisation of a million-vertex connection
 * Laplacian takes minutes (its fill grows like n log n with a large constant
 * in 3D-embedded meshes), while multigrid needs a few sweeps over the matrix
 * per iteration and an iteration count that does not grow with the mesh.
 *
 * Hierarchy (purely algebraic, built from the matrix):
 *  - aggregation: greedy aggregates of a root and its strongly connected
 *    neighbours (|a_ij| >= StrengthThreshold sqrt(a_ii a_jj)), leftovers
 *    joined to their strongest aggregated neighbour;
 *  - tentative prolongation that respects the transport: an entry of a
 *    connection Laplacian is a_ij = -w exp(i N rho_ji), so the coarse value
 *    of an aggregate (in its root's frame) reaches vertex j as
 *    (-conj(a_ij) / |a_ij|) times its value at i, along the aggregate's tree.
 *    A prolongation with plain ones treats a parallel field as rough, and CG
 *    needs several times more iterations (35 instead of 5 on a 100k torus);
 *  - smoothed prolongation P = (I - omega D^-1 A) P_tent, omega = 4 / (3 rho)
 *    with rho the Gershgorin bound of D^-1 A; Galerkin coarse matrices
 *    P^H A P (row by row with a sparse accumulator, P^H stored as compressed
 *    rows), down to CoarsestSize unknowns, which are factorised (Eigen
 *    SimplicialLDLT).
 * The preconditioner is one V-cycle with a forward Gauss-Seidel sweep before
 * and a backward one after the coarse correction, so it is Hermitian positive
 * definite as CG requires. The forward sweep starts from zero, which lets it
 * produce the residual in the same pass over the matrix (A is Hermitian: each
 * row's lower entries carry the upper part's share of the earlier rows);
 * with rows sorted by column (as Setup's own matrices are), the lower
 * entries are a prefix of each row, found once in Setup, so the sweep tests
 * no entry.
 * Warm start: the right-hand side is restricted to the coarsest level,
 * solved there, and prolonged back level by level with
 * one V-cycle correction each (full multigrid), so CG starts from a solution
 * that is already right at coarse scales. The CG work vectors are kept from
 * one Solve to the next, so repeated solves with one hierarchy (inverse
 * iteration) reuse them instead of allocating three fine-level vectors each
 * (A p lives in the preconditioned residual's vector, dead by then);
 * the prolongations and coarse matrices, the largest fresh buffers of Setup,
 * get their entries' storage fresh, with huge-page advice before its first
 * touch and without Eigen's zero fill (ResizeFreshEntries, rapHugePages.h).
 * A double cover's matrix [B C; conj(C) conj(B)] can be given as its first
 * half of the rows (SetupMirrored): the finest level then reads the others
 * as their mirror, in the whole matrix's order, for the same bits.
 */
#ifndef rapMultilevelSolver_h
#define rapMultilevelSolver_h

#include "vtkRAPFiltersModule.h" // for export macro

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <complex>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace rap
{

class VTKRAPFILTERS_EXPORT MultilevelSolver
{
public:
  using Complex = std::complex<double>;
  using Matrix = Eigen::SparseMatrix<Complex, Eigen::RowMajor, int>;
  using Vector = Eigen::VectorXcd;

  struct Options
  {
    /** Levels stop at or below this many unknowns, solved directly. */
    int CoarsestSize = 2000;
    int MaximumLevels = 12;
    double StrengthThreshold = 0.08;
    /**
     * Smooth the tentative prolongation (smoothed aggregation). Off, P is the
     * tentative one (one transported entry per row): a weaker V-cycle, but a
     * much cheaper setup (Galerkin products of a quarter of the work) and
     * cycle, for callers that need only a rough solve, such as the capped
     * inner solves of the stripes' inverse iteration.
     */
    bool SmoothProlongation = true;
    /** Stop when ||b - A x|| <= Tolerance ||b||. */
    double Tolerance = 1e-6;
    int MaximumIterations = 300;
  };

  /** How CG starts: from zero, from the given x, or from the coarse solution. */
  enum class Start
  {
    Zero,
    Guess,
    Coarse
  };

  MultilevelSolver();
  ~MultilevelSolver();
  MultilevelSolver(const MultilevelSolver&) = delete;
  MultilevelSolver& operator=(const MultilevelSolver&) = delete;

  Options& GetOptions() { return this->Settings; }

  /** Build the hierarchy for A (Hermitian, both triangles stored); takes A's storage. */
  bool Setup(Matrix&& a, std::string& error);

  /**
   * Setup for a Hermitian A of the double cover's form [B C; conj(C) conj(B)]
   * (n = 2 h unknowns; row i + h is row i conjugated, with its columns moved
   * by h, mod n), given only its first h rows (`top`, h x n; takes its
   * storage). The finest level keeps only them (half its memory: the
   * largest buffer of a big solve) and reads the other rows as their mirror
   * in the order the whole matrix would store them, so the hierarchy, the
   * products, the sweeps and every Solve give the same bits as Setup with
   * the whole matrix. The whole matrix is formed where it is needed anyway
   * (SmoothProlongation, a single level, a row that repeats a column).
   */
  bool SetupMirrored(Matrix&& top, std::string& error);

  /**
   * Solve A x = b. Returns false on a breakdown (A not positive definite);
   * reaching MaximumIterations is not an error: see Converged().
   */
  bool Solve(const Vector& b, Vector& x, Start start, std::string& error);

  /** Called after every CG iteration with (iteration, relative residual). */
  std::function<void(int, double)> Monitor;

  /**
   * One V-cycle for A z = r from z = 0: the preconditioner of Solve, a
   * Hermitian positive definite approximation of A^-1 (for
   * SmallestEigenvector, for instance).
   */
  void Precondition(const Vector& r, Vector& z);

  /**
   * A start for SmallestEigenvector of A' x = mu M x, where this hierarchy
   * is that of A' + sigma M: the `count` lowest Ritz vectors of the coarsest
   * level's problem (its Galerkin matrix, and M carried down the levels by
   * the prolongations' weights), found there by SmallestEigenvector with the
   * coarsest factorisation, then prolonged to the finest level. They are
   * right at the coarse scales, so the fine iteration only corrects the
   * fine ones. Empty when the hierarchy has a single level.
   */
  Eigen::MatrixXcd CoarseEigenvectors(const Eigen::VectorXd& mass, int count);

  int NumberOfLevels() const { return static_cast<int>(this->Levels.size()); }
  /** Unknowns and non-zeros of level l (0 is the finest). */
  int LevelSize(int l) const;
  long long LevelNonZeros(int l) const;
  /** Non-zeros stored for level l: half of LevelNonZeros for SetupMirrored's finest level. */
  long long LevelStoredNonZeros(int l) const;
  int Iterations() const { return this->LastIterations; }
  double RelativeResidual() const { return this->LastResidual; }
  bool Converged() const { return this->LastConverged; }

private:
  struct Level;
  bool BuildLevels(std::unique_ptr<Level> finest, std::string& error);
  /** y = A_l x and r = b - A_l x, with the bits of Eigen's products (mirrored or not). */
  void Multiply(int l, const Vector& x, Vector& y) const;
  void Residual(int l, const Vector& b, const Vector& x, Vector& r) const;
  void VCycle(int l, const Vector& b, Vector& x);
  void CoarseStart(const Vector& b, Vector& x);

  Options Settings;
  std::vector<std::unique_ptr<Level>> Levels;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<Complex>, Eigen::Lower> Coarsest;
  // CG's vectors, kept between solves (A p shares z's: see Solve).
  Vector WorkResidual, WorkPreconditioned, WorkDirection;
  int LastIterations = 0;
  double LastResidual = 0.0;
  bool LastConverged = false;
};

/**
 * The smallest eigenpair of A x = mu M x, A Hermitian positive
 * semi-definite, M diagonal positive (vertex areas): block LOBPCG (Knyazev
 * 2001) on the M-orthonormal form M^-1/2 A M^-1/2, with a Hermitian positive
 * definite preconditioner T ~ (A + sigma M)^-1 (a multigrid V-cycle, or an
 * exact solve). Each iteration applies T and A once per block column and
 * takes the Rayleigh-Ritz pairs of the span of the block, its preconditioned
 * residuals and the previous search directions. The block converges at the
 * gap between mu_1 and mu_{k+1} (k the block size), not mu_1 / mu_2 as
 * inverse iteration does, and with a V-cycle for T the iterations do not
 * grow with the mesh: no inner solves to convergence. The basis is
 * orthonormalised through the eigen-decomposition of its Gram matrix,
 * dropping directions below 1e-10 of the largest (near convergence the new
 * directions are tiny and nearly dependent).
 */
struct EigenOptions
{
  /** Stop when ||A x - mu M x||_{M^-1} <= Tolerance (mu + Shift) ||x||_M. */
  double Tolerance = 1e-6;
  /** The scale of the criterion (the shift of the preconditioner). */
  double Shift = 0.0;
  int MaximumIterations = 200;
  /** Called after every iteration with (iteration, residual as in EigenResult). */
  std::function<void(int, double)> Monitor;
};
struct EigenResult
{
  double Value = 0.0;
  /** ||A x - mu M x||_{M^-1} / (mu + Shift) for the returned x (||x||_M = 1). */
  double Residual = 0.0;
  int Iterations = 0;
  int Preconditionings = 0;
  bool Converged = false;
};
/**
 * start: n x k, the first block (its columns need not be orthonormal, nor
 * smooth: they are preconditioned first). x: the eigenvector, ||x||_M = 1;
 * block, when given: all k Ritz vectors, M-orthonormal.
 * False with a one-line error when A is not Hermitian positive semi-definite
 * enough for the Rayleigh-Ritz steps (a NaN, or a block that collapses).
 */
VTKRAPFILTERS_EXPORT bool SmallestEigenvector(const MultilevelSolver::Matrix& a,
  const Eigen::VectorXd& mass,
  const std::function<void(const MultilevelSolver::Vector&, MultilevelSolver::Vector&)>&
    precondition,
  const Eigen::MatrixXcd& start,
  const EigenOptions& options,
  MultilevelSolver::Vector& x,
  EigenResult& result,
  std::string& error,
  Eigen::MatrixXcd* block = nullptr);

} // namespace rap

#endif
