#pragma once

#include <QWidget>

#include "inkrig/document/document.h"
#include "viewport_widget.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;
class QGroupBox;

namespace inkrig::studio {

class CommandRunner;

/// The parameters of every stage, the selected joint's type and limits, and, for a joint of a
/// separately drawn piece, the joint that piece hangs from. Each change is a
/// document command (undoable, refused with a reason when out of range); the fields follow the
/// document after undo and redo.
class PropertiesPanel : public QWidget {
    Q_OBJECT

public:
    PropertiesPanel(document::Document& document, CommandRunner& runner, QWidget* parent = nullptr);

    void setSelectedJoint(JointRef joint);

private:
    void refresh();
    void applyInflation();
    void applyJoints();
    void applyWeights();
    void applyJointType();
    void applyPiece();

    document::Document& m_document;
    CommandRunner& m_runner;
    JointRef m_joint;
    bool m_refreshing = false;

    QComboBox* m_mode;
    QDoubleSpinBox* m_amount;
    QSpinBox* m_rings;
    QDoubleSpinBox* m_spacing;  // 0: automatic
    QCheckBox* m_prune;
    QCheckBox* m_fillHoles;
    QDoubleSpinBox* m_sensitivity;
    QDoubleSpinBox* m_minPartSize;
    QCheckBox* m_chains;
    QCheckBox* m_symmetric;
    QComboBox* m_weights;
    QDoubleSpinBox* m_blend;
    QGroupBox* m_jointBox;
    QLabel* m_jointName;
    QComboBox* m_jointType;
    QDoubleSpinBox* m_limitA;  // hinge: min; ball: swing (degrees)
    QDoubleSpinBox* m_limitB;  // hinge: max; ball: twist (degrees)
    QLabel* m_limitALabel;
    QLabel* m_limitBLabel;
    QGroupBox* m_pieceBox;
    QLabel* m_pieceName;
    QComboBox* m_pieceParent;
    std::vector<std::pair<int, int>> m_pieceTargets;  // per item: shape and joint (−1: free)
};

}  // namespace inkrig::studio
