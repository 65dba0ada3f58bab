#pragma once
/// \file rigid_markers.h
/// Finding the markers that move with the skull: the largest set whose mutual distances
/// stay constant over a take (a headband, the nose bridge, or whatever happens not to
/// move in this take), for `--stabilize auto`.

#include <string>
#include <vector>

#include <facedrive/capture/marker_set.h>
#include <facedrive/core/result.h>

namespace fd {

struct RigidSetOptions {
    /// Two markers are rigid together when the 2nd to 98th percentile range of their
    /// distance over the take is at most this, in the capture's units (robust to noise
    /// spikes and to gaps: frames missing either marker are skipped).
    double tolerance = 0.0;       // capture units; the command line asks for 2 mm by default
    int minFramesTogether = 10;   ///< pairs seen together less often are not trusted
    std::vector<int> candidates;  ///< capture markers to consider; empty: all
};

struct RigidSet {
    std::vector<int> markers;  ///< capture columns, at least 3 (empty when none was found)
    double spread = 0.0;       ///< the largest pair range within the set, capture units
};

/// The largest set of at least three markers whose pairwise distance ranges are all
/// within tolerance (ties: the smallest spread), less the members much less rigid than the
/// rest (their median range to the others over twice the members' typical one) while
/// more than four remain. Errors when no such set exists, naming
/// the capture, the smallest spread of any three markers and the tolerance.
Result<RigidSet> findRigidMarkers(const MarkerSet& capture, const RigidSetOptions& options, const std::string& captureName);

/// How the stabilisation markers move over a take: as one rigid body (the head) and apart
/// from it (the face's expression, noise). Each frame's rigid fit to `reference`'s positions
/// of them: how far it moves them (RMS), and how far they are from where it puts them.
struct HeadMotion {
    double rigidMax = 0.0;        ///< the largest rigid motion of any frame, capture units
    double residualMedian = 0.0;  ///< the median over frames of what is left (faults in fewer than half the frames do not count)
    int frames = 0;               ///< frames with at least 3 of the markers
    /// Whether the head moves beyond what the markers' own motion explains: the rigid
    /// motion somewhere exceeds kHeadMotionOverResidual times what is left (a fit to markers
    /// that only express moves them about as much as it leaves).
    bool moves() const;
};

/// The rigid motion must exceed what is left of the markers' motion by this much.
inline constexpr double kHeadMotionOverResidual = 3.0;

/// Measures `markers` of `capture` against their positions in frame `reference`.
HeadMotion measureHeadMotion(const MarkerSet& capture, const std::vector<int>& markers, int reference);

}  // namespace fd
