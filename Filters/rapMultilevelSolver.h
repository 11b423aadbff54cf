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
 * row's lower entries carry the upper part's share of the earlier rows).
 * Warm start: the right-hand side is restricted to the coarsest level,
 * solved there, and prolonged back level by level with
 * one V-cycle correction each (full multigrid), so CG starts from a solution
 * that is already right at coarse scales. The CG work vectors are kept from
 * one Solve to the next, so repeated solves with one hierarchy (inverse
 * iteration) reuse them instead of allocating four fine-level vectors each;
 * the prolongations and coarse matrices, the largest fresh buffers of Setup,
 * get huge-page advice (rapHugePages.h).
 */
#ifndef rapMultilevelSolver_h
#define rapMultilevelSolver_h

#include "vtkRAPFiltersModule.h" // for export macro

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
   * Solve A x = b. Returns false on a breakdown (A not positive definite);
   * reaching MaximumIterations is not an error: see Converged().
   */
  bool Solve(const Vector& b, Vector& x, Start start, std::string& error);

  /** Called after every CG iteration with (iteration, relative residual). */
  std::function<void(int, double)> Monitor;

  int NumberOfLevels() const { return static_cast<int>(this->Levels.size()); }
  /** Unknowns and stored non-zeros of level l (0 is the finest). */
  int LevelSize(int l) const;
  long long LevelNonZeros(int l) const;
  int Iterations() const { return this->LastIterations; }
  double RelativeResidual() const { return this->LastResidual; }
  bool Converged() const { return this->LastConverged; }

private:
  struct Level;
  void VCycle(int l, const Vector& b, Vector& x);
  void CoarseStart(const Vector& b, Vector& x);

  Options Settings;
  std::vector<std::unique_ptr<Level>> Levels;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<Complex>, Eigen::Lower> Coarsest;
  Vector WorkResidual, WorkPreconditioned, WorkDirection, WorkProduct; // CG, kept between solves
  int LastIterations = 0;
  double LastResidual = 0.0;
  bool LastConverged = false;
};

} // namespace rap

#endif
