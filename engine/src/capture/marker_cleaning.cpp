#include <facedrive/capture/marker_cleaning.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <facedrive/core/missing_samples.h>
#include <facedrive/core/quoted_text.h>
#include "marker_neighbours.h"
#include "neighbour_motion.h"

namespace fd {

std::optional<CleaningMode> parseCleaningMode(const std::string& name) {
    if (name == "none") return CleaningMode::None;
    if (name == "report") return CleaningMode::Report;
    if (name == "repair") return CleaningMode::Repair;
    return std::nullopt;
}

const char* cleaningModeName(CleaningMode mode) {
    switch (mode) {
        case CleaningMode::None: return "none";
        case CleaningMode::Report: return "report";
        case CleaningMode::Repair: return "repair";
    }
    return "?";
}

namespace {

long samplesIn(const std::vector<FrameSpan>& spans) {
    long n = 0;
    for (const FrameSpan& s : spans) n += s.frames();
    return n;
}

}  // namespace

long MarkerCleaning::rejectedSamples() const { return samplesIn(rejected); }
long MarkerCleaning::frozenSamples() const { return samplesIn(frozen); }

long CleaningReport::rejectedSamples() const {
    long n = 0;
    for (const auto& m : markers) n += m.rejectedSamples();
    return n;
}

long CleaningReport::frozenSamples() const {
    long n = 0;
    for (const auto& m : markers) n += m.frozenSamples();
    return n;
}

double CleaningReport::maxJitterMm() const {
    double j = 0.0;
    for (const auto& m : markers) j = std::max(j, m.jitterMm);
    return j;
}

std::string CleaningReport::summary() const {
    size_t faults = 0, frozenSpans = 0, smoothed = 0;
    for (const auto& m : markers) faults += m.rejected.size(), frozenSpans += m.frozen.size(), smoothed += m.smoothing > 0;
    char text[256];
    std::snprintf(text, sizeof text,
                  "%zu spike(s) or fault(s) (%ld samples), %zu swap(s), %zu frozen span(s) (%ld samples), %zu unresolved jump(s), "
                  "jitter up to %.2g mm%s",
                  faults, rejectedSamples(), swaps.size(), frozenSpans, frozenSamples(), jumps.size(), maxJitterMm(),
                  smoothed ? (", " + std::to_string(smoothed) + " marker(s) smoothed").c_str() : "");
    return text;
}

std::string CleaningReport::notice(const std::string& captureName) const {
    std::vector<std::string> items;
    const auto frames = [](const FrameSpan& s) {
        return s.first == s.last ? "frame " + std::to_string(s.first) : "frames " + std::to_string(s.first) + "-" + std::to_string(s.last);
    };
    for (const MarkerSwap& s : swaps) items.push_back(quote(markers[s.a].label) + " and " + quote(markers[s.b].label) + " swapped in " + frames(s.frames));
    for (const auto& m : markers) {
        for (const FrameSpan& s : m.rejected) items.push_back(quote(m.label) + " " + frames(s));
        for (const FrameSpan& s : m.frozen) items.push_back(quote(m.label) + " frozen in " + frames(s));
    }
    for (const UnresolvedJump& j : jumps) {
        char mm[32];
        std::snprintf(mm, sizeof mm, "%.3g mm", j.mm);
        items.push_back(quote(markers[j.marker].label) + " jumps " + mm + " at frame " + std::to_string(j.frame) + " and does not return");
    }
    for (const auto& m : markers)
        if (m.smoothing > 0) items.push_back(quote(m.label) + " smoothed over " + std::to_string(2 * m.smoothing + 1) + " frames");
    if (items.empty()) return "";
    std::string text = captureName + ": " + (mode == CleaningMode::Repair ? "cleaned: " : "found (not repaired): ") + summary() + ":";
    for (size_t i = 0; i < std::min<size_t>(items.size(), 8); ++i) text += (i ? "; " : " ") + items[i];
    if (items.size() > 8) text += "; ...";
    return text;
}

Result<void> checkCleaningOptions(const CleaningOptions& o) {
    const auto positive = [](double v) { return v > 0 && std::isfinite(v); };
    if (!positive(o.spikeMm)) return makeOptionError(ErrorCode::InvalidInput, "spikeMm", "the spike threshold is a positive length in mm");
    if (!positive(o.jumpMm)) return makeOptionError(ErrorCode::InvalidInput, "jumpMm", "the jump threshold is a positive length in mm");
    if (!positive(o.frozenMm) || !positive(o.frozenMoveMm) || !positive(o.liveFrozenMoveMm) || !positive(o.jitterMm) || o.frozenFrames < 2 ||
        o.maxFaultFrames < 1 || o.neighbours < 1)
        return makeOptionError(ErrorCode::InvalidInput, "clean", "the cleaning's thresholds are positive (frozen spans 2 frames or more)");
    return {};
}

Eigen::MatrixXd skinDistances(const RigRuntime& rig, const std::vector<std::string>& labels) {
    const int n = static_cast<int>(labels.size());
    std::vector<int> feature(n);
    for (int a = 0; a < n; ++a) feature[a] = rig.featureIndex(labels[a]);
    const auto& g = rig.featureGeodesics;
    Eigen::MatrixXd d = Eigen::MatrixXd::Constant(n, n, kMissing);
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b)
            if (feature[a] >= 0 && feature[b] >= 0 && feature[a] < g.rows() && feature[b] < g.cols()) d(a, b) = g(feature[a], feature[b]);
    return d;
}

