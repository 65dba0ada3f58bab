// `facedrive convert`: any supported capture to CSV or TRC.
#include <iostream>
#include <memory>

#include <facedrive/capture/capture_plan.h>
#include <facedrive/capture/mocap_reader.h>
#include <facedrive/core/units.h>
#include "cleaning_options.h"
#include "commands.h"

namespace fd::cli {
namespace {

struct ConvertArgs {
    std::string in, out, mocapUnits;
    CleaningArgs clean{"none"};
};

int runConvert(const ConvertArgs& args) {
    const std::string &in = args.in, &out = args.out;
    auto markers = readMocap(in);
    if (!markers) return reportError(markers.error());
    for (const auto& w : markers->warnings) reportWarning(in + ": " + w);
    const CleaningOptions clean = cleaningOptions(args.clean);
    if (clean.mode != CleaningMode::None) {
        const CaptureUnits units = decideCaptureUnits(args.mocapUnits, *markers, 0, "");
        if (units.units.empty())
            return reportError(makeOptionError(ErrorCode::InvalidInput, "captureUnits", in + ": cleaning needs the capture's units, and the file gives none"));
        const CleaningReport report = cleanMarkers(*markers, clean, *metresPerUnit(units.units) * 1000.0);
        if (auto notice = report.notice(in); !notice.empty()) reportWarning(notice, "clean");
    }
    if (auto written = writeMocap(*markers, out); !written) return reportError(written.error());
    return 0;
}

}  // namespace

Command addConvertCommand(CLI::App& parent) {
    auto a = std::make_shared<ConvertArgs>();
    CLI::App* app =
        parent.add_subcommand("convert", "Convert a capture (.c3d, .trc, .csv) to .csv or .trc (missing samples as empty fields), cleaned if asked");
    app->add_option("in", a->in, "Input capture")->required();
    app->add_option("out", a->out, "Output .csv or .trc")->required();
    app->add_option("--mocap-units", a->mocapUnits, "Units of the capture, for --clean (default: the file's, else what its markers' spread says)")
        ->check(CLI::IsMember({"mm", "cm", "m"}));
    addCleaningOptions(app, a->clean);
    return {app, [a] { return runConvert(*a); }};
}

}  // namespace fd::cli
