#pragma once
// Runs the real `facedrive` binary for command-line tests.
#include <string>

namespace fd::test {

struct CliRun {
    int exitCode = -1;
    std::string output;  // stdout and stderr together
};

/// Runs `facedrive <args>` (args are passed to /bin/sh as written).
CliRun runFacedrive(const std::string& args);

/// Runs any command line through /bin/sh (another tool that checks our files).
CliRun runCommand(const std::string& commandLine);

/// A fresh empty directory under the system temp directory, unique to this process.
std::string makeTempDir(const std::string& name);

/// Writes `text` to `path`.
void writeText(const std::string& path, const std::string& text);

/// Reads the whole file (empty if missing).
std::string readText(const std::string& path);

}  // namespace fd::test
