// Helpers for tests of vtkRAPIllusion's cached chain and of the views built
// on it (vtkRAPInteractiveView).
#ifndef rapTestIllusion_h
#define rapTestIllusion_h

#include <map>
#include <string>

class vtkRAPIllusion;

namespace rap {
namespace test {

/** Which stages executed in the illusion's last update, by name (GetStageExecuted). */
std::map<std::string, bool> StagesExecuted(vtkRAPIllusion* illusion);

} // namespace test
} // namespace rap

#endif
