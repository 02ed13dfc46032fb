#pragma once
// A mesh file's name in what the readers and writers return: its lower-case extension
// (which picks the format) and a Status whose message starts with the file's name.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

#include "core/base/status.h"

namespace shellmaps {

// ".obj" for "a/Mesh.OBJ"; "" without an extension.
inline std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// `s` with its message prefixed by "'<path>': ".
inline Status file_error(const std::string& path, const Status& s) {
  Status out = s;
  out.message = "'" + path + "': " + s.message;
  return out;
}

inline Status file_error(const std::string& path, StatusCode code, const std::string& what) {
  return Status::Error(code, "'" + path + "': " + what);
}

}  // namespace shellmaps
