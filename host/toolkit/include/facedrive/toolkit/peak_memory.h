#pragma once
/// \file peak_memory.h
/// The process's peak resident memory, for the tools' reports (what a precompute or a
/// flood of datagrams took).

namespace fd::toolkit {

/// The highest resident set size so far, MB.
double peakResidentMb();

}  // namespace fd::toolkit
