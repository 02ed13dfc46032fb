#pragma once
// Records the ErrorEvent messages and ProgressEvent values of a VTK algorithm, for the
// filter tests (errors must name the problem; progress must rise to 1).
#include <string>
#include <vector>

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"

namespace shellmaps::test {

struct Recorder {
  std::vector<std::string> errors;
  std::vector<double> progress;
  vtkNew<vtkCallbackCommand> on_error, on_progress;

  explicit Recorder(vtkAlgorithm* alg) {
    on_error->SetClientData(this);
    on_error->SetCallback([](vtkObject*, unsigned long, void* self, void* data) {
      static_cast<Recorder*>(self)->errors.emplace_back(data ? static_cast<const char*>(data) : "");
    });
    on_progress->SetClientData(this);
    on_progress->SetCallback([](vtkObject*, unsigned long, void* self, void* data) {
      static_cast<Recorder*>(self)->progress.push_back(*static_cast<double*>(data));
    });
    alg->AddObserver(vtkCommand::ErrorEvent, on_error);
    alg->AddObserver(vtkCommand::ProgressEvent, on_progress);
  }
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  std::string all() const {  // every error, one per line
    std::string s;
    for (const auto& e : errors) s += e + "\n";
    return s;
  }
};

}  // namespace shellmaps::test
