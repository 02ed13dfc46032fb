#include "cli_options.h"

namespace shellmap {

ParsedOptions parse_options(const Args& args, const std::string& command, const std::string& synopsis,
                            po::options_description visible, const po::positional_options_description& positional,
                            const po::options_description& hidden) {
  visible.add_options()("help,h", "print this help");
  po::options_description all;
  all.add(visible).add(hidden);
  ParsedOptions out;
  try {
    po::store(po::command_line_parser(args).options(all).positional(positional).run(), out.vm);
    if (out.vm.count("help")) {
      std::cout << "usage: shellmap " << command << " " << synopsis << "\n\n" << visible << "\n";
      out.help = true;
      return out;
    }
    po::notify(out.vm);
  } catch (const po::error& e) {
    throw UsageError(e.what());
  }
  return out;
}

void print_json(const nlohmann::json& j) {
  std::cout << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
}

}  // namespace shellmap
