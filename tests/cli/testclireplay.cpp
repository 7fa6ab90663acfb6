#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include "testsupport.h"
#include "video/replaysource.h"

using namespace tandem;

namespace {

test::ProcessRun cli(const QStringList& args)
{
    return test::runProcess(QStringLiteral(TANDEM_CLI), args, 300000);
}

QString readAll(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? QString::fromUtf8(file.readAll()) : QString();
}

/** Copies the files of session @p from into the folder @p to. */
bool copySession(const QString& from, const QString& to)
{
    for (const QString& name : QDir(from).entryList(QDir::Files)) {
        if (!QFile::copy(QDir(from).filePath(name), QDir(to).filePath(name))) {
            return false;
        }
    }
    return true;
}

bool writeLines(const QString& path, const QStringList& lines)
{
    QFile file(path);
    return file.open(QIODevice::WriteOnly | QIODevice::Truncate)
        && file.write(lines.join(u'\n').toUtf8()) >= 0;
}

} // namespace

class TestCliReplay : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_session;
    QString m_csvRecorded;

private Q_SLOTS:
    void initTestCase()
    {
        // Three seconds of the closed loop with the shipped cascades, recorded.
        QVERIFY(m_dir.isValid());
        m_session = m_dir.filePath(QStringLiteral("session"));
        m_csvRecorded = m_dir.filePath(QStringLiteral("recorded.csv"));
        const test::ProcessRun r = cli({QStringLiteral("follow"), QStringLiteral("--sim"),
            QStringLiteral("--duration"), QStringLiteral("3"), QStringLiteral("--csv"),
            m_csvRecorded, QStringLiteral("--record"), m_session});
        QVERIFY(!r.crashed);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY(r.out.contains(QStringLiteral("within_10cm_percent=")));
    }

    void sessionFolderHoldsTheRun()
    {
        const QDir dir(m_session);
        QCOMPARE(dir.entryList(QDir::Files, QDir::Name),
            (QStringList{QStringLiteral("frames.avi"), QStringLiteral("settings.json"),
                QStringLiteral("telemetry.csv")}));
        QString error;
        auto replay = ReplaySource::open(m_session, &error);
        QVERIFY2(replay, qPrintable(error));
        // 3 s at 15 fps; 60 control steps of 50 ms, each with a row (one per frame, or one).
        QCOMPARE(replay->frameCount(), 45);
        int lastStep = -1;
        int hits = 0;
        for (const TelemetryRow& row : replay->rows()) {
            QVERIFY(row.step == lastStep || row.step == lastStep + 1);
            lastStep = row.step;
            QVERIFY(row.trueDistanceCm && *row.trueDistanceCm > 100);
            if (row.frame >= 0) {
                QVERIFY(row.detection);
                QCOMPARE(int(row.detection->cascadeHits.size()), 5);
                hits += row.detection->hit;
                // The frame is the scene 250 ms before the step, at the latest.
                QVERIFY(row.frameTimeS <= row.tS - 0.25 + 1e-9);
            }
        }
        QCOMPARE(lastStep, 59);
        // The leader is found: a check over only empty detections would prove little.
        QVERIFY2(hits >= 20, qPrintable(QString::number(hits)));
        const QJsonObject settings = QJsonDocument::fromJson(
            readAll(dir.filePath(QStringLiteral("settings.json"))).toUtf8())
                                         .object();
        QCOMPARE(settings.value(QStringLiteral("source")).toString(),
            QStringLiteral("tandem-cli follow --sim"));
        QCOMPARE(settings.value(QStringLiteral("run"))
                     .toObject()
                     .value(QStringLiteral("trajectory"))
                     .toString(),
            QStringLiteral("circle"));
    }

    void recordingLeavesTheCsvAlone()
    {
        // The same run without --record writes the same CSV, byte for byte.
        const QString csv = m_dir.filePath(QStringLiteral("plain.csv"));
        const test::ProcessRun r = cli({QStringLiteral("follow"), QStringLiteral("--sim"),
            QStringLiteral("--duration"), QStringLiteral("3"), QStringLiteral("--csv"), csv});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(readAll(csv), readAll(m_csvRecorded));
    }

    void replayReproducesTheDetectionsExactly()
    {
        const test::ProcessRun r
            = cli({QStringLiteral("replay"), m_session, QStringLiteral("--check")});
        QVERIFY(!r.crashed);
        QVERIFY2(r.exitCode == 0, qPrintable(r.out + r.err));
        QCOMPARE(r.out.trimmed(), QStringLiteral("frames=45 matched=45"));
        QVERIFY2(r.err.isEmpty(), qPrintable(r.err));
    }

    void replayWithoutCheckListsTheDetections()
    {
        const test::ProcessRun r = cli({QStringLiteral("replay"), m_session});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QStringList lines = r.out.trimmed().split(u'\n');
        QCOMPARE(lines.size(), 46);
        QCOMPARE(lines[0],
            QStringLiteral("frame,t_s,search,selected,hit,view_class,x,y,width,height,"
                           "cascade_hits"));
        QVERIFY(lines[1].startsWith(QStringLiteral("0,")));
        QVERIFY(r.err.contains(QStringLiteral("frames=45")));
    }

    void alteredDetectionIsTheFirstMismatch()
    {
        // A copy of the session whose telemetry says frame 20's window was one pixel wider.
        QTemporaryDir copy;
        QVERIFY(copySession(m_session, copy.path()));
        const QString telemetry = copy.filePath(QStringLiteral("telemetry.csv"));
        QStringList lines = readAll(telemetry).split(u'\n');
        int changed = -1;
        for (int i = 1; i < lines.size() && changed < 0; ++i) {
            QStringList f = lines[i].split(u',');
            // frame >= 20 and a decided window (columns frame=2, width=15)
            if (f.size() > 15 && f[2].toInt() >= 20 && !f[15].isEmpty()) {
                f[15] = QString::number(f[15].toInt() + 1);
                lines[i] = f.join(u',');
                changed = f[2].toInt();
            }
        }
        QVERIFY(changed >= 20);
        QVERIFY(writeLines(telemetry, lines));

        const test::ProcessRun r
            = cli({QStringLiteral("replay"), copy.path(), QStringLiteral("--check")});
        QVERIFY(!r.crashed);
        QCOMPARE(r.exitCode, 1);
        QCOMPARE(r.out.trimmed(), QStringLiteral("frames=45 matched=44"));
        QVERIFY2(r.err.contains(QStringLiteral("first mismatch at frame %1 ").arg(changed)),
            qPrintable(r.err));
    }

    void badSessionIsRefused()
    {
        QTemporaryDir copy;
        QVERIFY(copySession(m_session, copy.path()));
        const QString telemetry = copy.filePath(QStringLiteral("telemetry.csv"));
        QStringList lines = readAll(telemetry).split(u'\n');
        lines[6].replace(0, lines[6].indexOf(u','), QStringLiteral("0.x"));
        QVERIFY(writeLines(telemetry, lines));
        const test::ProcessRun r
            = cli({QStringLiteral("replay"), copy.path(), QStringLiteral("--check")});
        const QString problem = test::refusalProblem(
            r, telemetry + QStringLiteral(" line 7: field 't_s': '0.x' is not a number"));
        QVERIFY2(problem.isEmpty(), qPrintable(problem));

        const test::ProcessRun again
            = cli({QStringLiteral("follow"), QStringLiteral("--sim"), QStringLiteral("--duration"),
                QStringLiteral("1"), QStringLiteral("--record"), m_session});
        const QString refused
            = test::refusalProblem(again, QStringLiteral("already holds a recording"));
        QVERIFY2(refused.isEmpty(), qPrintable(refused));
    }
};

QTEST_APPLESS_MAIN(TestCliReplay)
#include "testclireplay.moc"
