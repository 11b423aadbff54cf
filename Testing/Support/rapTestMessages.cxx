#include "rapTestMessages.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkObject.h"

namespace rap
{
namespace test
{

MessageLog::MessageLog(vtkObject* object)
{
  this->Callback->SetClientData(this);
  this->Callback->SetCallback([](vtkObject*, unsigned long event, void* self, void* text) {
    auto* log = static_cast<MessageLog*>(self);
    std::string& to = event == vtkCommand::ErrorEvent ? log->Errors : log->Warnings;
    to += text ? static_cast<const char*>(text) : "";
    if (to.empty() || to.back() != '\n')
    {
      to += '\n';
    }
  });
  object->AddObserver(vtkCommand::ErrorEvent, this->Callback);
  object->AddObserver(vtkCommand::WarningEvent, this->Callback);
}

MessageLog::~MessageLog() = default;

} // namespace test
} // namespace rap
