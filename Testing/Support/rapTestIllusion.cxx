#include "rapTestIllusion.h"

#include "vtkRAPIllusion.h"

namespace rap {
namespace test {

std::map<std::string, bool> StagesExecuted(vtkRAPIllusion* illusion)
{
  std::map<std::string, bool> executed;
  for (int i = 0; i < illusion->GetNumberOfStages(); ++i)
  {
    executed[illusion->GetStageName(i)] = illusion->GetStageExecuted(i);
  }
  return executed;
}

} // namespace test
} // namespace rap
