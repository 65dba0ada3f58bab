#include "cleaning_options.h"

#include <cstdio>

#include "json_text.h"

namespace fd::cli {

void addCleaningOptions(CLI::App* app, CleaningArgs& a, bool withMode) {
    if (withMode)
        app->add_option("--clean", a.mode,
                        "Spikes, swapped labels, frozen markers and jitter in the capture: repair (found, reported, repaired), report (found and "
                        "reported only) or none")
            ->check(CLI::IsMember({"none", "report", "repair"}))
            ->capture_default_str();
    app->add_option("--clean-spike", a.spikeMm, "A sample this many mm from where the frames around it put it (relative to its neighbours) is a spike")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app->add_option("--clean-jump", a.jumpMm, "A step of this many mm between frames (relative to its neighbours) starts or ends a fault")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
}

CleaningOptions cleaningOptions(const CleaningArgs& a) {
    CleaningOptions o;
    o.mode = *parseCleaningMode(a.mode);  // the option's check allows no other
    o.spikeMm = a.spikeMm;
    o.jumpMm = a.jumpMm;
    return o;
}

namespace {

std::string spansJson(const std::vector<FrameSpan>& spans) {
    std::string out = "[";
    for (size_t i = 0; i < spans.size(); ++i) out += (i ? ",[" : "[") + std::to_string(spans[i].first) + "," + std::to_string(spans[i].last) + "]";
    return out + "]";
}

}  // namespace

std::string cleaningJson(const CleaningReport& r) {
    char number[64];
    std::snprintf(number, sizeof number, "%.4g", r.maxJitterMm());
    std::string out = "\"cleaning\":{\"mode\":\"" + std::string(cleaningModeName(r.mode)) + "\",\"rejected_samples\":" + std::to_string(r.rejectedSamples()) +
                      ",\"frozen_samples\":" + std::to_string(r.frozenSamples()) + ",\"swaps\":" + std::to_string(r.swaps.size()) +
                      ",\"unresolved_jumps\":" + std::to_string(r.jumps.size()) + ",\"max_jitter_mm\":" + number + ",\"markers\":[";
    for (size_t i = 0; i < r.markers.size(); ++i) {
        const MarkerCleaning& m = r.markers[i];
        std::snprintf(number, sizeof number, "%.4g", m.jitterMm);
        out += std::string(i ? "," : "") + "{\"label\":" + jsonString(m.label) + ",\"rejected\":" + spansJson(m.rejected) +
               ",\"frozen\":" + spansJson(m.frozen) + ",\"swaps\":" + std::to_string(m.swaps) + ",\"jitter_mm\":" + number +
               ",\"smoothing\":" + std::to_string(m.smoothing) + "}";
    }
    out += "],\"swap_spans\":[";
    for (size_t i = 0; i < r.swaps.size(); ++i) {
        const MarkerSwap& s = r.swaps[i];
        out += std::string(i ? "," : "") + "{\"a\":" + jsonString(r.markers[s.a].label) + ",\"b\":" + jsonString(r.markers[s.b].label) +
               ",\"frames\":" + spansJson({s.frames}) + "}";
    }
    out += "],\"jumps\":[";
    for (size_t i = 0; i < r.jumps.size(); ++i) {
        std::snprintf(number, sizeof number, "%.4g", r.jumps[i].mm);
        out += std::string(i ? "," : "") + "{\"marker\":" + jsonString(r.markers[r.jumps[i].marker].label) + ",\"frame\":" + std::to_string(r.jumps[i].frame) +
               ",\"mm\":" + number + "}";
    }
    return out + "]}";
}

}  // namespace fd::cli
