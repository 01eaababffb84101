#pragma once

#include <QGroupBox>

class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace yalta::monitor {

class RunSession;

// The teleoperation pad (control.md §4, manual mode and recovery): jog the chosen
// effector by ± step along x, y or z, at once, through the simulated world; grasp the
// chosen object (within 2 cm) with it, or release what it holds. What the world refuses
// (out of reach, a primitive using the effector, nothing within 2 cm) is shown under the
// pad.
class TeleopPad : public QGroupBox {
    Q_OBJECT

public:
    explicit TeleopPad(RunSession *session, QWidget *parent = nullptr);

    QComboBox *effectorCombo() const { return m_effector; }
    QDoubleSpinBox *stepSpin() const { return m_step; }
    QComboBox *objectCombo() const { return m_object; }
    QLabel *feedback() const { return m_feedback; }
    // Jogs the chosen effector; axis 0, 1, 2 for x, y, z, sign ±1.
    void jog(int axis, int sign);
    // The chosen effector grasps the chosen object, or releases what it holds.
    void grasp();
    void release();

private:
    void showPosition();

    RunSession *m_session;
    QComboBox *m_effector;
    QDoubleSpinBox *m_step;
    QComboBox *m_object;
    QLabel *m_feedback;
};

} // namespace yalta::monitor