namespace {

/// One pass over a whole take; thresholds in capture units.
class TakeCleaner {
public:
    TakeCleaner(const MarkerSet& markers, const CleaningOptions& options, double mmPerUnit, const Eigen::MatrixXd* skin)
        : m_options(options), m_mm(mmPerUnit), m_w(markers.positions), m_frames(markers.frameCount()), m_markers(markers.markerCount()),
          m_state(static_cast<size_t>(m_frames) * m_markers, Sample::Kept) {
        const int count = std::clamp(options.neighbours, 1, cleaning::kMaxNeighbours);
        const bool onSkin = skin && skin->rows() == m_markers && skin->cols() == m_markers;
        m_nearest =
            cleaning::chooseNeighbours(cleaning::stayingNearDistances(markers, cleaning::restDistances(markers), 3 * count), onSkin ? skin : nullptr, count);
        m_spike = options.spikeMm / mmPerUnit;
        m_jump = options.jumpMm / mmPerUnit;
    }

    CleaningReport run(const std::vector<std::string>& labels) {
        findSwaps();
        findFrozen();
        m_jitter.resize(m_markers);
        for (int m = 0; m < m_markers; ++m) m_jitter[m] = jitter(m);
        findFaults();
        findSpikes();
        CleaningReport report;
        report.mode = m_options.mode;
        report.swaps = m_swaps;
        report.jumps = m_jumps;
        for (int m = 0; m < m_markers; ++m) {
            MarkerCleaning c;
            c.label = labels[m];
            c.rejected = spans(m, Sample::Rejected);
            c.frozen = spans(m, Sample::Frozen);
            for (const MarkerSwap& s : m_swaps) c.swaps += s.a == m || s.b == m;
            c.jitterMm = m_jitter[m] * m_mm;
            if (m_options.mode == CleaningMode::Repair && c.jitterMm > m_options.jitterMm) {
                const double excess = c.jitterMm / m_options.jitterMm;
                c.smoothing = std::clamp(static_cast<int>(std::ceil((excess * excess - 1.0) / 2.0)), 1, 3);
                smooth(m, c.smoothing);
            }
            report.markers.push_back(std::move(c));
        }
        return report;
    }

    const Eigen::MatrixXd& positions() const { return m_w; }

private:
    enum class Sample : unsigned char { Kept, Rejected, Frozen };

    bool present(int k, int m) const { return !std::isnan(m_w(k, 3 * m)); }
    Eigen::Vector3d at(int k, int m) const { return m_w.block<1, 3>(k, 3 * m).transpose(); }
    Sample& state(int k, int m) { return m_state[static_cast<size_t>(k) * m_markers + m]; }

