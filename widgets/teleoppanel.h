#pragma once

#include <QPointer>
#include <QSet>
#include <QTimer>
#include <QWidget>

#include "robot/robotlink.h"

class QCheckBox;
class QLabel;
class QSlider;

namespace tandem {

/**
 * @brief Drives a Wifibot from the keyboard: W/A/S/D or the arrow keys, Space stops.
 *
 * Forward and back drive both wheels at the forward speed, left and right turn at the turn
 * speed (in place, or in a curve together with forward or back): left wheel v − w, right wheel
 * v + w, scaled down together when one would exceed 360. The panel is a deadman's switch: the
 * robot moves only while a drive key is held, with teleoperation switched on and the keyboard on
 * the panel. Releasing the last drive key, Space, the keyboard going elsewhere (another widget,
 * the window inactive, the panel hidden), a change of the link's state, switching teleoperation
 * off, a new link and the panel's destruction all stop the robot. Auto-repeated key events change
 * nothing; while keys are held the command is refreshed every refreshMs so that the link's own
 * deadman (250 ms for TcpRobotLink) does not stop it. The panel also shows the link's state and
 * what its replies report: wheel speeds, odometry, battery, IR.
 */
class TeleopPanel : public QWidget
{
    Q_OBJECT

public:
    /** @brief How often a held command is sent again, in ms. */
    static constexpr int refreshMs = 100;

    explicit TeleopPanel(QWidget* parent = nullptr);
    /** @brief Stops the robot. */
    ~TeleopPanel() override;

    /** @brief Drives @p link from now on (none: nullptr); the previous link is stopped first. */
    void setLink(RobotLink* link);
    RobotLink* link() const { return m_link; }

    /** @brief Whether keys drive the robot (the "Teleoperation on" box); off stops it. */
    bool isTeleopEnabled() const;
    void setTeleopEnabled(bool enabled);

    /** @brief Forward speed, ticks per 50 ms (0..360). */
    int forwardSpeed() const;
    void setForwardSpeed(int ticks);
    /** @brief Turn speed: half the difference between the wheels, ticks per 50 ms (0..360). */
    int turnSpeed() const;
    void setTurnSpeed(int ticks);

    /** @brief True while held drive keys command the robot. */
    bool isDriving() const { return !m_held.isEmpty(); }

    /** @brief The wheel speeds (left, right) the held keys ask for; (0, 0) with none held. */
    QPair<int, int> commandedSpeeds() const;

    /** @brief The name of @p state as the panel and the status bar show it. */
    static QString stateName(RobotLink::State state);

    QCheckBox* enableBox() const { return m_enable; }
    QSlider* forwardSlider() const { return m_forwardSlider; }
    QSlider* turnSlider() const { return m_turnSlider; }

Q_SIGNALS:
    /** Emitted with every command the panel gives the link (a stop is 0, 0). */
    void commanded(int left, int right);

protected:
    bool event(QEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;
    void focusInEvent(QFocusEvent* event) override;
    void focusOutEvent(QFocusEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;

private:
    /** True for the keys that drive (W/A/S/D, arrows) and Space. */
    static bool isTeleopKey(int key);
    /** Sends the command of the held keys (a stop when none is held). */
    void sendCommand();
    /** Forgets the held keys; stops the robot if it was being driven. */
    void releaseAll();
    void showState();
    void showReply(const wifibot::Reply& reply);
    void showHint();

    QPointer<RobotLink> m_link;
    QSet<int> m_held; ///< drive keys held now
    QTimer m_refresh;

    QCheckBox* m_enable = nullptr;
    QLabel* m_hint = nullptr;
    QSlider* m_forwardSlider = nullptr;
    QLabel* m_forwardValue = nullptr;
    QSlider* m_turnSlider = nullptr;
    QLabel* m_turnValue = nullptr;
    QLabel* m_state = nullptr;
    QLabel* m_command = nullptr;
    QLabel* m_wheels = nullptr;
    QLabel* m_odometry = nullptr;
    QLabel* m_battery = nullptr;
    QLabel* m_ir = nullptr;
};

} // namespace tandem
