#include "retarget_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <QCommandLineParser>
#include <QFileInfo>

#include "cli_common.h"
#include "inkrig/anim/find_body_plan.h"
#include "inkrig/anim/map_motion_to_skeleton.h"
#include "inkrig/anim/measure_interpenetration.h"
#include "inkrig/anim/measure_retarget_quality.h"
#include "inkrig/document/document_files.h"
#include "inkrig/document/project_file.h"
#include "inkrig/plugins/plugin_registry.h"
#include "project_commands.h"

namespace inkrig::cli {
namespace {

const char* kCommand = "retarget";

void printMapping(const anim::MotionMapping& mapping, const rig::Skeleton& skeleton,
                  const anim::MotionClip& clip) {
    const anim::BodyPlan body = anim::findBodyPlan(skeleton, mapping.legRoles);
    std::printf("body plan        %s: %s\n", std::string(anim::bodyPlanName(body.kind)).c_str(),
                body.reason.c_str());
    if (const std::string legs = anim::describeLegs(body, skeleton); !legs.empty())
        std::printf("  legs           %s\n", legs.c_str());
    std::printf("mapping          %zu of %zu joints follow the motion\n", mapping.joints.size(),
                skeleton.joints.size());
    for (const anim::MappedJoint& m : mapping.joints)
        std::printf("  %-16s <- %s%s%s%s%s\n", m.joint.c_str(), m.motionJoint.c_str(),
                    m.motionEndJoint.empty() ? "" : " -> ", m.motionEndJoint.c_str(),
                    m.mirrored ? " (mirrored)" : "", m.relative ? " (relative)" : "");
    const auto chains = anim::findMotionChains(clip);
    if (chains && !body.legs.empty() && !chains->find(anim::ChainKind::LeftLeg) &&
        !chains->find(anim::ChainKind::RightLeg))
        std::printf(
            "note             the clip has no legs (an upper-body clip): the drawing's %zu "
            "leg%s stay at rest\n",
            body.legs.size(), body.legs.size() == 1 ? "" : "s");
}

}  // namespace

RetargetOptions::RetargetOptions(QCommandLineParser& parser)
    : m_plane("plane",
              "sketch (default): the motion stays in the drawing's plane; 3d: it keeps depth.",
              "sketch|3d", "sketch"),
      m_view("view",
             "Sketch plane: auto (default: the view in which the limbs move most), front (the "
             "performer faces the viewer) or side (faces right: a walk crosses the drawing).",
             "auto|front|side", "auto"),
      m_keepRoot("keep-root", "Keep the root where it is drawn (no root motion)."),
      m_respectLimits(
          "respect-limits",
          "Hold the joint limits guessed from the drawing too (by default retargeting follows "
          "the performer's range; limits set by hand always hold)."),
      m_noLayering(
          "no-layering",
          "Sketch plane: leave every limb in the plane, even where it crosses the body (by "
          "default it passes in front of or behind it)."),
      m_slideFeet("slide-feet",
                  "Let feet slide as the transferred angles put them (by default a foot that is "
                  "down in the clip stays where it was put down).") {
    parser.addOptions({m_plane, m_view, m_keepRoot, m_respectLimits, m_noLayering, m_slideFeet});
}

std::expected<anim::RetargetParams, QString> RetargetOptions::read(
    const QCommandLineParser& parser) const {
    anim::RetargetParams params;
    if (parser.value(m_plane) == "3d")
        params.plane = anim::RetargetPlane::Full3D;
    else if (parser.value(m_plane) != "sketch")
        return std::unexpected("--plane is sketch or 3d, not '" + parser.value(m_plane) + "'");
    params.moveRoot = !parser.isSet(m_keepRoot);
    params.respectGuessedLimits = parser.isSet(m_respectLimits);
    params.layerLimbs = !parser.isSet(m_noLayering);
    params.plantFeet = !parser.isSet(m_slideFeet);
    if (parser.value(m_view) == "front")
        params.view = anim::SketchView::Front;
    else if (parser.value(m_view) == "side")
        params.view = anim::SketchView::Side;
    else if (parser.value(m_view) != "auto")
        return std::unexpected("--view is auto, front or side, not '" + parser.value(m_view) + "'");
    return params;
}

Result<plugins::MotionImport> importMotionClip(const plugins::PluginRegistry& registry,
                                               const QString& clipPath) {
    auto imported = registry.importMotion(clipPath);
    if (!imported && imported.error().code == ErrorCode::UnsupportedFormat &&
        registry.motionImporters().empty())
        return fail(ErrorCode::UnsupportedFormat,
                    imported.error().message + " (no motion plugin was found in " +
                        registry.searchPaths().join(", ").toStdString() + ")");
    return imported;
}

Result<Retargeted> retargetOnto(document::Document& doc, const QString& input,
                                const anim::MotionClip& clip, const QString& clipPath,
                                const anim::RetargetParams& params,
                                std::optional<anim::MotionMapping> mapping) {
    if (doc.rigs().empty())
        return fail(ErrorCode::EmptyInput, input.toStdString() + " has no drawing to animate");
    document::MotionSource source;
    source.clipPath = QFileInfo(clipPath).absoluteFilePath().toStdString();
    source.params = params;
    if (mapping && (!mapping->joints.empty() || mapping->legRoles.empty())) {
        source.mapping = std::move(*mapping);
    } else {
        // No mapping, or only the legs' roles (and views): the automatic one, with them.
        anim::MappingParams mappingParams;
        if (mapping)
            mappingParams.legRoles = mapping->legRoles;
        auto automatic =
            anim::mapMotionToSkeleton(clip, doc.rigs().front().skeleton, mappingParams);
        if (!automatic)
            return std::unexpected(automatic.error());
        if (mapping)
            automatic->views = mapping->views;
        source.mapping = std::move(*automatic);
    }
    Retargeted retargeted;
    retargeted.mapping = source.mapping;
    auto tally = doc.retargetMotion(clip, std::move(source));
    if (!tally)
        return std::unexpected(tally.error());
    retargeted.tally = std::move(*tally);
    return retargeted;
}

int runRetargetCommand(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Retargets a motion-capture clip onto a drawn character: the clip's chains (spine,\n"
        "head, arms, legs, tail) are matched to the character's limbs by topology and by their\n"
        "direction in the drawing (or taken from --mapping), and the motion is baked into a key\n"
        "at every frame. The input is an outline file, SVG or image, or an .inkrig project; the\n"
        "output is a rigged, animated .glb or a project with the animation on its timeline.");
    parser.addPositionalArgument("input", "Outline file, SVG, image or .inkrig project.");
    parser.addPositionalArgument("clip", "Motion file (BVH, or a format a plugin adds).");
    const QCommandLineOption output({"o", "output"}, "The .glb or .inkrig to write.", "file");
    const QCommandLineOption mapping("mapping", "Take the mapping from this file (see README).",
                                     "map.json");
    const QCommandLineOption writeMapping(
        "write-mapping", "Also write the mapping used, to edit and pass back with --mapping.",
        "map.json");
    const QCommandLineOption legRole(
        "leg-role",
        "Give a leg its role by hand, by its top joint: front or hind (a four-legged plan), left "
        "or right (many legs); repeat for each leg. The automatic mapping follows them.",
        "joint=role");
    parser.addOptions({output, mapping, writeMapping, legRole});
    const RetargetOptions retargetOptions(parser);
    const RigOptions rigOptions(parser);
    const InflationOptions inflation(parser);
    if (auto done =
            parseCommandLine(parser, kCommand, "<input> <clip> -o <out.glb|out.inkrig>", arguments))
        return *done;
    const QStringList positional = parser.positionalArguments();
    if (positional.size() != 2)
        return usageError(kCommand, "give an input and a motion clip, got " +
                                        QString::number(positional.size()) + " file(s)");
    if (!parser.isSet(output))
        return usageError(kCommand, "no output given (-o out.glb)");
    const QString outputPath = parser.value(output);
    const QString outputSuffix = QFileInfo(outputPath).suffix().toLower();
    if (outputSuffix != "glb" && outputSuffix != "inkrig")
        return usageError(kCommand, "cannot write '" + outputPath + "': use .glb or .inkrig");
    const auto retargetParams = retargetOptions.read(parser);
    if (!retargetParams)
        return usageError(kCommand, retargetParams.error());
    const anim::RetargetParams& params = *retargetParams;

