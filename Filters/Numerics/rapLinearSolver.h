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

using LinearSolverFactory = std::function<std::unique_ptr<LinearSolver>()>;

/** The default solver: a sparse LDL^T factorisation (Eigen::SimplicialLDLT). */
VTKRAPFILTERS_EXPORT std::unique_ptr<LinearSolver> NewDirectSolver();

} // namespace rap

#endif
