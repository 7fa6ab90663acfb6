#include <vector>

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QDockWidget>
#include <QLabel>
#include <QLineEdit>
#include <QMainWindow>
#include <QMenuBar>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>
#include <QVBoxLayout>

#include "mainwindow.h"
#include "robot/tcprobotlink.h"
#include "robotconnection.h"
#include "sim/simrobots.h"
#include "sim/wifibotsimserver.h"
#include "teleoppanel.h"

using namespace tandem;

namespace {

/** A link that records what it is told, for the panel's commands without a robot. */
class RecordingLink : public RobotLink
{
public:
    struct Call
    {
        bool stop = false;
        int left = 0;
        int right = 0;
    };

    void open() override { setState(State::Connected); }
    void close() override
    {
        stop();
        setState(State::Disconnected);
    }
    void setSpeeds(int left, int right) override { calls.push_back({false, left, right}); }
    void stop() override { calls.push_back({true, 0, 0}); }
    State state() const override { return m_state; }
    QString description() const override { return QStringLiteral("recording link"); }

    void setState(State state)
    {
        m_state = state;
        Q_EMIT stateChanged(state);
    }
    bool lastIsStop() const { return !calls.empty() && calls.back().stop; }
    bool lastIsSpeeds(int left, int right) const
    {
        return !calls.empty() && !calls.back().stop && calls.back().left == left
            && calls.back().right == right;
    }
    int stops() const
    {
        int n = 0;
        for (const Call& c : calls) {
            n += c.stop ? 1 : 0;
        }
        return n;
    }

    std::vector<Call> calls;

private:
    State m_state = State::Connected;
};

/** A window holding the panel and a line edit to move the keyboard to, shown and active. */
struct Rig
{
    Rig()
    {
        auto* layout = new QVBoxLayout(&window);
        panel = new TeleopPanel(&window);
        elsewhere = new QLineEdit(&window);
        layout->addWidget(panel);
        layout->addWidget(elsewhere);
        panel->setLink(&link);
        panel->setTeleopEnabled(true);
        window.show();
        window.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        panel->setFocus();
        QTRY_VERIFY(panel->hasFocus());
        link.calls.clear();
    }

    /** A key as the window system delivers it: to the focus widget, past the shortcuts. */
    void press(int key, bool autoRepeat = false)
    {
        QTest::simulateEvent(
            window.windowHandle(), true, key, Qt::NoModifier, QString(), autoRepeat);
    }
    void release(int key, bool autoRepeat = false)
    {
        QTest::simulateEvent(
            window.windowHandle(), false, key, Qt::NoModifier, QString(), autoRepeat);
    }

    RecordingLink link;
    QWidget window;
    TeleopPanel* panel = nullptr;
    QLineEdit* elsewhere = nullptr;
};

SimRobots::Options quietWorld()
{
    SimRobots::Options o;
    o.leaderMoves = false;
    o.encoderNoiseTicks = 0;
    return o;
}

/** The text of all the panel's labels, for what it shows. */
QString labelsOf(const QWidget* widget)
{
    QStringList texts;
    for (const QLabel* label : widget->findChildren<QLabel*>()) {
        texts << label->text();
    }
    return texts.join(QLatin1Char('\n'));
}

} // namespace

