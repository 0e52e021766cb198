#include "properties_panel.h"

#include <numbers>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

#include "command_runner.h"

namespace inkrig::studio {
namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

QDoubleSpinBox* numberField(double low, double high, double step, int decimals,
                            const QString& tip) {
    auto* field = new QDoubleSpinBox;
    field->setRange(low, high);
    field->setSingleStep(step);
    field->setDecimals(decimals);
    field->setKeyboardTracking(false);  // one command when the value is entered, not per key
    field->setToolTip(tip);
    return field;
}

}  // namespace

PropertiesPanel::PropertiesPanel(document::Document& document, CommandRunner& runner,
                                 QWidget* parent)
    : QWidget(parent), m_document(document), m_runner(runner) {
    auto* layout = new QVBoxLayout(this);

    auto* surface = new QGroupBox(tr("Surface"));
    auto* surfaceForm = new QFormLayout(surface);
    m_mode = new QComboBox;
    m_mode->addItems({tr("Smooth"), tr("Teddy (the paper's)")});
    m_amount = numberField(0.05, 10, 0.1, 2, tr("Height scale: 1 gives round limbs"));
    m_amount->setObjectName("inflationAmount");
    m_rings = new QSpinBox;
    m_rings->setRange(2, 64);
    m_rings->setKeyboardTracking(false);
    m_rings->setToolTip(tr("Samples per quarter cross-section"));
    m_spacing = numberField(0, 1000, 0.5, 2, tr("Contour sample spacing in sketch units"));
    m_spacing->setSpecialValueText(tr("automatic"));
    m_prune = new QCheckBox(tr("Prune small branches"));
    m_fillHoles = new QCheckBox(tr("Fill holes"));
    surfaceForm->addRow(tr("Inflation"), m_mode);
    surfaceForm->addRow(tr("Amount"), m_amount);
    surfaceForm->addRow(tr("Rings"), m_rings);
    surfaceForm->addRow(tr("Spacing"), m_spacing);
    surfaceForm->addRow(m_prune);
    surfaceForm->addRow(m_fillHoles);
    layout->addWidget(surface);

    auto* skeleton = new QGroupBox(tr("Skeleton"));
    auto* skeletonForm = new QFormLayout(skeleton);
    m_sensitivity = numberField(0.1, 10, 0.1, 2, tr("Above 1 finds more joints, below 1 fewer"));
    m_minPartSize = numberField(-1, 10, 0.25, 2, tr("Drops joints of parts that barely stick out"));
    m_chains = new QCheckBox(tr("Joints along long parts"));
    m_symmetric = new QCheckBox(tr("Mirror symmetric"));
    m_symmetric->setToolTip(tr("Mirrored limbs of a mirror-symmetric drawing get the same joints"));
    skeletonForm->addRow(tr("Sensitivity"), m_sensitivity);
    skeletonForm->addRow(tr("Minimum part"), m_minPartSize);
    skeletonForm->addRow(m_chains);
    skeletonForm->addRow(m_symmetric);
    layout->addWidget(skeleton);

    auto* skin = new QGroupBox(tr("Skin"));
    auto* skinForm = new QFormLayout(skin);
    m_weights = new QComboBox;
    // In WeightMethod's order.
    m_weights->addItems({tr("Bone heat"), tr("Smooth falloff"), tr("Paper")});
    m_blend = numberField(0.05, 4, 0.1, 2, tr("Blend zone around a joint, in part radii"));
    skinForm->addRow(tr("Weights"), m_weights);
    skinForm->addRow(tr("Blend"), m_blend);
    layout->addWidget(skin);

    m_jointBox = new QGroupBox(tr("Joint"));
    auto* jointForm = new QFormLayout(m_jointBox);
    m_jointName = new QLabel;
    m_jointType = new QComboBox;
    m_jointType->addItems({tr("Hinge"), tr("Ball")});
    m_limitA = numberField(-180, 180, 5, 1, {});
    m_limitB = numberField(-180, 180, 5, 1, {});
    m_limitALabel = new QLabel;
    m_limitBLabel = new QLabel;
    jointForm->addRow(tr("Name"), m_jointName);
    jointForm->addRow(tr("Type"), m_jointType);
    jointForm->addRow(m_limitALabel, m_limitA);
    jointForm->addRow(m_limitBLabel, m_limitB);
    layout->addWidget(m_jointBox);

    // A separately drawn piece (a head, an eye, a hat): which joint it hangs from.
    m_pieceBox = new QGroupBox(tr("Piece"));
    auto* pieceForm = new QFormLayout(m_pieceBox);
    m_pieceName = new QLabel;
    m_pieceParent = new QComboBox;
    m_pieceParent->setObjectName("pieceParent");
    // Its items (joint names) must not widen the panel.
    m_pieceParent->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_pieceParent->setMinimumContentsLength(8);
    m_pieceParent->setToolTip(tr("The joint this piece moves with, or Free: it stays where drawn"));
    pieceForm->addRow(tr("Piece"), m_pieceName);
    pieceForm->addRow(tr("Hangs from"), m_pieceParent);
    layout->addWidget(m_pieceBox);
    layout->addStretch();

    for (auto* field : {m_amount, m_spacing})
        connect(field, &QDoubleSpinBox::valueChanged, this, &PropertiesPanel::applyInflation);
    connect(m_rings, &QSpinBox::valueChanged, this, &PropertiesPanel::applyInflation);
    connect(m_mode, &QComboBox::currentIndexChanged, this, &PropertiesPanel::applyInflation);
    for (auto* box : {m_prune, m_fillHoles})
        connect(box, &QCheckBox::toggled, this, &PropertiesPanel::applyInflation);
    for (auto* field : {m_sensitivity, m_minPartSize})
        connect(field, &QDoubleSpinBox::valueChanged, this, &PropertiesPanel::applyJoints);
    for (auto* box : {m_chains, m_symmetric})
        connect(box, &QCheckBox::toggled, this, &PropertiesPanel::applyJoints);
    connect(m_pieceParent, &QComboBox::currentIndexChanged, this, &PropertiesPanel::applyPiece);
    connect(m_weights, &QComboBox::currentIndexChanged, this, &PropertiesPanel::applyWeights);
    connect(m_blend, &QDoubleSpinBox::valueChanged, this, &PropertiesPanel::applyWeights);
    connect(m_jointType, &QComboBox::currentIndexChanged, this, &PropertiesPanel::applyJointType);
    for (auto* field : {m_limitA, m_limitB})
        connect(field, &QDoubleSpinBox::valueChanged, this, &PropertiesPanel::applyJointType);
    connect(&m_document, &document::Document::changed, this, &PropertiesPanel::refresh);
    refresh();
}

