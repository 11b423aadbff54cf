#include "vtkRAPInteractiveView.h"

#include "vtkRAPIllusion.h"
#include "vtkRAPMapper.h"
#include "vtkRAPPatternSource.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkImageData.h"
#include "vtkInteractorObserver.h"
#include "vtkObjectFactory.h"
#include "vtkPNGWriter.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkTexture.h"
#include "vtkTimerLog.h"
#include "vtkWeakPointer.h"

#include "rapMessageObserver.h"

// The overlay's text needs VTK's FreeType text renderer, which programs
// would otherwise have to register themselves (vtk_module_autoinit).
#include "vtkAutoInit.h"
VTK_MODULE_INIT(vtkRenderingFreeType);

#include <algorithm>
#include <cstdio>
#include <functional>
#include <vector>

vtkStandardNewMacro(vtkRAPInteractiveView);

namespace {
const char* OnOff(bool on)
{
  return on ? "on" : "off";
}

const char* ShadingName(int mode)
{
  return mode == vtkRAPMapper::NONE ? "none" : mode == vtkRAPMapper::GOOCH ? "gooch" : "phong";
}

// One key binding: the keys, what the help calls it, its current value (""
// for an action) and what it does.
struct Binding
{
  const char* Keys;
  const char* Name;
  std::function<std::string(vtkRAPInteractiveView*)> Value;
  std::function<void(vtkRAPInteractiveView*)> Act;
};

void Toggle(vtkRAPIllusion* illusion,
  bool (vtkRAPIllusion::*get)(),
  void (vtkRAPIllusion::*set)(bool))
{
  (illusion->*set)(!(illusion->*get)());
}

// The bindings in the help's order: one home for what each key does and says.
const std::vector<Binding>& Bindings()
{
  using V = vtkRAPInteractiveView;
  static const std::vector<Binding> bindings = {
    { "b",
      "background flow",
      [](V* v) { return std::string(OnOff(v->GetIllusion()->GetBackgroundFlow())); },
      [](V* v) {
        Toggle(
          v->GetIllusion(), &vtkRAPIllusion::GetBackgroundFlow, &vtkRAPIllusion::SetBackgroundFlow);
      } },
    { "s",
      "shading",
      [](V* v) { return std::string(ShadingName(v->GetIllusion()->GetShadingMode())); },
      [](
        V* v) { v->GetIllusion()->SetShadingMode((v->GetIllusion()->GetShadingMode() + 1) % 3); } },
    { "l",
      "LIC",
      [](V* v) { return std::string(OnOff(v->GetIllusion()->GetLIC())); },
      [](V* v) { Toggle(v->GetIllusion(), &vtkRAPIllusion::GetLIC, &vtkRAPIllusion::SetLIC); } },
    { "u",
      "unsharp mask",
      [](V* v) { return std::string(OnOff(v->GetIllusion()->GetUnsharpMask())); },
      [](V* v) {
        Toggle(v->GetIllusion(), &vtkRAPIllusion::GetUnsharpMask, &vtkRAPIllusion::SetUnsharpMask);
      } },
    { "a",
      "flow adjustment",
      [](V* v) { return std::string(OnOff(v->GetIllusion()->GetFlowAdjust())); },
      [](V* v) {
        Toggle(v->GetIllusion(), &vtkRAPIllusion::GetFlowAdjust, &vtkRAPIllusion::SetFlowAdjust);
      } },
    { "p",
      "pattern",
      [](V* v) {
        return std::string(
          vtkRAPPatternSource::GetPatternTypeName(v->GetIllusion()->GetUsedPatternType()));
      },
      [](V* v) {
        v->GetIllusion()->SetPatternType(
          (v->GetIllusion()->GetUsedPatternType() + 1) % (vtkRAPPatternSource::DIAMOND + 1));
      } },
    { "+ -",
      "RAP size",
      [](V* v) {
        char text[32];
        std::snprintf(text, sizeof text, "%.0f px", v->GetIllusion()->GetRAPSize());
        return std::string(text);
      },
      nullptr }, // two keys: HandleKey
    { "w",
      "write PNG",
      [](V* v) { return std::string(v->GetSnapshotFileName() ? v->GetSnapshotFileName() : ""); },
      [](V* v) { v->SaveSnapshot(v->GetSnapshotFileName()); } },
    { "r", "reset view", nullptr, [](V* v) { v->ResetView(); } },
    { "h", "help on/off", nullptr, [](V* v) { v->SetShowHelp(!v->GetShowHelp()); } },
    { "q", "quit", nullptr, nullptr }, // the style's own
  };
  return bindings;
}
}

