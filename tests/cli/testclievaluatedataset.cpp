#include <map>

#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include "annotation/imglabdataset.h"
#include "evaluation/datasetevaluation.h"
#include "testsupport.h"

using namespace tandem;

namespace {

test::ProcessRun cli(const QStringList& args, int timeoutMs = 600000)
{
    return test::runProcess(QStringLiteral(TANDEM_CLI), args, timeoutMs);
}

QStringList lines(const QString& text)
{
    return text.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
}

const QRegularExpression kScoreLine(
    QStringLiteral("^TP=(\\d+) FP=(\\d+) FN=(\\d+) TN=(\\d+) precision=(\\d\\.\\d{3}) "
                   "recall=(\\d\\.\\d{3}) f=(\\d\\.\\d{3}) ms_per_frame=(\\d+\\.\\d{2})$"));

/** The decided window of each frame, empty without a hit. */
using Windows = std::map<int, std::optional<cv::Rect>>;

/** From `tandem-cli detect`'s CSV: the selected cascade's representative where hit = 1. */
Windows detectWindows(const QString& csv)
{
    Windows w;
    const QStringList rows = lines(csv);
    for (int i = 1; i < rows.size(); ++i) {
        const QStringList f = rows[i].split(QLatin1Char(','));
        const int frame = f[0].toInt();
        if (!w.count(frame)) {
            w[frame] = std::nullopt;
        }
        if (f[9] == QLatin1String("1")) {
            w[frame] = cv::Rect(f[4].toInt(), f[5].toInt(), f[6].toInt(), f[7].toInt());
        }
    }
    return w;
}

/** From `evaluate --csv`: `index,image,boxes,ignored,hit,cascade,x,y,width,height,iou,outcome`. */
Windows evaluateWindows(const QString& path, QStringList* outcomes)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) {
        return {};
    }
    Windows w;
    const QStringList rows = lines(QString::fromUtf8(file.readAll()));
    for (int i = 1; i < rows.size(); ++i) {
        const QStringList f = rows[i].split(QLatin1Char(','));
        w[f[0].toInt()] = f[4] == QLatin1String("1") ? std::optional<cv::Rect>(
                              cv::Rect(f[6].toInt(), f[7].toInt(), f[8].toInt(), f[9].toInt()))
                                                     : std::nullopt;
        outcomes->append(f[11]);
    }
    return w;
}

} // namespace

class TestCliEvaluateDataset : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_set;
    QString m_dataset;
    const QString m_cascades = QStringLiteral(TANDEM_CASCADES_DIR);

