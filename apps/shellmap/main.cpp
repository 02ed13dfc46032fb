// shellmap: command-line front end of the shellmaps toolkit. Exit codes: 0 success,
// 2 bad usage or bad input (one line on stderr naming the file and the problem),
// 1 an internal failure.
#include <algorithm>
#include <exception>
#include <new>
#include <iostream>

#include "command.h"
#include "core/base/version.h"

namespace shellmap {
std::vector<Command>& commands() {
  static std::vector<Command> all;
  return all;
}
}  // namespace shellmap

namespace {
void print_usage(std::ostream& os) {
  auto cmds = shellmap::commands();
  std::sort(cmds.begin(), cmds.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  os << "usage: shellmap <command> [options]   (shellmap <command> --help for its options)\n\ncommands:\n";
  for (const auto& c : cmds) os << "  " << c.name << std::string(c.name.size() < 12 ? 12 - c.name.size() : 1, ' ') << c.summary << "\n";
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    print_usage(std::cerr);
    return 2;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    print_usage(std::cout);
    return 0;
  }
  if (name == "--version") {
    std::cout << "shellmap " << shellmaps::version() << "\n";
    return 0;
  }
  const auto& cmds = shellmap::commands();
  auto it = std::find_if(cmds.begin(), cmds.end(), [&](const auto& c) { return c.name == name; });
  if (it == cmds.end()) {
    std::cerr << "shellmap: unknown command '" << name << "'\n";
    print_usage(std::cerr);
    return 2;
  }
  try {
    return it->run(shellmap::Args(argv + 2, argv + argc));
  } catch (const shellmap::UsageError& e) {
    std::cerr << "shellmap " << name << ": " << e.what() << " (see shellmap " << name << " --help)\n";
    return 2;
  } catch (const shellmap::InputError& e) {
    std::cerr << "shellmap " << name << ": " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "shellmap " << name << ": out of memory (the input or the options need more memory than this "
              << "machine has; try fewer layers or a smaller mesh)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "shellmap " << name << ": internal error: " << e.what() << "\n";
    return 1;
  }
}
