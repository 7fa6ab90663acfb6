#include <cmath>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QHostAddress>
#include <QLabel>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QSpinBox>
#include <QFile>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include "detectionview.h"
#include "estimation/profilefile.h"
#include "followpanel.h"
#include "liverun.h"
#include "mainwindow.h"
#include "thresholdspanel.h"
#include "robot/tcprobotlink.h"
#include "robotconnection.h"
#include "robotfollower.h"
#include "sim/mjpegserver.h"
#include "testsupport.h"
#include "video/replaysource.h"

using namespace tandem;

namespace {

FollowSimulationOptions simulatedWorld()
{
    QString error;
    auto world = test::simulatedWorld(600, &error);
    if (!world) {
        qFatal("%s", qPrintable(error));
    }
    FollowSimulationOptions o = *world;
    o.follow.offsetRotationGain = 1.0 / o.follow.trackCm;
    return o;
}

QStringList shippedCascades()
{
    QStringList files;
    for (const QString& name : wifiCascadeNames()) {
        files << QStringLiteral(TANDEM_CASCADES_DIR "/%1.xml").arg(name);
    }
    return files;
}

/** A run whose work throws, as a cascade or a decoder may deep inside OpenCV. */
class ThrowingRun final : public LiveRun
{
public:
    ~ThrowingRun() override { stop(); }
    bool start(bool openCv)
    {
        return launch([openCv]() -> QString {
            if (openCv) {
                CV_Error(cv::Error::StsBadArg, "bad frame");
            }
            throw std::runtime_error("index out of range");
        });
    }
    QString description() const override { return QStringLiteral("Throwing run"); }

protected:
    SessionSettings recordingSettings() const override { return {}; }
};

/** The frames @p window shows from now on, while the log lives: the connection goes with it
 *  (the window, closed while its run goes on, lets the run go on without it). */
struct FrameLog
{
    explicit FrameLog(MainWindow& window)
    {
        QObject::connect(window.liveRun(), &LiveRun::frameReady, &context,
            [this](const LiveFrame& f) { frames.push_back(f); });
    }
    std::vector<LiveFrame> frames;
    QObject context;
};

} // namespace

