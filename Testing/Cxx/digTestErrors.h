// SPDX-License-Identifier: BSD-3-Clause
/// @file digTestErrors.h
/// @brief Captures the errors and warnings an algorithm reports, so tests can assert on them.
#ifndef digTestErrors_h
#define digTestErrors_h

#include <vtkCommand.h>
#include <vtkObject.h>
#include <vtkSmartPointer.h>

#include <string>

namespace digtest
{

class MessageCapture : public vtkCommand
{
public:
  static MessageCapture* New() { return new MessageCapture; }
  void Execute(vtkObject*, unsigned long event, void* callData) override
  {
    const std::string text = callData ? static_cast<const char*>(callData) : "";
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
  }
  std::string Errors;
  std::string Warnings;
};

} // namespace digtest

#endif