    void drop(int k, int m, Sample why) {
        if (!present(k, m)) return;
        m_w.block<1, 3>(k, 3 * m).setConstant(kMissing);
        state(k, m) = why;
    }

    /// The median displacement of m's neighbours present in frames a and b.
    Eigen::Vector3d neighbourMotion(int m, int a, int b) {
        m_motion.clear();
        for (int n : m_nearest[m])
            if (present(a, n) && present(b, n)) m_motion.add(at(b, n) - at(a, n));
        return m_motion.median();
    }

    /// m's displacement from frame a to b, less its neighbours'.
    Eigen::Vector3d relative(int m, int a, int b) { return at(b, m) - at(a, m) - neighbourMotion(m, a, b); }

    /// Two markers that both jump in a frame, and would not with their samples exchanged,
    /// swapped labels there: exchanged for the rest of the take (a swap back is found as
    /// one more swap).
    void findSwaps() {
        std::vector<int> jumpers;
        std::vector<std::tuple<double, int, int>> pairs;
        std::vector<std::tuple<int, int, int>> swaps;  // frame, a, b
        for (int k = 1; k < m_frames; ++k) {
            jumpers.clear();
            for (int m = 0; m < m_markers; ++m)
                if (present(k - 1, m) && present(k, m) && relative(m, k - 1, k).norm() > m_jump) jumpers.push_back(m);
            if (jumpers.size() < 2) continue;
            pairs.clear();
            for (size_t i = 0; i < jumpers.size(); ++i)
                for (size_t j = i + 1; j < jumpers.size(); ++j) {
                    const int a = jumpers[i], b = jumpers[j];
                    const double sa = (at(k, b) - at(k - 1, a) - neighbourMotion(a, k - 1, k)).norm();
                    const double sb = (at(k, a) - at(k - 1, b) - neighbourMotion(b, k - 1, k)).norm();
                    if (sa < m_jump && sb < m_jump) pairs.emplace_back(sa + sb, a, b);
                }
            std::sort(pairs.begin(), pairs.end());
            std::vector<char> used(m_markers, 0);
            for (const auto& [cost, a, b] : pairs) {
                if (used[a] || used[b]) continue;
                used[a] = used[b] = 1;
                for (int f = k; f < m_frames; ++f)
                    for (int c = 0; c < 3; ++c) std::swap(m_w(f, 3 * a + c), m_w(f, 3 * b + c));
                swaps.emplace_back(k, a, b);
            }
        }
        // A pair's swaps alternate: swapped from one to the next, then back.
        for (size_t i = 0; i < swaps.size(); ++i) {
            const auto [k, a, b] = swaps[i];
            bool open = true;  // is this one a swap (not a swap back)?
            for (size_t j = 0; j < i; ++j)
                if (std::get<1>(swaps[j]) == a && std::get<2>(swaps[j]) == b) open = !open;
            if (!open) continue;
            int last = m_frames - 1;
            for (size_t j = i + 1; j < swaps.size(); ++j)
                if (std::get<1>(swaps[j]) == a && std::get<2>(swaps[j]) == b) {
                    last = std::get<0>(swaps[j]) - 1;
                    break;
                }
            m_swaps.push_back({a, b, {k, last}});
        }
    }

    /// How far m moves over the take for each unit its neighbours' median moves: skin that
    /// hardly moves with its neighbours (a forehead beside the brows) is not lost when it
    /// keeps still while they move.
    double follows(int m) {
        double own = 0, theirs = 0;
        for (int k = 1; k < m_frames; ++k)
            if (present(k - 1, m) && present(k, m)) own += (at(k, m) - at(k - 1, m)).norm(), theirs += neighbourMotion(m, k - 1, k).norm();
        return theirs > 0 ? std::min(1.0, own / theirs) : 1.0;
    }

