#pragma once

#include <chrono>
#include <optional>
#include <string>

#include "inkrig/base/progress.h"

// The progress line of long work on a terminal.
namespace inkrig::cli {

/// While it lives, and only when stderr is a terminal, shows how far long work has got on one
/// line of stderr ("inkrig: meshing shape 412 of
/// 1000, 3.1 s, about 4 s left"): from 0.3 s into a stage, at most
/// ten times a second, erased when the stage ends. Elsewhere (a pipe, a file) it prints nothing.
class TerminalProgress {
public:
    TerminalProgress();

private:
    void report(std::string_view stage, std::size_t done, std::size_t total);

    std::optional<ScopedProgressListener> m_listener;
    std::chrono::steady_clock::time_point m_stageStart, m_lastShown;
};

/// Erases the progress line if one is shown, so that a message starts on a clean line.
void clearProgressLine();

/// Whether stderr is a terminal (progress lines are shown only there).
bool progressLineWanted();

/// Shows `text` as the progress line ("inkrig: " in front), replacing the one shown; nothing
/// when stderr is not a terminal. Call from one thread only (the main thread).
void showProgressLine(std::string_view text);

}  // namespace inkrig::cli