struct vtkRAPInteractiveView::vtkInternals
{
  vtkNew<vtkRAPIllusion> Illusion;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRAPMapper> Mapper;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkTexture> Texture;
  vtkNew<vtkImageData> Picture;
  vtkNew<vtkTextActor> Help;
  vtkNew<vtkCamera> HomeCamera;
  vtkNew<vtkCallbackCommand> Command;
  // Weak: in Python the interactor may go before the view.
  vtkWeakPointer<vtkRenderWindowInteractor> Interactor;
  std::vector<std::pair<vtkWeakPointer<vtkObject>, unsigned long>> Observed;
  int StopTimer = 0; // a wheel zoom or a resize: the picture once it settles
  bool HavePicture = false;
  bool Dragging = false;
  bool WheelStep = false;
  // The interactor's style, whose Start/EndInteractionEvent mark a drag.
  vtkWeakPointer<vtkInteractorObserver> Style;
  unsigned long StyleObservers[2] = { 0, 0 };

  // Observe the interactor's current style (the caller may change it).
  void AttachStyle()
  {
    vtkInteractorObserver* style =
      this->Interactor ? this->Interactor->GetInteractorStyle() : nullptr;
    if (style == this->Style.GetPointer())
    {
      return;
    }
    this->DetachStyle();
    this->Style = style;
    if (style)
    {
      this->StyleObservers[0] =
        style->AddObserver(vtkCommand::StartInteractionEvent, this->Command, 0.0f);
      this->StyleObservers[1] =
        style->AddObserver(vtkCommand::EndInteractionEvent, this->Command, 0.0f);
    }
  }
  void DetachStyle()
  {
    if (this->Style)
    {
      this->Style->RemoveObserver(this->StyleObservers[0]);
      this->Style->RemoveObserver(this->StyleObservers[1]);
    }
    this->Style = nullptr;
  }

  void Forget()
  {
    this->DetachStyle();
    for (const auto& entry : this->Observed)
    {
      if (entry.first)
      {
        entry.first->RemoveObserver(entry.second);
      }
    }
    this->Observed.clear();
  }
  void Observe(vtkObject* object, unsigned long event, float priority)
  {
    this->Observed.emplace_back(
      vtkWeakPointer<vtkObject>(object), object->AddObserver(event, this->Command, priority));
  }
};

vtkRAPInteractiveView::vtkRAPInteractiveView()
  : SnapshotFileName(nullptr)
  , ShowHelp(true)
  , ShowingPicture(false)
  , Initialized(false)
  , LastUpdateSeconds(0.0)
  , Internals(new vtkInternals)
{
  vtkInternals* I = this->Internals;
  this->SetSnapshotFileName("rap-view.png");
  // Zooms within a factor 1.5 keep the tiles (the mapper keeps the patterns
  // within a factor sqrt(2) of the RAP size on screen meanwhile).
  I->Illusion->SetTileSizeTolerance(1.5);
  // The drag-time view: the illusion's own scene (mid-grey, no specular).
  I->Renderer->SetBackground(0.5, 0.5, 0.5);
  I->Actor->SetMapper(I->Mapper);
  I->Actor->GetProperty()->SetSpecular(0.0);
  I->Actor->VisibilityOff();
  I->Renderer->AddActor(I->Actor);
  // The picture fills the viewport texel for texel (same size, no filtering).
  I->Texture->InterpolateOff();
  I->Texture->SetInputData(I->Picture);
  I->Renderer->SetBackgroundTexture(I->Texture);
  I->Help->GetTextProperty()->SetFontFamilyToCourier();
  I->Help->GetTextProperty()->SetFontSize(14);
  I->Help->GetTextProperty()->SetColor(1.0, 1.0, 1.0);
  I->Help->GetTextProperty()->SetBackgroundColor(0.0, 0.0, 0.0);
  I->Help->GetTextProperty()->SetBackgroundOpacity(0.6);
  I->Help->SetDisplayPosition(8, 8);
  I->Renderer->AddActor2D(I->Help);
  I->Command->SetClientData(this);
  I->Command->SetCallback(&vtkRAPInteractiveView::OnEvent);
}

