#include "terminal_progress.h"

#include <algorithm>
#include <cstdio>

#include <unistd.h>

namespace inkrig::cli {
namespace {

using Clock = std::chrono::steady_clock;

constexpr auto kQuietStart = std::chrono::milliseconds(300);  // quick work shows nothing
constexpr auto kInterval = std::chrono::milliseconds(100);

bool g_lineShown = false;

}  // namespace

void clearProgressLine() {
    if (!g_lineShown)
        return;
    std::fputs("\r\033[K", stderr);
    std::fflush(stderr);
    g_lineShown = false;
}

bool progressLineWanted() {
    return isatty(STDERR_FILENO);
}

void showProgressLine(std::string_view text) {
    if (!progressLineWanted())
        return;
    std::fprintf(stderr, "\r\033[Kinkrig: %.*s", int(text.size()), text.data());
    std::fflush(stderr);
    g_lineShown = true;
}

TerminalProgress::TerminalProgress() {
    if (progressLineWanted())
        m_listener.emplace([this](std::string_view stage, std::size_t done, std::size_t total) {
            report(stage, done, total);
        });
}

void TerminalProgress::report(std::string_view stage, std::size_t done, std::size_t total) {
    const Clock::time_point now = Clock::now();
    if (done == 0)
        m_stageStart = now;
    if (done >= total) {
        clearProgressLine();
        return;
    }
    if (now - m_stageStart < kQuietStart || (g_lineShown && now - m_lastShown < kInterval))
        return;
    m_lastShown = now;
    const double seconds = std::chrono::duration<double>(now - m_stageStart).count();
    char line[160];
    int length = std::snprintf(line, sizeof line, "%.*s shape %zu of %zu, %.1f s",
                               int(std::min<size_t>(stage.size(), 40)), stage.data(), done + 1,
                               total, seconds);
    if (done > 0)
        std::snprintf(line + length, sizeof line - size_t(length), ", about %.0f s left",
                      seconds / double(done) * double(total - done));
    showProgressLine(line);
}

}  // namespace inkrig::cli
