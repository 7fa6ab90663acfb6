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

constexpr double kPhotoMinFoundPercent = 93.0;
constexpr double kPhotoMaxFalsePositives = 0.08;

} // namespace

/**
 * The README's figures of "Measuring a detector on a dataset": 200 random renders of seed 7
 * through the shipped cascades, measured F = 0.184 (min_percentage 50) and 0.972 (0); this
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
        for (const Case& c : {Case{"50", 0.15, 0.08, 0.75}, Case{"0", 0.90, 0.95, 0.82}}) {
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

    /**
     * cascades/README.md's photo-backdrop figures: renders whose walls carry OpenCV's sample
     * photographs, which no training saw (the first 200 frames of the README's 600 of seed
     * 9009). Measured: Wifi_All found 46 of 46 leaders, 0.020 false
     * positives per frame; the bounds leave a margin.
     */
    void photoBackdropFigures()
    {
        QTemporaryDir dir;
        const QString set = dir.filePath(QStringLiteral("photo"));
        const test::ProcessRun r = cli({QStringLiteral("render"), QStringLiteral("--out"), set,
            QStringLiteral("--count"), QStringLiteral("200"), QStringLiteral("--seed"),
            QStringLiteral("9009"), QStringLiteral("--leader-free"), QStringLiteral("0.2"),
            QStringLiteral("--backgrounds"), QStringLiteral(TANDEM_OPENCV_DATA_DIR)});
        QVERIFY2(!r.crashed && r.exitCode == 0, qPrintable(r.err));
        const test::ProcessRun e = cli({QStringLiteral("evaluate"), QStringLiteral("--cascade"),
            QStringLiteral(TANDEM_CASCADES_DIR "/wifi_all.xml"), QStringLiteral("--data"), set});
        QVERIFY2(!e.crashed && e.exitCode == 0, qPrintable(e.err));
        static const QRegularExpression line(
            QStringLiteral("^frames=200 leaders=(\\d+) found=(\\d+) found_percent=([\\d.]+) "
                           "false_positives_per_frame=([\\d.]+) "));
        const auto m = line.match(e.out.trimmed());
        QVERIFY2(m.hasMatch(), qPrintable(e.out));
        QVERIFY2(m.captured(3).toDouble() >= kPhotoMinFoundPercent, qPrintable(e.out));
        QVERIFY2(m.captured(4).toDouble() <= kPhotoMaxFalsePositives, qPrintable(e.out));
    }
};

QTEST_GUILESS_MAIN(TestCliEvaluateQuality)
#include "testclievaluatequality.moc"
