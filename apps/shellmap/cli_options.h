#pragma once
// Option parsing shared by the subcommands: Boost.Program_options with --help, and
// every parse error turned into a UsageError (exit 2).
#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>
#include <iostream>
#include <string>

#include "command.h"

namespace shellmap {

namespace po = boost::program_options;

struct ParsedOptions {
  po::variables_map vm;
  bool help = false;  // --help was given and printed; the command should return 0
};

// Parses `args` against `visible` (named options) and `positional`; prints
// "usage: shellmap <cmd> <synopsis>" and the options on --help.
ParsedOptions parse_options(const Args& args, const std::string& command, const std::string& synopsis,
                            po::options_description visible,
                            const po::positional_options_description& positional = {},
                            const po::options_description& hidden = po::options_description());

// Prints `j` on stdout, indented; bytes that are not UTF-8 (a file name) are replaced
// rather than failing the command.
void print_json(const nlohmann::json& j);

}  // namespace shellmap
