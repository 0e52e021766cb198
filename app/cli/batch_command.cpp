#include "batch_command.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <mutex>
#include <new>
#include <numeric>
#include <set>
#include <shared_mutex>
#include <thread>

#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QTemporaryFile>

#include "cli_common.h"
#include "inkrig/document/document.h"
#include "inkrig/document/document_files.h"
#include "inkrig/plugins/plugin_registry.h"
#include "retarget_command.h"
#include "rig_command.h"
#include "terminal_progress.h"

namespace inkrig::cli {
namespace {

using Clock = std::chrono::steady_clock;

const char* kCommand = "batch";
constexpr int kExitInterrupted = 130;  // 128 + SIGINT, as shells report it
constexpr auto kProgressInterval = std::chrono::milliseconds(100);
constexpr auto kQuietStart = std::chrono::milliseconds(300);

// Ctrl+C (and SIGTERM) while a batch runs: the first stops new files from starting, the second
// stops at once. The handler only counts; the main thread acts.
std::atomic<int> g_interrupts{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void countInterrupt(int) {
    g_interrupts.fetch_add(1, std::memory_order_relaxed);
}

// Installs countInterrupt() for SIGINT and SIGTERM while it lives (and after, once it has counted
// one).
class InterruptHandler {
public:
    InterruptHandler() {
        g_interrupts = 0;
        struct sigaction action {};
        action.sa_handler = countInterrupt;
        sigemptyset(&action.sa_mask);
        sigaction(SIGINT, &action, &m_previousInt);
        sigaction(SIGTERM, &action, &m_previousTerm);
    }
    // Once interrupted, the process is on its way out with the interrupted exit code: a later
    // Ctrl+C (one that comes after the files in progress are done) is still only counted, so it
    // cannot kill the process while it prints the table.
    ~InterruptHandler() {
        if (g_interrupts.load(std::memory_order_relaxed) > 0)
            return;
        sigaction(SIGINT, &m_previousInt, nullptr);
        sigaction(SIGTERM, &m_previousTerm, nullptr);
    }
    InterruptHandler(const InterruptHandler&) = delete;
    InterruptHandler& operator=(const InterruptHandler&) = delete;

private:
    struct sigaction m_previousInt {};
    struct sigaction m_previousTerm {};
};

bool isBatchInput(const QFileInfo& file) {
    static const QStringList kSuffixes{"json", "svg", "png", "gif", "jpg", "jpeg", "inkrig"};
    return kSuffixes.contains(file.suffix().toLower());
}

enum class Outcome { NotStarted, Written, BadInput, WriteFailed, Stopped };

struct Job {
    QString input;   // as given, or <folder>/<name> for a folder's files
    QString output;  // <out folder>/<name>.glb
};

struct JobResult {
    Outcome outcome = Outcome::NotStarted;
    std::string message;  // the error, without the file's name in front
    std::vector<std::string> warnings;
    size_t shapes = 0, joints = 0, vertices = 0, frames = 0;
    double milliseconds = 0.0;
};

struct Settings {
    geometry::InflationParams inflation;
    rig::RigParams rig;
    anim::RetargetParams retarget;
    const anim::MotionClip* clip = nullptr;  // --motion: read once, shared read-only
    QString clipPath;
    bool demoMotion = false;
};

// The message of an error, without the file's path or name in front (the table names it).
std::string withoutFileName(const std::string& message, const QString& input) {
    for (const QString& prefix : {input, QFileInfo(input).fileName()}) {
        const std::string start = prefix.toStdString() + ": ";
        if (!prefix.isEmpty() && message.starts_with(start))
            return message.substr(start.size());
    }
    return message;
}

JobResult failed(Outcome outcome, const Error& error, const QString& input) {
    JobResult result;
    result.outcome = outcome;
    result.message =
        withoutFileName(error.message, input) + " (" + std::string(errorCodeName(error.code)) + ")";
    return result;
}

// What the main thread does between the workers' files.
struct Shared {
    std::mutex mutex;
    std::condition_variable finished;
    std::vector<size_t> done;   // indices of finished jobs, in finishing order
    std::vector<size_t> order;  // the jobs in the order they start: the largest input first
    size_t next = 0;            // the next of `order` to start
    std::vector<bool> started;
    // Set once a job's file is written, before its result is posted: when stopping at once,
    // the table then counts a file that is on disk as written.
    std::unique_ptr<std::atomic<bool>[]> written;
    std::atomic<bool> stopTaking{false};
    std::atomic<bool> stopNow{false};
    // Held shared while a file is written, exclusively by the main thread when it stops at
    // once: then no write is half done, and none starts.
    std::shared_mutex writing;
};

// One file: the same way in and out as `inkrig rig` and `inkrig retarget` (document_files.h,
// retargetOnto()). Everything it touches is its own or read-only, so files run in parallel.
JobResult rigOne(const Job& job, const Settings& settings, Shared& shared,
                 std::atomic<bool>& written) {
    const auto start = Clock::now();
    const bool project = QFileInfo(job.input).suffix().toLower() == "inkrig";
    auto opened = project ? document::loadProject(job.input)
                          : document::importOutlines(job.input, settings.inflation, settings.rig);
    if (!opened)
        return failed(Outcome::BadInput, opened.error(), job.input);
    JobResult result;
    result.warnings = std::move(opened->warnings);
    document::DocumentState state = std::move(opened->state);
    if (!state.rigs || state.rigs->empty())
        return failed(Outcome::BadInput, {ErrorCode::EmptyInput, "there is no drawing to rig"},
                      job.input);
    if (settings.clip) {
        document::Document doc;
        doc.resetToState(std::move(state));
        auto retargeted =
            retargetOnto(doc, job.input, *settings.clip, settings.clipPath, settings.retarget);
        if (!retargeted)
            return failed(Outcome::BadInput, retargeted.error(), job.input);
        for (const std::string& note : retargeted->tally.notes)
            result.warnings.push_back(note);
        state = doc.state();
    } else if (settings.demoMotion) {
        addDemoMotion(state);
    }
    {
        std::shared_lock writing(shared.writing);
        if (shared.stopNow) {
            JobResult stopped;
            stopped.outcome = Outcome::Stopped;
            return stopped;
        }
        if (auto exported = document::exportState(state, job.output); !exported)
            return failed(Outcome::WriteFailed, exported.error(), job.input);
        written = true;
    }
    result.outcome = Outcome::Written;
    result.shapes = state.model->shapes.size();
    for (size_t s = 0; s < state.rigs->size(); ++s) {
        result.joints += (*state.rigs)[s].skeleton.joints.size();
        result.vertices += state.model->shapes[s].surface.positions.size();
    }
    result.frames =
        state.animation && !state.animation->rotations.empty() ? state.animation->frameCount() : 0;
    result.milliseconds = millisecondsSince(start);
    return result;
}

// rigOne() with no exception let out (a worker thread's exception would end the program).
JobResult rigOneSafely(const Job& job, const Settings& settings, Shared& shared,
                       std::atomic<bool>& written) {
    const auto start = Clock::now();
    JobResult result;
    try {
        result = rigOne(job, settings, shared, written);
    } catch (const std::bad_alloc&) {
        result = failed(Outcome::BadInput,
                        {ErrorCode::TooLarge, "too large: it needs more memory than there is"},
                        job.input);
    } catch (const std::exception& e) {
        result = failed(Outcome::BadInput,
                        {ErrorCode::InvalidParameter, std::string("internal error: ") + e.what()},
                        job.input);
    }
    if (result.milliseconds == 0.0)
        result.milliseconds = millisecondsSince(start);
    return result;
}

void work(const std::vector<Job>& jobs, const Settings& settings, Shared& shared,
          std::vector<JobResult>& results) {
    for (;;) {
        size_t index;
        {
            const std::lock_guard lock(shared.mutex);
            if (shared.next >= jobs.size() || shared.stopTaking)
                return;
            index = shared.order[shared.next++];
            shared.started[index] = true;
        }
        JobResult result = rigOneSafely(jobs[index], settings, shared, shared.written[index]);
        const std::lock_guard lock(shared.mutex);
        results[index] = std::move(result);
        shared.done.push_back(index);
        shared.finished.notify_one();
    }
}

// <stem>.glb for each input; a stem that comes with several types keeps the type in the name
// (doll-json.glb, doll-svg.glb), and any name still taken gets -2, -3, ...
std::vector<QString> outputNames(const std::vector<QString>& inputs) {
    std::map<QString, std::set<QString>> suffixesOfStem;
    for (const QString& input : inputs)
        suffixesOfStem[QFileInfo(input).completeBaseName()].insert(
            QFileInfo(input).suffix().toLower());
    std::set<QString> taken;
    std::vector<QString> names;
    for (const QString& input : inputs) {
        const QFileInfo info(input);
        QString base = info.completeBaseName();
        if (base.isEmpty())
            base = info.fileName();
        if (suffixesOfStem[info.completeBaseName()].size() > 1)
            base += "-" + info.suffix().toLower();
        QString name = base + ".glb";
        for (int k = 2; taken.contains(name); ++k)
            name = base + "-" + QString::number(k) + ".glb";
        taken.insert(name);
        names.push_back(name);
    }
    return names;
}

const char* outcomeName(Outcome outcome) {
    switch (outcome) {
        case Outcome::Written:
            return "ok";
        case Outcome::BadInput:
            return "failed";
        case Outcome::WriteFailed:
            return "not written";
        case Outcome::Stopped:
            return "stopped";
        case Outcome::NotStarted:
            return "not started";
    }
    return "?";
}

struct Skipped {
    QString path;
    QString why;
};

void printTable(const std::vector<Job>& jobs, const std::vector<JobResult>& results,
                const std::vector<Skipped>& skipped) {
    int width = 4;
    for (const Job& job : jobs)
        width = std::max(width, int(job.input.size()));
    for (const Skipped& skip : skipped)
        width = std::max(width, int(skip.path.size()));
    width = std::min(width, 48);
    std::printf("%-*s  %-11s %6s %6s %9s %6s %9s  %s\n", width, "file", "result", "shapes",
                "joints", "vertices", "frames", "ms", "output or error");
    for (size_t i = 0; i < jobs.size(); ++i) {
        const JobResult& r = results[i];
        if (r.outcome == Outcome::Written)
            std::printf("%-*s  %-11s %6zu %6zu %9zu %6zu %9.1f  %s\n", width,
                        qPrintable(jobs[i].input), outcomeName(r.outcome), r.shapes, r.joints,
                        r.vertices, r.frames, r.milliseconds, qPrintable(jobs[i].output));
        else if (r.outcome == Outcome::NotStarted || r.outcome == Outcome::Stopped)
            std::printf("%-*s  %-11s %6s %6s %9s %6s %9s  %s\n", width, qPrintable(jobs[i].input),
                        outcomeName(r.outcome), "", "", "", "", "", "interrupted: nothing written");
        else
            std::printf("%-*s  %-11s %6s %6s %9s %6s %9.1f  %s\n", width, qPrintable(jobs[i].input),
                        outcomeName(r.outcome), "-", "-", "-", "-", r.milliseconds,
                        r.message.c_str());
    }
    for (const Skipped& skip : skipped)
        std::printf("%-*s  %-11s %6s %6s %9s %6s %9s  %s\n", width, qPrintable(skip.path),
                    "skipped", "", "", "", "", "", qPrintable(skip.why));
}

struct Tally {
    size_t written = 0, badInput = 0, notWritten = 0, notDone = 0;
    double fileMilliseconds = 0.0;
};

Tally tallyOf(const std::vector<JobResult>& results) {
    Tally tally;
    for (const JobResult& r : results) {
        tally.written += r.outcome == Outcome::Written;
        tally.badInput += r.outcome == Outcome::BadInput;
        tally.notWritten += r.outcome == Outcome::WriteFailed;
        tally.notDone += r.outcome == Outcome::NotStarted || r.outcome == Outcome::Stopped;
        tally.fileMilliseconds += r.milliseconds;
    }
    return tally;
}

void printSummary(const std::vector<Job>& jobs, const std::vector<JobResult>& results,
                  const std::vector<Skipped>& skipped, double seconds, int threads) {
    printTable(jobs, results, skipped);
    const Tally tally = tallyOf(results);
    std::printf("batch            %zu file%s: %zu written, %zu failed", jobs.size(),
                jobs.size() == 1 ? "" : "s", tally.written, tally.badInput + tally.notWritten);
    if (tally.notDone)
        std::printf(", %zu not done (interrupted)", tally.notDone);
    if (!skipped.empty())
        std::printf("; %zu skipped", skipped.size());
    std::printf("\ntime             %.2f s on %d thread%s (the files took %.2f s in all)\n",
                seconds, threads, threads == 1 ? "" : "s", tally.fileMilliseconds / 1000.0);
}

void printFinished(const Job& job, const JobResult& result) {
    clearProgressLine();
    for (const std::string& warning : result.warnings)
        std::fprintf(stderr, "inkrig: warning: %s: %s\n", qPrintable(job.input), warning.c_str());
    if (result.outcome == Outcome::BadInput || result.outcome == Outcome::WriteFailed)
        std::fprintf(stderr, "inkrig: error: %s: %s\n", qPrintable(job.input),
                     result.message.c_str());
}

}  // namespace

int runBatchCommand(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Rigs many drawings at once: every outline file (.json), SVG, image (.png, .gif, .jpg)\n"
        "and project (.inkrig) named, or found in a folder named (not in its subfolders), is\n"
        "inflated, rigged and written as <out folder>/<name>.glb, on several threads. With\n"
        "--motion the clip is retargeted onto each. A file that fails is reported and the\n"
        "others go on; a table of every file ends the run. Exit code 0 when every file was\n"
        "written, 2 when an input was bad, 1 when a file could not be written (or the output\n"
        "folder cannot be made), 130 when interrupted. Ctrl+C lets the files in progress finish\n"
        "and starts no more; a second Ctrl+C stops at once. Either way no file is left\n"
        "half-written.");
    parser.addPositionalArgument("inputs", "Folders, outline files, SVGs, images, projects.",
                                 "<folder or file>...");
    const QCommandLineOption output(
        {"o", "output"}, "The folder to write the .glb files into (made if missing).", "folder");
    const QCommandLineOption jobsOption({"j", "jobs"},
                                        "Worker threads (default: the number of cores).", "N");
    const QCommandLineOption motion("motion", "Retarget this motion clip onto every drawing.",
                                    "clip.bvh");
    const QCommandLineOption demoMotion = demoMotionOption();
    parser.addOptions({output, jobsOption, motion, demoMotion});
    const RigOptions rigOptions(parser);
    const InflationOptions inflation(parser);
    const RetargetOptions retargetOptions(parser);
    if (auto done =
            parseCommandLine(parser, kCommand, "<folder or file>... -o <out folder>", arguments))
        return *done;

