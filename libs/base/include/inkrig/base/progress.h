#pragma once

#include <cstddef>
#include <functional>
#include <string_view>

// How far long work has got, told to whoever listens on the thread doing it: the command line's
// progress line on a terminal, nothing by default. The pipeline's loops over shapes report
// through reportProgress(); the call costs one thread-local load when nobody listens.
namespace inkrig {

/// Told that `done` of `total` steps of `stage` ("meshing", "rigging", "writing") are done:
/// first with done = 0, last with done = total. Called on the working thread; keep it quick.
using ProgressListener =
    std::function<void(std::string_view stage, std::size_t done, std::size_t total)>;

namespace detail {
inline thread_local const ProgressListener* g_progressListener = nullptr;
}  // namespace detail

/// Listens on this thread while it lives; the listener before it comes back afterwards.
class ScopedProgressListener {
public:
    explicit ScopedProgressListener(ProgressListener listener)
        : m_listener(std::move(listener)), m_previous(detail::g_progressListener) {
        detail::g_progressListener = &m_listener;
    }
    ~ScopedProgressListener() { detail::g_progressListener = m_previous; }
    ScopedProgressListener(const ScopedProgressListener&) = delete;
    ScopedProgressListener& operator=(const ScopedProgressListener&) = delete;

private:
    ProgressListener m_listener;
    const ProgressListener* m_previous;
};

/// Tells this thread's listener, if there is one.
inline void reportProgress(std::string_view stage, std::size_t done, std::size_t total) {
    if (const ProgressListener* listener = detail::g_progressListener)
        (*listener)(stage, done, total);
}

}  // namespace inkrig
