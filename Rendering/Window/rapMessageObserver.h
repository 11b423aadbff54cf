/**
 * @file    rapMessageObserver.h
 * @brief   What VTK objects say (vtkErrorMacro, vtkWarningMacro), one line each.
 *
 * VTK gives a message to the ErrorEvent or WarningEvent observers of the
 * object that raised it (and then prints nothing) as "ERROR: In <file>, line
 * <n>\n<Class> (<address>): <text>\n\n" ("Warning: ..." for warnings).
 * MessageObserver observes the objects handed to Watch() and keeps <text>:
 * everything before the caller's own "<Class> (<address>): " (the exact
 * string VTK builds from the object, matched as such) is dropped, and so is a
 * leading "<Class>: " that vtkRAP's filters put on their messages; line breaks
 * inside the text become spaces. Messages are kept in order, and an optional
 * callback sees each one as it arrives. Destroying the observer removes it
 * from the objects that still exist.
 *
 * WatchUnownedMessages() also collects what VTK says without an object
 * (vtkGenericWarningMacro: VTK's legacy and PLY readers report damaged data
 * this way, and nothing else tells) and the messages of objects that nobody
 * observes: they arrive through a vtkLogger callback, which gets VTK's text
 * without the file and line (an unobserved object's text keeps its
 * "<Class> (<address>): ").
 *
 * The events need vtkObject::GlobalWarningDisplay on: VTK 9.1 builds no
 * message at all when it is off. A program that prints every message itself
 * calls SilenceVTKOutput() instead: it installs a vtkOutputWindow that prints
 * nothing and turns vtkLogger's stderr output off, so that the messages of
 * objects nobody observes (executives, filters inside filters) do not reach
 * the terminal as VTK's multi-line dumps.
 *
 * Used by rap-illusion (readers, writers, vtkRAPIllusion) and by
 * vtkRAPIllusion for each stage it runs.
 */
#ifndef rapMessageObserver_h
#define rapMessageObserver_h

#include "vtkNew.h"                // for vtkNew
#include "vtkRAPRenderingModule.h" // for export macro
#include "vtkWeakPointer.h"        // for vtkWeakPointer

#include <functional>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

class vtkCallbackCommand;
class vtkObject;

namespace rap
{

struct Message
{
  bool IsError = false;
  bool Owned = true; ///< false: it came without an object (WatchUnownedMessages)
  std::string Text;
};

class VTKRAPRENDERING_EXPORT MessageObserver
{
public:
  MessageObserver();
  ~MessageObserver();
  MessageObserver(const MessageObserver&) = delete;
  MessageObserver& operator=(const MessageObserver&) = delete;

  /** Observe object's ErrorEvent and WarningEvent from now on. */
  void Watch(vtkObject* object);
  /** Collect the messages that come without an object from now on (see above). */
  void WatchUnownedMessages();
  /** Called with each message as it arrives (after it is stored). */
  void SetCallback(std::function<void(const Message&)> callback);

  /** Every message so far, in order. */
  const std::vector<Message>& GetMessages() const { return this->Messages; }
  /** Whether an error came, and the first error's text ("" when none came). */
  bool HasError() const;
  std::string GetFirstError() const;
  /** Forget the messages so far. */
  void Clear() { this->Messages.clear(); }

private:
  static void OnEvent(vtkObject* caller, unsigned long event, void* self, void* text);
  void Add(bool isError, bool owned, std::string text);

  std::string LogId; // the vtkLogger callback's id, "" when none
  std::mutex Lock;   // vtkLogger calls back from whichever thread logs

  vtkNew<vtkCallbackCommand> Command;
  std::vector<std::pair<vtkWeakPointer<vtkObject>, unsigned long>> Tags;
  std::vector<Message> Messages;
  std::function<void(const Message&)> Callback;
};

/** Keep VTK's own output window and logger silent (see the file description). */
VTKRAPRENDERING_EXPORT void SilenceVTKOutput();

} // namespace rap

#endif
