#include <array>
#include <cmath>
#include <optional>

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include "estimation/profilefile.h"
#include "testsupport.h"

using namespace tandem;

namespace {

test::ProcessRun cli(const QStringList& args)
{
    return test::runProcess(QStringLiteral(TANDEM_CLI), args, 300000);
}

} // namespace

class TestCliFollow : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void followsInTheSimulatedWorld()
    {
        // Three seconds of the closed loop with the shipped cascades and profile: one CSV row per
        // 50 ms period, the issue's header first, and a summary.
        QTemporaryDir dir;
        const QString csv = dir.filePath(QStringLiteral("follow.csv"));
        const test::ProcessRun r = cli({QStringLiteral("follow"), QStringLiteral("--sim"),
            QStringLiteral("--duration"), QStringLiteral("3"), QStringLiteral("--csv"), csv});
        QVERIFY(!r.crashed);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QFile file(csv);
        QVERIFY(file.open(QIODevice::ReadOnly | QIODevice::Text));
        const QStringList rows = QString::fromUtf8(file.readAll()).trimmed().split(u'\n');
        QCOMPARE(rows.size(), 61);
        QVERIFY(rows[0].startsWith(QStringLiteral("t_s,true_distance_cm,raw_distance_cm,"
                                                  "ekf_distance_cm,true_offset_cm,raw_offset_cm,"
                                                  "ekf_offset_cm")));
        QVERIFY2(rows[0].endsWith(QStringLiteral(",true_yaw_deg,est_yaw_deg,row_distance_cm,"
                                                 "inconsistent,captured_distance_cm,"
                                                 "captured_offset_cm,partial")),
            qPrintable(rows[0]));
        const QStringList header = rows[0].split(u',');
        const int columns = int(header.size());
        const auto column
            = [&header](const char* name) { return int(header.indexOf(QLatin1String(name))); };
        const int yawColumn = column("est_yaw_deg");
        const int rowColumn = column("row_distance_cm");
        const int inconsistentColumn = column("inconsistent");
        const int capturedDistance = column("captured_distance_cm");
        const int capturedOffset = column("captured_offset_cm");
        int measured = 0;
        int yaws = 0;
        for (int i = 1; i < rows.size(); ++i) {
            const QStringList f = rows[i].split(u',');
            QCOMPARE(int(f.size()), columns);
            QCOMPARE(f[0].toDouble(), (i - 1) * 0.05);
            // The leader starts 150 cm ahead of the camera and stays in sight for 3 s.
            QVERIFY(f[1].toDouble() > 100 && f[1].toDouble() < 220);
            QCOMPARE(f[2].isEmpty(), f[5].isEmpty()); // raw columns empty together
            if (!f[2].isEmpty()) {
                ++measured;
                QVERIFY2(std::fabs(f[2].toDouble() - f[1].toDouble()) < 40, qPrintable(rows[i]));
                // The row's ground-plane range comes with every detection.
                QVERIFY2(
                    std::fabs(f[rowColumn].toDouble() - f[1].toDouble()) < 40, qPrintable(rows[i]));
            }
            // The truth the detection's frame saw comes with every detection and only then:
            // 250 ms before the truth now, a few cm from it at the robots' speeds.
            QCOMPARE(f[capturedDistance].isEmpty(), f[2].isEmpty());
            QCOMPARE(f[capturedOffset].isEmpty(), f[2].isEmpty());
            if (!f[2].isEmpty()) {
                QVERIFY2(std::fabs(f[capturedDistance].toDouble() - f[1].toDouble()) < 20,
                    qPrintable(rows[i]));
                QVERIFY2(std::fabs(f[capturedOffset].toDouble() - f[4].toDouble()) < 20,
                    qPrintable(rows[i]));
            }
            // A detection whose width and row disagree is flagged; only a detection can be.
            QVERIFY2(f[inconsistentColumn] == QStringLiteral("0")
                    || (f[inconsistentColumn] == QStringLiteral("1") && !f[2].isEmpty()),
                qPrintable(rows[i]));
            // A yaw estimate only with a detection; in (-180, 180].
            if (!f[yawColumn].isEmpty()) {
                ++yaws;
                QVERIFY(!f[2].isEmpty());
                QVERIFY(f[yawColumn].toDouble() > -180 && f[yawColumn].toDouble() <= 180);
            }
        }
        // 15 fps against 20 periods a second: most periods with a frame carry a detection.
        QVERIFY2(measured >= 20, qPrintable(QString::number(measured)));
        QVERIFY2(yaws >= measured / 2, qPrintable(QString::number(yaws)));
        QVERIFY(QRegularExpression(QStringLiteral("yaw estimates=[0-9]+ median_error_deg=[0-9.]+"))
                    .match(r.out)
                    .hasMatch());
        QVERIFY(r.out.contains(QStringLiteral("filter=ekf trajectory=circle set_point_cm=160")));
        QVERIFY(QRegularExpression(QStringLiteral("distance_rmse_cm raw=[0-9.]+ median=[0-9.]+ "
                                                  "ekf=[0-9.]+ ekf_over_raw=[0-9.]+"))
                    .match(r.out)
                    .hasMatch());
        for (const char* line : {"all_periods_distance_rmse_cm", "all_periods_offset_rmse_cm"}) {
            QVERIFY2(QRegularExpression(QLatin1String(line)
                         + QStringLiteral(" held_raw=[0-9.]+ median=[0-9.]+ ekf=[0-9.]+ "
                                          "ekf_over_raw=[0-9.]+"))
                         .match(r.out)
                         .hasMatch(),
                qPrintable(r.out));
        }
    }

    void summaryComparesLikeWithLike()
    {
        // The summary's RMSEs, worked out again from the CSV: raw, median and EKF over the
        // same periods (those with a detection), and over every period once there was one
        // with the raw measurement held.
        QTemporaryDir dir;
        const QString csv = dir.filePath(QStringLiteral("follow.csv"));
        const test::ProcessRun r = cli({QStringLiteral("follow"), QStringLiteral("--sim"),
            QStringLiteral("--duration"), QStringLiteral("9"), QStringLiteral("--csv"), csv});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QFile file(csv);
        QVERIFY(file.open(QIODevice::ReadOnly | QIODevice::Text));
        const QStringList rows = QString::fromUtf8(file.readAll()).trimmed().split(u'\n');
        const QStringList header = rows[0].split(u',');
        const auto at = [&header](const QStringList& f, const char* name) {
            return f[header.indexOf(QLatin1String(name))];
        };
        struct Sum
        {
            double squares = 0;
            int n = 0;
            void add(double e) { squares += e * e, ++n; }
            double rms() const { return std::sqrt(squares / n); }
        };
        Sum raw, median, ekf, held, allMedian, allEkf;
        std::optional<double> heldOffset;
        for (int i = 1; i < rows.size(); ++i) {
            const QStringList f = rows[i].split(u',');
            const double truth = at(f, "true_offset_cm").toDouble();
            if (!at(f, "raw_offset_cm").isEmpty()) {
                heldOffset = at(f, "raw_offset_cm").toDouble();
            }
            if (f[0].toDouble() < 5 - 1e-9) {
                continue;
            }
            if (!at(f, "raw_offset_cm").isEmpty()) {
                raw.add(at(f, "raw_offset_cm").toDouble() - truth);
                median.add(at(f, "median_offset_cm").toDouble() - truth);
                ekf.add(at(f, "ekf_offset_cm").toDouble() - truth);
            }
            if (heldOffset) {
                held.add(*heldOffset - truth);
                allMedian.add(at(f, "median_offset_cm").toDouble() - truth);
                allEkf.add(at(f, "ekf_offset_cm").toDouble() - truth);
            }
        }
        QVERIFY(raw.n > 20 && held.n > raw.n);
        const auto printed = [&r](const QString& pattern) {
            const QRegularExpressionMatch m = QRegularExpression(pattern).match(r.out);
            return std::array<double, 3>{
                m.captured(1).toDouble(), m.captured(2).toDouble(), m.captured(3).toDouble()};
        };
        // The CSV holds two decimals: a few thousandths of a cm either way.
        const auto near = [](double a, double b) { return std::fabs(a - b) < 0.01; };
        const auto sameRows = printed(
            QStringLiteral("\\noffset_rmse_cm raw=([0-9.]+) median=([0-9.]+) ekf=([0-9.]+)"));
        QVERIFY2(near(sameRows[0], raw.rms()), qPrintable(r.out));
        QVERIFY2(near(sameRows[1], median.rms()), qPrintable(r.out));
        QVERIFY2(near(sameRows[2], ekf.rms()), qPrintable(r.out));
        const auto everyRow = printed(QStringLiteral(
            "all_periods_offset_rmse_cm held_raw=([0-9.]+) median=([0-9.]+) ekf=([0-9.]+)"));
        QVERIFY2(near(everyRow[0], held.rms()), qPrintable(r.out));
        QVERIFY2(near(everyRow[1], allMedian.rms()), qPrintable(r.out));
        QVERIFY2(near(everyRow[2], allEkf.rms()), qPrintable(r.out));
    }

    void idealDetectionsAreTheDelayedTruth()
    {
        // Without the cascades the measurement is the truth at capture time: 250 ms old, so it
        // differs from the truth now by what the robots moved in between (up to 40 cm/s
        // apart at the start), a couple of cm on average.
        QTemporaryDir dir;
        const QString csv = dir.filePath(QStringLiteral("ideal.csv"));
        const test::ProcessRun r = cli({QStringLiteral("follow"), QStringLiteral("--sim"),
            QStringLiteral("--duration"), QStringLiteral("4"), QStringLiteral("--ideal-detections"),
            QStringLiteral("--filter"), QStringLiteral("raw"), QStringLiteral("--csv"), csv});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QFile file(csv);
        QVERIFY(file.open(QIODevice::ReadOnly | QIODevice::Text));
        const QStringList rows = QString::fromUtf8(file.readAll()).trimmed().split(u'\n');
        int measured = 0;
        double sum = 0;
        for (int i = 1; i < rows.size(); ++i) {
            const QStringList f = rows[i].split(u',');
            if (!f[2].isEmpty()) {
                ++measured;
                const double e = std::fabs(f[2].toDouble() - f[1].toDouble());
                QVERIFY2(e < 12.0, qPrintable(rows[i]));
                sum += e;
            }
        }
        QVERIFY2(sum / measured < 3.0, qPrintable(QString::number(sum / measured)));
        // A frame every 66.7 ms: 60 of the 80 periods carry one.
        QVERIFY2(measured >= 55 && measured <= 61, qPrintable(QString::number(measured)));
    }

    void refusals_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<int>("exitCode");
        QTest::addColumn<QString>("mention");
        const QString f = QStringLiteral("follow");
        QTest::newRow("no --sim") << QStringList{f} << 2 << QStringLiteral("--sim");
        QTest::newRow("both --sim and --host") << QStringList{f, QStringLiteral("--sim"),
            QStringLiteral("--host"), QStringLiteral("127.0.0.1")}
                                               << 2 << QStringLiteral("--host");
        QTest::newRow("--host without --camera") << QStringList{f, QStringLiteral("--host"),
            QStringLiteral("127.0.0.1")} << 2 << QStringLiteral("--camera");
        QTest::newRow("--host with --ideal-detections") << QStringList{f, QStringLiteral("--host"),
            QStringLiteral("127.0.0.1"), QStringLiteral("--camera"),
            QStringLiteral("http://127.0.0.1:1/"),
            QStringLiteral("--ideal-detections")} << 2 << QStringLiteral("--ideal-detections");
        QTest::newRow("--host, nothing there") << QStringList{f, QStringLiteral("--host"),
            QStringLiteral("127.0.0.1"), QStringLiteral("--port"), QStringLiteral("1"),
            QStringLiteral("--camera"), QStringLiteral("http://127.0.0.1:1/?action=stream")}
                                               << 1 << QStringLiteral("127.0.0.1:1");
        QTest::newRow("bad filter") << QStringList{f, QStringLiteral("--sim"),
            QStringLiteral("--filter"), QStringLiteral("kalman")}
                                    << 2 << QStringLiteral("--filter");
        QTest::newRow("bad trajectory") << QStringList{f, QStringLiteral("--sim"),
            QStringLiteral("--trajectory"), QStringLiteral("spiral")}
                                        << 2 << QStringLiteral("--trajectory");
        QTest::newRow("bad gain") << QStringList{f, QStringLiteral("--sim"),
            QStringLiteral("--distance-gain"), QStringLiteral("fast")}
                                  << 2 << QStringLiteral("--distance-gain");
        QTest::newRow("negative R")
            << QStringList{f, QStringLiteral("--sim"), QStringLiteral("--r"), QStringLiteral("-1")}
            << 2 << QStringLiteral("--r");
        QTest::newRow("range ratio below 1") << QStringList{f, QStringLiteral("--sim"),
            QStringLiteral("--max-range-ratio"), QStringLiteral("0.8")}
                                             << 2 << QStringLiteral("--max-range-ratio");
        QTest::newRow("missing profile") << QStringList{f, QStringLiteral("--sim"),
            QStringLiteral("--profile"), QStringLiteral("/nonexistent/p.json")}
                                         << 1 << QStringLiteral("/nonexistent/p.json");
        QTest::newRow("missing cascades") << QStringList{f, QStringLiteral("--sim"),
            QStringLiteral("--cascades"), QStringLiteral("/nonexistent/bank")}
                                          << 1 << QStringLiteral("/nonexistent/bank");
        QTest::newRow("bad profile field") << QStringList{f, QStringLiteral("--sim"),
            QStringLiteral("--profile"), QStringLiteral(TANDEM_TEST_DATA_DIR "/bad_profile.json")}
                                           << 1 << QStringLiteral("'b1'");
    }

    void refusals()
    {
        QFETCH(QStringList, args);
        QFETCH(int, exitCode);
        QFETCH(QString, mention);
        const test::ProcessRun r = cli(args);
        QVERIFY(!r.crashed);
        QCOMPARE(r.exitCode, exitCode);
        QVERIFY2(r.err.contains(mention), qPrintable(r.err));
    }

    void followsARobotOverLoopback()
    {
        // sim-serve is a whole Wifibot (protocol and MJPEG camera) and writes the truth; follow
        // --host drives it through its camera for 30 s, judged on that truth.
        QTemporaryDir dir;
        const QString truth = dir.filePath(QStringLiteral("truth.csv"));
        const QString csv = dir.filePath(QStringLiteral("follow.csv"));
        QProcess server;
        const test::SimServePorts ports = test::startSimServe(
            server, QStringLiteral(TANDEM_CLI), 90, {QStringLiteral("--truth"), truth});
        QVERIFY2(ports.camera != 0 && ports.protocol != 0, ports.banner.constData());
        const test::ProcessRun r = cli({QStringLiteral("follow"), QStringLiteral("--host"),
            QStringLiteral("127.0.0.1"), QStringLiteral("--port"), QString::number(ports.protocol),
            QStringLiteral("--camera"),
            QStringLiteral("http://127.0.0.1:%1/?action=stream").arg(ports.camera),
            QStringLiteral("--duration"), QStringLiteral("30"), QStringLiteral("--set-point"),
            QStringLiteral("160"), QStringLiteral("--csv"), csv});
        QVERIFY(!r.crashed);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err + r.out.right(400)));
        static const QRegularExpression stopped(
            QStringLiteral("stopped: periods=(\\d+) detections=(\\d+) replies=(\\d+)"));
        const QRegularExpressionMatch m = stopped.match(r.out);
        QVERIFY2(m.hasMatch(), qPrintable(r.out.right(400)));
        // A period every 50 ms, whatever the frame rate.
        const int periods = m.captured(1).toInt();
        QVERIFY2(periods >= 570 && periods <= 610, qPrintable(m.captured(0)));
        QVERIFY2(m.captured(2).toInt() > 100, qPrintable(m.captured(0)));

        // follow --sim's columns without the truth, a row per period.
        QFile file(csv);
        QVERIFY(file.open(QIODevice::ReadOnly | QIODevice::Text));
        const QStringList rows = QString::fromUtf8(file.readAll()).trimmed().split(u'\n');
        QCOMPARE(rows[0],
            QStringLiteral("t_s,raw_distance_cm,ekf_distance_cm,raw_offset_cm,ekf_offset_cm,"
                           "median_distance_cm,median_offset_cm,left_cm_s,right_cm_s,tracking,"
                           "view_class,est_yaw_deg,row_distance_cm,inconsistent,partial"));
        QCOMPARE(int(rows.size()) - 1, periods);

        // Judged on the world's truth from 5 s to 30 s of the server's clock (the run started a
        // moment after it): the follower keeps the circling leader near the set point.
        QTest::qWait(1000);
        QFile truthFile(truth);
        QVERIFY(truthFile.open(QIODevice::ReadOnly | QIODevice::Text));
        const QStringList truthRows = QString::fromUtf8(truthFile.readAll()).trimmed().split(u'\n');
        QCOMPARE(truthRows[0],
            QStringLiteral("t_s,true_distance_cm,true_offset_cm,leader_x_cm,leader_y_cm,"
                           "follower_x_cm,follower_y_cm"));
        int judged = 0;
        int within10 = 0;
        for (qsizetype i = 1; i < truthRows.size(); ++i) {
            const QStringList f = truthRows[i].split(u',');
            QCOMPARE(f.size(), 7);
            const double t = f[0].toDouble();
            if (t >= 5.0 && t <= 30.0) {
                ++judged;
                within10 += std::fabs(f[1].toDouble() - 160.0) <= 10.0 ? 1 : 0;
            }
        }
        const double percent = judged ? 100.0 * within10 / judged : 0.0;
        qInfo("follow --host on sim-serve: %.1f %% of %d periods within 10 cm", percent, judged);
        QVERIFY2(judged > 400, qPrintable(QString::number(judged)));
        // "Most of the time": 67-80 % measured on a loaded 2-core machine, 96 % in follow --sim.
        QVERIFY2(percent >= 50.0, qPrintable(QString::number(percent)));

        // The stop frame came last: the follower stands still after the run.
        const QStringList last = truthRows.back().split(u',');
        QTest::qWait(600);
        truthFile.seek(0);
        const QStringList later = QString::fromUtf8(truthFile.readAll()).trimmed().split(u'\n');
        const QStringList now = later.back().split(u',');
        QVERIFY(later.size() > truthRows.size());
        QVERIFY2(std::fabs(now[5].toDouble() - last[5].toDouble()) < 0.5
                && std::fabs(now[6].toDouble() - last[6].toDouble()) < 0.5,
            qPrintable(truthRows.back() + QStringLiteral(" -> ") + later.back()));
        server.kill();
        server.waitForFinished();
    }

    void robotFollowingEndsOnSignalAndOnALostRobot()
    {
        QTemporaryDir dir;
        const QString truth = dir.filePath(QStringLiteral("truth.csv"));
        QProcess server;
        const test::SimServePorts ports = test::startSimServe(
            server, QStringLiteral(TANDEM_CLI), 60, {QStringLiteral("--truth"), truth});
        QVERIFY2(ports.camera != 0 && ports.protocol != 0, ports.banner.constData());
        const QStringList args{QStringLiteral("follow"), QStringLiteral("--host"),
            QStringLiteral("127.0.0.1"), QStringLiteral("--port"), QString::number(ports.protocol),
            QStringLiteral("--camera"),
            QStringLiteral("http://127.0.0.1:%1/?action=stream").arg(ports.camera)};

        // SIGTERM: a stop frame, the summary, 128 + 15.
        QProcess follow;
        QByteArray output;
        const auto following = [&] {
            output += follow.readAllStandardOutput();
            return output.contains("tracking=");
        };
        follow.start(QStringLiteral(TANDEM_CLI), args);
        QVERIFY(follow.waitForStarted());
        QTRY_VERIFY2_WITH_TIMEOUT(
            following(), (output + follow.readAllStandardError()).right(600).constData(), 30000);
        follow.terminate();
        QVERIFY(follow.waitForFinished(10000));
        QCOMPARE(follow.exitStatus(), QProcess::NormalExit);
        QCOMPARE(follow.exitCode(), 143);
        const QString out = QString::fromUtf8(output + follow.readAllStandardOutput());
        QVERIFY2(out.contains(QStringLiteral("interrupted by SIGTERM: stopping")), qPrintable(out));
        QVERIFY2(out.contains(QStringLiteral("stopped: periods=")), qPrintable(out));

        // The robot gone mid-run: it is reported and the run ends with status 1.
        output.clear();
        follow.start(QStringLiteral(TANDEM_CLI), args);
        QVERIFY(follow.waitForStarted());
        QTRY_VERIFY2_WITH_TIMEOUT(
            following(), (output + follow.readAllStandardError()).right(600).constData(), 30000);
        server.kill();
        server.waitForFinished();
        QVERIFY(follow.waitForFinished(15000));
        QCOMPARE(follow.exitCode(), 1);
        const QString err = QString::fromUtf8(follow.readAllStandardError());
        QVERIFY2(err.contains(QStringLiteral("robot stopped"))
                || err.contains(QStringLiteral("lost")) || err.contains(QStringLiteral("camera")),
            qPrintable(err));
    }

    void calibrateWritesAProfile()
    {
        // Truth window widths of a few renders: a profile that reads back, and maps a window of
        // the width seen at 160 cm back to about 160 cm.
        QTemporaryDir dir;
        const QString renders = dir.filePath(QStringLiteral("renders"));
        QCOMPARE(cli({QStringLiteral("render"), QStringLiteral("--out"), renders,
                         QStringLiteral("--count"), QStringLiteral("120"), QStringLiteral("--seed"),
                         QStringLiteral("77")})
                     .exitCode,
            0);
        const QString profile = dir.filePath(QStringLiteral("profile.json"));
        const test::ProcessRun r = cli({QStringLiteral("calibrate"), QStringLiteral("--data"),
            renders, QStringLiteral("--out"), profile});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err + r.out));
        QVERIFY(r.out.contains(QStringLiteral("converged=1")));
        QVERIFY2(r.out.contains(QStringLiteral("\nrow pairs=")), qPrintable(r.out));
        QString error;
        const auto loaded = loadDistanceProfile(profile, &error);
        QVERIFY2(loaded, qPrintable(error));
        // The row profile reads back and ranges like the shipped one.
        const auto mine = loadDistanceCalibration(profile, &error);
        const auto theirs = loadDistanceCalibration(
            QStringLiteral(TANDEM_CASCADES_DIR "/sim-distance-profile.json"), &error);
        QVERIFY2(mine && theirs && mine->row.valid() && theirs->row.valid(), qPrintable(error));
        for (double d : {120.0, 160.0, 250.0}) {
            QVERIFY2(std::fabs(mine->row.distanceCm(theirs->row.rowPx(d)) - d) < 0.1 * d,
                qPrintable(QString::number(d)));
        }
        const auto shipped = loadDistanceProfile(
            QStringLiteral(TANDEM_CASCADES_DIR "/sim-distance-profile.json"), &error);
        QVERIFY2(shipped, qPrintable(error));
        for (double d : {100.0, 160.0, 300.0}) {
            QVERIFY2(std::fabs(loaded->distanceCm(shipped->widthPx(d)) - d) < 0.1 * d,
                qPrintable(QString::number(d)));
        }
        const test::ProcessRun none = cli({QStringLiteral("calibrate"), QStringLiteral("--data"),
            QStringLiteral(TANDEM_TEST_DATA_DIR)});
        QCOMPARE(none.exitCode, 1);
        QVERIFY(none.err.contains(QStringLiteral("truth.csv")));
    }
};

QTEST_GUILESS_MAIN(TestCliFollow)
#include "testclifollow.moc"