    // The character.
    const auto start = std::chrono::steady_clock::now();
    document::Document doc;
    const QString input = positional[0];
    if (QFileInfo(input).suffix().toLower() == "inkrig") {
        if (auto opened = openProject(doc, input); !opened)
            return opened.error();
    } else {
        const auto inflationParams = inflation.read(parser);
        if (!inflationParams)
            return usageError(kCommand, inflationParams.error());
        const auto rigParams = rigOptions.read(parser);
        if (!rigParams)
            return usageError(kCommand, rigParams.error());
        if (auto opened = openOutlines(doc, input, *inflationParams, *rigParams); !opened)
            return opened.error();
    }

    // The motion, through the plugins.
    const plugins::PluginRegistry registry;
    for (const plugins::PluginFailure& failure : registry.failures())
        std::fprintf(stderr, "inkrig: warning: plugin not loaded: %s\n",
                     qPrintable(failure.message));
    const QString clipPath = positional[1];
    auto imported = importMotionClip(registry, clipPath);
    if (!imported) {
        printError(imported.error());
        return kExitBadInput;
    }
    for (const std::string& warning : imported->warnings)
        std::fprintf(stderr, "inkrig: warning: %s: %s\n",
                     qPrintable(QFileInfo(clipPath).fileName()), warning.c_str());
    const anim::MotionClip& clip = imported->clip;