    const QStringList positional = parser.positionalArguments();
    if (positional.isEmpty())
        return usageError(kCommand, "give the folders or files to rig");
    if (!parser.isSet(output))
        return usageError(kCommand, "missing the output folder (-o out)");
    int threads = int(std::max(1u, std::thread::hardware_concurrency()));
    if (parser.isSet(jobsOption)) {
        bool ok = false;
        threads = parser.value(jobsOption).toInt(&ok);
        if (!ok || threads < 1 || threads > 256)
            return usageError(kCommand, "--jobs needs a whole number from 1 to 256, got '" +
                                            parser.value(jobsOption) + "'");
    }
    if (parser.isSet(motion) && parser.isSet(demoMotion))
        return usageError(kCommand, "give --motion or --demo-motion, not both");
    Settings settings;
    const auto inflationParams = inflation.read(parser);
    if (!inflationParams)
        return usageError(kCommand, inflationParams.error());
    settings.inflation = *inflationParams;
    const auto rigParams = rigOptions.read(parser);
    if (!rigParams)
        return usageError(kCommand, rigParams.error());
    settings.rig = *rigParams;
    const auto retargetParams = retargetOptions.read(parser);
    if (!retargetParams)
        return usageError(kCommand, retargetParams.error());
    settings.retarget = *retargetParams;
    settings.demoMotion = parser.isSet(demoMotion);

