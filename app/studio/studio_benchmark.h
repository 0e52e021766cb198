#pragma once

#include <QElapsedTimer>

namespace inkrig::studio {

class MainWindow;

/// `inkrig-studio --benchmark`: shows the window and measures what the studio's issue asks
/// for, printing one line each:
/// - cold start: from the process's creation to the first painted window;
/// - stroke end to updated view on the doll sample (the stroke added, every stage re-run, the
///   view rendered), median of 20;
/// - a posing drag on the lobster (21 560 triangles) with the Pose tool: frames per second
///   over 200 pointer moves, each posing a joint, skinning and painting the view, with the
///   picture at half and at full resolution;
/// - scrubbing the timeline over a keyed lobster: sample the clip, skin, render and paint, per
///   frame, median of 61.
/// Returns the exit code (0; 2 when the bundled samples cannot be read).
int runStudioBenchmark(MainWindow& window, const QElapsedTimer& sinceMain);

}  // namespace inkrig::studio
