#include <QDir>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include "testsupport.h"

using namespace tandem;

namespace {

test::ProcessRun cli(const QStringList& args)
{
    return test::runProcess(QStringLiteral(TANDEM_CLI), args, 1200000);
}

} // namespace

/**
 * The README's figures of "Measuring a detector on a dataset": 200 random renders of seed 7
 * through the shipped cascades, measured F = 0.255 (min_percentage 50) and 0.926 (0); this
 * fails when a change of the cascades, the search or the decision drops them below a margin.
 */
class TestCliEvaluateQuality : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void readmeFigures()
    {
        QTemporaryDir dir;
        const QString set = dir.filePath(QStringLiteral("x"));
        const test::ProcessRun r = cli(
            {QStringLiteral("render"), QStringLiteral("--out"), set, QStringLiteral("--count"),
                QStringLiteral("200"), QStringLiteral("--seed"), QStringLiteral("7")});
        QVERIFY2(!r.crashed && r.exitCode == 0, qPrintable(r.err));
        const QRegularExpression line(QStringLiteral(
            "TP=(\\d+) FP=(\\d+) FN=(\\d+) TN=(\\d+) precision=([\\d.]+) recall=([\\d.]+) "
            "f=([\\d.]+) ms_per_frame=[\\d.]+$"));
        struct Case
        {
            const char* minPercentage;
            double minF;
            double minRecall;
            double minPrecision;
        };
        for (const Case& c : {Case{"50", 0.20, 0.10, 0.75}, Case{"0", 0.90, 0.95, 0.82}}) {
            const test::ProcessRun e = cli({QStringLiteral("evaluate"), QStringLiteral("--dataset"),
                QDir(set).filePath(QStringLiteral("dataset.xml")), QStringLiteral("--cascades-dir"),
                QStringLiteral(TANDEM_CASCADES_DIR), QStringLiteral("--min-percentage"),
                QString::fromLatin1(c.minPercentage)});
            QVERIFY2(!e.crashed && e.exitCode == 0, qPrintable(e.err));
            const QString last = e.out.trimmed().section(QLatin1Char('\n'), -1);
            const auto m = line.match(last);
            QVERIFY2(m.hasMatch(), qPrintable(last));
            // Every frame is counted once: 87 leaders in view, the rest leader-free or ignored.
            QVERIFY2(m.captured(1).toInt() + m.captured(3).toInt() == 87, qPrintable(last));
            QVERIFY2(m.captured(7).toDouble() >= c.minF, qPrintable(last));
            QVERIFY2(m.captured(6).toDouble() >= c.minRecall, qPrintable(last));
            QVERIFY2(m.captured(5).toDouble() >= c.minPrecision, qPrintable(last));
        }
    }
};

QTEST_GUILESS_MAIN(TestCliEvaluateQuality)
#include "testclievaluatequality.moc"
