// libFuzzer target: check_ply_counts, the PLY check that stands before VTK's PLY reader,
// must never crash, hang or allocate from a count; a refusal must say why; and a file it
// accepts has exactly the body its header says, so one more token after it is refused.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "readers/parse/ply_counts.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const shellmaps::Status s = shellmaps::check_ply_counts(text);
  if (!s.ok()) {
    if (s.message.empty()) std::abort();
    return 0;
  }
  if (shellmaps::check_ply_counts(text + "\n7\n").ok()) std::abort();
  return 0;
}
