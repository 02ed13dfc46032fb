#pragma once
// Runs a shell command for the CLI tests, capturing its exit code, stdout and stderr
// (through files in a scratch folder, so nothing depends on pipes or a terminal).
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace shellmaps::test {

struct CommandResult {
  int exit_code = -1;  // -1 when the command was killed by a signal (a crash)
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs `command` (a shell command line) with stdout and stderr captured in `dir`.
inline CommandResult run_command(const std::string& command, const std::filesystem::path& dir) {
  const auto out = dir / "cmd.stdout", err = dir / "cmd.stderr";
  const int status = std::system((command + " >'" + out.string() + "' 2>'" + err.string() + "'").c_str());
  CommandResult r;
  if (status != -1 && WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

inline std::string quoted(const std::string& s) { return "'" + s + "'"; }

}  // namespace shellmaps::test
