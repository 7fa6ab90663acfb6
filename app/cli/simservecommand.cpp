#include "simservecommand.h"

#include <atomic>
#include <csignal>

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QFile>
#include <QHostAddress>
#include <QTextStream>
#include <QTimer>

#include "cliutil.h"
#include "sim/crossingrobots.h"
#include "sim/mjpegserver.h"
#include "sim/simcamerastreamer.h"
#include "sim/simrobots.h"
#include "sim/simworld.h"
#include "sim/wifibotsimserver.h"

namespace tandem::cli {

namespace {

const char* const usage
    = "Usage: tandem-cli sim-serve [--port 15020] [--camera-port 8080] [--bind 127.0.0.1]\n"
      "                            [--trajectory circle|line|figure8|stopgo|random] [--seed S]\n"
      "                            [--fps F] [--delay-ms MS] [--quit-after SECONDS]\n"
      "                            [--truth FILE] [--robots N]\n";

std::atomic<bool> g_stop{false};

void onSignal(int)
{
    g_stop = true;
}

} // namespace

int runSimServe(const QStringList& arguments)
{
    QCommandLineParser parser;
    parser.addOptions({
        {QStringLiteral("port"), QStringLiteral("Wifibot protocol port (default 15020)."),
            QStringLiteral("PORT")},
        {QStringLiteral("camera-port"), QStringLiteral("MJPEG camera port (default 8080)."),
            QStringLiteral("PORT")},
        {QStringLiteral("bind"), QStringLiteral("Address to listen on (default 127.0.0.1)."),
            QStringLiteral("ADDRESS")},
        {QStringLiteral("trajectory"), QStringLiteral("The leader's drive (default circle)."),
            QStringLiteral("T")},
        {QStringLiteral("seed"), QStringLiteral("Seed of the world (default 1)."),
            QStringLiteral("S")},
        {QStringLiteral("robots"),
            QStringLiteral("Robots in the world besides the follower, the leader included (1-4; "
                           "default 1): the others cross the camera's line of sight."),
            QStringLiteral("N")},
        {QStringLiteral("fps"), QStringLiteral("Camera frame rate (default 15)."),
            QStringLiteral("F")},
        {QStringLiteral("delay-ms"), QStringLiteral("Camera pipeline delay (default 250)."),
            QStringLiteral("MS")},
        {QStringLiteral("quit-after"), QStringLiteral("Stop after SECONDS (default: never)."),
            QStringLiteral("SECONDS")},
        {QStringLiteral("truth"),
            QStringLiteral("Write the world's truth every 50 ms to FILE: t_s, the leader's true "
                           "distance and offset from the follower's camera, both robots' "
                           "positions (cm); with --robots N > 1 a row per robot, its own, and "
                           "a last column robot (0 the leader)."),
            QStringLiteral("FILE")},
        {QStringLiteral("help"), QStringLiteral("Show this help.")},
    });
    if (const auto done = parseCommandLine(parser, arguments, "sim-serve", usage)) {
        return *done;
    }
    OptionReader read(parser);
    const int port = read.integer(QStringLiteral("port"), 15020, 0, 65535);
    const int cameraPort = read.integer(QStringLiteral("camera-port"), 8080, 0, 65535);
    const QString trajectory
        = read.choice(QStringLiteral("trajectory"), QStringLiteral("circle"), trajectoryNames());
    const auto seed = std::uint32_t(read.number(QStringLiteral("seed"), 1, 0, 4294967295.0));
    const int robotCount = read.integer(QStringLiteral("robots"), 1, 1, CrossingRobots::kMaxRobots);
    const double fps = read.number(QStringLiteral("fps"), 15.0, 1.0, 60.0);
    const int delayMs = read.integer(QStringLiteral("delay-ms"), 250, 0, 10000);
    const double quitAfter = read.number(QStringLiteral("quit-after"), 0.0, 0.0, 1e6);
    if (!read.ok()) {
        err() << "tandem-cli sim-serve: " << read.error() << "\n";
        return ExitUsage;
    }
    const QString bindText = parser.isSet(QStringLiteral("bind"))
        ? parser.value(QStringLiteral("bind"))
        : QStringLiteral("127.0.0.1");
    QHostAddress bind;
    if (!bind.setAddress(bindText)) {
        err() << "tandem-cli sim-serve: --bind: '" << bindText << "' is not an IP address\n";
        return ExitUsage;
    }

    SimRobots::Options options;
    trajectoryFromName(trajectory, &options.trajectory);
    options.seed = seed;
    options.robots = robotCount;
    SimRobots robots(options);
    WifibotSimServer protocol(robots);
    if (!protocol.listen(bind, quint16(port))) {
        err() << "tandem-cli sim-serve: cannot listen on " << bindText << ":" << port << ": "
              << protocol.errorString() << "\n";
        return ExitFailure;
    }
    MjpegServer camera;
    if (!camera.listen(bind, quint16(cameraPort))) {
        err() << "tandem-cli sim-serve: cannot listen on " << bindText << ":" << cameraPort << ": "
              << camera.errorString() << "\n";
        return ExitFailure;
    }
    SimCameraStreamer streamer(robots, seed);
    streamer.setFrameRate(fps);
    streamer.setDelayMs(delayMs);
    QObject::connect(&streamer, &SimCameraStreamer::frameReady, &camera,
        [&camera](const QByteArray& jpeg, qint64) { camera.publish(jpeg); });
    streamer.start();

    // The truth, so that a follow run against this world can be judged: whole lines, flushed,
    // so a reader sees every row up to the last 50 ms while the server runs.
    QFile truthFile(parser.value(QStringLiteral("truth")));
    QTextStream truth(&truthFile);
    QTimer truthTimer;
    if (parser.isSet(QStringLiteral("truth"))) {
        if (!truthFile.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text)) {
            err() << "tandem-cli sim-serve: --truth: " << truthFile.fileName()
                  << ": cannot be written: " << truthFile.errorString() << "\n";
            return ExitFailure;
        }
        const bool several = robots.robotCount() > 1;
        truth << "t_s,true_distance_cm,true_offset_cm,leader_x_cm,leader_y_cm,follower_x_cm,"
                 "follower_y_cm"
              << (several ? ",robot\n" : "\n");
        truth.flush();
        const std::int64_t startMs = protocol.nowMs();
        const PinholeCamera pinhole;
        truthTimer.setInterval(50);
        truthTimer.setTimerType(Qt::PreciseTimer);
        QObject::connect(
            &truthTimer, &QTimer::timeout, &truthTimer, [&, startMs, pinhole, several] {
                const std::int64_t nowMs = protocol.nowMs();
                robots.advance(nowMs);
                const Pose2D& follower = robots.followerPose();
                const std::vector<Pose2D> poses = robots.robotPoses();
                const auto cm = [](double v) { return QString::number(v, 'f', 2); };
                const QString t = QString::number((nowMs - startMs) / 1000.0, 'f', 3);
                // The leader's columns keep their names; with several robots each has its row.
                for (size_t r = 0; r < poses.size(); ++r) {
                    const Pose2D& robot = poses[r];
                    const LeaderGeometry g = leaderGeometry(pinhole, follower, robot);
                    truth << t << ',' << cm(g.distanceCm) << ',' << cm(g.offsetCm) << ','
                          << cm(robot.x * 100) << ',' << cm(robot.y * 100) << ','
                          << cm(follower.x * 100) << ',' << cm(follower.y * 100);
                    if (several) {
                        truth << ',' << r;
                    }
                    truth << '\n';
                }
                truth.flush();
            });
        truthTimer.start();
    }

    out() << "Wifibot protocol on " << bindText << ":" << protocol.port() << "\n"
          << "camera on http://" << bindText << ":" << camera.port() << "/?action=stream\n"
          << "leader: " << trajectory << ", seed " << seed << "; Ctrl+C stops\n";
    out().flush();

    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    QTimer poll;
    QObject::connect(&poll, &QTimer::timeout, qApp, [] {
        if (g_stop) {
            QCoreApplication::quit();
        }
    });
    poll.start(50);
    if (quitAfter > 0) {
        QTimer::singleShot(int(quitAfter * 1000), qApp, &QCoreApplication::quit);
    }
    QCoreApplication::exec();
    streamer.stop();
    out() << "served " << protocol.validFrames() << " commands (" << protocol.crcErrors()
          << " CRC errors), " << streamer.framesRendered() << " camera frames\n";
    return ExitOk;
}

} // namespace tandem::cli
