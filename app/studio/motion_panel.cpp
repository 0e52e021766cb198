#include "motion_panel.h"

#include <algorithm>
#include <cmath>

#include <QCheckBox>
#include <QComboBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QVBoxLayout>

#include "command_runner.h"
#include "inkrig/anim/find_body_plan.h"
#include "inkrig/anim/map_motion_to_skeleton.h"
#include "inkrig/anim/performer_view.h"
#include "inkrig/plugins/plugin_registry.h"

namespace inkrig::studio {

namespace {

enum Column {
    kJointColumn,
    kFollowsColumn,
    kTowardsColumn,
    kMirrorColumn,
    kRelativeColumn,
    kLegRoleColumn,
    kColumns
};

// Whether mocap joint `joint` lies below `ancestor`.
bool descends(const anim::MotionClip& clip, int joint, int ancestor) {
    for (int j = clip.joints[joint].parent; j >= 0; j = clip.joints[j].parent)
        if (j == ancestor)
            return true;
    return false;
}

MotionPlaneChoice planeChoiceOf(const anim::RetargetParams& params) {
    if (params.plane == anim::RetargetPlane::Full3D)
        return MotionPlaneChoice::Full3D;
    return params.view == anim::SketchView::Front  ? MotionPlaneChoice::SketchFront
           : params.view == anim::SketchView::Side ? MotionPlaneChoice::SketchSide
                                                   : MotionPlaneChoice::SketchAuto;
}

int motionJointIndex(const anim::MotionClip& clip, const std::string& name) {
    for (size_t j = 0; j < clip.joints.size(); ++j)
        if (clip.joints[j].name == name)
            return int(j);
    return -1;
}

}  // namespace

MotionPanel::MotionPanel(document::Document& document, CommandRunner& runner,
                         const plugins::PluginRegistry& plugins, QWidget* parent)
    : QWidget(parent), m_document(document), m_runner(runner), m_plugins(plugins) {
    auto* layout = new QVBoxLayout(this);
    m_info =
        new QLabel(tr("No motion loaded: File ▸ Import Motion, or drop a motion file "
                      "on the window."));
    m_info->setWordWrap(true);
    m_info->setObjectName("motionInfo");
    layout->addWidget(m_info);
    auto* form = new QFormLayout;
    m_plane = new QComboBox;
    m_plane->setObjectName("motionPlane");
    m_plane->addItem(tr("Sketch plane, the view it moves most in"),
                     int(MotionPlaneChoice::SketchAuto));
    m_plane->addItem(tr("Sketch plane, seen from the front"), int(MotionPlaneChoice::SketchFront));
    m_plane->addItem(tr("Sketch plane, seen from the side"), int(MotionPlaneChoice::SketchSide));
    m_plane->addItem(tr("Full 3D"), int(MotionPlaneChoice::Full3D));
    m_plane->setToolTip(
        tr("A drawn character is flat: in the sketch plane its bones never turn "
           "towards the viewer"));
    form->addRow(tr("Motion"), m_plane);
    // Each limb group's view, chosen automatically or by hand.
    for (anim::LimbGroup group : anim::kLimbGroups) {
        auto* box = new QComboBox;
        box->setObjectName(QString("view-%1").arg(
            QString::fromStdString(std::string(anim::limbGroupName(group)))));
        box->addItem(tr("Auto"), int(anim::SketchView::Auto));
        box->addItem(tr("Front"), int(anim::SketchView::Front));
        box->addItem(tr("Side"), int(anim::SketchView::Side));
        box->setToolTip(tr("The view the drawing shows this group of limbs from"));
        box->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        box->setMinimumContentsLength(8);
        form->addRow(group == anim::LimbGroup::Body   ? tr("Body seen from")
                     : group == anim::LimbGroup::Arms ? tr("Arms seen from")
                                                      : tr("Legs seen from"),
                     box);
        m_groupViews[size_t(group)] = box;
        connect(box, &QComboBox::currentIndexChanged, this, [this, group, box] {
            if (m_rebuilding)
                return;
            m_mapping.views[group] = anim::SketchView(box->currentData().toInt());
            m_mappingEdited = true;
            preparePreview();
            emit previewChanged();
        });
    }
    m_moveRoot = new QCheckBox(tr("Move the root (scaled by leg length)"));
    m_moveRoot->setChecked(true);
    form->addRow(QString(), m_moveRoot);
    m_layer = new QCheckBox(tr("Limbs pass the body"));
    m_layer->setToolTip(
        tr("Limbs that cross the body in the drawing pass in front of or behind "
           "it, as the performer's do, instead of sinking into it"));
    m_layer->setChecked(true);
    form->addRow(QString(), m_layer);
    m_plantFeet = new QCheckBox(tr("Feet stay planted"));
    m_plantFeet->setToolTip(
        tr("A foot that is down in the clip stays where it was put down (the "
           "hip and the knee bend to keep it there) instead of sliding"));
    m_plantFeet->setChecked(true);
    form->addRow(QString(), m_plantFeet);
    m_respectLimits = new QCheckBox(tr("Hold guessed limits"));
    m_respectLimits->setToolTip(
        tr("Hold the joint limits guessed from the drawing. Off: the "
           "character follows the performer's range; limits set by hand "
           "always hold"));
    form->addRow(QString(), m_respectLimits);
    m_preview = new QCheckBox(tr("Show the clip beside the character"));
    m_preview->setChecked(true);
    form->addRow(QString(), m_preview);
    layout->addLayout(form);

    m_table = new QTableWidget(0, kColumns);
    m_table->setHorizontalHeaderLabels(
        {tr("Joint"), tr("Follows"), tr("Towards"), tr("Mirror"), tr("Relative"), tr("Leg role")});
    m_table->horizontalHeaderItem(kLegRoleColumn)
        ->setToolTip(tr("A leg's role by hand, on its top joint, where the body plan guessed "
                        "wrong or missed the leg: the automatic mapping is made again with it"));
    m_table->horizontalHeaderItem(kRelativeColumn)
        ->setToolTip(tr("Off: the bone points where the mocap bone points. On: it turns as the "
                        "mocap bone turns, keeping the angle it was drawn at."));
    m_table->verticalHeader()->hide();
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->setSelectionMode(QAbstractItemView::NoSelection);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setMinimumHeight(60);
    layout->addWidget(m_table, 1);

    auto* buttons = new QHBoxLayout;
    auto* automatic = new QPushButton(tr("Map Automatically"));
    m_retarget = new QPushButton(tr("Retarget"));
    m_retarget->setDefault(true);
    buttons->addWidget(automatic);
    buttons->addStretch();
    buttons->addWidget(m_retarget);
    layout->addLayout(buttons);

    connect(automatic, &QPushButton::clicked, this, &MotionPanel::resetMapping);
    connect(m_retarget, &QPushButton::clicked, this, &MotionPanel::retarget);
    connect(m_preview, &QCheckBox::toggled, this, &MotionPanel::previewChanged);
    connect(m_plane, &QComboBox::currentIndexChanged, this, [this] {
        preparePreview();
        emit previewChanged();
    });
    connect(&m_document, &document::Document::changed, this, &MotionPanel::documentChanged);
    adoptDocumentSource();
    rebuildTable();
}

Result<void> MotionPanel::loadMotion(const QString& path) {
    auto imported = m_plugins.importMotion(path);
    if (!imported)
        return std::unexpected(imported.error());
    if (auto chains = anim::findMotionChains(imported->clip); !chains)
        return std::unexpected(chains.error());
    m_clip = std::move(imported->clip);
    preparePreview();
    m_path = path;
    m_mappingEdited = false;
    resetMapping();
    showClipInfo();
    for (const std::string& warning : imported->warnings)
        emit statusMessage(QFileInfo(path).fileName() + ": " + QString::fromStdString(warning));
    emit previewChanged();
    return {};
}

void MotionPanel::preparePreview() {
    m_view.reset();
    m_placement.reset();
    if (!m_clip || m_document.rigs().empty())
        return;
    // The figure moves as the retargeting will see it: standing, facing forward, each group of
    // limbs in its view.
    auto view =
        anim::PerformerView::of(*m_clip, m_document.rigs().front().skeleton, m_mapping, params());
    if (!view)
        return;
    m_view = std::move(*view);
    for (anim::LimbGroup group : anim::kLimbGroups) {
        // "Auto" says what it chose.
        QComboBox* box = m_groupViews[size_t(group)];
        const QSignalBlocker blocker(box);
        box->setItemText(0, tr("Auto (%1)").arg(viewText(m_view->choice().views[group])));
    }
    placePreview();
}

QString MotionPanel::viewText(anim::SketchView view) {
    return view == anim::SketchView::Side ? tr("side") : tr("front");
}

void MotionPanel::showClipInfo() {
    if (!m_clip)
        return;
    QString text = tr("<b>%1</b>: %2 joints, %3 frames at %4 fps (%5 s)")
                       .arg(QFileInfo(m_path).fileName().toHtmlEscaped())
                       .arg(m_clip->joints.size())
                       .arg(m_clip->frameCount())
                       .arg(m_clip->framesPerSecond, 0, 'g', 4)
                       .arg(m_clip->durationSeconds(), 0, 'f', 2);
    // How the drawing stands decides how the clip reaches it (anim::findBodyPlan()).
    if (!m_document.rigs().empty()) {
        const anim::BodyPlan body = bodyPlan();
        text += tr("<br>Body plan: <b>%1</b> (%2)")
                    .arg(QString::fromUtf8(anim::bodyPlanName(body.kind).data(),
                                           qsizetype(anim::bodyPlanName(body.kind).size())),
                         QString::fromStdString(body.reason).toHtmlEscaped());
        const std::string legs = anim::describeLegs(body, m_document.rigs().front().skeleton);
        if (!legs.empty())
            text += tr("<br>Legs: %1").arg(QString::fromStdString(legs).toHtmlEscaped());
    }
    m_info->setText(text);
}

void MotionPanel::resetMapping() {
    m_mappingEdited = false;
    // The legs' roles are the drawing's, not the clip's: they stay.
    anim::MappingParams params;
    params.legRoles = m_mapping.legRoles;
    m_mapping = {};
    if (m_clip && !m_document.rigs().empty()) {
        auto mapping =
            anim::mapMotionToSkeleton(*m_clip, m_document.rigs().front().skeleton, params);
        if (!mapping && !params.legRoles.empty()) {
            // Roles that no longer apply (the drawing changed): the plan as found.
            emit statusMessage(tr("The legs' roles were dropped: %1")
                                   .arg(QString::fromStdString(mapping.error().message)));
            mapping = anim::mapMotionToSkeleton(*m_clip, m_document.rigs().front().skeleton);
        }
        if (mapping) {
            m_mapping = std::move(*mapping);
        } else {
            emit statusMessage(tr("No automatic mapping: %1")
                                   .arg(QString::fromStdString(mapping.error().message)));
        }
    }
    preparePreview();
    rebuildTable();
    showClipInfo();
}

anim::BodyPlan MotionPanel::bodyPlan() const {
    if (m_document.rigs().empty())
        return {};
    return anim::findBodyPlan(m_document.rigs().front().skeleton, m_mapping.legRoles);
}

bool MotionPanel::setLegRole(const std::string& joint, std::optional<anim::LegRole> role) {
    std::vector<anim::LegRoleEdit> roles = m_mapping.legRoles;
    std::erase_if(roles, [&](const anim::LegRoleEdit& r) { return r.joint == joint; });
    if (role)
        roles.push_back({joint, *role});
    if (!m_document.rigs().empty())
        if (auto plan = anim::applyLegRoles(anim::findBodyPlan(m_document.rigs().front().skeleton),
                                            m_document.rigs().front().skeleton, roles);
            !plan) {
            emit statusMessage(
                tr("Leg role refused: %1").arg(QString::fromStdString(plan.error().message)));
            rebuildTable();  // the box shows the role as it was
            return false;
        }
    m_mapping.legRoles = std::move(roles);
    resetMapping();
    emit previewChanged();
    return true;
}

void MotionPanel::setMappingEntry(const std::string& joint,
                                  std::optional<anim::MappedJoint> entry) {
    auto& joints = m_mapping.joints;
    const auto it =
        std::ranges::find_if(joints, [&](const anim::MappedJoint& m) { return m.joint == joint; });
    if (entry) {
        entry->joint = joint;
        if (it != joints.end())
            *it = *entry;
        else
            joints.push_back(*entry);
    } else if (it != joints.end()) {
        joints.erase(it);
    }
    m_mappingEdited = true;
    rebuildTable();
}

void MotionPanel::adoptDocumentSource() {
    // A project keeps the mapping it was retargeted with: show it, and the clip when its file
    // is still there.
    const document::MotionSource& source = m_document.motionSource();
    if (source.empty())
        return;
    const QString path = QString::fromStdString(source.clipPath);
    if ((!m_clip || m_path != path) && QFileInfo::exists(path))
        (void)loadMotion(path);
    m_mapping = source.mapping;
    m_mappingEdited = true;
    const QSignalBlocker a(m_plane), b(m_moveRoot);
    m_plane->setCurrentIndex(m_plane->findData(int(planeChoiceOf(source.params))));
    m_moveRoot->setChecked(source.params.moveRoot);
    {
        const QSignalBlocker c(m_layer), d(m_respectLimits), e(m_plantFeet);
        m_layer->setChecked(source.params.layerLimbs);
        m_plantFeet->setChecked(source.params.plantFeet);
        m_respectLimits->setChecked(source.params.respectGuessedLimits);
    }
    preparePreview();
    rebuildTable();
    showClipInfo();  // the body plan with the source's leg roles
    emit previewChanged();
}

void MotionPanel::documentChanged(document::Changes changes) {
    if (changes & document::Change::Motion)
        adoptDocumentSource();
    if (changes & document::Change::Skeleton) {
        // New joints: an automatic mapping follows them; an edited one keeps its entries.
        if (m_mappingEdited)
            rebuildTable();
        else
            resetMapping();
    }
    if (changes & document::Change::Surface)
        placePreview();
    if (changes & (document::Change::Surface | document::Change::Skeleton))
        emit previewChanged();
}

void MotionPanel::rebuildTable() {
    m_rebuilding = true;
    for (anim::LimbGroup group : anim::kLimbGroups) {
        const anim::SketchView view = m_mapping.views[group];
        QComboBox* box = m_groupViews[size_t(group)];
        box->setCurrentIndex(box->findData(int(view)));
    }
    m_table->setRowCount(0);
    const auto& rigs = m_document.rigs();
    m_retarget->setEnabled(m_clip && !rigs.empty());
    if (rigs.empty()) {
        m_rebuilding = false;
        return;
    }
    const auto& joints = rigs.front().skeleton.joints;
    m_table->setRowCount(int(joints.size()));
    for (int row = 0; row < int(joints.size()); ++row) {
        const std::string& name = joints[row].name;
        m_table->setItem(row, kJointColumn, new QTableWidgetItem(QString::fromStdString(name)));
        const anim::MappedJoint* entry = m_mapping.find(name);
        auto* follows = new QComboBox;
        auto* towards = new QComboBox;
        auto* mirror = new QCheckBox;
        auto* relative = new QCheckBox;
        follows->addItem(tr("(rest)"), -1);
        if (m_clip)
            for (int j = 0; j < int(m_clip->joints.size()); ++j)
                if (!m_clip->joints[j].endSite)
                    follows->addItem(QString::fromStdString(m_clip->joints[j].name), j);
        const int from = entry && m_clip ? motionJointIndex(*m_clip, entry->motionJoint) : -1;
        follows->setCurrentIndex(std::max(0, follows->findData(from)));
        const bool root = joints[row].parent < 0;
        if (from >= 0 && !root) {
            for (int j = from + 1; j < int(m_clip->joints.size()); ++j)
                if (descends(*m_clip, j, from))
                    towards->addItem(QString::fromStdString(m_clip->joints[j].name), j);
            towards->setCurrentIndex(
                std::max(0, towards->findData(motionJointIndex(*m_clip, entry->motionEndJoint))));
        }
        towards->setEnabled(from >= 0 && !root);
        mirror->setChecked(entry && entry->mirrored);
        mirror->setEnabled(from >= 0 && !root);
        relative->setChecked(entry && entry->relative);
        relative->setEnabled(from >= 0 && !root);
        m_table->setCellWidget(row, kFollowsColumn, follows);
        m_table->setCellWidget(row, kTowardsColumn, towards);
        m_table->setCellWidget(row, kMirrorColumn, mirror);
        m_table->setCellWidget(row, kRelativeColumn, relative);
        auto* legRole = new QComboBox;
        legRole->addItem(tr("as found"), -1);
        for (anim::LegRole r : anim::kLegRoles)
            legRole->addItem(QString::fromUtf8(anim::legRoleName(r).data(),
                                               qsizetype(anim::legRoleName(r).size())),
                             int(r));
        const auto given = std::ranges::find(m_mapping.legRoles, name, &anim::LegRoleEdit::joint);
        legRole->setCurrentIndex(
            given == m_mapping.legRoles.end() ? 0 : legRole->findData(int(given->role)));
        legRole->setEnabled(!root);
        m_table->setCellWidget(row, kLegRoleColumn, legRole);
        connect(legRole, &QComboBox::currentIndexChanged, this, [this, name, legRole] {
            if (m_rebuilding)
                return;
            const int role = legRole->currentData().toInt();
            // Queued: the table is rebuilt, and this box with it.
            QMetaObject::invokeMethod(
                this,
                [this, name, role] {
                    setLegRole(name, role < 0 ? std::nullopt
                                              : std::optional<anim::LegRole>(anim::LegRole(role)));
                },
                Qt::QueuedConnection);
        });

        // A change in a row becomes that joint's entry.
        auto apply = [this, name, follows, towards, mirror, relative, root](bool newStart) {
            if (m_rebuilding || !m_clip)
                return;
            const int start = follows->currentData().toInt();
            if (start < 0) {
                setMappingEntry(name, std::nullopt);
                return;
            }
            anim::MappedJoint mapped;
            mapped.motionJoint = m_clip->joints[start].name;
            if (!root) {
                int end = newStart ? -1 : towards->currentData().toInt();
                if (end < 0)  // towards its first child (or End Site)
                    for (int j = start + 1; j < int(m_clip->joints.size()) && end < 0; ++j)
                        if (m_clip->joints[j].parent == start)
                            end = j;
                if (end >= 0)
                    mapped.motionEndJoint = m_clip->joints[end].name;
                mapped.mirrored = mirror->isChecked();
                mapped.relative = relative->isChecked();
            }
            setMappingEntry(name, mapped);
        };
        connect(follows, &QComboBox::currentIndexChanged, this, [apply] { apply(true); });
        connect(towards, &QComboBox::currentIndexChanged, this, [apply] { apply(false); });
        connect(mirror, &QCheckBox::toggled, this, [apply] { apply(false); });
        connect(relative, &QCheckBox::toggled, this, [apply] { apply(false); });
    }
    m_rebuilding = false;
}

anim::RetargetParams MotionPanel::params() const {
    anim::RetargetParams params;
    const auto choice = MotionPlaneChoice(m_plane->currentData().toInt());
    params.plane = choice == MotionPlaneChoice::Full3D ? anim::RetargetPlane::Full3D
                                                       : anim::RetargetPlane::Sketch;
    params.view = choice == MotionPlaneChoice::SketchFront  ? anim::SketchView::Front
                  : choice == MotionPlaneChoice::SketchSide ? anim::SketchView::Side
                                                            : anim::SketchView::Auto;
    params.moveRoot = m_moveRoot->isChecked();
    params.layerLimbs = m_layer->isChecked();
    params.plantFeet = m_plantFeet->isChecked();
    params.respectGuessedLimits = m_respectLimits->isChecked();
    return params;
}

bool MotionPanel::retarget() {
    if (!m_clip) {
        emit statusMessage(tr("Import a motion first (File ▸ Import Motion)"));
        return false;
    }
    document::MotionSource source;
    source.clipPath = m_path.toStdString();
    source.mapping = m_mapping;
    source.params = params();
    const bool inSketchPlane = source.params.plane == anim::RetargetPlane::Sketch;
    std::optional<anim::RetargetTally> tally;
    const bool done = m_runner.run(tr("Retarget"), [&]() -> Result<void> {
        auto result = m_document.retargetMotion(*m_clip, std::move(source));
        if (!result)
            return std::unexpected(result.error());
        tally = std::move(*result);
        return {};
    });
    if (done && tally) {
        QString text = tr("Retargeted %1 frames: %2 joints follow the motion, %3 stay at rest")
                           .arg(tally->frames)
                           .arg(tally->mappedJoints)
                           .arg(tally->unmappedJoints);
        if (inSketchPlane)
            text += tr(" (body %1, arms %2, legs %3)")
                        .arg(viewText(tally->views[anim::LimbGroup::Body]),
                             viewText(tally->views[anim::LimbGroup::Arms]),
                             viewText(tally->views[anim::LimbGroup::Legs]));
        if (tally->layeredSamples > 0)
            text += tr("; %1 limb-frames kept out of the body").arg(tally->layeredSamples);
        if (tally->plantedSamples > 0)
            text += tr("; %1 footfalls held in place").arg(tally->footfalls);
        if (tally->clampedSamples > 0)
            text += tr("; %1 samples held at a joint's limits").arg(tally->clampedSamples);
        if (!tally->notes.empty())
            text += tr("; %1").arg(QString::fromStdString(tally->notes.front()));
        emit statusMessage(text);
    }
    return done;
}

bool MotionPanel::previewShown() const {
    return m_view && m_preview->isChecked() && !m_document.model().shapes.empty();
}

void MotionPanel::placePreview() {
    m_placement.reset();
    if (!m_view || m_view->frameCount() == 0 || m_document.model().shapes.empty() ||
        m_document.rigs().empty())
        return;
    // The character's box in the sketch plane.
    double minX = 1e300, maxX = -1e300, minY = 1e300, maxY = -1e300;
    for (const auto& shape : m_document.model().shapes)
        for (const auto& p : shape.surface.positions) {
            minX = std::min(minX, p.x());
            maxX = std::max(maxX, p.x());
            minY = std::min(minY, p.y());
            maxY = std::max(maxY, p.y());
        }
    Placement place;
    const std::vector<geometry::Vec3> first = m_view->positions(0);
    double left = 1e300;
    place.lowest = 1e300;
    for (const geometry::Vec3& p : first) {
        place.lowest = std::min(place.lowest, p.y());
        left = std::min(left, p.x());
    }
    place.scale = m_view->height() > 0 ? (maxY - minY) / m_view->height() : 1.0;
    place.origin = first[size_t(m_view->hips())];
    // Standing on the character's lowest point, a little to its right; travelling as the
    // character's root does (by the retargeting's root scale), so that it stays beside it.
    place.anchor = geometry::Vec3(
        maxX + 0.15 * (maxX - minX) - place.scale * (left - place.origin.x()), minY, 0.0);
    const anim::BodyPlan body = bodyPlan();
    if (body.topView)
        place.heading = body.headDirection.normalized();
    m_placement = place;
}

std::vector<std::array<geometry::Vec3, 2>> MotionPanel::previewBones(double timeSeconds) const {
    if (!previewShown() || !m_placement)
        return {};
    const Placement& place = *m_placement;
    const size_t frames = m_view->frameCount();
    const size_t frame = size_t(
        std::clamp<double>(std::round(std::max(0.0, timeSeconds) * m_view->framesPerSecond()), 0.0,
                           double(frames - 1)));
    const std::vector<geometry::Vec3> now = m_view->positions(frame);
    const int hips = m_view->hips();
    // Forward as far as the character's root goes, its way.
    const geometry::Vec3 travel =
        m_view->rootScale() * (now[size_t(hips)] - place.origin).x() * place.heading;
    auto at = [&](const geometry::Vec3& p) {
        const geometry::Vec3 pose = place.scale * (p - now[size_t(hips)]);
        return geometry::Vec3(place.anchor.x() + travel.x() + pose.x(),
                              place.anchor.y() + travel.y() +
                                  place.scale * (now[size_t(hips)].y() - place.lowest) + pose.y(),
                              pose.z());
    };
    std::vector<std::array<geometry::Vec3, 2>> bones;
    // The body from the hips down (a file's root joint on the ground below them is no bone).
    const auto& joints = m_view->joints();
    for (size_t j = size_t(hips) + 1; j < joints.size(); ++j)
        if (joints[j].parent >= hips)
            bones.push_back({at(now[size_t(joints[j].parent)]), at(now[j])});
    return bones;
}

}  // namespace inkrig::studio
