// `catlas generate` interrupted by a signal (Ctrl-C, or a kill from a batch system) cancels the run as
// the time limit does: it still writes the consistent partial graph, which verify accepts and which
// --resume can go on from. Before, a signal ended the process and hours of a long run were lost.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "test_helpers.h"

namespace catlas {
namespace {

int runShell(const std::string& script) {
  const int status = std::system(("/bin/sh -c '" + script + "'").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(GenerateCli, ASignalCancelsTheRunAndTheGraphIsStillWritten) {
  const std::string dir = ::testing::TempDir() + "catlas_signal_test";
  std::filesystem::create_directories(dir);
  const std::string out = dir + "/ex3.json", log = dir + "/log.txt";
  std::filesystem::remove(out);
  const std::string scene = test::samplePath("example3/scene.yaml");
  for (const char* sig : {"INT", "TERM"}) {
    // Example 3 takes hours; two seconds in, it is well inside the expansion.
    const int rc = runShell(std::string("\"") + CATLAS_CLI + "\" generate \"" + scene + "\" --out \"" + out +
                            "\" > \"" + log + "\" 2>&1 & pid=$!; sleep 2; kill -" + sig +
                            " $pid; wait $pid; exit $?");
    EXPECT_EQ(rc, 0) << "SIG" << sig;
    std::ifstream in(out);
    ASSERT_TRUE(in.good()) << "SIG" << sig << ": no graph written";
    const nlohmann::json g = nlohmann::json::parse(in);
    EXPECT_TRUE(g.value("partial", false)) << "SIG" << sig;
    ASSERT_GE(g["states"].size(), 1u);
    EXPECT_TRUE(g["states"][0].value("seed", false));
    EXPECT_EQ(runShell(std::string("\"") + CATLAS_CLI + "\" verify \"" + scene + "\" \"" + out + "\" > /dev/null"), 0)
        << "SIG" << sig;
    std::filesystem::remove(out);
  }
}

}  // namespace
}  // namespace catlas