    // The inputs: files as named; a folder's files of the types read (others are listed as
    // skipped); each file once.
    std::vector<QString> inputs;
    std::vector<Skipped> skipped;
    std::set<QString> seen;
    const auto add = [&](const QString& path) {
        const QString key = QFileInfo(path).absoluteFilePath();
        if (seen.insert(key).second)
            inputs.push_back(path);
    };
    for (const QString& argument : positional) {
        const QFileInfo info(argument);
        if (!info.isDir()) {
            add(argument);
            continue;
        }
        const QDir folder(argument);
        if (!info.isReadable() || !info.isExecutable()) {
            add(argument);  // reported as unreadable by the reader
            continue;
        }
        const QFileInfoList entries =
            folder.entryInfoList(QDir::Files | QDir::NoDotAndDotDot, QDir::Name);
        for (const QFileInfo& entry : entries) {
            const QString path = folder.filePath(entry.fileName());
            if (isBatchInput(entry))
                add(path);
            else
                skipped.push_back(
                    {path, "not an outline file, SVG, image or project (by its name)"});
        }
    }
    if (inputs.empty()) {
        std::fprintf(stderr, "inkrig batch: no outline files, SVGs, images or projects in %s\n",
                     qPrintable(positional.join(", ")));
        return kExitBadInput;
    }

