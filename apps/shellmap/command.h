#pragma once
// Subcommands of `shellmap`: each cmd_<name>.cpp defines a run function and registers
// it with SHELLMAP_COMMAND, so main.cpp never lists them.
#include <stdexcept>
#include <string>
#include <vector>

namespace shellmap {

using Args = std::vector<std::string>;  // the subcommand's arguments (argv after its name)
using RunFn = int (*)(const Args&);

struct Command {
  std::string name;
  std::string summary;
  RunFn run;
};

std::vector<Command>& commands();

struct CommandRegistrar {
  CommandRegistrar(const char* name, const char* summary, RunFn run) {
    commands().push_back({name, summary, run});
  }
};

// Bad usage or bad input: main prints "shellmap <cmd>: <what>" and exits with 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace shellmap

#define SHELLMAP_COMMAND(name, summary, fn) \
  static const ::shellmap::CommandRegistrar shellmap_registrar_##fn(name, summary, fn)