    /// A marker that stays put while its neighbours travel, as far as it usually goes with
    /// them, has been lost by the cameras.
    void findFrozen() {
        const double still = m_options.frozenMm / m_mm, travel = m_options.frozenMoveMm / m_mm;
        for (int m = 0; m < m_markers; ++m) {
            const double follow = follows(m);
            for (int k = 1; k < m_frames;) {
                const auto stays = [&](int f) { return present(f - 1, m) && present(f, m) && (at(f, m) - at(f - 1, m)).norm() <= still; };
                if (!stays(k)) {
                    ++k;
                    continue;
                }
                const int first = k;
                while (k < m_frames && stays(k)) ++k;
                // Where it should have gone meanwhile, as far as it goes with its neighbours;
                // a lost marker catches up with that when it is found again, one that
                // resumes from where it stayed was still (a synthetic take's skin).
                const double missed = follow * neighbourMotion(m, first - 1, k - 1).norm();
                const bool caughtUp = k < m_frames && present(k, m) && relative(m, k - 1, k).norm() >= std::max(0.5 * missed, travel);
                if (k - first >= m_options.frozenFrames && missed >= travel && caughtUp)
                    for (int f = first; f < k; ++f) drop(f, m, Sample::Frozen);
            }
        }
    }

    /// A jump away from the track that returns within maxFaultFrames: the frames between are
    /// wrong, whichever way the marker left (a jump, or a slide it snaps back from).
    void findFaults() {
        const int longest = m_options.maxFaultFrames;
        for (int m = 0; m < m_markers; ++m) {
            int last = -1;  // the last believed sample
            for (int k = 0; k < m_frames; ++k) {
                if (!present(k, m)) continue;
                if (last < 0 || k - last > longest) {
                    last = k;
                    continue;
                }
                const double step = relative(m, last, k).norm();
                if (step <= jumpOf(m) || step <= cleaning::kFaultOverMotion * motionAround(m, last, k)) {
                    last = k;
                    continue;
                }
                // Returned: nearer the track than a quarter of the jump, else than half of it
                // (the face's own motion meanwhile).
                int returned = -1;
                for (double back : {std::max(0.5 * jumpOf(m), 0.25 * step), 0.5 * step})
                    for (int e = k + 1; e < std::min(m_frames, k + longest + 1) && returned < 0; ++e)
                        if (present(e, m) && relative(m, last, e).norm() < back) returned = e;
                if (returned >= 0) {
                    for (int f = k; f < returned; ++f) drop(f, m, Sample::Rejected);
                    k = returned - 1;  // the loop resumes at the return, from `last`
                    continue;
                }
                int left = -1;  // a slide: the latest earlier sample the jump returns to
                for (double back : {std::max(0.5 * jumpOf(m), 0.25 * step), 0.5 * step})
                    for (int s = last - 1; s >= std::max(0, k - longest - 1) && left < 0; --s)
                        if (present(s, m) && relative(m, s, k).norm() < back) left = s;
                if (left >= 0) {
                    for (int f = left + 1; f < k; ++f) drop(f, m, Sample::Rejected);
                } else {
                    m_jumps.push_back({m, k, step * m_mm});
                }
                last = k;
            }
        }
    }

    /// m's steps (relative to its neighbours) into frame `first` and out of frame `last`,
    /// the larger: a fast genuine motion takes more than one frame, so it moves those too.
    double motionAround(int m, int first, int last) {
        double around = 0.0;
        if (first > 0 && present(first - 1, m)) around = std::max(around, relative(m, first - 1, first).norm());
        if (last + 1 < m_frames && present(last + 1, m)) around = std::max(around, relative(m, last, last + 1).norm());
        return around;
    }

    /// One to three samples in a row far from the line between the samples around them
    /// (relative to the neighbours' motion), which are nearer each other than the spike:
    /// a spike goes and comes back, an edge does not. And where the marker moves much less
    /// just before and after: a fast but genuine motion (a blink) moves those frames too.
    /// Widest first: a narrower window inside a wide spike would see a plateau.
    void findSpikes() {
        for (int width = 3; width >= 1; --width)
            for (int m = 0; m < m_markers; ++m)
                for (int k = 1; k + width < m_frames; ++k) {
                    const int a = k - 1, b = k + width;
                    bool all = true;
                    for (int f = a; f <= b && all; ++f) all = present(f, m);
                    if (!all) continue;
                    const Eigen::Vector3d across = relative(m, a, b);
                    double off = INFINITY;
                    for (int f = k; f < b; ++f) off = std::min(off, (relative(m, a, f) - across * double(f - a) / double(b - a)).norm());
                    if (off <= spikeOf(m) || across.norm() >= off) continue;
                    if (off > cleaning::kFaultOverMotion * motionAround(m, a, b))  // the steps into the first anchor and out of the last
                        for (int f = k; f < b; ++f) drop(f, m, Sample::Rejected);
                }
    }

