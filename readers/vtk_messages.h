#pragma once
// Keeping VTK's own messages off stderr so that callers can report one line: a scope
// that captures what VTK would print (its output window and vtkLogger), an observer of
// one algorithm's errors, and the readable part of a VTK message.
#include <string>

#include "shellmapsReadersModule.h"
#include "vtkCallbackCommand.h"
#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkOutputWindow.h"
#include "vtkSmartPointer.h"

class vtkAlgorithm;
class vtkObject;

namespace shellmaps {

// The readable part of a VTK message: its last non-empty line, without the
// "vtkClass (0x...): " prefix.
SHELLMAPSREADERS_EXPORT std::string clean_vtk_message(const std::string& msg);

// Collects every message VTK would print (the pipeline's own errors included).
class SHELLMAPSREADERS_EXPORT CaptureOutputWindow : public vtkOutputWindow {
 public:
  static CaptureOutputWindow* New();
  vtkTypeMacro(CaptureOutputWindow, vtkOutputWindow);
  void DisplayText(const char*) override {}
  void DisplayErrorText(const char* text) override;
  void DisplayWarningText(const char*) override {}
  void DisplayGenericWarningText(const char*) override {}
  void DisplayDebugText(const char*) override {}
  std::string first_error;  // as VTK printed it; clean_vtk_message() for one line
};

// Installs a CaptureOutputWindow for its lifetime (and silences vtkLogger's stderr),
// then puts the previous ones back.
struct SHELLMAPSREADERS_EXPORT CaptureScope {
  vtkSmartPointer<vtkOutputWindow> previous = vtkOutputWindow::GetInstance();
  vtkNew<CaptureOutputWindow> window;
  vtkLogger::Verbosity previous_verbosity = vtkLogger::GetCurrentVerbosityCutoff();
  CaptureScope();
  ~CaptureScope();
  CaptureScope(const CaptureScope&) = delete;
  CaptureScope& operator=(const CaptureScope&) = delete;
};

// The first ErrorEvent of one algorithm (cleaned), its warnings swallowed.
struct SHELLMAPSREADERS_EXPORT VTKMessages {
  std::string error;
  vtkNew<vtkCallbackCommand> callback;
  explicit VTKMessages(vtkAlgorithm* algo);
};

}  // namespace shellmaps