void PropertiesPanel::setSelectedJoint(JointRef joint) {
    m_joint = joint;
    refresh();
}

void PropertiesPanel::refresh() {
    m_refreshing = true;
    const QList<QWidget*> fields{m_mode,   m_amount,    m_rings,       m_spacing,
                                 m_prune,  m_fillHoles, m_sensitivity, m_minPartSize,
                                 m_chains, m_weights,   m_blend,       m_jointType,
                                 m_limitA, m_limitB,    m_symmetric,   m_pieceParent};
    std::vector<std::unique_ptr<QSignalBlocker>> blockers;
    for (QWidget* field : fields)
        blockers.push_back(std::make_unique<QSignalBlocker>(field));
    const auto& inflation = m_document.inflationParams();
    m_mode->setCurrentIndex(inflation.mode == geometry::InflationMode::Teddy ? 1 : 0);
    m_amount->setValue(inflation.amount);
    m_rings->setValue(inflation.rings);
    m_spacing->setValue(inflation.spacing);
    m_prune->setChecked(inflation.prune);
    m_fillHoles->setChecked(inflation.fillHoles);
    const auto& rig = m_document.rigParams();
    m_sensitivity->setValue(rig.joints.sensitivity);
    m_minPartSize->setValue(rig.joints.minPartSize);
    m_chains->setChecked(rig.joints.chains);
    m_symmetric->setChecked(rig.joints.symmetric);
    m_weights->setCurrentIndex(static_cast<int>(rig.weights.method));
    m_blend->setValue(rig.weights.blend);
    m_blend->setEnabled(rig.weights.method != rig::WeightMethod::Heat);

    const auto& rigs = m_document.rigs();
    const bool hasJoint =
        m_joint.valid() && m_joint.shape < static_cast<int>(rigs.size()) &&
        m_joint.joint < static_cast<int>(rigs[m_joint.shape].skeleton.joints.size());
    m_jointBox->setEnabled(hasJoint && m_document.staleStage() == document::Stage::Current);
    if (hasJoint) {
        const rig::Joint& joint = rigs[m_joint.shape].skeleton.joints[m_joint.joint];
        m_jointName->setText(QString::fromStdString(joint.name));
        const bool hinge = joint.type == rig::JointType::Hinge;
        m_jointType->setCurrentIndex(hinge ? 0 : 1);
        m_limitALabel->setText(hinge ? tr("Minimum °") : tr("Swing °"));
        m_limitBLabel->setText(hinge ? tr("Maximum °") : tr("Twist °"));
        m_limitA->setValue((hinge ? joint.limits.minAngle : joint.limits.swing) * kDegrees);
        m_limitB->setValue((hinge ? joint.limits.maxAngle : joint.limits.twist) * kDegrees);
    } else {
        m_jointName->setText(tr("(click a joint with the Pose or Edit Joints tool)"));
    }
    // The piece of the selected joint, and the joints of the larger shapes it may hang from.
    m_pieceParent->clear();
    m_pieceTargets.clear();
    const bool piece = hasJoint && m_joint.shape > 0;
    m_pieceBox->setEnabled(piece && m_document.staleStage() == document::Stage::Current);
    m_pieceName->setText(piece ? tr("shape %1").arg(m_joint.shape + 1)
                               : tr("(a joint of a piece)"));
    if (piece) {
        m_pieceParent->addItem(tr("Free"));
        m_pieceTargets.push_back({-1, -1});
        const rig::PieceAttachment& now = rigs[m_joint.shape].attachedTo;
        for (int t = 0; t < m_joint.shape; ++t)
            for (size_t j = 0; j < rigs[t].skeleton.joints.size(); ++j) {
                m_pieceParent->addItem(
                    tr("shape %1: %2")
                        .arg(t + 1)
                        .arg(QString::fromStdString(rigs[t].skeleton.joints[j].name)));
                m_pieceTargets.push_back({t, int(j)});
                if (now.shape == t && now.joint == int(j))
                    m_pieceParent->setCurrentIndex(m_pieceParent->count() - 1);
            }
    }
    m_refreshing = false;
}