    /// The RMS (3D) of white noise with this track's third differences (a smooth motion
    /// has next to none), from their median so that faults do not count: for noise of RMS
    /// j a third difference's squared length is 20/3 j^2 times a chi-square of 3 degrees
    /// of freedom (median 2.366).
    double jitter(int m) const {
        std::vector<double> squared;
        for (int k = 3; k < m_frames; ++k)
            if (present(k - 3, m) && present(k - 2, m) && present(k - 1, m) && present(k, m))
                squared.push_back((at(k, m) - 3.0 * at(k - 1, m) + 3.0 * at(k - 2, m) - at(k - 3, m)).squaredNorm());
        if (squared.empty()) return 0.0;
        std::nth_element(squared.begin(), squared.begin() + squared.size() / 2, squared.end());
        return std::sqrt(squared[squared.size() / 2] / (20.0 / 3.0 * 2.366));
    }

    // A jittering marker's own noise must not pass for faults: its thresholds grow with it.
    double jumpOf(int m) const { return std::max(m_jump, 6.0 * m_jitter[m]); }
    double spikeOf(int m) const { return std::max(m_spike, 4.0 * m_jitter[m]); }

    void smooth(int m, int radius) {
        const Eigen::MatrixXd track = m_w.middleCols(3 * m, 3);
        for (int k = 0; k < m_frames; ++k) {
            if (std::isnan(track(k, 0))) continue;
            Eigen::RowVector3d sum = Eigen::RowVector3d::Zero();
            int count = 0;
            for (int j = std::max(0, k - radius); j <= std::min(m_frames - 1, k + radius); ++j)
                if (!std::isnan(track(j, 0))) sum += track.row(j), ++count;
            m_w.block<1, 3>(k, 3 * m) = sum / count;
        }
    }

    std::vector<FrameSpan> spans(int m, Sample which) {
        std::vector<FrameSpan> out;
        for (int k = 0; k < m_frames; ++k) {
            if (state(k, m) != which) continue;
            if (!out.empty() && out.back().last == k - 1) out.back().last = k;
            else out.push_back({k, k});
        }
        return out;
    }

    const CleaningOptions& m_options;
    double m_mm, m_spike = 0, m_jump = 0;
    Eigen::MatrixXd m_w;  // the take as cleaning goes
    int m_frames, m_markers;
    std::vector<Sample> m_state;
    std::vector<std::vector<int>> m_nearest;
    std::vector<double> m_jitter;  // each marker's, capture units
    cleaning::NeighbourMotion m_motion;
    std::vector<MarkerSwap> m_swaps;
    std::vector<UnresolvedJump> m_jumps;
};

}  // namespace

CleaningOptions forFrameRate(CleaningOptions options, double rateHz) {
    if (rateHz > 0 && rateHz < kCleaningRateHz) {
        const double longer = kCleaningRateHz / rateHz;
        options.spikeMm *= longer, options.jumpMm *= longer;
    }
    return options;
}

CleaningReport cleanMarkers(MarkerSet& markers, const CleaningOptions& options, double mmPerUnit, const Eigen::MatrixXd* skin) {
    CleaningReport report;
    if (options.mode == CleaningMode::None) return report;
    const CleaningOptions atItsRate = forFrameRate(options, markers.rateHz);  // the cleaner keeps a reference
    TakeCleaner cleaner(markers, atItsRate, mmPerUnit, skin);
    report = cleaner.run(markers.labels);
    if (options.mode == CleaningMode::Repair) markers.positions = cleaner.positions();
    return report;
}

}  // namespace fd
