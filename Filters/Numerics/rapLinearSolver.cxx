#include "rapLinearSolver.h"

#include <Eigen/SparseCholesky>

namespace rap
{

namespace
{
class DirectSolver : public LinearSolver
{
public:
  bool Factorize(const Matrix& a) override
  {
    this->Solver.compute(a);
    return this->Solver.info() == Eigen::Success;
  }
  Eigen::VectorXd Solve(const Eigen::VectorXd& b) const override { return this->Solver.solve(b); }

private:
  Eigen::SimplicialLDLT<Matrix> Solver;
};
}

std::unique_ptr<LinearSolver> NewDirectSolver()
{
  return std::unique_ptr<LinearSolver>(new DirectSolver);
}

} // namespace rap
