#include "drivecommand.h"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <functional>
#include <optional>

#include <fcntl.h>
#include <unistd.h>

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QSocketNotifier>
#include <QTimer>

#include "cliutil.h"
#include "robot/tcprobotlink.h"

namespace tandem::cli {

namespace {

const char* const usage
    = "Usage: tandem-cli drive --host H [--port 15020] --left L --right R --duration S\n"
      "                        [--deadman-ms 250]\n";

int g_signalPipe[2] = {-1, -1};

void onSignal(int signal)
{
    // Only async-signal-safe calls here: the event loop reads the byte and does the rest.
    const int savedErrno = errno;
    const auto byte = static_cast<unsigned char>(signal);
    [[maybe_unused]] const ssize_t written = ::write(g_signalPipe[1], &byte, 1);
    errno = savedErrno;
}

/**
 * While it lives, SIGINT and SIGTERM reach the event loop through a self-pipe read by a
 * QSocketNotifier and call the onInterrupt() handler there; the previous handlers come back when
 * it goes.
 */
class InterruptWatch
{
public:
    InterruptWatch()
    {
        if (::pipe2(g_signalPipe, O_CLOEXEC | O_NONBLOCK) != 0) {
            err() << "tandem-cli drive: warning: no signal pipe (" << std::strerror(errno)
                  << "); Ctrl-C will end it without a stop frame, the firmware's watchdog stops "
                     "the motors\n";
            return;
        }
        m_notifier.emplace(g_signalPipe[0], QSocketNotifier::Read);
        QObject::connect(&*m_notifier, &QSocketNotifier::activated, &*m_notifier, [this] {
            unsigned char byte = 0;
            while (::read(g_signalPipe[0], &byte, 1) == 1) {
                if (m_signal == 0) {
                    m_signal = byte;
                    if (m_onSignal) {
                        m_onSignal(m_signal);
                    }
                }
            }
        });
        struct sigaction action = {};
        action.sa_handler = onSignal;
        sigemptyset(&action.sa_mask);
        action.sa_flags = SA_RESTART;
        ::sigaction(SIGINT, &action, &m_oldInt);
        ::sigaction(SIGTERM, &action, &m_oldTerm);
    }
    ~InterruptWatch()
    {
        if (!m_notifier) {
            return;
        }
        ::sigaction(SIGINT, &m_oldInt, nullptr);
        ::sigaction(SIGTERM, &m_oldTerm, nullptr);
        m_notifier.reset();
        ::close(g_signalPipe[0]);
        ::close(g_signalPipe[1]);
        g_signalPipe[0] = g_signalPipe[1] = -1;
    }
    InterruptWatch(const InterruptWatch&) = delete;
    InterruptWatch& operator=(const InterruptWatch&) = delete;

    /** @brief Called in the event loop with the first signal that came. */
    void onInterrupt(std::function<void(int)> handler) { m_onSignal = std::move(handler); }
    /** @brief The first signal that came, 0 when none. */
    int signal() const { return m_signal; }

private:
    std::optional<QSocketNotifier> m_notifier;
    std::function<void(int)> m_onSignal;
    struct sigaction m_oldInt = {};
    struct sigaction m_oldTerm = {};
    int m_signal = 0;
};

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

    InterruptWatch interrupts;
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
