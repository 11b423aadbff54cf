#include "rapTestIllusion.h"

#include "vtkRAPIllusion.h"

#include "vtkCommand.h"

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

void InteractiveWindow::Open(int width, int height)
{
  this->Window->SetSize(width, height);
  this->Interactor->SetRenderWindow(this->Window);
  this->Interactor->SetInteractorStyle(this->Style);
  this->View->SetInteractor(this->Interactor);
}

void InteractiveWindow::Key(char key)
{
  const char text[2] = { key, '\0' };
  this->Interactor->SetKeyEventInformation(0, 0, key, 0, text);
  this->Interactor->InvokeEvent(vtkCommand::KeyPressEvent);
  this->Interactor->InvokeEvent(vtkCommand::CharEvent);
  this->Interactor->InvokeEvent(vtkCommand::KeyReleaseEvent);
}

} // namespace test
} // namespace rap