class TestTeleopPanel : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void eachKeyDrivesAndReleaseStops_data()
    {
        QTest::addColumn<int>("key");
        QTest::addColumn<int>("left");
        QTest::addColumn<int>("right");
        // Forward speed 100, turn speed 40 (the defaults); turning left: right wheel faster.
        QTest::newRow("W") << int(Qt::Key_W) << 100 << 100;
        QTest::newRow("Up") << int(Qt::Key_Up) << 100 << 100;
        QTest::newRow("S") << int(Qt::Key_S) << -100 << -100;
        QTest::newRow("Down") << int(Qt::Key_Down) << -100 << -100;
        QTest::newRow("A") << int(Qt::Key_A) << -40 << 40;
        QTest::newRow("Left") << int(Qt::Key_Left) << -40 << 40;
        QTest::newRow("D") << int(Qt::Key_D) << 40 << -40;
        QTest::newRow("Right") << int(Qt::Key_Right) << 40 << -40;
    }

    void eachKeyDrivesAndReleaseStops()
    {
        QFETCH(int, key);
        QFETCH(int, left);
        QFETCH(int, right);
        Rig rig;
        QCOMPARE(rig.panel->forwardSpeed(), 100);
        QCOMPARE(rig.panel->turnSpeed(), 40);
        rig.press(key);
        QVERIFY(rig.link.lastIsSpeeds(left, right));
        QVERIFY(rig.panel->isDriving());
        rig.release(key);
        QVERIFY(rig.link.lastIsStop());
        QVERIFY(!rig.panel->isDriving());
        QCOMPARE(rig.link.stops(), 1);
    }

    void keysCombine()
    {
        Rig rig;
        rig.press(Qt::Key_W);
        rig.press(Qt::Key_A); // forward and left: a curve to the left
        QVERIFY(rig.link.lastIsSpeeds(60, 140));
        rig.release(Qt::Key_A); // forward still held: straight on, no stop
        QVERIFY(rig.link.lastIsSpeeds(100, 100));
        rig.press(Qt::Key_Right);
        QVERIFY(rig.link.lastIsSpeeds(140, 60));
        rig.press(Qt::Key_Left); // left and right cancel
        QVERIFY(rig.link.lastIsSpeeds(100, 100));
        rig.press(Qt::Key_Up); // W and Up are one forward
        QVERIFY(rig.link.lastIsSpeeds(100, 100));
        rig.press(Qt::Key_S); // forward and back cancel
        QVERIFY(rig.link.lastIsSpeeds(0, 0));
        QCOMPARE(rig.link.stops(), 0);
        for (int key : {Qt::Key_W, Qt::Key_Right, Qt::Key_Up, Qt::Key_Left}) {
            rig.release(key);
            QVERIFY(!rig.link.lastIsStop()); // back still held
        }
        QVERIFY(rig.link.lastIsSpeeds(-100, -100));
        rig.press(Qt::Key_A); // back and left
        QVERIFY(rig.link.lastIsSpeeds(-140, -60));
        rig.release(Qt::Key_S);
        QVERIFY(rig.link.lastIsSpeeds(-40, 40));
        rig.release(Qt::Key_A);
        QVERIFY(rig.link.lastIsStop());
        QCOMPARE(rig.link.stops(), 1);
    }

    void fastCurvesAreScaledToTheMaximum()
    {
        Rig rig;
        rig.panel->setForwardSpeed(360);
        rig.panel->setTurnSpeed(100);
        rig.press(Qt::Key_W);
        QVERIFY(rig.link.lastIsSpeeds(360, 360));
        rig.press(Qt::Key_D);
        // 460 / 260 would be too fast: both scaled by 360/460, the curve kept.
        QVERIFY(rig.link.lastIsSpeeds(360, 203));
    }

    void spaceStopsAtOnce()
    {
        Rig rig;
        rig.press(Qt::Key_W);
        rig.press(Qt::Key_D);
        QVERIFY(rig.link.lastIsSpeeds(140, 60));
        rig.press(Qt::Key_Space);
        QVERIFY(rig.link.lastIsStop());
        QVERIFY(!rig.panel->isDriving());
        // The keys still down move nothing until pressed again.
        const size_t calls = rig.link.calls.size();
        rig.release(Qt::Key_D);
        rig.release(Qt::Key_W);
        QCOMPARE(rig.link.calls.size(), calls);
        rig.press(Qt::Key_Space); // Space stops even when nothing drives
        QVERIFY(rig.link.lastIsStop());
        QCOMPARE(rig.link.calls.size(), calls + 1);
    }

    void losingTheKeyboardStops()
    {
        Rig rig;
        rig.press(Qt::Key_W);
        QVERIFY(rig.link.lastIsSpeeds(100, 100));
        rig.elsewhere->setFocus(); // the release will go elsewhere
        QVERIFY(rig.elsewhere->hasFocus());
        QVERIFY(rig.link.lastIsStop());
        QVERIFY(!rig.panel->isDriving());
        // Keys typed elsewhere drive nothing.
        const size_t calls = rig.link.calls.size();
        rig.release(Qt::Key_W);
        rig.press(Qt::Key_W);
        rig.release(Qt::Key_W);
        QCOMPARE(rig.link.calls.size(), calls);
        QCOMPARE(rig.elsewhere->text(), QStringLiteral("")); // no text given: nothing typed
    }

    void anotherWindowActiveStops()
    {
        Rig rig;
        rig.press(Qt::Key_Up);
        QVERIFY(rig.link.lastIsSpeeds(100, 100));
        QWidget other;
        other.show();
        other.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&other));
        QTRY_VERIFY(rig.link.lastIsStop());
        QVERIFY(!rig.panel->isDriving());
    }

    void hidingStops()
    {
        Rig rig;
        rig.press(Qt::Key_S);
        QVERIFY(rig.link.lastIsSpeeds(-100, -100));
        rig.panel->hide(); // e.g. its dock closed
        QVERIFY(rig.link.lastIsStop());
    }

    void autoRepeatIsIgnored()
    {
        Rig rig;
        rig.press(Qt::Key_W);
        QVERIFY(rig.link.lastIsSpeeds(100, 100));
        // X11 repeats a held key as release/press pairs marked auto-repeat: no stop among them
        // (only the panel's own refreshes of the command, should one fall due).
        for (int i = 0; i < 5; ++i) {
            rig.release(Qt::Key_W, true);
            rig.press(Qt::Key_W, true);
        }
        QCOMPARE(rig.link.stops(), 0);
        QVERIFY(rig.link.lastIsSpeeds(100, 100));
        QVERIFY(rig.panel->isDriving());
        rig.release(Qt::Key_W);
        QVERIFY(rig.link.lastIsStop());
        // An auto-repeated press alone does not start driving.
        rig.press(Qt::Key_A, true);
        QVERIFY(rig.link.lastIsStop());
        QVERIFY(!rig.panel->isDriving());
    }

    void switchedOffKeysDoNothing()
    {
        Rig rig;
        rig.panel->setTeleopEnabled(false);
        QVERIFY(!rig.panel->enableBox()->isChecked());
        for (int key : {Qt::Key_W, Qt::Key_A, Qt::Key_Down, Qt::Key_Right, Qt::Key_Space}) {
            rig.press(key);
            rig.release(key);
        }
        QVERIFY(rig.link.calls.empty());
        // On again, driving; switching off while driving stops.
        rig.panel->enableBox()->click();
        QVERIFY(rig.panel->isTeleopEnabled());
        QVERIFY(rig.panel->hasFocus());
        rig.press(Qt::Key_W);
        QVERIFY(rig.link.lastIsSpeeds(100, 100));
        rig.panel->enableBox()->click();
        QVERIFY(!rig.panel->isTeleopEnabled());
        QVERIFY(rig.link.lastIsStop());
        const size_t calls = rig.link.calls.size();
        rig.release(Qt::Key_W);
        rig.press(Qt::Key_S);
        QCOMPARE(rig.link.calls.size(), calls);
    }

    void drivingKeysWinOverShortcuts()
    {
        Rig rig;
        QAction action(&rig.window);
        action.setShortcut(QKeySequence(Qt::Key_W));
        rig.window.addAction(&action);
        QSignalSpy triggered(&action, &QAction::triggered);
        rig.press(Qt::Key_W);
        rig.release(Qt::Key_W);
        QCOMPARE(triggered.count(), 0);
        QVERIFY(!rig.link.calls.empty());
        QVERIFY(rig.link.calls.front().left == 100 && rig.link.calls.front().right == 100);
        QVERIFY(rig.link.lastIsStop());
        rig.panel->setTeleopEnabled(false); // off, the shortcut is the window's again
        const size_t calls = rig.link.calls.size();
        rig.press(Qt::Key_W);
        rig.release(Qt::Key_W);
        QCOMPARE(triggered.count(), 1);
        QCOMPARE(rig.link.calls.size(), calls);
    }

    void slidersSetTheSpeeds()
    {
        Rig rig;
        rig.panel->forwardSlider()->setValue(250);
        QVERIFY(rig.link.calls.empty()); // no key held: nothing to send
        rig.press(Qt::Key_W);
        QVERIFY(rig.link.lastIsSpeeds(250, 250));
        rig.panel->forwardSlider()->setValue(180); // a held key follows the slider at once
        QVERIFY(rig.link.lastIsSpeeds(180, 180));
        rig.press(Qt::Key_A);
        QVERIFY(rig.link.lastIsSpeeds(140, 220));
        rig.panel->turnSlider()->setValue(10);
        QVERIFY(rig.link.lastIsSpeeds(170, 190));
        QCOMPARE(rig.panel->forwardSpeed(), 180);
        QCOMPARE(rig.panel->turnSpeed(), 10);
        QCOMPARE(rig.panel->forwardSlider()->maximum(), 360);
    }

    void aHeldKeyIsRefreshedAndStopsForGood()
    {
        Rig rig;
        rig.press(Qt::Key_W);
        // The link's own deadman stops a command not refreshed: held, it is sent again.
        QTRY_VERIFY(rig.link.calls.size() >= 3);
        for (const RecordingLink::Call& c : rig.link.calls) {
            QVERIFY(!c.stop && c.left == 100 && c.right == 100);
        }
        rig.release(Qt::Key_W);
        QVERIFY(rig.link.lastIsStop());
        const size_t calls = rig.link.calls.size();
        QTest::qWait(3 * TeleopPanel::refreshMs);
        QCOMPARE(rig.link.calls.size(), calls);
    }

    void linkStateChangeChangingLinksAndDestructionStop()
    {
        Rig rig;
        rig.press(Qt::Key_W);
        rig.link.setState(RobotLink::State::Lost);
        QVERIFY(rig.link.lastIsStop());
        QVERIFY(!rig.panel->isDriving());
        QVERIFY(labelsOf(rig.panel).contains(QStringLiteral("Lost (recording link)")));
        rig.release(Qt::Key_W);
        rig.link.setState(RobotLink::State::Connected);

        RecordingLink other;
        rig.press(Qt::Key_W);
        QVERIFY(rig.link.lastIsSpeeds(100, 100));
        rig.panel->setLink(&other);
        QVERIFY(rig.link.lastIsStop()); // the old link was stopped
        const int stops = rig.link.stops();
        QVERIFY(other.calls.empty());
        rig.release(Qt::Key_W); // the held key belonged to the old link
        QVERIFY(other.calls.empty());
        rig.press(Qt::Key_D);
        QVERIFY(other.lastIsSpeeds(40, -40));
        delete rig.panel;
        QVERIFY(other.lastIsStop());
        QCOMPARE(rig.link.stops(), stops); // nothing more to the first link
    }

    void aDestroyedLinkIsForgotten()
    {
        Rig rig;
        auto* link = new RecordingLink;
        rig.panel->setLink(link);
        rig.press(Qt::Key_W);
        QVERIFY(link->lastIsSpeeds(100, 100));
        delete link;
        QVERIFY(!rig.panel->link());
        QVERIFY(!rig.panel->isDriving());
        rig.release(Qt::Key_W); // nothing to crash on
        QVERIFY(labelsOf(rig.panel).contains(QStringLiteral("no robot")));
    }

    void showsWhatTheRobotReports()
    {
        Rig rig;
        QVERIFY(labelsOf(rig.panel).contains(QStringLiteral("Connected (recording link)")));
        wifibot::Reply reply;
        reply.leftSpeed = 98;
        reply.rightSpeed = -97;
        reply.batteryDeciVolts = 117;
        reply.leftOdometry = 16080;
        reply.rightOdometry = -1234;
        reply.irFrontLeft = 11;
        reply.irFrontRight = 22;
        reply.irRearLeft = 33;
        reply.irRearRight = 44;
        Q_EMIT rig.link.replyReceived(reply);
        const QString shown = labelsOf(rig.panel);
        QVERIFY2(
            shown.contains(QStringLiteral("left 98, right -97 ticks/50 ms")), qPrintable(shown));
        QVERIFY(shown.contains(QStringLiteral("left 16080, right -1234 ticks")));
        QVERIFY(shown.contains(QStringLiteral("11.7 V")));
        QVERIFY(shown.contains(QStringLiteral("front 11 / 22, rear 33 / 44")));
    }

    void keysDriveTheSimulatedRobotOverTcp()
    {
        SimRobots robots(quietWorld());
        WifibotSimServer server(robots);
        QVERIFY2(server.listen(QHostAddress::LocalHost, 0), qPrintable(server.errorString()));
        std::vector<wifibot::Command> applied;
        connect(&server, &WifibotSimServer::commandApplied, this,
            [&applied](const wifibot::Command& c) { applied.push_back(c); });
        TcpRobotLink::Options options;
        options.port = server.port();
        options.replyTimeoutMs = 3000; // a loaded machine is no lost robot
        TcpRobotLink link(options);

        QWidget window;
        auto* layout = new QVBoxLayout(&window);
        auto* panel = new TeleopPanel(&window);
        layout->addWidget(panel);
        panel->setLink(&link);
        panel->setTeleopEnabled(true);
        window.show();
        window.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        QTRY_VERIFY(panel->hasFocus());
        link.open();
        QTRY_COMPARE_WITH_TIMEOUT(link.state(), RobotLink::State::Connected, 5000);
        QTRY_VERIFY(labelsOf(panel).contains(QStringLiteral("Connected (Wifibot at 127.0.0.1")));
        const std::int32_t before = robots.reply().leftOdometry;
        QCOMPARE(robots.reply().leftSpeed, 0);

        QTest::simulateEvent(window.windowHandle(), true, Qt::Key_W, Qt::NoModifier, {}, false);
        // Both wheels turn forward, for longer than the link's 250 ms deadman: 2000 ticks at
        // 100 per 50 ms take a second.
        QTRY_COMPARE_WITH_TIMEOUT(robots.reply().leftSpeed, 100, 5000);
        QTRY_VERIFY_WITH_TIMEOUT(robots.reply().leftOdometry > before + 2000, 10000);
        QVERIFY(robots.reply().rightOdometry > before + 2000);
        QTRY_VERIFY(labelsOf(panel).contains(QStringLiteral("left 100, right 100 ticks/50 ms")));

        QTest::simulateEvent(window.windowHandle(), false, Qt::Key_W, Qt::NoModifier, {}, false);
        QTRY_COMPARE_WITH_TIMEOUT(robots.reply().leftSpeed, 0, 5000);
        QVERIFY(!applied.empty());
        QCOMPARE(applied.back(), wifibot::Command{});
        // Stopped for good: the odometry stands still over the next replies.
        const std::int32_t stoppedAt = robots.reply().leftOdometry;
        QSignalSpy replies(&link, &RobotLink::replyReceived);
        QTRY_VERIFY_WITH_TIMEOUT(replies.count() >= 6, 5000);
        QCOMPARE(robots.reply().leftOdometry, stoppedAt);
        QCOMPARE(robots.reply().rightSpeed, 0);
        QVERIFY(labelsOf(panel).contains(QStringLiteral("left 0, right 0 ticks/50 ms")));
    }

    void theWindowConnectsDrivesAndDisconnects()
    {
        SimRobots robots(quietWorld());
        WifibotSimServer server(robots);
        QVERIFY2(server.listen(QHostAddress::LocalHost, 0), qPrintable(server.errorString()));
        std::vector<wifibot::Command> applied;
        connect(&server, &WifibotSimServer::commandApplied, this,
            [&applied](const wifibot::Command& c) { applied.push_back(c); });

        MainWindow window;
        RobotConnection* robot = window.robot();
        QVERIFY(robot);
        QAction* connectAction = nullptr;
        QAction* disconnectAction = nullptr;
        for (QAction* a : robot->menu()->actions()) {
            if (a->text() == QStringLiteral("&Connect to Wifibot...")) {
                connectAction = a;
            } else if (a->text() == QStringLiteral("&Disconnect")) {
                disconnectAction = a;
            }
        }
        QVERIFY(connectAction && disconnectAction);
        QVERIFY(window.menuBar()->actions().contains(robot->menu()->menuAction()));
        QVERIFY(!disconnectAction->isEnabled());
        QCOMPARE(robot->statusLabel()->text(), QStringLiteral("No robot"));
        window.show();
        window.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        QVERIFY(robot->dock()->isVisible());

        TcpRobotLink::Options options;
        options.port = server.port();
        options.replyTimeoutMs = 3000; // a loaded machine is no lost robot
        robot->connectTo(options);
        QVERIFY(disconnectAction->isEnabled());
        const QString connected
            = QStringLiteral("Wifibot at 127.0.0.1:%1: Connected").arg(server.port());
        QTRY_COMPARE_WITH_TIMEOUT(robot->statusLabel()->text(), connected, 5000);

        TeleopPanel* panel = robot->panel();
        QCOMPARE(panel->link(), robot->link());
        panel->setTeleopEnabled(true);
        QTRY_VERIFY(panel->hasFocus());
        QTest::simulateEvent(window.windowHandle(), true, Qt::Key_Up, Qt::NoModifier, {}, false);
        QTRY_COMPARE_WITH_TIMEOUT(robots.reply().leftSpeed, 100, 5000);
        // Disconnecting while the key is held: a stop frame is the last command.
        disconnectAction->trigger();
        QVERIFY(!robot->link());
        QVERIFY(!disconnectAction->isEnabled());
        QCOMPARE(robot->statusLabel()->text(), QStringLiteral("No robot"));
        QVERIFY(!applied.empty());
        QTRY_COMPARE_WITH_TIMEOUT(applied.back(), wifibot::Command{}, 3000);
        QTRY_COMPARE_WITH_TIMEOUT(server.clientCount(), 0, 3000);
        QTest::simulateEvent(window.windowHandle(), false, Qt::Key_Up, Qt::NoModifier, {}, false);
    }
};

QTEST_MAIN(TestTeleopPanel)
#include "testteleoppanel.moc"
