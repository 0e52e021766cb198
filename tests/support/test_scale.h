#pragma once

#include <algorithm>
#include <cmath>

#include <QByteArray>
#include <QtGlobal>

namespace inkrig::test {

/// The share of their workload the long tests run: INKRIG_TEST_SCALE, a number in (0, 1], 1
/// when unset. The sanitizer build (scripts/sanitize) sets 0.2: the same checks on fewer random
/// steps and fewer measured frames, since every step costs it 3 to 10 times as much. A value
/// out of range is a mistake in the caller's environment and ends the test (qFatal).
inline double testScale() {
    if (!qEnvironmentVariableIsSet("INKRIG_TEST_SCALE"))
        return 1.0;
    const QByteArray text = qgetenv("INKRIG_TEST_SCALE");
    bool ok = false;
    const double scale = text.toDouble(&ok);
    if (!ok || !(scale > 0.0 && scale <= 1.0))
        qFatal("INKRIG_TEST_SCALE=%s: expected a number above 0 and at most 1", text.constData());
    return scale;
}

/// `full` times testScale(), rounded, and at least `least`.
inline int scaledCount(int full, int least = 1) {
    return std::max(least, int(std::lround(full * testScale())));
}

}  // namespace inkrig::test
