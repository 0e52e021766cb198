#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include <QDir>
#include <QFile>

#include "bench_support.h"
#include "inkrig/document/document.h"
#include "inkrig/document/project_file.h"
#include "inkrig/document/write_rigged_gltf.h"
#include "inkrig/rig/make_demo_motion.h"

namespace inkrig::bench {
namespace {

using document::Document;

// The lobster as a document. Argument 0: the lobster-size model of the paper (243 contour
// samples); 1: the default spacing, what `inkrig new` gives.
geometry::InflationParams lobsterInflation(int64_t variant) {
    geometry::InflationParams params;
    if (variant == 0)
        params.spacing = lobsterSpacingFor(243);
    return params;
}

std::unique_ptr<Document> lobsterDocument(int64_t variant) {
    auto doc = std::make_unique<Document>();
    (void)doc->setInflationParams(lobsterInflation(variant));
    for (const auto& outline : lobsterOutlines())
        (void)doc->addStroke(outline);
    return doc;
}

// A round stroke over the lobster's body, as a user adds a part.
geometry::Outline overlappingStroke() {
    Eigen::AlignedBox2d box;
    for (const auto& outline : lobsterOutlines())
        for (const auto& p : outline.points)
            box.extend(p);
    geometry::Outline outline;
    const double radius = 0.08 * box.diagonal().norm();
    const geometry::Vec2 center = box.center() + geometry::Vec2(radius, 0);
    for (int i = 0; i < 64; ++i) {
        const double t = 2 * std::numbers::pi * i / 64;
        outline.points.push_back(center + radius * geometry::Vec2(std::cos(t), std::sin(t)));
    }
    return outline;
}

void addCounters(benchmark::State& state, const Document& doc) {
    size_t samples = 0, vertices = 0;
    for (const auto& shape : doc.model().shapes) {
        for (const auto& loop : shape.shape.loops)
            samples += loop.size();
        vertices += shape.surface.positions.size();
    }
    state.counters["samples"] = static_cast<double>(samples);
    state.counters["vertices"] = static_cast<double>(vertices);
}

// A stroke added to the lobster, every downstream stage re-run: contours, triangulation,
// axis, pruning, inflation, spine tree, joints, skeleton, weights.
void BM_DocumentAddStroke(benchmark::State& state) {
    auto doc = lobsterDocument(state.range(0));
    const geometry::Outline stroke = overlappingStroke();
    for (auto _ : state) {
        if (!doc->addStroke(stroke))
            state.SkipWithError("the stroke was refused");
        state.PauseTiming();
        doc->undoStack().undo();
        state.ResumeTiming();
    }
    (void)doc->addStroke(stroke);
    addCounters(state, *doc);
}

// Undo and then redo of one command on the lobster document (argument: which command).
void BM_DocumentUndoRedo(benchmark::State& state) {
    auto doc = lobsterDocument(0);
    const char* names[] = {"add stroke", "pose joint", "joint sensitivity", "bind skin",
                           "add joint"};
    Result<void> pushed;
    switch (state.range(0)) {
        case 0:
            if (auto added = doc->addStroke(overlappingStroke()); !added)
                pushed = std::unexpected(added.error());
            break;
        case 1:
            pushed = doc->poseJoint(
                0, 1, Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ())));
            break;
        case 2:
            pushed = doc->setJointSensitivity(2.0);
            break;
        case 3:
            pushed = doc->bindSkin({rig::WeightMethod::Paper, 1.0});
            break;
        case 4: {
            const auto& bone = doc->rigs()[0].skeleton.bones[1];
            pushed = doc->addJoint(bone.frames[bone.frames.size() / 2].position.head<2>());
            break;
        }
    }
    if (!pushed) {
        state.SkipWithError("the command was refused");
        return;
    }
    for (auto _ : state) {
        doc->undoStack().undo();
        doc->undoStack().redo();
    }
    state.SetLabel(std::string(names[state.range(0)]) + ", undo + redo");
}

QString benchFile(const char* name) {
    return QDir::tempPath() + "/inkrig-bench-" + name;
}

// The lobster project written to disk (atomic save with a backup of the previous file).
void BM_SaveLobsterProject(benchmark::State& state) {
    auto doc = lobsterDocument(state.range(0));
    (void)doc->setAnimation(anim::keyEveryFrame(rig::makeDemoMotion(doc->rigs()[0].skeleton)));
    const QString path = benchFile("save.inkrig");
    for (auto _ : state)
        if (!doc->save(path))
            state.SkipWithError("save failed");
    state.counters["bytes"] = static_cast<double>(QFile(path).size());
    QFile::remove(path);
    QFile::remove(document::projectBackupPath(path));
    addCounters(state, *doc);
}

// The lobster project read from disk and every stage recomputed.
void BM_LoadLobsterProject(benchmark::State& state) {
    const QString path = benchFile("load.inkrig");
    {
        auto doc = lobsterDocument(state.range(0));
        (void)doc->setAnimation(anim::keyEveryFrame(rig::makeDemoMotion(doc->rigs()[0].skeleton)));
        (void)doc->save(path);
    }
    Document doc;
    for (auto _ : state)
        if (!doc.open(path))
            state.SkipWithError("load failed");
    QFile::remove(path);
    addCounters(state, doc);
}

// A drawing of N separate small pieces (ellipses on a grid), rigged, with the demo motion on
// the first: the .glb written from it. Linear in N (Assimp 5.2's exporter, used before, was not:
// `inkrig rig` of 100 such pieces took 2.15 s, 55% of it in Assimp).
void BM_WriteGlbOfManyShapes(benchmark::State& state) {
    const int count = int(state.range(0));
    std::vector<geometry::Outline> outlines(static_cast<size_t>(count));
    const int columns = int(std::ceil(std::sqrt(count)));
    for (int i = 0; i < count; ++i)
        for (int k = 0; k < 24; ++k) {
            const double t = 2 * std::numbers::pi * k / 24;
            outlines[size_t(i)].points.push_back(geometry::Vec2(
                40.0 * (i % columns) + 15 * std::cos(t), 40.0 * (i / columns) + 8 * std::sin(t)));
        }
    auto model = geometry::buildModel(outlines, {});
    if (!model) {
        state.SkipWithError(model.error().message.c_str());
        return;
    }
    auto rigs = rig::buildRig(*model, {});
    if (!rigs) {
        state.SkipWithError(rigs.error().message.c_str());
        return;
    }
    const rig::SampledClip clip = rig::makeDemoMotion((*rigs)[0].skeleton);
    const QString path = benchFile("many.glb");
    for (auto _ : state)
        if (!document::writeRiggedGltf(*model, *rigs, &clip, path))
            state.SkipWithError("export failed");
    state.counters["bytes"] = static_cast<double>(QFile(path).size());
    state.counters["shapes"] = count;
    QFile::remove(path);
}

}  // namespace

BENCHMARK(BM_WriteGlbOfManyShapes)->Arg(250)->Arg(500)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DocumentAddStroke)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DocumentUndoRedo)->DenseRange(0, 4)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SaveLobsterProject)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadLobsterProject)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace inkrig::bench