class TestLiveSources : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase()
    {
        // Settings of our own, not the user's.
        QVERIFY(m_config.isValid());
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, m_config.path());
        QCoreApplication::setOrganizationName(QStringLiteral("TandemTest"));
        QCoreApplication::setApplicationName(QStringLiteral("TestLiveSources"));
    }

    void init() { QSettings().clear(); }

    void layoutAndSettingsAreRestored()
    {
        {
            MainWindow window;
            window.resize(1300, 950);
            window.show();
            QVERIFY(QTest::qWaitForWindowExposed(&window));
            auto* neighbours = window.findChild<QDockWidget*>(QStringLiteral("neighboursDock"));
            auto* follow = window.findChild<QDockWidget*>(QStringLiteral("followDock"));
            QVERIFY(neighbours && follow);
            neighbours->hide();
            window.addDockWidget(Qt::LeftDockWidgetArea, follow);
            window.minNeighboursSlider()->setValue(9);
            QVERIFY(window.decisionOptions().historyCount == HistoryCount::Detected);
            window.thresholdsPanel()->historyCountCombo()->setCurrentIndex(1);
            QVERIFY(window.decisionOptions().historyCount == HistoryCount::Selected);
            window.followPanel()->setPointSpin()->setValue(135);
            window.followPanel()->pathCombo()->setCurrentIndex(1);    // median
            QVERIFY(window.followPanel()->headingBox()->isChecked()); // the default
            window.followPanel()->headingBox()->setChecked(false);
            QVERIFY(!window.searchOptions().autoGain);
            window.thresholdsPanel()->autoGainCheck()->setChecked(true);
            window.close();
        }
        MainWindow again;
        again.show();
        QVERIFY(QTest::qWaitForWindowExposed(&again));
        auto* neighbours = again.findChild<QDockWidget*>(QStringLiteral("neighboursDock"));
        auto* follow = again.findChild<QDockWidget*>(QStringLiteral("followDock"));
        QVERIFY(!neighbours->isVisible());
        QVERIFY(follow->isVisible());
        QCOMPARE(again.dockWidgetArea(follow), Qt::LeftDockWidgetArea);
        QCOMPARE(again.size(), QSize(1300, 950));
        QCOMPARE(again.minNeighboursSlider()->value(), 9);
        QCOMPARE(again.decisionOptions().minNeighbours, 9);
        QVERIFY(again.decisionOptions().historyCount == HistoryCount::Selected);
        QCOMPARE(again.thresholdsPanel()->historyCountCombo()->currentIndex(), 1);
        QCOMPARE(again.followPanel()->options().setPointCm, 135.0);
        QCOMPARE(again.followPanel()->options().path, MeasurementPath::Median);
        QVERIFY(!again.followPanel()->options().useHeading);
        QVERIFY(!again.followPanel()->headingBox()->isChecked());
        QVERIFY(again.searchOptions().autoGain);
        QVERIFY(!again.searchOptions().equalizeHistogram);
    }

    void followDockActsFromTheNextPeriod()
    {
        MainWindow window;
        window.show();
        window.setSimulationOptions(simulatedWorld());
        QVERIFY(window.startSimulation());
        FrameLog log(window);
        QTRY_VERIFY_WITH_TIMEOUT(log.frames.size() >= 5, 60000);
        const FollowStep& before = log.frames.back().step;
        QVERIFY(before.tracking);
        // The heading is on by default, and the dock shows the leader's estimated speed.
        QVERIFY2(window.followPanel()->errorsText().contains(QStringLiteral("Leader speed")),
            qPrintable(window.followPanel()->errorsText()));
        QCOMPARE(before.distanceErrorCm, before.ekfDistanceCm - 160.0);

        window.followPanel()->setPointSpin()->setValue(120);
        log.frames.clear();
        QTRY_VERIFY_WITH_TIMEOUT(log.frames.size() >= 3, 60000);
        const FollowStep& after = log.frames.back().step;
        QCOMPARE(after.distanceErrorCm, after.ekfDistanceCm - 120.0);

        // Stop following: estimates go on, the command is zero.
        window.followPanel()->followButton()->click();
        QVERIFY(!window.followPanel()->options().driving);
        log.frames.clear();
        QTRY_VERIFY_WITH_TIMEOUT(log.frames.size() >= 3, 60000);
        QCOMPARE(log.frames.back().step.leftCmS, 0.0);
        QCOMPARE(log.frames.back().step.rightCmS, 0.0);
        QVERIFY(log.frames.back().step.ekfDistanceCm > 0);
    }

    void searchSettingsRunAStillImageAgain()
    {
        MainWindow window;
        window.show();
        QSignalSpy shown(&window, &MainWindow::detectionShown);
        window.setCascades(
            {test::stockCascade(QStringLiteral("haarcascade_frontalface_alt2.xml"))});
        QVERIFY(window.openImage(test::opencvData(QStringLiteral("messi5.jpg"))));
        QTRY_VERIFY_WITH_TIMEOUT(!window.isBusy() && window.lastDetection(), 60000);
        // The paper's step, exactly (a rounded spin box once made it 1.053).
        QCOMPARE(window.searchOptions().scaleFactor, SearchOptions().scaleFactor);
        int widest = 0;
        for (const cv::Rect& r : window.lastDetection()->cascades[0].rawHits) {
            widest = std::max(widest, r.width);
        }
        QVERIFY(widest > 0);
        // Windows wider than any raw hit: none left, with a new detection.
        shown.clear();
        window.minWidthSpin()->setValue(widest + 1);
        QTRY_VERIFY_WITH_TIMEOUT(shown.count() >= 1 && !window.isBusy(), 60000);
        QCOMPARE(window.lastDetection()->minSize.width, widest + 1);
        QVERIFY(window.lastDetection()->cascades[0].rawHits.empty());
        shown.clear();
        window.minWidthSpin()->setValue(0);
        QTRY_VERIFY_WITH_TIMEOUT(shown.count() >= 1 && !window.isBusy(), 60000);
        QVERIFY(!window.lastDetection()->cascades[0].rawHits.empty());
        // A coarser scale step finds fewer raw hits.
        const size_t fine = window.lastDetection()->cascades[0].rawHits.size();
        shown.clear();
        window.scaleStepSpin()->setValue(0.77); // a scale factor of 1.3
        QTRY_VERIFY_WITH_TIMEOUT(shown.count() >= 1 && !window.isBusy(), 60000);
        QVERIFY(window.lastDetection()->cascades[0].rawHits.size() < fine);
    }

    void searchSettingsApplyLiveFromTheNextFrame()
    {
        MainWindow window;
        window.show();
        window.setSimulationOptions(simulatedWorld());
        QVERIFY(window.startSimulation());
        FrameLog log(window);
        QTRY_VERIFY_WITH_TIMEOUT(log.frames.size() >= 3, 60000);
        window.minWidthSpin()->setValue(150);
        QCOMPARE(window.liveRun()->searchOptions().minSize.width, 150);
        log.frames.clear();
        QTRY_VERIFY_WITH_TIMEOUT(log.frames.size() >= 3, 60000);
        QVERIFY(log.frames.back().detection.minSize.width >= 150);
    }

    void imageFolderRunsThroughTheCascades()
    {
        QTemporaryDir dir;
        const QString face = test::stockCascade(QStringLiteral("haarcascade_frontalface_alt2.xml"));
        for (int i = 0; i < 3; ++i) {
            QVERIFY(QFile::copy(test::opencvData(QStringLiteral("messi5.jpg")),
                dir.filePath(QStringLiteral("frame%1.jpg").arg(i))));
        }
        MainWindow window;
        window.show();
        window.setCascades({face});
        QVERIFY(window.openSource(dir.path()));
        FrameLog log(window);
        QSignalSpy finished(window.liveRun(), &LiveRun::finished);
        QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 60000);
        QCOMPARE(window.liveRun()->errorString(), QString());
        QCOMPARE(window.liveRun()->produced(), 3);
        QVERIFY(!log.frames.empty());
        // Messi's face, each frame (tracking keeps it).
        for (const LiveFrame& f : log.frames) {
            QVERIFY(!f.hasTruth);
            QCOMPARE(f.detection.cascades.size(), size_t(1));
            QVERIFY(!f.detection.cascades[0].rawHits.empty());
        }
        QCOMPARE(window.view()->image().size(),
            QImage(test::opencvData(QStringLiteral("messi5.jpg"))).size());
        // Ended by itself: not live any more, nothing to record.
        QVERIFY(!window.isLive());
        QVERIFY(window.startRecording(dir.path()).isEmpty());
    }

    void thresholdsAfterALiveRunNeverRedecideItsFrame()
    {
        // The simulation has five cascades, the still view one: redeciding the last live
        // detection with the still detector would index past its bank.
        MainWindow window;
        window.show();
        window.setCascades(
            {test::stockCascade(QStringLiteral("haarcascade_frontalface_alt2.xml"))});
        window.setSimulationOptions(simulatedWorld());
        QVERIFY(window.startSimulation());
        QTRY_VERIFY_WITH_TIMEOUT(window.liveStats().frames >= 3, 60000);
        window.stopLive();
        window.minNeighboursSlider()->setValue(7);
        window.minPercentageSlider()->setValue(20);
        QVERIFY(!window.lastDetection());
    }

    void mjpegStreamOfTheSimulatedRobot()
    {
        // The Wifibot's camera path: MJPEG over HTTP from sim-serve, on loopback.
        QProcess server;
        const test::SimServePorts ports
            = test::startSimServe(server, QStringLiteral(TANDEM_CLI), 60);
        QVERIFY2(ports.camera != 0, ports.banner.constData());
        MainWindow window;
        window.show();
        window.setCascades(shippedCascades());
        const QString url = QStringLiteral("http://127.0.0.1:%1/?action=stream").arg(ports.camera);
        QVERIFY(window.openSource(url));
        FrameLog log(window);
        QTRY_VERIFY_WITH_TIMEOUT(log.frames.size() >= 10, 60000);
        QCOMPARE(window.liveRun()->description(), url);
        QCOMPARE(log.frames.back().image.cols, 640);
        QCOMPARE(log.frames.back().image.rows, 480);
        // The leader is in sight of the parked follower: the cascades find it.
        int hits = 0;
        for (const LiveFrame& f : log.frames) {
            hits += f.detection.decision.hit ? 1 : 0;
        }
        QVERIFY2(hits >= 5, qPrintable(QString::number(hits)));
        window.stopLive();
        QVERIFY(!window.isLive());
        server.kill();
        server.waitForFinished();
    }

    void followsWithARobotThroughItsCamera()
    {
        // sim-serve is a whole Wifibot: its camera as MJPEG, its wheels over the protocol.
        QProcess server;
        const test::SimServePorts ports
            = test::startSimServe(server, QStringLiteral(TANDEM_CLI), 120);
        QVERIFY2(ports.camera != 0 && ports.protocol != 0, ports.banner.constData());
        MainWindow window;
        window.show();
        window.setCascades(shippedCascades());
        window.setSimulationOptions(simulatedWorld()); // the simulated camera's profile
        TcpRobotLink::Options link;
        link.port = ports.protocol;
        window.robot()->connectTo(link);
        TcpRobotLink* robot = window.robot()->link();
        QTRY_VERIFY_WITH_TIMEOUT(robot->state() == RobotLink::State::Connected, 15000);
        std::vector<wifibot::Reply> replies;
        connect(robot, &RobotLink::replyReceived, this,
            [&replies](const wifibot::Reply& r) { replies.push_back(r); });
        QVERIFY(!window.startRobotFollowing()); // no camera yet

        QVERIFY(window.openSource(
            QStringLiteral("http://127.0.0.1:%1/?action=stream").arg(ports.camera)));
        QTRY_VERIFY_WITH_TIMEOUT(window.liveStats().frames >= 3, 60000);
        QVERIFY(window.startRobotFollowing());
        QTRY_VERIFY_WITH_TIMEOUT(window.robotFollower()->periods() >= 60, 30000); // 3 s
        QVERIFY(window.robotFollower()->lastStep()->tracking);
        QTRY_VERIFY_WITH_TIMEOUT(!replies.empty(), 5000);
        const wifibot::Reply before = replies.back();
        QTRY_VERIFY_WITH_TIMEOUT(window.robotFollower()->periods() >= 100, 30000);
        const wifibot::Reply after = replies.back();
        // The robot drove: its own odometry moved under the follower's commands.
        QVERIFY2(std::abs(after.leftOdometry - before.leftOdometry)
                    + std::abs(after.rightOdometry - before.rightOdometry)
                > 50,
            qPrintable(QStringLiteral("%1 %2 -> %3 %4")
                           .arg(before.leftOdometry)
                           .arg(before.rightOdometry)
                           .arg(after.leftOdometry)
                           .arg(after.rightOdometry)));

        // The camera gone, the robot stops.
        window.stopLive();
        QVERIFY(!window.robotFollower()->isFollowing());
        replies.clear();
        QTRY_VERIFY_WITH_TIMEOUT(replies.size() >= 4, 5000);
        QCOMPARE(replies.back().leftSpeed, std::int16_t(0));
        QCOMPARE(replies.back().rightSpeed, std::int16_t(0));
        window.robot()->disconnectRobot();
        server.kill();
        server.waitForFinished();
    }

    void aStalledStreamIsShownAndStopsAtOnce()
    {
        // An MJPEG server that sends one frame, then nothing, the connection held open.
        MjpegServer server;
        QVERIFY(server.listen(QHostAddress::LocalHost, 0));
        std::vector<uchar> jpeg;
        QVERIFY(cv::imencode(".jpg", test::readImage(QStringLiteral("messi5.jpg")), jpeg));
        const QByteArray frame(reinterpret_cast<const char*>(jpeg.data()), qsizetype(jpeg.size()));
        // Published until the first client takes one, then never again.
        QTimer publish;
        QObject::connect(&publish, &QTimer::timeout, &server, [&] { server.publish(frame); });
        publish.start(100);

        MainWindow window;
        window.show();
        window.setCascades(shippedCascades());
        QVERIFY(window.openSource(
            QStringLiteral("http://127.0.0.1:%1/?action=stream").arg(server.port())));
        QTRY_VERIFY_WITH_TIMEOUT(window.liveStats().frames >= 1, 30000);
        publish.stop();
        auto* state = window.findChild<QLabel*>(QStringLiteral("captureState"));
        QVERIFY(state);
        // The capture calls it a stall after a second without a frame; the window says so.
        QTRY_VERIFY_WITH_TIMEOUT(state->isVisible(), 10000);
        QVERIFY2(
            state->text().startsWith(QStringLiteral("camera stalled ")), qPrintable(state->text()));
        QVERIFY(window.isLive());

        // Stop returns at once although the source's thread is held by the stalled stream.
        QElapsedTimer clock;
        clock.start();
        window.stopLive();
        const qint64 stopMs = clock.elapsed();
        QVERIFY2(stopMs < 100, qPrintable(QString::number(stopMs)));
        QVERIFY(!window.isLive());
        QVERIFY(!state->isVisible());
        // The window goes on: a still image runs while the old run winds down.
        QVERIFY(window.openImage(test::opencvData(QStringLiteral("messi5.jpg"))));
    }

    void aSourceThatCannotBeOpenedIsNamed()
    {
        MainWindow window;
        window.show();
        window.setCascades(
            {test::stockCascade(QStringLiteral("haarcascade_frontalface_alt2.xml"))});
        const QString missing = QStringLiteral("/nonexistent/tandem/video.avi");
        QVERIFY(window.openSource(missing));
        QSignalSpy finished(window.liveRun(), &LiveRun::finished);
        QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 30000);
        QVERIFY2(window.liveRun()->errorString().contains(missing),
            qPrintable(window.liveRun()->errorString()));
        // Told in a box that does not hold the window up.
        QMessageBox* box = nullptr;
        QTRY_VERIFY((box = window.findChild<QMessageBox*>()) != nullptr);
        QVERIFY(box->text().contains(missing));
        QVERIFY(!box->isModal() || box->windowModality() != Qt::ApplicationModal);
        box->close();
    }

    void recordThenReplay()
    {
        QTemporaryDir parent;
        MainWindow window;
        window.show();
        window.setCascades(shippedCascades());
        window.setSimulationOptions(simulatedWorld());
        QVERIFY(window.startSimulation());
        // Recording starts in mid-run, with the detector tracking and a history behind it.
        QTRY_VERIFY_WITH_TIMEOUT(window.liveStats().frames >= 8, 60000);
        const QString dir = window.startRecording(parent.path());
        QVERIFY(!dir.isEmpty());
        QVERIFY(window.liveRun()->isRecording());
        const int produced = window.liveRun()->produced();
        QTRY_VERIFY_WITH_TIMEOUT(window.liveRun()->produced() >= produced + 10, 60000);
        // Thresholds and search changed while recording: the replay applies them where they
        // took effect.
        window.minNeighboursSlider()->setValue(window.minNeighboursSlider()->value() + 4);
        QTRY_VERIFY_WITH_TIMEOUT(window.liveRun()->produced() >= produced + 15, 60000);
        window.scaleStepSpin()->setValue(0.9);
        QTRY_VERIFY_WITH_TIMEOUT(window.liveRun()->produced() >= produced + 20, 60000);
        QVERIFY(window.stopRecording());
        checkReplay(dir, 2);
        if (QTest::currentTestFailed()) {
            return;
        }
        QVERIFY(!window.liveRun()->isRecording());
        for (const char* name : {"frames.avi", "telemetry.csv", "settings.json"}) {
            QVERIFY2(QFile::exists(QDir(dir).filePath(QString::fromLatin1(name))), name);
        }
        QString error;
        const auto replay = ReplaySource::open(dir, &error);
        QVERIFY2(replay, qPrintable(error));
        const int recorded = int(replay->rows().size());
        QVERIFY(recorded >= 10);
        QVERIFY(replay->frameCount() >= 10);

        // The recording plays back in the window, with the simulation's truth, through the
        // recorded cascades whatever the window has loaded.
        window.setCascades(
            {test::stockCascade(QStringLiteral("haarcascade_frontalface_alt2.xml"))});
        QVERIFY(window.openSource(dir));
        FrameLog log(window);
        QSignalSpy finished(window.liveRun(), &LiveRun::finished);
        QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 120000);
        QCOMPARE(window.liveRun()->errorString(), QString());
        QVERIFY(!log.frames.empty());
        QVERIFY(log.frames.back().hasTruth);
        QVERIFY(log.frames.back().trueDistanceCm > 50);
        QCOMPARE(int(log.frames.back().detection.cascades.size()), 5);
    }

    void anExceptionOnTheWorkerEndsTheRunWithItsName()
    {
        for (const bool openCv : {true, false}) {
            ThrowingRun run;
            QSignalSpy finished(&run, &LiveRun::finished);
            QVERIFY(run.start(openCv));
            QTRY_COMPARE(finished.count(), 1);
            QVERIFY(run.hasEnded());
            QCOMPARE(run.errorString(),
                openCv ? QStringLiteral("Throwing run failed: OpenCV: bad frame")
                       : QStringLiteral("Throwing run failed: index out of range"));
        }
    }

    void sourceRecordingReplaysWithCheck()
    {
        // A video through the window, recorded in mid-run with a threshold changed on the way.
        QTemporaryDir parent;
        MainWindow window;
        window.show();
        window.setCascades(
            {test::stockCascade(QStringLiteral("haarcascade_frontalface_alt2.xml"))});
        QVERIFY(window.openSource(test::opencvData(QStringLiteral("vtest.avi"))));
        QTRY_VERIFY_WITH_TIMEOUT(window.liveRun()->produced() >= 5, 60000);
        const QString dir = window.startRecording(parent.path());
        QVERIFY(!dir.isEmpty());
        const int produced = window.liveRun()->produced();
        QTRY_VERIFY_WITH_TIMEOUT(window.liveRun()->produced() >= produced + 6, 60000);
        window.minNeighboursSlider()->setValue(0);
        QTRY_VERIFY_WITH_TIMEOUT(window.liveRun()->produced() >= produced + 12, 60000);
        QVERIFY(window.stopRecording());
        checkReplay(dir, 1);
    }

    void recordingKeepsTheSourcesFrameRate()
    {
        // A video file's frames.avi is marked with the file's own rate, not the default 15.
        const QString video = test::opencvData(QStringLiteral("vtest.avi"));
        const double fps
            = cv::VideoCapture(video.toStdString(), cv::CAP_FFMPEG).get(cv::CAP_PROP_FPS);
        QVERIFY2(fps > 0 && std::fabs(fps - 15.0) > 0.5, qPrintable(QString::number(fps)));
        QTemporaryDir parent;
        MainWindow window;
        window.show();
        window.setCascades(
            {test::stockCascade(QStringLiteral("haarcascade_frontalface_alt2.xml"))});
        QVERIFY(window.openSource(video));
        QTRY_VERIFY_WITH_TIMEOUT(window.liveRun()->produced() >= 2, 60000);
        const QString dir = window.startRecording(parent.path());
        QVERIFY(!dir.isEmpty());
        const int produced = window.liveRun()->produced();
        QTRY_VERIFY_WITH_TIMEOUT(window.liveRun()->produced() >= produced + 5, 60000);
        QVERIFY(window.stopRecording());
        QString error;
        const auto replay = ReplaySource::open(dir, &error);
        QVERIFY2(replay, qPrintable(error));
        QCOMPARE(replay->settings().fps, fps);
        QCOMPARE(replay->nominalFps(), fps);
        QCOMPARE(cv::VideoCapture(
                     QDir(dir).filePath(QStringLiteral("frames.avi")).toStdString(), cv::CAP_FFMPEG)
                     .get(cv::CAP_PROP_FPS),
            fps);
    }

private:
    /** `tandem-cli replay DIR --check` passes, and the telemetry holds the settings changes. */
    static void checkReplay(const QString& dir, int minChanges)
    {
        QString error;
        const auto replay = ReplaySource::open(dir, &error);
        QVERIFY2(replay, qPrintable(error));
        int changes = 0;
        for (const TelemetryRow& row : replay->rows()) {
            changes += row.settingsChange ? 1 : 0;
        }
        QVERIFY2(changes >= minChanges, qPrintable(QString::number(changes)));
        const test::ProcessRun run = test::runProcess(
            QStringLiteral(TANDEM_CLI), {QStringLiteral("replay"), dir, QStringLiteral("--check")});
        QVERIFY2(run.exitCode == 0, qPrintable(run.err + run.out));
        QVERIFY2(run.out.contains(QStringLiteral("matched=")), qPrintable(run.out));
    }

    QTemporaryDir m_config;
};

QTEST_MAIN(TestLiveSources)
#include "testlivesources.moc"
