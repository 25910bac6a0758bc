// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digMessages.h
 * @brief VTK's error and warning messages, collected instead of printed, so that a program can
 * say each one once, in its own words and at the right moment.
 */
#ifndef digMessages_h
#define digMessages_h

#include <vtkOutputWindow.h>
#include <vtkSmartPointer.h>

#include <functional>
#include <string>
#include <vector>

namespace dig
{

/// A VTK message without what VTK adds around it ("ERROR: In <file>, line <n>", the object's
/// class and address), on one line.
std::string CleanVTKMessage(const std::string& text);

/// A vtkOutputWindow that keeps errors and warnings (cleaned) and prints nothing itself.
class MessageCollector : public vtkOutputWindow
{
public:
  static MessageCollector* New();
  vtkTypeMacro(MessageCollector, vtkOutputWindow);

  void DisplayText(const char*) override {}
  void DisplayErrorText(const char* text) override;
  void DisplayWarningText(const char* text) override;
  void DisplayGenericWarningText(const char* text) override;
  void DisplayDebugText(const char*) override {}

  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
  /// Called for every message as it arrives (error = true for errors), when set.
  std::function<void(bool error, const std::string& message)> OnMessage;

protected:
  MessageCollector() = default;
  ~MessageCollector() override = default;

private:
  MessageCollector(const MessageCollector&) = delete;
  void operator=(const MessageCollector&) = delete;
};

/// Makes a new MessageCollector VTK's output window for its own lifetime; the previous window
/// comes back after. VTK's logger, which writes errors to stderr on its own, is turned off
/// stderr for good (vtkLogger cannot say what it was).
class ScopedMessageCapture
{
public:
  ScopedMessageCapture();
  ~ScopedMessageCapture();
  ScopedMessageCapture(const ScopedMessageCapture&) = delete;
  ScopedMessageCapture& operator=(const ScopedMessageCapture&) = delete;

  MessageCollector* Collector() const { return this->Current; }

private:
  vtkSmartPointer<vtkOutputWindow> Previous;
  vtkSmartPointer<MessageCollector> Current;
};

} // namespace dig

#endif
