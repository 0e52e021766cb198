#pragma once

#include <expected>
#include <optional>

#include <QCommandLineParser>
#include <QStringList>

#include "inkrig/anim/map_motion_to_skeleton.h"
#include "inkrig/anim/retarget_motion.h"
#include "inkrig/document/document.h"
#include "inkrig/plugins/plugin_registry.h"

namespace inkrig::cli {

/// The options of retargeting (--plane, --view, --keep-root, --respect-limits, --no-layering,
/// --slide-feet), added to a parser; shared by `retarget` and `batch --motion`.
class RetargetOptions {
public:
    explicit RetargetOptions(QCommandLineParser& parser);
    /// The parameters, or a message for a usage error.
    std::expected<anim::RetargetParams, QString> read(const QCommandLineParser& parser) const;

private:
    QCommandLineOption m_plane, m_view, m_keepRoot, m_respectLimits, m_noLayering, m_slideFeet;
};

/// Imports a motion clip through the plugins. Fails with PluginRegistry::importMotion()'s
/// errors; when no plugin loaded at all, the message names the folders searched.
Result<plugins::MotionImport> importMotionClip(const plugins::PluginRegistry& registry,
                                               const QString& clipPath);

/// What retargetOnto() did: the tally and the mapping it used.
struct Retargeted {
    anim::RetargetTally tally;
    anim::MotionMapping mapping;
};

/// Retargets `clip` (read from `clipPath`) onto the first skeleton of `doc`, one undo step
/// (Document::retargetMotion()), with `mapping` when given, else the automatic one
/// (anim::mapMotionToSkeleton()). Uses no shared state: documents on different threads may
/// retarget the same clip at once. Fails with EmptyInput when `input` (the document's file,
/// for the message) has no drawing, or with the mapping's or the retargeting's error.
Result<Retargeted> retargetOnto(document::Document& doc, const QString& input,
                                const anim::MotionClip& clip, const QString& clipPath,
                                const anim::RetargetParams& params,
                                std::optional<anim::MotionMapping> mapping = std::nullopt);

/// `inkrig retarget <input> <clip> -o <out.glb|out.inkrig> [options]`.
int runRetargetCommand(const QStringList& arguments);

}  // namespace inkrig::cli
