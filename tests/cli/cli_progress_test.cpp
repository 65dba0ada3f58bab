// Progress of a long precompute: a bar on a terminal (a real pseudo-terminal, script(1)),
// nothing when the output is piped.
#include <gtest/gtest.h>

#include "cli/cli_runner.h"

namespace fd::test {
namespace {

TEST(CliProgress, ALongPrecomputeShowsItsBarOnATerminalAndNothingWhenPiped) {
    const std::string bench = "bench --backend cpu --vertices 60000 --coarse-vertices 30000 --frames 1 --json";
    const CliRun terminal = runCommand("script -qec '" + std::string(FACEDRIVE_CLI_PATH) + " " + bench + "' /dev/null");
    ASSERT_EQ(terminal.exitCode, 0) << terminal.output;
    EXPECT_NE(terminal.output.find("points, solved on a simplified copy of 30000; about "), std::string::npos) << terminal.output;
    EXPECT_NE(terminal.output.find("GB of memory at peak"), std::string::npos) << terminal.output;
    for (const char* stage : {"simplifying", "geodesics", "biharmonic weights", "tables"})
        EXPECT_NE(terminal.output.find(stage), std::string::npos) << stage << " missing from " << terminal.output;
    EXPECT_NE(terminal.output.find("[##############################] 100%  done"), std::string::npos) << terminal.output;

    const CliRun piped = runFacedrive(bench);
    ASSERT_EQ(piped.exitCode, 0) << piped.output;
    EXPECT_EQ(piped.output.find("memory at peak"), std::string::npos) << piped.output;
    EXPECT_EQ(piped.output.find('\r'), std::string::npos) << piped.output;
    EXPECT_NE(piped.output.find("\"solved_points\":30000"), std::string::npos) << piped.output;
}

}  // namespace
}  // namespace fd::test