private Q_SLOTS:
    void initTestCase()
    {
        m_set = m_dir.filePath(QStringLiteral("set"));
        const test::ProcessRun r = cli({QStringLiteral("render"), QStringLiteral("--out"), m_set,
            QStringLiteral("--count"), QStringLiteral("16"), QStringLiteral("--seed"),
            QStringLiteral("7"), QStringLiteral("--leader-free"), QStringLiteral("0.3")});
        QVERIFY2(!r.crashed && r.exitCode == 0, qPrintable(r.err));
        m_dataset = QDir(m_set).filePath(QStringLiteral("dataset.xml"));
    }

    void agreesWithDetect_data()
    {
        QTest::addColumn<int>("minNeighbours");
        QTest::addColumn<int>("minPercentage");
        QTest::newRow("defaults") << 3 << 50;
        QTest::newRow("each frame alone") << 2 << 0;
    }

    /** The decided windows are those `tandem-cli detect --no-tracking` prints; the counts are
     *  theirs matched to the dataset's boxes. */
    void agreesWithDetect()
    {
        QFETCH(int, minNeighbours);
        QFETCH(int, minPercentage);
        const QStringList thresholds{QStringLiteral("--min-neighbours"),
            QString::number(minNeighbours), QStringLiteral("--min-percentage"),
            QString::number(minPercentage)};
        const QString csv = m_dir.filePath(QStringLiteral("frames-%1.csv").arg(minNeighbours));
        const test::ProcessRun e
            = cli(QStringList{QStringLiteral("evaluate"), QStringLiteral("--dataset"), m_dataset,
                      QStringLiteral("--cascades-dir"), m_cascades, QStringLiteral("--csv"), csv}
                + thresholds);
        QVERIFY2(!e.crashed && e.exitCode == 0, qPrintable(e.err));
        const QStringList out = lines(e.out);
        const auto last = kScoreLine.match(out.last());
        QVERIFY2(last.hasMatch(), qPrintable(out.last()));
        // One line per cascade before it.
        QCOMPARE(out.size(), 6);
        QVERIFY(out[0].startsWith(QStringLiteral("cascade=wifi_all TP=")));

        const test::ProcessRun d = cli(
            QStringList{QStringLiteral("detect"), QStringLiteral("--cascades-dir"), m_cascades,
                QStringLiteral("--no-tracking"), QDir(m_set).filePath(QStringLiteral("images"))}
            + thresholds);
        QVERIFY2(!d.crashed && d.exitCode == 0, qPrintable(d.err));
        const Windows detected = detectWindows(d.out);
        QStringList outcomes;
        const Windows evaluated = evaluateWindows(csv, &outcomes);
        QCOMPARE(int(detected.size()), 16);
        QCOMPARE(int(evaluated.size()), 16);

        QString error;
        const auto dataset = ImglabDataset::load(m_dataset, &error);
        QVERIFY2(dataset, qPrintable(error));
        DetectionCounts counts;
        int hits = 0;
        for (int i = 0; i < 16; ++i) {
            QVERIFY2(detected.at(i) == evaluated.at(i), qPrintable(QString::number(i)));
            TruthFrame t;
            for (const ImglabBox& b : dataset->images[size_t(i)].boxes) {
                (b.ignore ? t.ignored : t.boxes).push_back(b.rect);
            }
            const FrameOutcome o = matchFrame(detected.at(i), t.boxes, t.ignored, 0.5);
            counts.add(o);
            QCOMPARE(outcomes[i], outcomeName(o));
            hits += detected.at(i) ? 1 : 0;
        }
        QCOMPARE(last.captured(1).toInt(), counts.truePositives);
        QCOMPARE(last.captured(2).toInt(), counts.falsePositives);
        QCOMPARE(last.captured(3).toInt(), counts.falseNegatives);
        QCOMPARE(last.captured(4).toInt(), counts.trueNegatives);
        QCOMPARE(last.captured(5), QString::number(counts.precision(), 'f', 3));
        QCOMPARE(last.captured(6), QString::number(counts.recall(), 'f', 3));
        QCOMPARE(last.captured(7), QString::number(counts.fMeasure(), 'f', 3));
        if (minPercentage == 0) {
            QVERIFY(hits > 0); // each frame alone: the leaders are found at all
        }
    }

    void sweepLines()
    {
        const test::ProcessRun e = cli({QStringLiteral("evaluate"), QStringLiteral("--dataset"),
            m_dataset, QStringLiteral("--cascades-dir"), m_cascades,
            QStringLiteral("--min-percentage"), QStringLiteral("0"),
            QStringLiteral("--sweep-min-neighbours"), QStringLiteral("2:4")});
        QVERIFY2(!e.crashed && e.exitCode == 0, qPrintable(e.err));
        const QStringList out = lines(e.out);
        QCOMPARE(out.size(), 3 + 5 + 1);
        for (int k = 0; k < 3; ++k) {
            const QString prefix = QStringLiteral("min_neighbours=%1 ").arg(2 + k);
            QVERIFY2(out[k].startsWith(prefix), qPrintable(out[k]));
            QVERIFY2(kScoreLine.match(out[k].mid(prefix.size())).hasMatch(), qPrintable(out[k]));
        }
        // The last line is the chosen threshold's (--min-neighbours, default 3).
        QCOMPARE(out[1], QStringLiteral("min_neighbours=3 ") + out.last());
        // A sweep line is what a run at that threshold gives.
        const test::ProcessRun two
            = cli({QStringLiteral("evaluate"), QStringLiteral("--dataset"), m_dataset,
                QStringLiteral("--cascades-dir"), m_cascades, QStringLiteral("--min-percentage"),
                QStringLiteral("0"), QStringLiteral("--min-neighbours"), QStringLiteral("2")});
        QVERIFY2(!two.crashed && two.exitCode == 0, qPrintable(two.err));
        const QString counts = lines(two.out).last().section(QStringLiteral(" ms_per_frame"), 0, 0);
        QCOMPARE(out[0].section(QStringLiteral(" ms_per_frame"), 0, 0),
            QStringLiteral("min_neighbours=2 ") + counts);
    }

    void trackingSweepRunsAgain()
    {
        // Tracking: every threshold is a detection run of its own.
        const test::ProcessRun e = cli({QStringLiteral("evaluate"), QStringLiteral("--dataset"),
            m_dataset, QStringLiteral("--cascade"),
            QDir(m_cascades).filePath(QStringLiteral("wifi_all.xml")), QStringLiteral("--cascade"),
            QDir(m_cascades).filePath(QStringLiteral("wifi_side.xml")),
            QStringLiteral("--tracking"), QStringLiteral("--sweep-min-neighbours"),
            QStringLiteral("3:4")});
        QVERIFY2(!e.crashed && e.exitCode == 0, qPrintable(e.err));
        const QStringList out = lines(e.out);
        QCOMPARE(out.size(), 2 + 2 + 1);
        QVERIFY(out[2].startsWith(QStringLiteral("cascade=wifi_all ")));
        QVERIFY(out[3].startsWith(QStringLiteral("cascade=wifi_side ")));
        QCOMPARE(out[0], QStringLiteral("min_neighbours=3 ") + out.last());
        QCOMPARE(e.err.count(QStringLiteral("evaluated 16/16")), 2);
    }

    void errorsNameTheFile()
    {
        const QString missing = m_dir.filePath(QStringLiteral("missing.xml"));
        QString problem
            = test::refusalProblem(cli({QStringLiteral("evaluate"), QStringLiteral("--dataset"),
                                       missing, QStringLiteral("--cascades-dir"), m_cascades}),
                missing);
        QVERIFY2(problem.isEmpty(), qPrintable(problem));

        const QString bad = m_dir.filePath(QStringLiteral("bad.xml"));
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("<opencv_storage><cascade>not a cascade</cascade></opencv_storage>\n");
        f.close();
        problem = test::refusalProblem(cli({QStringLiteral("evaluate"), QStringLiteral("--dataset"),
                                           m_dataset, QStringLiteral("--cascade"), bad}),
            bad);
        QVERIFY2(problem.isEmpty(), qPrintable(problem));

        // A dataset naming an image that is not there.
        QString error;
        auto dataset = ImglabDataset::load(m_dataset, &error);
        QVERIFY2(dataset, qPrintable(error));
        dataset->images[3].file = QStringLiteral("images/nowhere.png");
        const QString broken = QDir(m_set).filePath(QStringLiteral("broken.xml"));
        QVERIFY(dataset->save(broken, &error));
        problem = test::refusalProblem(cli({QStringLiteral("evaluate"), QStringLiteral("--dataset"),
                                           broken, QStringLiteral("--cascades-dir"), m_cascades}),
            QDir(m_set).filePath(QStringLiteral("images/nowhere.png")));
        QVERIFY2(problem.isEmpty(), qPrintable(problem));

        const test::ProcessRun sweep = cli({QStringLiteral("evaluate"), QStringLiteral("--dataset"),
            m_dataset, QStringLiteral("--cascades-dir"), m_cascades,
            QStringLiteral("--sweep-min-neighbours"), QStringLiteral("5:2")});
        QCOMPARE(sweep.exitCode, 2);
        QVERIFY(sweep.err.contains(QStringLiteral("--sweep-min-neighbours: '5:2'")));
        const test::ProcessRun both
            = cli({QStringLiteral("evaluate"), QStringLiteral("--dataset"), m_dataset,
                QStringLiteral("--cascades-dir"), m_cascades, QStringLiteral("--cascade"), bad});
        QCOMPARE(both.exitCode, 2);
        const test::ProcessRun mixed = cli({QStringLiteral("evaluate"), QStringLiteral("--data"),
            m_set, QStringLiteral("--cascade"), bad, QStringLiteral("--tracking")});
        QCOMPARE(mixed.exitCode, 2);
        QVERIFY(mixed.err.contains(QStringLiteral("--tracking goes with --dataset")));
    }
};

QTEST_GUILESS_MAIN(TestCliEvaluateDataset)
#include "testclievaluatedataset.moc"
