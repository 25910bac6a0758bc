// SPDX-License-Identifier: BSD-3-Clause
#include "digMessages.h"

#include <vtkLogger.h>
#include <vtkObjectFactory.h>

namespace dig
{

std::string CleanVTKMessage(const std::string& text)
{
  std::string message = text;
  // "ERROR: In /path/file.cxx, line 12\n" (and "Warning: In ...") comes first.
  if (message.rfind("ERROR: In ", 0) == 0 || message.rfind("Warning: In ", 0) == 0 ||
    message.rfind("Generic Warning: In ", 0) == 0)
  {
    const std::size_t newline = message.find('\n');
    message = newline == std::string::npos ? std::string() : message.substr(newline + 1);
  }
  // Then "vtkClassName (0x55d0c0ffee00): ".
  if (message.rfind("vtk", 0) == 0)
  {
    const std::size_t open = message.find(" (0x");
    const std::size_t close = message.find("): ");
    const std::size_t space = message.find(' ');
    if (open != std::string::npos && close != std::string::npos && open == space && open < close)
    {
      message = message.substr(close + 3);
    }
  }
  // One line: runs of white space (VTK's messages break lines) become one space.
  std::string line;
  for (char c : message)
  {
    const bool space = c == ' ' || c == '\t' || c == '\r' || c == '\n';
    if (!space)
    {
      line += c;
    }
    else if (!line.empty() && line.back() != ' ')
    {
      line += ' ';
    }
  }
  if (!line.empty() && line.back() == ' ')
  {
    line.pop_back();
  }
  return line;
}

vtkStandardNewMacro(MessageCollector);

void MessageCollector::DisplayErrorText(const char* text)
{
  this->Errors.push_back(CleanVTKMessage(text ? text : ""));
  if (this->OnMessage)
  {
    this->OnMessage(true, this->Errors.back());
  }
}

void MessageCollector::DisplayWarningText(const char* text)
{
  this->Warnings.push_back(CleanVTKMessage(text ? text : ""));
  if (this->OnMessage)
  {
    this->OnMessage(false, this->Warnings.back());
  }
}

void MessageCollector::DisplayGenericWarningText(const char* text)
{
  this->DisplayWarningText(text);
}

ScopedMessageCapture::ScopedMessageCapture()
  : Previous(vtkOutputWindow::GetInstance())
  , Current(vtkSmartPointer<MessageCollector>::New())
{
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  vtkOutputWindow::SetInstance(this->Current);
}

ScopedMessageCapture::~ScopedMessageCapture()
{
  vtkOutputWindow::SetInstance(this->Previous);
}

} // namespace dig