    // The motion, read once through the plugins and shared by every worker.
    std::optional<plugins::PluginRegistry> registry;
    std::optional<plugins::MotionImport> imported;
    if (parser.isSet(motion)) {
        registry.emplace();
        for (const plugins::PluginFailure& failure : registry->failures())
            std::fprintf(stderr, "inkrig: warning: plugin not loaded: %s\n",
                         qPrintable(failure.message));
        settings.clipPath = parser.value(motion);
        auto read = importMotionClip(*registry, settings.clipPath);
        if (!read) {
            printError(read.error());
            return kExitBadInput;
        }
        imported = std::move(*read);
        for (const std::string& warning : imported->warnings)
            std::fprintf(stderr, "inkrig: warning: %s: %s\n",
                         qPrintable(QFileInfo(settings.clipPath).fileName()), warning.c_str());
        settings.clip = &imported->clip;
    }

    // The output folder, made and tried before any work.
    const QString outFolder = parser.value(output);
    if (!QDir().mkpath(outFolder) || !QFileInfo(outFolder).isDir()) {
        std::fprintf(stderr, "inkrig batch: cannot create the output folder '%s'\n",
                     qPrintable(outFolder));
        return kExitFailure;
    }
    {
        QTemporaryFile probe(QDir(outFolder).filePath(".inkrig-batch-XXXXXX"));
        if (!probe.open()) {
            std::fprintf(stderr, "inkrig batch: cannot write into the output folder '%s': %s\n",
                         qPrintable(outFolder), qPrintable(probe.errorString()));
            return kExitFailure;
        }
    }

