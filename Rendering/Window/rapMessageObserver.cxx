#include "rapMessageObserver.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkLogger.h"
#include "vtkObject.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"

#include <sstream>

namespace
{
// The text that a vtkErrorMacro / vtkWarningMacro of caller put after VTK's
// header (see the file description of rapMessageObserver.h).
std::string OwnText(vtkObject* caller, const char* raw)
{
  std::string text = raw ? raw : "";
  if (caller)
  {
    std::ostringstream prefix;
    prefix << caller->GetClassName() << " (" << static_cast<void*>(caller) << "): ";
    const size_t at = text.find(prefix.str());
    if (at != std::string::npos)
    {
      text.erase(0, at + prefix.str().size());
    }
    const std::string named = std::string(caller->GetClassName()) + ": ";
    if (text.compare(0, named.size(), named) == 0)
    {
      text.erase(0, named.size());
    }
  }
  for (char& c : text)
  {
    c = (c == '\n' || c == '\r') ? ' ' : c;
  }
  const size_t end = text.find_last_not_of(' ');
  text.erase(end == std::string::npos ? 0 : end + 1);
  return text.empty() ? std::string("(no message)") : text;
}

// Drops everything: the program that installs it reports messages itself.
class SilentOutputWindow : public vtkOutputWindow
{
public:
  static SilentOutputWindow* New();
  vtkTypeMacro(SilentOutputWindow, vtkOutputWindow);
  void DisplayText(const char*) override {}
  void DisplayErrorText(const char*) override {}
  void DisplayWarningText(const char*) override {}
  void DisplayGenericWarningText(const char*) override {}
  void DisplayDebugText(const char*) override {}

protected:
  SilentOutputWindow() = default;
  ~SilentOutputWindow() override = default;
};
vtkStandardNewMacro(SilentOutputWindow);
}

namespace rap
{

MessageObserver::MessageObserver()
{
  this->Command->SetClientData(this);
  this->Command->SetCallback(&MessageObserver::OnEvent);
}

MessageObserver::~MessageObserver()
{
  if (!this->LogId.empty())
  {
    vtkLogger::RemoveCallback(this->LogId.c_str());
  }
  for (auto& tag : this->Tags)
  {
    if (tag.first)
    {
      tag.first->RemoveObserver(tag.second);
    }
  }
}

void MessageObserver::Watch(vtkObject* object)
{
  if (!object)
  {
    return;
  }
  for (unsigned long event : { vtkCommand::ErrorEvent, vtkCommand::WarningEvent })
  {
    this->Tags.emplace_back(object, object->AddObserver(event, this->Command));
  }
}

void MessageObserver::WatchUnownedMessages()
{
  if (!this->LogId.empty())
  {
    return;
  }
  std::ostringstream id;
  id << "rap::MessageObserver " << static_cast<void*>(this);
  this->LogId = id.str();
  vtkLogger::AddCallback(
    this->LogId.c_str(),
    [](void* self, const vtkLogger::Message& message) {
      static_cast<MessageObserver*>(self)->Add(
        message.verbosity <= vtkLogger::VERBOSITY_ERROR, false, OwnText(nullptr, message.message));
    },
    this, vtkLogger::VERBOSITY_WARNING);
}

void MessageObserver::SetCallback(std::function<void(const Message&)> callback)
{
  this->Callback = std::move(callback);
}

bool MessageObserver::HasError() const
{
  for (const Message& m : this->Messages)
  {
    if (m.IsError)
    {
      return true;
    }
  }
  return false;
}

std::string MessageObserver::GetFirstError() const
{
  for (const Message& m : this->Messages)
  {
    if (m.IsError)
    {
      return m.Text;
    }
  }
  return std::string();
}

void MessageObserver::OnEvent(vtkObject* caller, unsigned long event, void* self, void* text)
{
  static_cast<MessageObserver*>(self)->Add(
    event == vtkCommand::ErrorEvent, true, OwnText(caller, static_cast<const char*>(text)));
}

void MessageObserver::Add(bool isError, bool owned, std::string text)
{
  Message message;
  message.IsError = isError;
  message.Owned = owned;
  message.Text = std::move(text);
  std::lock_guard<std::mutex> guard(this->Lock);
  this->Messages.push_back(message);
  if (this->Callback)
  {
    this->Callback(message);
  }
}

void SilenceVTKOutput()
{
  vtkNew<SilentOutputWindow> silent;
  vtkOutputWindow::SetInstance(silent);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
}

} // namespace rap
