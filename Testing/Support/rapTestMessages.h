// Collects the error and warning messages of a VTK object, so that tests can
// assert on what a filter said instead of letting it print.
#ifndef rapTestMessages_h
#define rapTestMessages_h

#include "vtkNew.h"

#include <string>

class vtkCallbackCommand;
class vtkObject;

namespace rap
{
namespace test
{

class MessageLog
{
public:
  /** Observe object's ErrorEvent and WarningEvent from now on. */
  explicit MessageLog(vtkObject* object);
  ~MessageLog();
  MessageLog(const MessageLog&) = delete;
  MessageLog& operator=(const MessageLog&) = delete;

  /** All error (warning) messages so far, each followed by a newline. */
  std::string Errors;
  std::string Warnings;

  bool HasError(const std::string& part) const { return this->Errors.find(part) != std::string::npos; }
  bool HasWarning(const std::string& part) const
  {
    return this->Warnings.find(part) != std::string::npos;
  }

private:
  vtkNew<vtkCallbackCommand> Callback;
};

} // namespace test
} // namespace rap

#endif