    std::vector<Job> jobs;
    const std::vector<QString> names = outputNames(inputs);
    for (size_t i = 0; i < inputs.size(); ++i)
        jobs.push_back({inputs[i], QDir(outFolder).filePath(names[i])});
    threads = int(std::min<size_t>(size_t(threads), jobs.size()));

    const auto start = Clock::now();
    const auto secondsSinceStart = [&] {
        return std::chrono::duration<double>(Clock::now() - start).count();
    };
    Shared shared;
    shared.started.assign(jobs.size(), false);
    // The largest inputs first (by bytes, which the work follows roughly), so that the last
    // file to finish is a small one and no thread idles long at the end.
    std::vector<qint64> bytes;
    for (const Job& job : jobs)
        bytes.push_back(QFileInfo(job.input).size());
    shared.order.resize(jobs.size());
    std::iota(shared.order.begin(), shared.order.end(), size_t(0));
    std::stable_sort(shared.order.begin(), shared.order.end(),
                     [&](size_t a, size_t b) { return bytes[a] > bytes[b]; });
    shared.written = std::make_unique<std::atomic<bool>[]>(jobs.size());
    std::vector<JobResult> results(jobs.size());
    const InterruptHandler interrupts;
    std::vector<std::thread> workers;
    for (int t = 0; t < threads; ++t)
        workers.emplace_back(work, std::cref(jobs), std::cref(settings), std::ref(shared),
                             std::ref(results));

