#pragma once

#include <array>
#include <optional>
#include <vector>

#include <QWidget>

#include "inkrig/anim/find_body_plan.h"
#include "inkrig/anim/performer_view.h"
#include "inkrig/document/document.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace inkrig::plugins {
class PluginRegistry;
}

namespace inkrig::studio {

class CommandRunner;

/// The Motion box's choices (each item's data): how the clip reaches the drawing.
enum class MotionPlaneChoice {
    SketchAuto,   ///< in the sketch plane, each group seen from the view it moves most in
    SketchFront,  ///< in the sketch plane, seen from the front
    SketchSide,   ///< in the sketch plane, seen from the side
    Full3D,       ///< the bones turn in 3D
};

/// The Motion dock: a motion-capture clip imported through the plugins, the mapping of the
/// character's joints onto it as a table the user can change (each joint follows a segment of
/// the mocap skeleton, from one joint towards a later one, or stays at rest), the transfer's
/// options and the Retarget button, which puts the result on the timeline as one undo step.
/// The clip is previewed as a stick figure beside the character, at the timeline's time, as
/// the retargeting sees it. Each group of limbs (body, arms, legs) has its view: automatic
/// (the combo says which it chose) or chosen by hand, saved with the mapping.
class MotionPanel : public QWidget {
    Q_OBJECT

public:
    MotionPanel(document::Document& document, CommandRunner& runner,
                const plugins::PluginRegistry& plugins, QWidget* parent = nullptr);

    /// Imports a motion file through the plugins and maps it automatically onto the character.
    /// On failure the panel keeps what it had.
    Result<void> loadMotion(const QString& path);
    bool hasMotion() const { return m_clip.has_value(); }
    const anim::MotionClip& motion() const { return *m_clip; }
    QString motionPath() const { return m_path; }
    /// The mapping the table shows.
    const anim::MotionMapping& mapping() const { return m_mapping; }
    /// Sets a character joint's entry (nullopt: it stays at rest), as the table's combo boxes do.
    void setMappingEntry(const std::string& joint, std::optional<anim::MappedJoint> entry);
    /// The automatic mapping again.
    void resetMapping();
    /// Retargets the clip with the table's mapping: one undo step. False (with the reason in
    /// the status) when it was refused.
    bool retarget();

    /// The clip's bones at `timeSeconds`, model space, as a figure beside the character: its
    /// size the character's height, standing on the character's lowest point, right of it.
    std::vector<std::array<geometry::Vec3, 2>> previewBones(double timeSeconds) const;
    bool previewShown() const;

    QTableWidget& table() { return *m_table; }

    /// Gives the leg whose top joint is `joint` a role by hand (none: as the body plan found
    /// it) and makes the automatic mapping again with the roles. Refused, with a message and
    /// nothing changed, when the roles do not apply (anim::applyLegRoles()).
    bool setLegRole(const std::string& joint, std::optional<anim::LegRole> role);
    /// The drawing's body plan with the mapping's leg roles.
    anim::BodyPlan bodyPlan() const;
    /// The retargeting parameters as the panel's boxes set them.
    anim::RetargetParams params() const;

signals:
    /// The clip or the preview setting changed: the viewport's figure must be drawn again.
    void previewChanged();
    void statusMessage(const QString& text);

private:
    void documentChanged(document::Changes changes);
    void rebuildTable();
    void showClipInfo();
    void adoptDocumentSource();
    void preparePreview();
    void placePreview();
    /// The retargeting's parameters as the panel's fields set them.
    static QString viewText(anim::SketchView view);

    document::Document& m_document;
    CommandRunner& m_runner;
    const plugins::PluginRegistry& m_plugins;
    std::optional<anim::MotionClip> m_clip;
    /// The clip as the retargeting will see it (standing, facing forward, each group of limbs
    /// in its view), shown beside the character.
    std::optional<anim::PerformerView> m_view;
    /// Where the figure stands beside the character: from the view and the model's box, so
    /// worked out when either changes, not at every frame of scrubbing.
    struct Placement {
        double scale = 1.0;
        double lowest = 0.0;    ///< the first frame's lowest point, sketch axes, file units
        geometry::Vec3 origin;  ///< the hips at frame 0, sketch axes, file units
        geometry::Vec3 anchor;  ///< model space
        /// Where the character travels in the sketch plane: +x, or a body drawn from above
        /// its head's way (unit).
        geometry::Vec3 heading = geometry::Vec3::UnitX();
    };
    std::optional<Placement> m_placement;
    QString m_path;
    anim::MotionMapping m_mapping;
    bool m_mappingEdited = false;
    bool m_rebuilding = false;

    QLabel* m_info;
    QComboBox* m_plane;
    QCheckBox* m_moveRoot;
    QCheckBox* m_layer;
    QCheckBox* m_plantFeet;
    QCheckBox* m_respectLimits;
    std::array<QComboBox*, 3> m_groupViews{};
    QCheckBox* m_preview;
    QTableWidget* m_table;
    QPushButton* m_retarget;
};

}  // namespace inkrig::studio
