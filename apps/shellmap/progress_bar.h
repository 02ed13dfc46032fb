#pragma once
// A progress bar on stderr driven by a VTK algorithm's ProgressEvent. Draws only when
// stderr is a terminal and --quiet was not given.
#include <string>

class vtkAlgorithm;

namespace shellmap {

class ProgressBar {
 public:
  // Observes `algorithm`'s progress under `label`; enabled = !quiet && isatty(stderr).
  ProgressBar(vtkAlgorithm* algorithm, std::string label, bool quiet);
  ~ProgressBar();  // finishes the line and removes the observer
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void draw(double fraction);

 private:
  vtkAlgorithm* algorithm_;
  std::string label_;
  bool enabled_;
  unsigned long tag_ = 0;
  int last_percent_ = -1;
};

}  // namespace shellmap