    size_t finished = 0, failures = 0;
    bool announcedStop = false;
    Clock::time_point lastShown{};
    while (finished < jobs.size()) {
        std::vector<size_t> done;
        bool allIdle = false;
        {
            std::unique_lock lock(shared.mutex);
            shared.finished.wait_for(lock, kProgressInterval, [&] { return !shared.done.empty(); });
            done.swap(shared.done);
            if (shared.stopTaking) {
                size_t running = 0;
                for (size_t i = 0; i < jobs.size(); ++i)
                    running += shared.started[i];
                allIdle = running == finished + done.size();
            }
        }
        for (size_t index : done) {
            printFinished(jobs[index], results[index]);
            failures += results[index].outcome != Outcome::Written;
        }
        finished += done.size();
        const int interruptCount = g_interrupts.load(std::memory_order_relaxed);
        if (interruptCount >= 2) {
            // Stop at once: wait for the writes in flight (a file is complete or not there),
            // let none start, and leave the rest unfinished.
            shared.stopNow = true;
            shared.writing.lock();
            const std::lock_guard lock(shared.mutex);  // no worker posts a result meanwhile
            clearProgressLine();
            std::fprintf(stderr,
                         "inkrig batch: interrupted again: stopped at once (the files in "
                         "progress are not written)\n");
            for (size_t i = 0; i < jobs.size(); ++i)
                if (shared.started[i] && results[i].outcome == Outcome::NotStarted)
                    results[i].outcome = shared.written[i] ? Outcome::Written : Outcome::Stopped;
            printSummary(jobs, results, skipped, secondsSinceStart(), threads);
            std::fflush(stdout);
            std::fflush(stderr);
            std::_Exit(kExitInterrupted);
        }
        if (interruptCount == 1 && !announcedStop) {
            shared.stopTaking = true;
            announcedStop = true;
            clearProgressLine();
            std::fprintf(stderr,
                         "inkrig batch: interrupted: finishing the files in progress, starting "
                         "no more (Ctrl+C again stops at once)\n");
        }
        if (allIdle)
            break;
        const auto now = Clock::now();
        if (progressLineWanted() && now - start >= kQuietStart &&
            now - lastShown >= kProgressInterval) {
            lastShown = now;
            const double seconds = secondsSinceStart();
            char line[200];
            const int length =
                std::snprintf(line, sizeof line, "batch: %zu of %zu files done, %zu failed, %.1f s",
                              finished, jobs.size(), failures, seconds);
            if (finished > 0 && !announcedStop)
                std::snprintf(line + length, sizeof line - size_t(length), ", about %.0f s left",
                              seconds / double(finished) * double(jobs.size() - finished));
            showProgressLine(line);
        }
    }
    for (std::thread& worker : workers)
        worker.join();
    clearProgressLine();
    printSummary(jobs, results, skipped, secondsSinceStart(), threads);

    const Tally tally = tallyOf(results);
    if (tally.notDone)
        return kExitInterrupted;
    if (tally.notWritten)
        return kExitFailure;
    if (tally.badInput)
        return kExitBadInput;
    return kExitOk;
}

}  // namespace inkrig::cli
