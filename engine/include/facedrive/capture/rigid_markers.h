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

}  // namespace fd