vtkRAPInteractiveView::~vtkRAPInteractiveView()
{
  this->SetInteractor(nullptr);
  delete this->Internals;
  this->SetSnapshotFileName(nullptr);
}

vtkRAPIllusion* vtkRAPInteractiveView::GetIllusion()
{
  return this->Internals->Illusion;
}

vtkRenderer* vtkRAPInteractiveView::GetRenderer()
{
  return this->Internals->Renderer;
}

vtkRenderWindowInteractor* vtkRAPInteractiveView::GetInteractor()
{
  return this->Internals->Interactor;
}

vtkImageData* vtkRAPInteractiveView::GetPicture()
{
  return this->Internals->HavePicture ? this->Internals->Picture.Get() : nullptr;
}

void vtkRAPInteractiveView::SetInteractor(vtkRenderWindowInteractor* interactor)
{
  vtkInternals* I = this->Internals;
  if (I->Interactor == interactor)
  {
    return;
  }
  I->Forget();
  if (I->Interactor && I->Interactor->GetRenderWindow())
  {
    I->Interactor->GetRenderWindow()->RemoveRenderer(I->Renderer);
  }
  I->Interactor = interactor;
  if (interactor)
  {
    if (interactor->GetRenderWindow())
    {
      interactor->GetRenderWindow()->AddRenderer(I->Renderer);
    }
    // Before the style's own handling (priority 0): the keys, which the
    // view's keys then do not reach, and the buttons and the wheel, which
    // tell which style acts (the style's StartInteractionEvent and
    // EndInteractionEvent mark a drag: a dragging style takes the mouse
    // events for itself until the button's release).
    for (unsigned long event : { vtkCommand::CharEvent,
           vtkCommand::LeftButtonPressEvent,
           vtkCommand::MiddleButtonPressEvent,
           vtkCommand::RightButtonPressEvent,
           vtkCommand::MouseWheelForwardEvent,
           vtkCommand::MouseWheelBackwardEvent })
    {
      I->Observe(interactor, event, 1.0f);
    }
    I->Observe(interactor, vtkCommand::ConfigureEvent, 0.0f);
    I->Observe(interactor, vtkCommand::TimerEvent, 0.0f);
    I->AttachStyle();
    if (I->Style && I->Style->IsA("vtkInteractorStyleSwitchBase"))
    {
      vtkWarningMacro(<< "the interactor's style is a style switch, whose drags the view does "
                         "not see (they come from the style it switches to): give the "
                         "interactor a vtkInteractorStyleTrackballCamera before SetInteractor");
    }
  }
  this->Modified();
}

void vtkRAPInteractiveView::OnEvent(vtkObject*, unsigned long event, void* client, void*)
{
  auto* self = static_cast<vtkRAPInteractiveView*>(client);
  vtkInternals* I = self->Internals;
  vtkRenderWindowInteractor* interactor = I->Interactor;
  if (!interactor)
  {
    return;
  }
  // Waits for the camera or the window to settle, with the mapper view on
  // screen meanwhile.
  auto settle = [self, I, interactor]() {
    self->ShowMapperView();
    if (I->StopTimer)
    {
      interactor->DestroyTimer(I->StopTimer);
    }
    I->StopTimer = interactor->CreateOneShotTimer(300);
  };
  switch (event)
  {
    case vtkCommand::LeftButtonPressEvent:
    case vtkCommand::MiddleButtonPressEvent:
    case vtkCommand::RightButtonPressEvent:
      I->AttachStyle();
      I->WheelStep = false;
      break;
    case vtkCommand::MouseWheelForwardEvent:
    case vtkCommand::MouseWheelBackwardEvent:
      I->AttachStyle();
      I->WheelStep = true;
      break;
    case vtkCommand::StartInteractionEvent:
      // The style draws the mapper view while the camera moves.
      I->Dragging = !I->WheelStep;
      self->ShowMapperView();
      break;
    case vtkCommand::EndInteractionEvent:
      // The style renders the window after this event.
      I->Dragging = false;
      if (I->WheelStep)
      {
        I->WheelStep = false;
        settle(); // a wheel turns in steps: the picture once they stop
      }
      else
      {
        self->UpdatePicture();
      }
      break;
    case vtkCommand::CharEvent:
      if (self->HandleKey(interactor->GetKeyCode()))
      {
        I->Command->SetAbortFlag(1); // the style's 'w', 's', 'p', 'r', 'u' are not ours
      }
      break;
    case vtkCommand::ConfigureEvent: {
      const int* size = I->Renderer->GetSize();
      int dims[3];
      I->Picture->GetDimensions(dims);
      if (self->Initialized && (!I->HavePicture || size[0] != dims[0] || size[1] != dims[1]))
      {
        settle();
      }
      break;
    }
    case vtkCommand::TimerEvent:
      if (I->StopTimer && interactor->GetTimerEventId() == I->StopTimer)
      {
        I->StopTimer = 0;
        if (!I->Dragging)
        {
          self->UpdatePicture();
        }
      }
      break;
    default:
      break;
  }
}