    std::optional<anim::MotionMapping> givenMapping;
    if (parser.isSet(legRole) && parser.isSet(mapping))
        return usageError(kCommand,
                          "give the legs' roles in the mapping file (\"legRoles\") or with "
                          "--leg-role, not both");
    if (parser.isSet(legRole)) {
        anim::MotionMapping roles;
        for (const QString& value : parser.values(legRole)) {
            const qsizetype equals = value.lastIndexOf('=');
            const QString role = equals < 0 ? QString() : value.mid(equals + 1);
            anim::LegRoleEdit edit;
            edit.joint = value.left(equals).toStdString();
            bool known = false;
            for (anim::LegRole r : anim::kLegRoles)
                if (role.toStdString() == anim::legRoleName(r)) {
                    edit.role = r;
                    known = true;
                }
            if (equals <= 0 || !known)
                return usageError(
                    kCommand, "--leg-role takes joint=front|hind|left|right, not '" + value + "'");
            roles.legRoles.push_back(std::move(edit));
        }
        givenMapping = std::move(roles);
    }
    if (parser.isSet(mapping)) {
        auto read = document::loadMotionMappingFile(parser.value(mapping));
        if (!read) {
            printError(read.error());
            return kExitBadInput;
        }
        givenMapping = std::move(*read);
    }
    auto retargeted = retargetOnto(doc, input, clip, clipPath, params, std::move(givenMapping));
    if (!retargeted) {
        printError(retargeted.error());
        return kExitBadInput;
    }
    const anim::RetargetTally* tally = &retargeted->tally;
    const anim::MotionMapping& used = retargeted->mapping;
    const rig::Skeleton& skeleton = doc.rigs().front().skeleton;
    const double milliseconds = millisecondsSince(start);
    const auto quality =
        anim::measureRetargetQuality(clip, skeleton, used, doc.animation(), params);

    if (outputSuffix == "glb") {
        if (auto written = document::exportState(doc.state(), outputPath); !written) {
            printError(written.error());
            return kExitFailure;
        }
    } else if (auto saved = doc.save(outputPath); !saved) {
        printError(saved.error());
        return kExitFailure;
    }
    if (parser.isSet(writeMapping))
        if (auto written = document::saveMotionMappingFile(used, parser.value(writeMapping));
            !written) {
            printError(written.error());
            return kExitFailure;
        }

