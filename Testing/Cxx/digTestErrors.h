// SPDX-License-Identifier: BSD-3-Clause
/// @file digTestErrors.h
/// @brief Captures the errors and warnings an algorithm reports, and its progress, so tests can
/// assert on them.
#ifndef digTestErrors_h
#define digTestErrors_h

#include <vtkAlgorithm.h>
#include <vtkCommand.h>
#include <vtkObject.h>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

namespace digtest
{

class MessageCapture : public vtkCommand
{
public:
  static MessageCapture* New() { return new MessageCapture; }
  void Execute(vtkObject*, unsigned long event, void* callData) override
  {
    const std::string text = callData ? static_cast<const char*>(callData) : "";
    this->Messages.push_back({ event == vtkCommand::ErrorEvent, text });
    if (event == vtkCommand::ErrorEvent)
    {
      this->Errors += text + "\n";
    }
    else
    {
      this->Warnings += text + "\n";
    }
  }
  /// Observes errors and warnings of `object` (which then no longer prints them).
  void Watch(vtkObject* object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this);
    object->AddObserver(vtkCommand::WarningEvent, this);
  }
  void Clear()
  {
    this->Errors.clear();
    this->Warnings.clear();
    this->Messages.clear();
  }
  std::string Errors;
  std::string Warnings;
  /// Both kinds in the order they came (VTK's text: "ERROR: In file, line N\nvtkClass (0x...):
  /// message").
  struct Message
  {
    bool IsError;
    std::string Text;
  };
  std::vector<Message> Messages;
};

/// Records progress and aborts the filter once progress passes `AbortAt` (> 1: never); observe
/// with a vtkCallbackCommand whose callback is Callback and client data the watch.
struct ProgressWatch
{
  std::vector<double> Values;
  double AbortAt = 2.0;
  static void Callback(vtkObject* caller, unsigned long, void* clientData, void* callData)
  {
    auto* self = static_cast<ProgressWatch*>(clientData);
    const double progress = *static_cast<double*>(callData);
    self->Values.push_back(progress);
    if (progress >= self->AbortAt)
    {
      static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
    }
  }
};

} // namespace digtest

#endif
