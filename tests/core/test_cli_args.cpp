#include <gtest/gtest.h>

#include "core/cli/Args.h"
#include "core/cli/Cli.h"
#include "core/util/Error.h"
#include "support/TestSupport.h"

namespace sw::cli {
namespace {

bool wants(std::vector<std::string> argv) {
  argv.insert(argv.begin(), "shaftwatch");
  std::vector<char*> raw;
  for (auto& a : argv)
    raw.push_back(a.data());
  return wantsCommandLine(static_cast<int>(raw.size()), raw.data());
}

TEST(CliDispatch, SubcommandsAndFlagsRunHeadless) {
  EXPECT_TRUE(wants({"info", "x"}));
  EXPECT_TRUE(wants({"--help"}));
  EXPECT_TRUE(wants({"--version"}));
  EXPECT_TRUE(wants({"frobnicate"}));  // an unknown command is a usage error, not a window
}

TEST(CliDispatch, CampaignDirectoriesAndWindowOptionsOpenTheWindow) {
  test::TempDir tmp;
  EXPECT_FALSE(wants({}));
  EXPECT_FALSE(wants({tmp.path().string()}));
  EXPECT_FALSE(wants({"--screenshot", "a.png"}));
  EXPECT_FALSE(wants({"-platform", "offscreen"}));
}

TEST(Args, ParsesOptionsFlagsAndPositionals) {
  const Args a({"in.ply", "--out", "dir", "--slice-height=0.25", "--force"},
               {{"--out", "DIR", ""}, {"--slice-height", "M", ""}, {"--force", "", ""}}, 1, 1);
  EXPECT_EQ(a.positional(), std::vector<std::string>{"in.ply"});
  EXPECT_EQ(a.required("--out"), "dir");
  EXPECT_DOUBLE_EQ(a.number("--slice-height", 0.5, 0.01, 10), 0.25);
  EXPECT_TRUE(a.flag("--force"));
  EXPECT_EQ(a.integer("--missing", 7, 0, 10), 7);
}

TEST(Args, RejectsWhatItDoesNotUnderstand) {
  const std::vector<OptionSpec> specs = {{"--out", "DIR", ""}, {"--n", "N", ""}};
  auto message = [&](std::vector<std::string> argv) {
    try {
      const Args a(argv, specs, 0, 1);
      (void)a.integer("--n", 0, 0, 10);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message({"--bogus"}), "unknown option --bogus");
  EXPECT_EQ(message({"--out"}), "--out needs a value (DIR)");
  EXPECT_EQ(message({"a", "b"}), "unexpected argument 'b'");
  EXPECT_EQ(message({"--n", "x"}), "--n: 'x' is not an integer");
  EXPECT_EQ(message({"--n", "11"}), "--n: 11 is outside [0, 10]");
}

}  // namespace
}  // namespace sw::cli
