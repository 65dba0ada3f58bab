// `facedrive convert`: any supported capture to CSV or TRC.
#include <iostream>
#include <memory>

#include <facedrive/capture/mocap_reader.h>
#include "commands.h"

namespace fd::cli {
namespace {

int runConvert(const std::string& in, const std::string& out) {
    auto markers = readMocap(in);
    if (!markers) return reportError(markers.error());
    for (const auto& w : markers->warnings) reportWarning(in + ": " + w);
    if (auto written = writeMocap(*markers, out); !written) return reportError(written.error());
    return 0;
}

}  // namespace

Command addConvertCommand(CLI::App& parent) {
    auto in = std::make_shared<std::string>(), out = std::make_shared<std::string>();
    CLI::App* app = parent.add_subcommand("convert", "Convert a capture (.c3d, .trc, .csv) to .csv or .trc (missing samples as empty fields)");
    app->add_option("in", *in, "Input capture")->required();
    app->add_option("out", *out, "Output .csv or .trc")->required();
    return {app, [in, out] { return runConvert(*in, *out); }};
}

}  // namespace fd::cli
