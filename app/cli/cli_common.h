#pragma once

#include <QCommandLineParser>
#include <QString>

#include <chrono>

#include "inkrig/base/error.h"
#include "inkrig/geometry/build_model.h"
#include "inkrig/geometry/inflation_params.h"
#include "inkrig/io/outline_file.h"
#include "inkrig/rig/build_rig.h"

// What the commands share: inflation options, reading the input, messages.
namespace inkrig::cli {

/// Exit codes of the command line tool.
enum ExitCode : int {
    kExitOk = 0,
    kExitFailure = 1,   ///< the work could not be done (writing failed, internal error)
    kExitBadInput = 2,  ///< the input or the arguments are wrong; the message says how
};

/// The options of the outline → mesh stages (--mode, --spacing, --rings, --amount,
/// --no-prune, --keep-holes), added to a parser.
class InflationOptions {
public:
    explicit InflationOptions(QCommandLineParser& parser);
    /// The parameters, or a message for a usage error.
    std::expected<geometry::InflationParams, QString> read(const QCommandLineParser& parser) const;
    QString modeName(const QCommandLineParser& parser) const { return parser.value(m_mode); }

private:
    QCommandLineOption m_mode, m_spacing, m_rings, m_amount, m_noPrune, m_keepHoles;
};

/// The options of the rig stages (--sensitivity, --weights), added to a parser.
class RigOptions {
public:
    explicit RigOptions(QCommandLineParser& parser);
    /// The parameters, or a message for a usage error.
    std::expected<rig::RigParams, QString> read(const QCommandLineParser& parser) const;

private:
    QCommandLineOption m_sensitivity, m_weights;
};

/// --demo-motion, shared by `rig` and `new`.
QCommandLineOption demoMotionOption();

void printError(const Error& error);
void printWarnings(const Warnings& warnings);
void printWarnings(const std::vector<std::string>& warnings);
/// Prints "inkrig <command>: <message>" and a pointer to --help; returns kExitBadInput.
int usageError(const QString& command, const QString& message);

/// Parses `arguments` (after the command name), prints help and usage errors itself. Returns
/// the exit code to stop with, or nothing when the command should go on.
std::optional<int> parseCommandLine(QCommandLineParser& parser, const QString& command,
                                    const QString& synopsis, const QStringList& arguments);

/// The one positional input and the -o output of a command, or the exit code of a usage
/// error already printed. `example` names the output in the message ("out.obj").
struct InputOutput {
    QString input;
    QString output;
};
std::expected<InputOutput, int> inputAndOutput(const QCommandLineParser& parser,
                                               const QString& command,
                                               const QCommandLineOption& output,
                                               const QString& example);

/// An outline file, SVG or image read and inflated, with the time the inflation took.
struct LoadedModel {
    io::OutlineFile file;
    geometry::Model model;
    std::chrono::steady_clock::time_point start;  ///< when inflating began
};

/// Reads and inflates `path`, printing warnings; on failure prints the error and returns
/// kExitBadInput.
std::expected<LoadedModel, int> loadModel(const QString& path,
                                          const geometry::InflationParams& params);

/// Milliseconds since `start`.
double millisecondsSince(std::chrono::steady_clock::time_point start);

}  // namespace inkrig::cli
