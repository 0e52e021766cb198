#include "cli_common.h"

#include <cstdio>

#include "inkrig/document/document_files.h"
#include "inkrig/io/read_outlines.h"
#include "terminal_progress.h"

namespace inkrig::cli {

InflationOptions::InflationOptions(QCommandLineParser& parser)
    : m_mode("mode", "Inflation: smooth (default) or teddy (the paper's).", "mode", "smooth"),
      m_spacing("spacing",
                "Contour sample spacing in sketch units (default: 1.1% of each shape's size).",
                "S"),
      m_rings("rings", "Samples per quarter cross-section (default 4).", "N"),
      m_amount("amount", "Inflation height scale (default 1 = round).", "A"),
      m_noPrune("no-prune", "Keep every chordal-axis branch (no Teddy pruning)."),
      m_keepHoles("keep-holes", "Keep holes as tunnels instead of filling them.") {
    parser.addOptions({m_mode, m_spacing, m_rings, m_amount, m_noPrune, m_keepHoles});
}

std::expected<geometry::InflationParams, QString> InflationOptions::read(
    const QCommandLineParser& parser) const {
    geometry::InflationParams params;
    const QString mode = parser.value(m_mode);
    if (mode == "smooth")
        params.mode = geometry::InflationMode::Smooth;
    else if (mode == "teddy")
        params.mode = geometry::InflationMode::Teddy;
    else
        return std::unexpected("unknown --mode '" + mode + "': use smooth or teddy");
    bool ok = true;
    if (parser.isSet(m_spacing) &&
        !((params.spacing = parser.value(m_spacing).toDouble(&ok)) > 0 && ok))
        return std::unexpected("--spacing needs a positive number, got '" +
                               parser.value(m_spacing) + "'");
    if (parser.isSet(m_rings) && !((params.rings = parser.value(m_rings).toInt(&ok)), ok))
        return std::unexpected("--rings needs a whole number, got '" + parser.value(m_rings) + "'");
    if (parser.isSet(m_amount) && !((params.amount = parser.value(m_amount).toDouble(&ok)), ok))
        return std::unexpected("--amount needs a number, got '" + parser.value(m_amount) + "'");
    params.prune = !parser.isSet(m_noPrune);
    params.fillHoles = !parser.isSet(m_keepHoles);
    return params;
}

RigOptions::RigOptions(QCommandLineParser& parser)
    : m_sensitivity("sensitivity",
                    "Joint sensitivity: above 1 finds more joints, below 1 fewer (default 1, the "
                    "paper's rule).",
                    "S"),
      m_weights("weights",
                "Skin weights: heat (bone heat, the default), smooth (a falloff along the spine) "
                "or paper (the paper's rule).",
                "method", "heat") {
    parser.addOptions({m_sensitivity, m_weights});
}

std::expected<rig::RigParams, QString> RigOptions::read(const QCommandLineParser& parser) const {
    rig::RigParams params;
    bool ok = true;
    if (parser.isSet(m_sensitivity) &&
        !((params.joints.sensitivity = parser.value(m_sensitivity).toDouble(&ok)), ok))
        return std::unexpected("--sensitivity needs a number, got '" + parser.value(m_sensitivity) +
                               "'");
    const QString method = parser.value(m_weights);
    if (method == "heat")
        params.weights.method = rig::WeightMethod::Heat;
    else if (method == "smooth")
        params.weights.method = rig::WeightMethod::Smooth;
    else if (method == "paper")
        params.weights.method = rig::WeightMethod::Paper;
    else
        return std::unexpected("unknown --weights '" + method + "': use heat, smooth or paper");
    return params;
}

QCommandLineOption demoMotionOption() {
    return QCommandLineOption("demo-motion",
                              "Add a short clip that swings every joint within its limits.");
}

void printError(const Error& error) {
    clearProgressLine();
    std::fprintf(stderr, "inkrig: error: %s (%s)\n", error.message.c_str(),
                 std::string(errorCodeName(error.code)).c_str());
}

void printWarnings(const Warnings& warnings) {
    printWarnings(document::warningMessages(warnings));
}

void printWarnings(const std::vector<std::string>& warnings) {
    clearProgressLine();
    for (const std::string& warning : warnings)
        std::fprintf(stderr, "inkrig: warning: %s\n", warning.c_str());
}

int usageError(const QString& command, const QString& message) {
    std::fprintf(stderr, "inkrig %s: %s\nTry 'inkrig %s --help'.\n", qPrintable(command),
                 qPrintable(message), qPrintable(command));
    return kExitBadInput;
}

std::optional<int> parseCommandLine(QCommandLineParser& parser, const QString& command,
                                    const QString& synopsis, const QStringList& arguments) {
    parser.addHelpOption();
    if (!parser.parse(QStringList{"inkrig " + command} + arguments))
        return usageError(command, parser.errorText());
    if (parser.isSet("help")) {
        // Qt's first line names the program's path and the positional arguments alone.
        QString help = parser.helpText();
        help = "Usage: inkrig " + command + " [options] " + synopsis + help.mid(help.indexOf('\n'));
        std::fputs(qPrintable(help), stdout);
        return kExitOk;
    }
    return std::nullopt;
}

std::expected<InputOutput, int> inputAndOutput(const QCommandLineParser& parser,
                                               const QString& command,
                                               const QCommandLineOption& output,
                                               const QString& example) {
    const QStringList positional = parser.positionalArguments();
    if (positional.size() != 1)
        return std::unexpected(usageError(command, "expected one input file"));
    if (!parser.isSet(output))
        return std::unexpected(usageError(command, "missing the output file (-o " + example + ")"));
    return InputOutput{positional.front(), parser.value(output)};
}

std::expected<LoadedModel, int> loadModel(const QString& path,
                                          const geometry::InflationParams& params) {
    auto file = io::readOutlines(path);
    if (!file) {
        printError(file.error());
        return std::unexpected(kExitBadInput);
    }
    printWarnings(file->warnings);
    const auto start = std::chrono::steady_clock::now();
    auto model = geometry::buildModel(file->outlines, params);
    if (!model) {
        printError(model.error());
        return std::unexpected(kExitBadInput);
    }
    printWarnings(model->warnings);
    return LoadedModel{std::move(*file), std::move(*model), start};
}

double millisecondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

}  // namespace inkrig::cli
