#pragma once
// `shellmap check SHELL --json` for the CLI tests: exit code 0 and zero findings of every kind
// (inverted tets, offset self-intersections, offset-base intersections), recomputed by the CLI.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

#include "support/run_command.h"

namespace shellmaps::test {

inline void expect_check_finds_nothing(const std::string& exe, const std::string& shell,
                                       const std::filesystem::path& dir) {
  const CommandResult c = run_command(exe + " check " + quoted(shell) + " --json", dir);
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const auto k = nlohmann::json::parse(c.out);
  EXPECT_EQ(k["valid"], true);
  EXPECT_EQ(k["inverted_tets"], 0);
  EXPECT_EQ(k["offset_self_intersections"], 0);
  EXPECT_EQ(k["offset_base_intersections"], 0);
}

}  // namespace shellmaps::test