void PropertiesPanel::applyPiece() {
    const int index = m_pieceParent->currentIndex();
    if (m_refreshing || !m_joint.valid() || index < 0 || size_t(index) >= m_pieceTargets.size())
        return;
    const auto [target, joint] = m_pieceTargets[size_t(index)];
    if (!m_runner.run(tr("Attach Piece"),
                      [&] { return m_document.attachPiece(m_joint.shape, target, joint); }))
        refresh();
}

void PropertiesPanel::applyInflation() {
    if (m_refreshing)
        return;
    geometry::InflationParams params = m_document.inflationParams();
    params.mode = m_mode->currentIndex() == 1 ? geometry::InflationMode::Teddy
                                              : geometry::InflationMode::Smooth;
    params.amount = m_amount->value();
    params.rings = m_rings->value();
    params.spacing = m_spacing->value();
    params.prune = m_prune->isChecked();
    params.fillHoles = m_fillHoles->isChecked();
    if (!m_runner.run(tr("Change Inflation"),
                      [&] { return m_document.setInflationParams(params); }))
        refresh();
}

void PropertiesPanel::applyJoints() {
    if (m_refreshing)
        return;
    rig::JointParams params = m_document.rigParams().joints;
    params.sensitivity = m_sensitivity->value();
    params.minPartSize = m_minPartSize->value();
    params.chains = m_chains->isChecked();
    params.symmetric = m_symmetric->isChecked();
    if (!m_runner.run(tr("Change Joint Parameters"),
                      [&] { return m_document.setJointParams(params); }))
        refresh();
}

void PropertiesPanel::applyWeights() {
    if (m_refreshing)
        return;
    rig::WeightParams params = m_document.rigParams().weights;
    params.method = static_cast<rig::WeightMethod>(m_weights->currentIndex());
    params.blend = m_blend->value();
    if (!m_runner.run(tr("Bind Skin"), [&] { return m_document.bindSkin(params); }))
        refresh();
}

void PropertiesPanel::applyJointType() {
    if (m_refreshing || !m_joint.valid())
        return;
    const rig::JointType type =
        m_jointType->currentIndex() == 0 ? rig::JointType::Hinge : rig::JointType::Ball;
    const auto& current = m_document.rigs()[m_joint.shape].skeleton.joints[m_joint.joint];
    rig::JointLimits limits = current.limits;
    if (type != current.type) {
        // A new type starts from the other type's usual limits.
        const rig::JointTypeParams defaults = m_document.rigParams().types;
        limits = type == rig::JointType::Hinge
                     ? rig::JointLimits{-defaults.hingeLimit, defaults.hingeLimit, 0, 0}
                     : rig::JointLimits{0, 0, defaults.ballSwing, defaults.ballTwist};
    } else if (type == rig::JointType::Hinge) {
        limits.minAngle = m_limitA->value() / kDegrees;
        limits.maxAngle = m_limitB->value() / kDegrees;
    } else {
        limits.swing = m_limitA->value() / kDegrees;
        limits.twist = m_limitB->value() / kDegrees;
    }
    if (!m_runner.run(tr("Set Joint Type"), [&] {
            return m_document.setJointType(m_joint.shape, m_joint.joint, type, limits);
        }))
        refresh();
}

}  // namespace inkrig::studio
