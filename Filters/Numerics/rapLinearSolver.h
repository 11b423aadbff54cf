/**
 * @file    rapLinearSolver.h
 * @brief   The one place where vtkRAP's eigen-solvers factorise and solve.
 *
 * rap::StripeParameterization finds smallest eigenvectors by inverse
 * iteration. On its direct path (problems of up to
 * StripeParameterization::Options::DirectMaximumSize unknowns, or when asked
 * for) that is one factorisation of a sparse symmetric positive definite
 * matrix, then a few solves with it. That is all it asks of a linear solver,
 * so the solver is this small interface: the default is Eigen's
 * SimplicialLDLT (AMD ordering); another can replace it through a
 * LinearSolverFactory (Options::DirectSolver). Larger problems are recast as
 * complex Hermitian systems and go to rap::MultilevelSolver instead.
 *
 * rap::SolverChoice is the one rule by which the cores (the field
 * propagation and the stripes) choose between their direct solver and
 * rap::MultilevelSolver; their Options derive from it.
 */
#ifndef rapLinearSolver_h
#define rapLinearSolver_h

#include "vtkRAPFiltersModule.h" // for export macro

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <functional>
#include <memory>

namespace rap
{

class VTKRAPFILTERS_EXPORT LinearSolver
{
public:
  using Matrix = Eigen::SparseMatrix<double>;
  virtual ~LinearSolver() = default;
  /** Factorise the symmetric positive definite matrix a; false if that fails. */
  virtual bool Factorize(const Matrix& a) = 0;
  /** Solve a x = b with the last factorisation. */
  virtual Eigen::VectorXd Solve(const Eigen::VectorXd& b) const = 0;
};

/** Direct or multilevel: one rule for every core that solves. */
enum class SolverMethod
{
  Automatic, ///< direct up to SolverChoice::DirectMaximumSize unknowns, multilevel above
  Direct,
  Multilevel
};

struct VTKRAPFILTERS_EXPORT SolverChoice
{
  SolverMethod Method = SolverMethod::Automatic;
  /**
   * Automatic: the direct solver for problems of up to this many unknowns,
   * where it is as fast as the multilevel one and exact.
   */
  int DirectMaximumSize = 5000;

  /** Whether a problem of this many unknowns goes to rap::MultilevelSolver. */
  bool UseMultilevel(long long unknowns) const
  {
    return this->Method == SolverMethod::Multilevel ||
      (this->Method == SolverMethod::Automatic && unknowns > this->DirectMaximumSize);
  }
};

using LinearSolverFactory = std::function<std::unique_ptr<LinearSolver>()>;

/** The default solver: a sparse LDL^T factorisation (Eigen::SimplicialLDLT). */
VTKRAPFILTERS_EXPORT std::unique_ptr<LinearSolver> NewDirectSolver();

} // namespace rap

#endif
