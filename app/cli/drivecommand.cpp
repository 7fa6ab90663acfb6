#include "drivecommand.h"

#include <csignal>

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTimer>

#include "cliutil.h"
#include "interruptwatch.h"
#include "robot/tcprobotlink.h"

namespace tandem::cli {

namespace {

const char* const usage
    = "Usage: tandem-cli drive --host H [--port 15020] --left L --right R --duration S\n"
      "                        [--deadman-ms 250]\n";

} // namespace

int runDrive(const QStringList& arguments)
{
    QCommandLineParser parser;
    parser.addOptions({
        {QStringLiteral("host"), QStringLiteral("The robot's address."), QStringLiteral("H")},
        {QStringLiteral("port"), QStringLiteral("Its protocol port (15020)."), QStringLiteral("P")},
        {QStringLiteral("left"),
            QStringLiteral("Left wheel speed, ticks per 50 ms (-360..360, negative backwards)."),
            QStringLiteral("L")},
        {QStringLiteral("right"), QStringLiteral("Right wheel speed, likewise."),
            QStringLiteral("R")},
        {QStringLiteral("duration"), QStringLiteral("Seconds to drive."), QStringLiteral("S")},
        {QStringLiteral("deadman-ms"),
            QStringLiteral("A command not refreshed this long becomes a stop (250)."),
            QStringLiteral("MS")},
        {QStringLiteral("help"), QStringLiteral("Show this help.")},
    });
    if (const auto done = parseCommandLine(parser, arguments, "drive", usage)) {
        return *done;
    }
    for (const char* required : {"host", "left", "right", "duration"}) {
        if (!parser.isSet(QString::fromLatin1(required))) {
            err() << "tandem-cli drive: --" << required << " is required\n" << usage;
            return ExitUsage;
        }
    }
    OptionReader read(parser);
    TcpRobotLink::Options o;
    o.host = parser.value(QStringLiteral("host"));
    o.port = quint16(read.integer(QStringLiteral("port"), 15020, 1, 65535));
    o.deadmanMs = read.integer(QStringLiteral("deadman-ms"), o.deadmanMs, 60, 60000);
    const int left = read.integer(QStringLiteral("left"), 0, -360, 360);
    const int right = read.integer(QStringLiteral("right"), 0, -360, 360);
    const double duration = read.number(QStringLiteral("duration"), 1, 0.05, 86400);
    if (!read.ok()) {
        err() << "tandem-cli drive: " << read.error() << "\n";
        return ExitUsage;
    }

    TcpRobotLink link(o);
    wifibot::Reply last;
    bool haveReply = false;
    bool everConnected = false;
    QElapsedTimer clock;
    QObject::connect(&link, &RobotLink::replyReceived, [&](const wifibot::Reply& r) {
        last = r;
        haveReply = true;
    });
    QObject::connect(&link, &RobotLink::stateChanged, [&](RobotLink::State s) {
        if (s == RobotLink::State::Connected) {
            if (everConnected) {
                out() << QStringLiteral("t=%1 link regained\n")
                             .arg(clock.elapsed() / 1000.0, 0, 'f', 1);
            }
            everConnected = true;
        } else if (s == RobotLink::State::Lost) {
            out() << QStringLiteral("t=%1 link lost: %2\n")
                         .arg(clock.elapsed() / 1000.0, 0, 'f', 1)
                         .arg(link.lastError());
        }
        out().flush();
    });
    // The command is refreshed well within the deadman; a report every second.
    QTimer refresh;
    refresh.setInterval(std::max(20, o.deadmanMs / 3));
    QObject::connect(&refresh, &QTimer::timeout, [&] { link.setSpeeds(left, right); });
    QTimer report;
    report.setInterval(1000);
    std::uint64_t crcReported = 0;
    QObject::connect(&report, &QTimer::timeout, [&] {
        QString line = QStringLiteral("t=%1 ").arg(clock.elapsed() / 1000.0, 0, 'f', 1);
        if (haveReply) {
            line += QStringLiteral("odometry left=%1 right=%2 speed left=%3 right=%4 battery=%5 V")
                        .arg(last.leftOdometry)
                        .arg(last.rightOdometry)
                        .arg(last.leftSpeed)
                        .arg(last.rightSpeed)
                        .arg(last.batteryDeciVolts / 10.0, 0, 'f', 1);
        } else {
            line += QStringLiteral("no reply yet");
        }
        // The robot answers each command in turn; far behind, its odometry is old news.
        if (link.replyLagMs() > 2 * o.commandPeriodMs) {
            line += QStringLiteral(" (replies %1 ms behind)").arg(link.replyLagMs());
        }
        if (link.crcErrors() != crcReported) {
            line += QStringLiteral(" (CRC errors: %1 corrupt replies dropped)")
                        .arg(link.crcErrors());
            crcReported = link.crcErrors();
        }
        out() << line << "\n";
        out().flush();
    });
    QTimer end;
    end.setSingleShot(true);
    QObject::connect(&end, &QTimer::timeout, [&] { QCoreApplication::exit(0); });

    InterruptWatch interrupts("drive");
    interrupts.onInterrupt([&](int signal) {
        out() << QStringLiteral("t=%1 interrupted by %2: stopping\n")
                     .arg(clock.elapsed() / 1000.0, 0, 'f', 1)
                     .arg(signal == SIGINT ? QStringLiteral("SIGINT") : QStringLiteral("SIGTERM"));
        out().flush();
        QCoreApplication::exit(0);
    });

    clock.start();
    link.setSpeeds(left, right);
    link.open();
    refresh.start();
    report.start();
    end.start(int(duration * 1000));
    QCoreApplication::exec();

    const bool connectedAtEnd = link.state() == RobotLink::State::Connected;
    link.close(); // sends the stop frame
    out() << QStringLiteral("stopped: replies=%1 crc_errors=%2\n")
                 .arg(link.replies())
                 .arg(link.crcErrors());
    if (interrupts.signal() != 0) {
        return 128 + interrupts.signal(); // as a shell reports a command its signal ended
    }
    if (!everConnected) {
        err() << "tandem-cli drive: could not connect: " << link.lastError() << "\n";
        return ExitFailure;
    }
    if (!connectedAtEnd) {
        err() << "tandem-cli drive: the link was lost and not regained before the end: "
              << link.lastError() << "\n";
        return ExitFailure;
    }
    return ExitOk;
}

} // namespace tandem::cli
