#include "teleoppanel.h"

#include <algorithm>
#include <cstdlib>

#include <QCheckBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QSlider>

namespace tandem {

namespace {

bool isForward(int key)
{
    return key == Qt::Key_W || key == Qt::Key_Up;
}

bool isBack(int key)
{
    return key == Qt::Key_S || key == Qt::Key_Down;
}

bool isLeft(int key)
{
    return key == Qt::Key_A || key == Qt::Key_Left;
}

bool isRight(int key)
{
    return key == Qt::Key_D || key == Qt::Key_Right;
}

/** Modifiers that make a key a shortcut rather than a drive key (Shift and the keypad are not). */
bool hasCommandModifier(const QKeyEvent* event)
{
    return (event->modifiers() & (Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier)) != 0;
}

} // namespace

TeleopPanel::TeleopPanel(QWidget* parent)
    : QWidget(parent)
{
    setFocusPolicy(Qt::StrongFocus);
    m_refresh.setInterval(refreshMs);
    connect(&m_refresh, &QTimer::timeout, this, [this] {
        if (isDriving()) {
            sendCommand();
        }
    });

    // Driving on the left, what the robot reports on the right.
    auto* columns = new QHBoxLayout(this);
    auto* form = new QFormLayout;
    auto* report = new QFormLayout;
    columns->addLayout(form, 1);
    columns->addSpacing(12);
    columns->addLayout(report, 1);
    // The keyboard stays on the panel: no child takes the focus (or the arrow keys) from it.
    m_enable = new QCheckBox(tr("&Teleoperation on"), this);
    m_enable->setFocusPolicy(Qt::NoFocus);
    m_enable->setToolTip(tr("Off, keys do nothing; on, they drive the robot while the panel "
                            "has the keyboard"));
    connect(m_enable, &QCheckBox::toggled, this, [this](bool on) {
        if (on) {
            setFocus(Qt::OtherFocusReason);
        } else {
            releaseAll();
        }
        showHint();
    });
    form->addRow(m_enable);
    m_hint = new QLabel(this);
    m_hint->setWordWrap(true);
    m_hint->setMargin(6);
    form->addRow(m_hint);

    const auto speedRow = [this](int value, const QString& tip, QSlider** slider, QLabel** label) {
        auto* row = new QWidget(this);
        auto* layout = new QHBoxLayout(row);
        layout->setContentsMargins(0, 0, 0, 0);
        *slider = new QSlider(Qt::Horizontal, row);
        (*slider)->setRange(0, wifibot::kMaxSpeed);
        (*slider)->setSingleStep(5);
        (*slider)->setPageStep(20);
        (*slider)->setValue(value);
        (*slider)->setFocusPolicy(Qt::NoFocus);
        (*slider)->setMinimumWidth(100);
        (*slider)->setToolTip(tip);
        *label = new QLabel(QString::number(value), row);
        (*label)->setMinimumWidth(
            (*label)->fontMetrics().horizontalAdvance(QStringLiteral("0000")));
        (*label)->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
        connect(*slider, &QSlider::valueChanged, this, [this, label = *label](int v) {
            label->setNum(v);
            if (isDriving()) {
                sendCommand(); // a held key follows the slider at once
            }
        });
        layout->addWidget(*slider, 1);
        layout->addWidget(*label);
        return row;
    };
    form->addRow(tr("Forward speed"),
        speedRow(100, tr("Wheel speed forward and back, ticks per 50 ms (at most 360)"),
            &m_forwardSlider, &m_forwardValue));
    form->addRow(tr("Turn speed"),
        speedRow(40, tr("How much faster the outer wheel turns than the middle, ticks per 50 ms"),
            &m_turnSlider, &m_turnValue));

    const auto value = [this] {
        auto* label = new QLabel(QStringLiteral("-"), this);
        label->setTextInteractionFlags(Qt::TextSelectableByMouse);
        label->setFocusPolicy(Qt::NoFocus);
        return label;
    };
    m_state = value();
    m_command = value();
    m_wheels = value();
    m_odometry = value();
    m_battery = value();
    m_ir = value();
    report->addRow(tr("Link"), m_state);
    report->addRow(tr("Command"), m_command);
    report->addRow(tr("Wheel speeds"), m_wheels);
    report->addRow(tr("Odometry"), m_odometry);
    report->addRow(tr("Battery"), m_battery);
    report->addRow(tr("IR"), m_ir);

    showState();
    showHint();
    m_command->setText(tr("stopped"));
}

TeleopPanel::~TeleopPanel()
{
    m_refresh.stop();
    if (m_link) {
        m_link->stop();
    }
}

void TeleopPanel::setLink(RobotLink* link)
{
    if (link == m_link) {
        return;
    }
    m_held.clear();
    m_refresh.stop();
    if (m_link) {
        disconnect(m_link, nullptr, this, nullptr);
        m_link->stop();
    }
    m_link = link;
    for (QLabel* label : {m_wheels, m_odometry, m_battery, m_ir}) {
        label->setText(QStringLiteral("-"));
    }
    m_command->setText(tr("stopped"));
    if (link) {
        connect(link, &RobotLink::stateChanged, this, [this] {
            releaseAll(); // whatever happened, a new press is needed to move again
            showState();
        });
        connect(link, &RobotLink::replyReceived, this, &TeleopPanel::showReply);
        connect(link, &QObject::destroyed, this, [this] {
            m_held.clear();
            m_refresh.stop();
            showState();
        });
    }
    showState();
}

bool TeleopPanel::isTeleopEnabled() const
{
    return m_enable->isChecked();
}

void TeleopPanel::setTeleopEnabled(bool enabled)
{
    m_enable->setChecked(enabled);
}

int TeleopPanel::forwardSpeed() const
{
    return m_forwardSlider->value();
}

void TeleopPanel::setForwardSpeed(int ticks)
{
    m_forwardSlider->setValue(ticks);
}

int TeleopPanel::turnSpeed() const
{
    return m_turnSlider->value();
}

void TeleopPanel::setTurnSpeed(int ticks)
{
    m_turnSlider->setValue(ticks);
}

QPair<int, int> TeleopPanel::commandedSpeeds() const
{
    // W and Up together are one forward; forward and back together cancel.
    const auto held
        = [this](bool (*is)(int)) { return std::any_of(m_held.begin(), m_held.end(), is) ? 1 : 0; };
    const int v = forwardSpeed() * (held(isForward) - held(isBack));
    const int w = turnSpeed() * (held(isLeft) - held(isRight));
    int left = v - w;
    int right = v + w;
    // Scaled down together, the curve keeps its radius.
    const int largest = std::max(std::abs(left), std::abs(right));
    if (largest > wifibot::kMaxSpeed) {
        left = left * wifibot::kMaxSpeed / largest;
        right = right * wifibot::kMaxSpeed / largest;
    }
    return {left, right};
}

QString TeleopPanel::stateName(RobotLink::State state)
{
    switch (state) {
    case RobotLink::State::Disconnected:
        return tr("Disconnected");
    case RobotLink::State::Connecting:
        return tr("Connecting");
    case RobotLink::State::Connected:
        return tr("Connected");
    case RobotLink::State::Lost:
        return tr("Lost");
    }
    return {};
}

bool TeleopPanel::isTeleopKey(int key)
{
    return key == Qt::Key_Space || isForward(key) || isBack(key) || isLeft(key) || isRight(key);
}

bool TeleopPanel::event(QEvent* event)
{
    // With teleoperation on, the drive keys are the panel's, not some action's shortcut.
    if (event->type() == QEvent::ShortcutOverride) {
        auto* key = static_cast<QKeyEvent*>(event);
        if (isTeleopEnabled() && isTeleopKey(key->key()) && !hasCommandModifier(key)) {
            event->accept();
            return true;
        }
    }
    return QWidget::event(event);
}

void TeleopPanel::keyPressEvent(QKeyEvent* event)
{
    const int key = event->key();
    if (!isTeleopEnabled() || !isTeleopKey(key) || hasCommandModifier(event)) {
        QWidget::keyPressEvent(event);
        return;
    }
    event->accept();
    if (event->isAutoRepeat()) {
        return; // the key was held before: nothing new
    }
    if (key == Qt::Key_Space) {
        m_held.clear();
        m_refresh.stop();
        if (m_link) {
            m_link->stop();
        }
        m_command->setText(tr("stopped"));
        Q_EMIT commanded(0, 0);
        return;
    }
    m_held.insert(key);
    sendCommand();
    m_refresh.start();
}

void TeleopPanel::keyReleaseEvent(QKeyEvent* event)
{
    const int key = event->key();
    if (!m_held.contains(key)) {
        QWidget::keyReleaseEvent(event);
        return;
    }
    event->accept();
    if (event->isAutoRepeat()) {
        return; // still held
    }
    m_held.remove(key);
    if (m_held.isEmpty()) {
        m_refresh.stop();
        if (m_link) {
            m_link->stop();
        }
        m_command->setText(tr("stopped"));
        Q_EMIT commanded(0, 0);
    } else {
        sendCommand(); // e.g. forward still held after a curve
    }
}

void TeleopPanel::focusInEvent(QFocusEvent* event)
{
    QWidget::focusInEvent(event);
    showHint();
}

void TeleopPanel::focusOutEvent(QFocusEvent* event)
{
    // Only the panel has the keys, so this is every way they go: another widget, another window
    // (ActiveWindowFocusReason), a menu, the panel or its dock hidden.
    releaseAll();
    QWidget::focusOutEvent(event);
    showHint();
}

void TeleopPanel::mousePressEvent(QMouseEvent* event)
{
    setFocus(Qt::MouseFocusReason);
    QWidget::mousePressEvent(event);
}

void TeleopPanel::sendCommand()
{
    const auto [left, right] = commandedSpeeds();
    if (m_link) {
        m_link->setSpeeds(left, right);
    }
    m_command->setText(tr("left %1, right %2").arg(left).arg(right));
    Q_EMIT commanded(left, right);
}

void TeleopPanel::releaseAll()
{
    m_refresh.stop();
    if (m_held.isEmpty()) {
        return;
    }
    m_held.clear();
    if (m_link) {
        m_link->stop();
    }
    m_command->setText(tr("stopped"));
    Q_EMIT commanded(0, 0);
}

void TeleopPanel::showState()
{
    if (!m_link) {
        m_state->setText(tr("no robot"));
        return;
    }
    m_state->setText(tr("%1 (%2)").arg(stateName(m_link->state()), m_link->description()));
}

void TeleopPanel::showReply(const wifibot::Reply& reply)
{
    m_wheels->setText(
        tr("left %1, right %2 ticks/50 ms").arg(reply.leftSpeed).arg(reply.rightSpeed));
    m_odometry->setText(
        tr("left %1, right %2 ticks").arg(reply.leftOdometry).arg(reply.rightOdometry));
    m_battery->setText(tr("%1 V").arg(reply.batteryDeciVolts / 10.0, 0, 'f', 1));
    m_ir->setText(tr("front %1 / %2, rear %3 / %4 (left / right)")
                      .arg(reply.irFrontLeft)
                      .arg(reply.irFrontRight)
                      .arg(reply.irRearLeft)
                      .arg(reply.irRearRight));
}

void TeleopPanel::showHint()
{
    QString text;
    QString style;
    if (!isTeleopEnabled()) {
        text = tr("Teleoperation is off: keys do nothing.");
    } else if (!hasFocus()) {
        text = tr("Click here to give the keyboard to the robot.");
        style = QStringLiteral("QLabel { background: #fff3cd; color: #664d03; }");
    } else {
        text = tr("Hold W/↑ S/↓ to drive, A/← D/→ to turn; release or Space stops.");
        style = QStringLiteral("QLabel { background: #d1e7dd; color: #0f5132; }");
    }
    m_hint->setText(text);
    m_hint->setStyleSheet(style);
}

} // namespace tandem