void vtkRAPInteractiveView::ShowMapperView()
{
  vtkInternals* I = this->Internals;
  I->Renderer->TexturedBackgroundOff();
  I->Actor->SetVisibility(I->Mapper->GetInput() != nullptr);
  I->Renderer->ResetCameraClippingRange();
  this->ShowingPicture = false;
}

bool vtkRAPInteractiveView::RunIllusion()
{
  vtkInternals* I = this->Internals;
  vtkRAPIllusion* illusion = I->Illusion;
  const int* size = I->Renderer->GetSize();
  illusion->SetImageSize(std::max(size[0], 16), std::max(size[1], 16));
  // The illusion's errors reach the status line, not VTK's output window.
  rap::MessageObserver messages;
  messages.Watch(illusion);
  illusion->Update();
  if (*illusion->GetFailedStage())
  {
    this->StatusText =
      std::string(illusion->GetFailedStage()) + ": " + illusion->GetLastErrorText();
    return false;
  }
  return true;
}

bool vtkRAPInteractiveView::Initialize()
{
  vtkInternals* I = this->Internals;
  if (!I->Interactor || !I->Interactor->GetRenderWindow())
  {
    vtkErrorMacro(<< "Initialize needs an interactor with a render window (SetInteractor)");
    return false;
  }
  this->Initialized = true;
  const double start = vtkTimerLog::GetUniversalTime();
  vtkRAPIllusion* illusion = I->Illusion;
  I->Interactor->GetRenderWindow()->Render(); // the window's size is known from here
  illusion->SetUserCamera(nullptr);
  if (!this->RunIllusion())
  {
    this->ShowMapperView();
    this->UpdateOverlay();
    I->Interactor->Render();
    return false;
  }
  I->HomeCamera->DeepCopy(illusion->GetCamera());
  if (!this->ResetView())
  {
    return false;
  }
  char text[96];
  std::snprintf(text,
    sizeof text,
    "first picture (every stage) in %.2f s",
    vtkTimerLog::GetUniversalTime() - start);
  this->StatusText = text;
  this->UpdateOverlay();
  I->Interactor->Render();
  return true;
}

bool vtkRAPInteractiveView::ResetView()
{
  vtkInternals* I = this->Internals;
  vtkCamera* camera = I->Renderer->GetActiveCamera();
  camera->DeepCopy(I->HomeCamera);
  camera->Modified(); // vtkCamera::DeepCopy does not
  return this->UpdatePicture();
}