    std::printf("character        %s: %zu joints\n", qPrintable(input), skeleton.joints.size());
    std::printf("motion           %s: %zu joints, %zu frames at %g fps (%.2f s)\n",
                qPrintable(clipPath), clip.joints.size(), clip.frameCount(), clip.framesPerSecond,
                clip.durationSeconds());
    printMapping(used, skeleton, clip);
    std::printf("retargeted       %zu frames, %zu joints moved, %zu at rest; plane %s\n",
                tally->frames, tally->mappedJoints, tally->unmappedJoints,
                params.plane == anim::RetargetPlane::Sketch ? "sketch" : "3d");
    if (params.plane == anim::RetargetPlane::Sketch) {
        const anim::SketchViewChoice& why = tally->viewChoice;
        std::printf("views            body %s, arms %s, legs %s\n",
                    std::string(anim::sketchViewName(tally->views[anim::LimbGroup::Body])).c_str(),
                    std::string(anim::sketchViewName(tally->views[anim::LimbGroup::Arms])).c_str(),
                    std::string(anim::sketchViewName(tally->views[anim::LimbGroup::Legs])).c_str());
        std::printf(
            "  because        the hips travel %.1f leg lengths; forward/side variance: arms "
            "%.3f/%.3f (reaching %.2f forward), legs %.3f/%.3f\n",
            why.travelLegLengths, why.arms.forwardVariance, why.arms.sideVariance,
            why.arms.meanForward, why.legs.forwardVariance, why.legs.sideVariance);
    }
    std::printf("limits           %zu samples clamped, %zu held (bone pointing at the viewer)\n",
                tally->clampedSamples, tally->heldSamples);
    if (params.plane == anim::RetargetPlane::Sketch)
        std::printf(
            "depth            %zu limb-frames turned out of the plane to pass the body "
            "(at most %.0f°), %zu folded joint-frames foreshortened\n",
            tally->layeredSamples, tally->maxLayerTiltDegrees, tally->foreshortenedSamples);
    if (params.plantFeet)
        std::printf(
            "feet             %zu footfalls held, %zu leg-frames planted (%zu out of reach)\n",
            tally->footfalls, tally->plantedSamples, tally->unreachedSamples);
    if (tally->wavedJoints > 0)
        std::printf(
            "wave             the performer's stride runs down the %s: %zu joints bent, "
            "one wavelength every %.2f s\n",
            tally->heldBase ? "stem from the top" : "chain", tally->wavedJoints,
            tally->wavePeriodSeconds);
    if (tally->heldBase)
        std::printf("base             held where it is drawn: the object stands on it\n");
    std::printf("root motion      x %.3g sketch units per motion unit\n", tally->rootScale);
    for (const std::string& note : tally->notes)
        std::fprintf(stderr, "inkrig: warning: %s\n", note.c_str());
    if (quality) {
        std::printf(
            "fidelity         limb direction against the performer's, as seen: "
            "%.1f° mean, %.1f° p90, %.0f%% within 30° (%zu limb-frames)\n",
            quality->overall.meanDegrees, quality->overall.p90Degrees,
            100.0 * quality->overall.within30, quality->overall.frames);
        for (const anim::LimbFidelity& limb : quality->limbs)
            std::printf("  %-16s %-10s %5.1f° mean, %5.1f° p90, %3.0f%% within 30°\n",
                        limb.joint.c_str(), std::string(anim::chainKindName(limb.chain)).c_str(),
                        limb.meanDegrees, limb.p90Degrees, 100.0 * limb.within30);
        std::printf(
            "bones            %.2f° mean from their targets (%.1f° max); foot sliding "
            "%.3g leg lengths/s over %zu contact samples\n",
            quality->meanTargetErrorDegrees, quality->maxTargetErrorDegrees,
            quality->footSlideLegsPerSecond, quality->contactSamples);
    }
    {
        // Limbs inside the body: up to about 300 frames of the clip.
        anim::InterpenetrationParams measure;
        const double frames = doc.animation().length * doc.animation().framesPerSecond + 1.0;
        measure.frameStride = std::max<size_t>(1, size_t(std::ceil(frames / 300.0)));
        const auto inside = anim::measureInterpenetration(
            doc.model().shapes.front().surface, doc.rigs().front(), doc.animation(), measure);
        if (inside) {
            std::printf(
                "inside the body  %.2f%% of %zu limb vertices at worst (t = %.2f s), "
                "%.2f%% mean, every %zu frames\n",
                100.0 * inside->worst, inside->limbVertices, inside->worstTime,
                100.0 * inside->mean, measure.frameStride);
            const auto limbs = anim::findCharacterLimbs(skeleton);
            for (size_t l = 0; l < limbs.size() && l < inside->limbWorst.size(); ++l)
                std::printf("  %-16s %.2f%% at worst (t = %.2f s)\n",
                            skeleton.joints[size_t(limbs[l].joints.front())].name.c_str(),
                            100.0 * inside->limbWorst[l], inside->limbWorstTime[l]);
        }
    }
    std::printf("time             %.1f ms (input to keys)\n", milliseconds);
    std::printf("wrote            %s\n", qPrintable(outputPath));
    if (parser.isSet(writeMapping))
        std::printf("wrote            %s\n", qPrintable(parser.value(writeMapping)));
    return kExitOk;
}

}  // namespace inkrig::cli
