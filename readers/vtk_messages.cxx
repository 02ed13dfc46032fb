#include "readers/vtk_messages.h"

#include <sstream>

#include "vtkAlgorithm.h"
#include "vtkCommand.h"
#include "vtkObjectFactory.h"

namespace shellmaps {

std::string clean_vtk_message(const std::string& msg) {
  std::istringstream lines(msg);
  std::string line, last;
  while (std::getline(lines, line))
    if (!line.empty()) last = line;
  const size_t p = last.find("): ");
  if (p != std::string::npos && last.find("(0x") != std::string::npos) last = last.substr(p + 3);
  while (!last.empty() && (last.back() == ' ' || last.back() == '\r')) last.pop_back();
  return last;
}

vtkStandardNewMacro(CaptureOutputWindow);

void CaptureOutputWindow::DisplayErrorText(const char* text) {
  if (first_error.empty() && text) first_error = text;
}

CaptureScope::CaptureScope() {
  vtkOutputWindow::SetInstance(window);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
}

CaptureScope::~CaptureScope() {
  vtkOutputWindow::SetInstance(previous);
  vtkLogger::SetStderrVerbosity(previous_verbosity);
}

VTKMessages::VTKMessages(vtkAlgorithm* algo) {
  callback->SetClientData(this);
  callback->SetCallback([](vtkObject*, unsigned long event, void* client, void* data) {
    auto* self = static_cast<VTKMessages*>(client);
    if (event == vtkCommand::ErrorEvent && self->error.empty() && data) {
      const std::string msg = clean_vtk_message(static_cast<const char*>(data));
      self->error = msg.empty() ? "the reader failed" : msg;
    }
  });
  algo->AddObserver(vtkCommand::ErrorEvent, callback);
  algo->AddObserver(vtkCommand::WarningEvent, callback);
}

}  // namespace shellmaps
