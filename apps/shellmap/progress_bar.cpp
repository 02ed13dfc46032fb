#include "progress_bar.h"

#include <unistd.h>

#include <cstdio>

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"

namespace shellmap {

namespace {
void on_progress(vtkObject*, unsigned long, void* client, void* call) {
  static_cast<ProgressBar*>(client)->draw(*static_cast<double*>(call));
}
}  // namespace

ProgressBar::ProgressBar(vtkAlgorithm* algorithm, std::string label, bool quiet)
    : algorithm_(algorithm), label_(std::move(label)), enabled_(!quiet && isatty(STDERR_FILENO)) {
  if (!enabled_ || !algorithm_) return;
  vtkNew<vtkCallbackCommand> cb;
  cb->SetCallback(on_progress);
  cb->SetClientData(this);
  tag_ = algorithm_->AddObserver(vtkCommand::ProgressEvent, cb);
}

ProgressBar::~ProgressBar() {
  if (!enabled_ || !algorithm_) return;
  algorithm_->RemoveObserver(tag_);
  if (last_percent_ >= 0) std::fputs("\n", stderr);
}

void ProgressBar::draw(double fraction) {
  const int percent = static_cast<int>(fraction * 100.0 + 0.5);
  if (percent == last_percent_) return;
  last_percent_ = percent;
  const int width = 30, filled = percent * width / 100;
  std::fprintf(stderr, "\r%-16s [%.*s%*s] %3d%%", label_.c_str(), filled, "##############################",
               width - filled, "", percent);
  std::fflush(stderr);
}

}  // namespace shellmap
