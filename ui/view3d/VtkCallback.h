#pragma once
// VTK 9.1 observers take a vtkCommand or a member function; this lets them take a lambda.

#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkObject.h>

#include <functional>
#include <utility>

namespace sw::ui {

class FunctionCommand final : public vtkCommand {
 public:
  using Callback = std::function<void(vtkObject* caller, unsigned long event, void* call_data)>;
  // VTK's reference counting owns the command (the vtkCommand idiom, as vtkCallbackCommand::New).
  static FunctionCommand* New() {
    return new FunctionCommand;
  }  // NOLINT(cppcoreguidelines-owning-memory)
  void Execute(vtkObject* caller, unsigned long event, void* call_data) override {
    if (m_callback) m_callback(caller, event, call_data);
  }
  void setCallback(Callback callback) { m_callback = std::move(callback); }

 private:
  FunctionCommand() = default;
  Callback m_callback;
};

// Adds `callback` as an observer of `event`; returns the tag for RemoveObserver.
inline unsigned long observe(vtkObject* subject, unsigned long event,
                             FunctionCommand::Callback callback, float priority = 0.0f) {
  vtkNew<FunctionCommand> command;
  command->setCallback(std::move(callback));
  return subject->AddObserver(event, command, priority);
}

}  // namespace sw::ui
