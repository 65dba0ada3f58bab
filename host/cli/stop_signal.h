#pragma once
/// \file stop_signal.h
/// SIGINT and SIGTERM as a flag the real-time loops poll, so they stop cleanly (their
/// outputs complete) instead of dying mid-write.

namespace fd::cli {

/// Installs the handlers (once); stopRequested() turns true on either signal.
void watchStopSignals();
bool stopRequested();

}  // namespace fd::cli
