#include "cli/cli_runner.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fd::test {

CliRun runFacedrive(const std::string& args) { return runCommand(std::string(FACEDRIVE_CLI_PATH) + " " + args); }

CliRun runCommand(const std::string& commandLine) {
    const std::string command = commandLine + " 2>&1";
    CliRun run;
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return run;
    std::array<char, 4096> buffer;
    size_t n;
    while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.output.append(buffer.data(), n);
    const int status = pclose(pipe);
    run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return run;
}

std::string makeTempDir(const std::string& name) {
    // The pid keeps concurrent runs of the suite (and parallel ctest) apart.
    std::string safe = name;
    for (char& c : safe)
        if (c == '/') c = '_';
    const auto dir = std::filesystem::temp_directory_path() / ("facedrive_test_" + std::to_string(::getpid()) + "_" + safe);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir.string();
}

void writeText(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string makePoseBasis(const std::string& dir) {
    namespace fs = std::filesystem;
    const CliRun poses = runFacedrive("animate --rig " + dir + "/rig.json --mocap " + dir + "/capture.csv --method biharmonic --out " + dir + "/poses --quiet");
    if (poses.exitCode != 0) return poses.output.empty() ? "animate failed" : poses.output;
    fs::create_directory(dir + "/shapes");
    for (const char* pose : kPoseShapes) fs::copy_file(dir + "/poses/" + pose + ".obj", dir + "/shapes/" + pose + ".obj");
    fs::remove_all(dir + "/poses");
    return "";
}

void expectValidGltf(const std::string& path) {
    namespace fs = std::filesystem;
    const std::string validator = FACEDRIVE_GLTF_VALIDATOR;
    ASSERT_TRUE(fs::exists(fs::path(validator).parent_path() / "node_modules" / "gltf-validator"))
        << "the glTF validator is not installed: npm ci --prefix " << fs::path(validator).parent_path() << " (scripts/install_deps.sh tests does it)";
    const CliRun run = runCommand("node " + validator + " " + path);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const auto report = nlohmann::json::parse(run.output);
    EXPECT_EQ(report["numErrors"], 0) << run.output;
    EXPECT_EQ(report["numWarnings"], 0) << run.output;
}

}  // namespace fd::test
