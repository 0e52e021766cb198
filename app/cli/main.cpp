// inkrig: the command-line tool for batch work.
#include <cstdio>
#include <exception>
#include <new>

#include <QFileInfo>
#include <QGuiApplication>

#include "batch_command.h"
#include "cli_common.h"
#include "inkrig/base/tune_allocator.h"
#include "inkrig/base/version.h"
#include "inkrig/plugins/plugin_registry.h"
#include "mesh_command.h"
#include "project_commands.h"
#include "qt_environment.h"
#include "retarget_command.h"
#include "rig_command.h"
#include "terminal_progress.h"
#include "version_text.h"

namespace {

void printUsage(std::FILE* to) {
    std::fputs(
        "Usage: inkrig <command> [options]\n"
        "Turns a sketched outline into a rigged, animated 3D character.\n"
        "\n"
        "Commands:\n"
        "  mesh <input> -o <out.obj|ply|stl|glb>     inflate an outline into a mesh\n"
        "  rig <input> -o <out.glb>                  inflate, rig and skin it; write glTF\n"
        "  new <input> -o <project.inkrig>           make a project from an outline\n"
        "  export <project> -o <out.glb>             export a project\n"
        "  info <project>                            describe a project\n"
        "  retarget <input> <clip.bvh> -o <out.glb|project.inkrig>\n"
        "                                            make a drawing perform a mocap clip\n"
        "  batch <folder or files...> -o <out dir>   rig many drawings on several threads\n"
        "\n"
        "Options:\n"
        "  -h, --help                                show this help\n"
        "  --version                                 show the version, the libraries' versions\n"
        "                                            and the motion plugins found\n"
        "\n"
        "Run 'inkrig <command> --help' for a command's options.\n",
        to);
}

// The version, the libraries' and the plugins found (and where), for bug reports.
void printVersion() {
    std::printf("inkrig %s\n", inkrig::kVersion);
    std::printf("libraries: %s\n", qPrintable(inkrig::coreLibraryVersions()));
    const inkrig::plugins::PluginRegistry registry;
    for (const QString& file : registry.loadedFiles())
        std::printf("plugin: %s\n", qPrintable(file));
    for (const inkrig::plugins::PluginFailure& failure : registry.failures())
        std::printf("plugin not loaded: %s\n", qPrintable(failure.message));
    if (registry.loadedFiles().isEmpty())
        std::printf("plugins: none found in %s\n", qPrintable(registry.searchPaths().join(", ")));
}

}  // namespace

int main(int argc, char** argv) {
    inkrig::keepFreedMemoryForReuse();
    // Reading SVG drawings renders them (text needs a QGuiApplication for its fonts); the
    // tool never opens a window, so the offscreen platform does.
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    inkrig::ensureRuntimeDirectory();
    QString command;
    QStringList arguments;
    try {
        QGuiApplication app(argc, argv);
        const inkrig::cli::TerminalProgress progress;
        arguments = app.arguments().mid(1);
        if (arguments.isEmpty()) {
            printUsage(stderr);
            return inkrig::cli::kExitBadInput;
        }
        command = arguments.takeFirst();
        if (command == "mesh")
            return inkrig::cli::runMeshCommand(arguments);
        if (command == "rig")
            return inkrig::cli::runRigCommand(arguments);
        if (command == "new")
            return inkrig::cli::runNewCommand(arguments);
        if (command == "export")
            return inkrig::cli::runExportCommand(arguments);
        if (command == "info")
            return inkrig::cli::runInfoCommand(arguments);
        if (command == "retarget")
            return inkrig::cli::runRetargetCommand(arguments);
        if (command == "batch")
            return inkrig::cli::runBatchCommand(arguments);
        if (command == "--version" || command == "version") {
            printVersion();
            return inkrig::cli::kExitOk;
        }
        if (command == "--help" || command == "-h" || command == "help") {
            printUsage(stdout);
            return inkrig::cli::kExitOk;
        }
        std::fprintf(stderr, "inkrig: unknown command '%s'\n\n", qPrintable(command));
        printUsage(stderr);
        return inkrig::cli::kExitBadInput;
    } catch (const std::bad_alloc&) {
        inkrig::cli::clearProgressLine();
        // What the input asked for does not fit in memory: the input's fault, not ours, and
        // nothing was written (every writer replaces its file only once it is complete).
        QStringList inputs;
        for (const QString& argument : arguments)
            if (!argument.startsWith('-') && QFileInfo::exists(argument))
                inputs << argument;
        std::fprintf(stderr, "inkrig %s: too large: %s needs more memory than there is\n",
                     qPrintable(command),
                     inputs.isEmpty() ? "the work" : qPrintable(inputs.join(", ")));
        return inkrig::cli::kExitBadInput;
    } catch (const std::exception& e) {
        inkrig::cli::clearProgressLine();
        std::fprintf(stderr, "inkrig: internal error: %s\n", e.what());
        return inkrig::cli::kExitFailure;
    }
}
