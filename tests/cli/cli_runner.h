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

/// The Khronos glTF Validator's report on `path` (gtest failures): installed, no errors,
/// no warnings.
void expectValidGltf(const std::string& path);

/// The names of poseBasis's shapes.
inline constexpr const char* kPoseShapes[] = {"frame_0008", "frame_0016", "frame_0024", "frame_0032"};

/// A blendshape basis for the demo face in `dir` (`demo --frames 40 --out dir` made it):
/// four poses of animate's output as an OBJ folder, dir/shapes. Returns animate's output
/// (empty when it succeeded).
std::string makePoseBasis(const std::string& dir);

}  // namespace fd::test