bool vtkRAPInteractiveView::UpdatePicture()
{
  vtkInternals* I = this->Internals;
  if (!this->Initialized)
  {
    return this->Initialize();
  }
  const double start = vtkTimerLog::GetUniversalTime();
  vtkRAPIllusion* illusion = I->Illusion;
  illusion->SetUserCamera(I->Renderer->GetActiveCamera());
  const bool ok = this->RunIllusion();
  if (ok)
  {
    I->Picture->DeepCopy(illusion->GetOutput());
    I->HavePicture = true;
    // The drag-time view starts from this stop's tiles and flow directions.
    illusion->ConfigureMapper(I->Mapper);
    I->Mapper->SetInputData(illusion->GetProcessedMesh());
    I->Renderer->TexturedBackgroundOn();
    I->Actor->VisibilityOff();
    this->ShowingPicture = true;
    std::string ran;
    for (int i = 0; i < illusion->GetNumberOfStages(); ++i)
    {
      if (illusion->GetStageExecuted(i) && std::string(illusion->GetStageName(i)) != "field")
      {
        ran += std::string(ran.empty() ? "" : ", ") + illusion->GetStageName(i);
      }
    }
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.2f s", vtkTimerLog::GetUniversalTime() - start);
    this->StatusText = "updated (" + ran + ") in " + seconds;
  }
  else
  {
    this->ShowMapperView();
  }
  this->UpdateOverlay();
  if (I->Interactor && I->Interactor->GetRenderWindow())
  {
    I->Interactor->GetRenderWindow()->Render();
  }
  this->LastUpdateSeconds = vtkTimerLog::GetUniversalTime() - start;
  return ok;
}

bool vtkRAPInteractiveView::HandleKey(char key)
{
  if (key == '+' || key == '=' || key == '-')
  {
    // The tolerance is for camera moves: a RAP size asked for re-tiles.
    vtkRAPIllusion* illusion = this->Internals->Illusion;
    const double tolerance = illusion->GetTileSizeTolerance();
    illusion->SetRAPSize(illusion->GetRAPSize() * (key == '-' ? 1.0 / 1.25 : 1.25));
    illusion->SetTileSizeTolerance(1.0);
    this->UpdatePicture();
    illusion->SetTileSizeTolerance(tolerance);
    return true;
  }
  for (const Binding& binding : Bindings())
  {
    if (binding.Act && binding.Keys[0] == key && binding.Keys[1] == '\0')
    {
      binding.Act(this);
      // A setting changed: the picture for it (the help and the snapshot
      // keys only redraw).
      if (key == 'h' || key == 'w')
      {
        this->UpdateOverlay();
        if (this->Internals->Interactor)
        {
          this->Internals->Interactor->Render();
        }
      }
      else if (key != 'r') // ResetView updated already
      {
        this->UpdatePicture();
      }
      return true;
    }
  }
  return false;
}

bool vtkRAPInteractiveView::SaveSnapshot(const char* fileName)
{
  if (!this->GetPicture() || !fileName || !*fileName)
  {
    this->StatusText = "write: no picture to write yet, or no file name";
    return false;
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(this->Internals->Picture);
  writer->SetFileName(fileName);
  rap::MessageObserver messages;
  messages.Watch(writer);
  writer->Write();
  if (messages.HasError() || writer->GetErrorCode() != 0)
  {
    this->StatusText = std::string("write: cannot write '") + fileName + "'" +
                       (messages.HasError() ? ": " + messages.GetFirstError() : "");
    return false;
  }
  this->StatusText = std::string("wrote ") + fileName;
  return true;
}

void vtkRAPInteractiveView::SetShowHelp(bool show)
{
  if (this->ShowHelp != show)
  {
    this->ShowHelp = show;
    this->UpdateOverlay();
    this->Modified();
  }
}

std::string vtkRAPInteractiveView::GetHelpText() const
{
  auto* self = const_cast<vtkRAPInteractiveView*>(this);
  std::string text;
  for (const Binding& binding : Bindings())
  {
    char line[128];
    const std::string value = binding.Value ? binding.Value(self) : std::string();
    std::snprintf(line, sizeof line, "%-4s %-17s %s\n", binding.Keys, binding.Name, value.c_str());
    text += line;
  }
  return text + "drag: orbit, shift-drag: pan, wheel: zoom";
}

void vtkRAPInteractiveView::UpdateOverlay()
{
  vtkInternals* I = this->Internals;
  I->Help->SetInput((this->GetHelpText() + "\n" + this->StatusText).c_str());
  I->Help->SetVisibility(this->ShowHelp);
}

void vtkRAPInteractiveView::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SnapshotFileName: " << (this->SnapshotFileName ? this->SnapshotFileName : "")
     << "\n";
  os << indent << "ShowHelp: " << this->ShowHelp << "\n";
  os << indent << "ShowingPicture: " << this->ShowingPicture << "\n";
  os << indent << "LastUpdateSeconds: " << this->LastUpdateSeconds << "\n";
  os << indent << "StatusText: " << this->StatusText << "\n";
}
