#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include "annotation/imglabdataset.h"
#include "detection/cascadebank.h"
#include "evaluation/datasetevaluation.h"
#include "sim/datasetrenderer.h"
#include "testsupport.h"

using namespace tandem;

namespace {

const cv::Rect kBox{100, 100, 100, 44};
const cv::Rect kOther{400, 300, 100, 44};

/** A cascade's output with @p neighbours around @p at (no raw hits needed by the decision). */
CascadeDetection cascade(int neighbours, std::optional<cv::Rect> at)
{
    CascadeDetection c;
    c.neighbours = neighbours;
    c.representative = neighbours > 0 ? at : std::nullopt;
    return c;
}

FrameDetection frame(CascadeDetection all, CascadeDetection side)
{
    FrameDetection f;
    f.cascades = {std::move(all), std::move(side)};
    f.detectMs = 10;
    return f;
}

TruthFrame truth(std::vector<cv::Rect> boxes, std::vector<cv::Rect> ignored = {})
{
    static int n = 0;
    TruthFrame t;
    t.file = QStringLiteral("images/%1.png").arg(n++);
    t.path = t.file;
    t.boxes = std::move(boxes);
    t.ignored = std::move(ignored);
    return t;
}

/**
 * Six frames, two cascades (wifi_all, wifi_side), thresholds 3 / 50 % / 10:
 *  0: box; all 6 on it                -> candidate all, share 1/1 = 100 %: hit, TP
 *  1: no box; side 9 elsewhere        -> candidate side, share 1/2 = 50 %, not > 50: TN
 *  2: box; all 2 on it                -> no candidate (2 <= 3): FN
 *  3: ignore box; all 8 on it         -> candidate all, share (f0, f3) 2/4 = 50 %: no hit, TN
 *  4: ignore box; all 8 on it         -> share (f0, f3, f4) 3/5 = 60 %: hit on the ignore box
 *  5: box + other box; all 7 on other, side 5 on box
 *                                     -> all, share 4/6: hit on the other box: TP, FN 1
 *  6: box; side 12 elsewhere          -> side, share (f1, f6) 2/7 = 29 %: no hit, FN
 */
DatasetEvaluation handMade()
{
    std::vector<TruthFrame> t{truth({kBox}), truth({}), truth({kBox}), truth({}, {kBox}),
        truth({}, {kBox}), truth({kBox, kOther}), truth({kBox})};
    const cv::Rect elsewhere{300, 20, 90, 40};
    std::vector<FrameDetection> d{frame(cascade(6, kBox), cascade(0, {})),
        frame(cascade(1, kBox), cascade(9, elsewhere)), frame(cascade(2, kBox), cascade(0, {})),
        frame(cascade(8, kBox), cascade(0, {})), frame(cascade(8, kBox), cascade(0, {})),
        frame(cascade(7, kOther), cascade(5, kBox)), frame(cascade(0, {}), cascade(12, elsewhere))};
    DatasetEvaluationOptions o;
    o.decision = {3, 50.0, 10};
    return DatasetEvaluation(std::move(t), std::move(d),
        {QStringLiteral("wifi_all"), QStringLiteral("wifi_side")},
        {CascadeRole::All, CascadeRole::Side}, o);
}

} // namespace

class TestDatasetEvaluation : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void matchingRules()
    {
        // No detection: every counted box is missed; no box at all is a true negative, even
        // with an ignore box in the frame.
        FrameOutcome o = matchFrame(std::nullopt, {}, {}, 0.5);
        QVERIFY(o.trueNegative);
        QCOMPARE(outcomeName(o), QStringLiteral("tn"));
        o = matchFrame(std::nullopt, {kBox, kOther}, {}, 0.5);
        QCOMPARE(o.falseNegatives, 2);
        QVERIFY(!o.trueNegative);
        QVERIFY(o.isMiss() && !o.isFalseAlarm());
        QCOMPARE(outcomeName(o), QStringLiteral("fn"));
        o = matchFrame(std::nullopt, {}, {kBox}, 0.5);
        QVERIFY(o.trueNegative);
        QVERIFY(!o.isError());

        // IoU 0.5 exactly is found, just below is not.
        o = matchFrame(cv::Rect(100, 100, 50, 44), {kBox}, {}, 0.5);
        QCOMPARE(o.truePositives, 1);
        QCOMPARE(o.falseNegatives, 0);
        QCOMPARE(o.iou, 0.5);
        QCOMPARE(outcomeName(o), QStringLiteral("tp"));
        o = matchFrame(cv::Rect(100, 100, 49, 44), {kBox}, {}, 0.5);
        QCOMPARE(o.truePositives, 0);
        QCOMPARE(o.falsePositives, 1);
        QCOMPARE(o.falseNegatives, 1);
        QVERIFY(o.isMiss() && o.isFalseAlarm());
        QCOMPARE(outcomeName(o), QStringLiteral("fp+fn"));

        // Two boxes: the one found is a TP, the other a FN.
        o = matchFrame(kOther, {kBox, kOther}, {}, 0.5);
        QCOMPARE(o.truePositives, 1);
        QCOMPARE(o.falseNegatives, 1);
        QCOMPARE(outcomeName(o), QStringLiteral("tp+fn"));

        // Two boxes overlapping so much that the one detection finds both at IoU 0.9: it is one
        // detection, so one TP and one FN.
        o = matchFrame(cv::Rect(105, 100, 100, 44),
            {cv::Rect(100, 100, 100, 44), cv::Rect(110, 100, 100, 44)}, {}, 0.5);
        QCOMPARE(o.truePositives, 1);
        QCOMPARE(o.falseNegatives, 1);
        QVERIFY(o.iou > 0.9);

        // On an ignore box: neither way; a counted box elsewhere is still missed.
        o = matchFrame(kBox, {}, {kBox}, 0.5);
        QVERIFY(o.onIgnored);
        QCOMPARE(o.falsePositives, 0);
        QVERIFY(!o.trueNegative);
        QVERIFY(!o.isError());
        QCOMPARE(outcomeName(o), QStringLiteral("ignored"));
        o = matchFrame(kBox, {kOther}, {kBox}, 0.5);
        QCOMPARE(o.falsePositives, 0);
        QCOMPARE(o.falseNegatives, 1);
        // A counted box wins over an ignore box under the same detection.
        o = matchFrame(kBox, {kBox}, {kBox}, 0.5);
        QCOMPARE(o.truePositives, 1);
        QVERIFY(!o.onIgnored);

        // A detection on nothing, in a frame without a box: a false alarm, not a TN.
        o = matchFrame(kOther, {}, {kBox}, 0.5);
        QCOMPARE(o.falsePositives, 1);
        QVERIFY(!o.trueNegative);
        QCOMPARE(outcomeName(o), QStringLiteral("fp"));
    }

    void metricsAndTheirZeroCases()
    {
        DetectionCounts c;
        // Nothing claimed, nothing to find: P = R = 1, F = 1.
        QCOMPARE(c.precision(), 1.0);
        QCOMPARE(c.recall(), 1.0);
        QCOMPARE(c.fMeasure(), 1.0);
        // Boxes but no detection: P = 1 (0/0), R = 0, F = 0.
        c.falseNegatives = 4;
        QCOMPARE(c.precision(), 1.0);
        QCOMPARE(c.recall(), 0.0);
        QCOMPARE(c.fMeasure(), 0.0);
        // Only false alarms, no box: P = 0, R = 1 (0/0), F = 0.
        c = {};
        c.falsePositives = 3;
        QCOMPARE(c.precision(), 0.0);
        QCOMPARE(c.recall(), 1.0);
        QCOMPARE(c.fMeasure(), 0.0);
        // 6 TP, 2 FP, 3 FN: P = 0.75, R = 2/3, F = 2 * 0.5 / (0.75 + 2/3) = 12/17.
        c = {};
        c.truePositives = 6;
        c.falsePositives = 2;
        c.falseNegatives = 3;
        QCOMPARE(c.precision(), 0.75);
        QCOMPARE(c.recall(), 6.0 / 9.0);
        QVERIFY(qAbs(c.fMeasure() - 12.0 / 17.0) < 1e-12);
    }

    void handComputedSequence()
    {
        const DatasetEvaluation e = handMade();
        const DatasetScore s = e.score();
        QCOMPARE(int(s.outcomes.size()), 7);
        const QStringList names{QStringLiteral("tp"), QStringLiteral("tn"), QStringLiteral("fn"),
            QStringLiteral("tn"), QStringLiteral("ignored"), QStringLiteral("tp+fn"),
            QStringLiteral("fn")};
        for (int i = 0; i < 7; ++i) {
            QCOMPARE(outcomeName(s.outcomes[size_t(i)]), names[i]);
        }
        QCOMPARE(s.decisions[1].sharePercent, 50.0);
        QCOMPARE(s.decisions[3].sharePercent, 50.0);
        QCOMPARE(s.decisions[4].sharePercent, 60.0);
        QCOMPARE(s.counts.frames, 7);
        QCOMPARE(s.counts.truePositives, 2);
        QCOMPARE(s.counts.falsePositives, 0);
        QCOMPARE(s.counts.falseNegatives, 3);
        QCOMPARE(s.counts.trueNegatives, 2);
        QCOMPARE(s.counts.precision(), 1.0);
        QCOMPARE(s.counts.recall(), 0.4);
        QCOMPARE(s.errorFrames(), (std::vector<int>{2, 5, 6}));
        QCOMPARE(s.nextError(-1), 2);
        QCOMPARE(s.nextError(2), 5);
        QCOMPARE(s.nextError(5), 6);
        QCOMPARE(s.nextError(6), -1);

        // Each cascade on its own (neighbours > 3, no history): wifi_all detects in 0 (TP),
        // 3 and 4 (ignore boxes), 5 (the other box: TP + FN); it misses 2 and 6; 1 is a TN.
        const DetectionCounts& all = s.perCascade[0];
        QCOMPARE(all.truePositives, 2);
        QCOMPARE(all.falsePositives, 0);
        QCOMPARE(all.falseNegatives, 3);
        QCOMPARE(all.trueNegatives, 1);
        // wifi_side: FPs in 1 and 6, TP in 5; frames 0, 2 and 6 missed, and 5's other box.
        const DetectionCounts& side = s.perCascade[1];
        QCOMPARE(side.truePositives, 1);
        QCOMPARE(side.falsePositives, 2);
        QCOMPARE(side.falseNegatives, 4);
        QCOMPARE(side.trueNegatives, 2);

        // min_percentage 0: frame 1 becomes a false alarm, frame 3 a neutral hit and frame 6
        // a false alarm on top of its miss.
        const DatasetScore zero = e.score({3, 0.0, 10});
        QCOMPARE(outcomeName(zero.outcomes[1]), QStringLiteral("fp"));
        QCOMPARE(outcomeName(zero.outcomes[3]), QStringLiteral("ignored"));
        QCOMPARE(outcomeName(zero.outcomes[6]), QStringLiteral("fp+fn"));
        QCOMPARE(zero.counts.falsePositives, 2);
        QCOMPARE(zero.counts.trueNegatives, 0);
        QCOMPARE(zero.errorFrames(), (std::vector<int>{1, 2, 5, 6}));

        // A history of one frame: the share is always 100 % for a candidate.
        const DatasetScore one = e.score({3, 50.0, 1});
        QCOMPARE(one.counts.falsePositives, 2);

        // The min_neighbours sweep: at 1 frame 2's two neighbours become a candidate.
        const std::vector<SweepPoint> sweep = e.sweepMinNeighbours(0, 12, {3, 50.0, 10});
        QCOMPARE(int(sweep.size()), 13);
        QCOMPARE(sweep[3].counts, s.counts);
        QCOMPARE(sweep[3].minNeighbours, 3);
        // Above every count: nothing detected, every box missed.
        QCOMPARE(sweep[12].counts.truePositives, 0);
        QCOMPARE(sweep[12].counts.falseNegatives, 5);
        QCOMPARE(sweep[12].counts.trueNegatives, 3);
        QCOMPARE(sweep[12].counts.precision(), 1.0);
        const std::vector<SweepPoint> percent = e.sweepMinPercentage({0.0, 50.0}, {3, 50.0, 10});
        QCOMPARE(percent[0].counts, zero.counts);
        QCOMPARE(percent[1].counts, s.counts);
        QCOMPARE(e.maxNeighbours(), 12);
        QCOMPARE(e.msPerFrame(), 10.0);
    }

    void csvRows()
    {
        const DatasetEvaluation e = handMade();
        const QStringList rows = datasetEvaluationCsv(e, e.score()).split(QLatin1Char('\n'));
        QCOMPARE(rows[0],
            QStringLiteral("index,image,boxes,ignored,hit,cascade,x,y,width,height,iou,outcome"));
        QCOMPARE(rows.size(), 9); // header, 7 rows, the last newline
        QVERIFY(rows[1].endsWith(QStringLiteral(",1,0,1,wifi_all,100,100,100,44,1.000,tp")));
        QVERIFY(rows[3].endsWith(QStringLiteral(",1,0,0,,,,,,,fn")));
        QVERIFY(rows[5].endsWith(QStringLiteral(",0,1,1,wifi_all,100,100,100,44,0.000,ignored")));
        QVERIFY(rows[6].endsWith(QStringLiteral(",2,0,1,wifi_all,400,300,100,44,1.000,tp+fn")));
    }

    /** The replay of the kept votes equals a fresh Detector run with the new thresholds. */
    void redecisionEqualsAFreshRun()
    {
        QTemporaryDir dir;
        RenderDatasetOptions render;
        render.outDir = dir.filePath(QStringLiteral("set"));
        render.count = 14;
        render.seed = 23;
        render.leaderFree = 0.3; // unrelated frames: the selected cascade and the history vary
        QString error;
        QVERIFY2(renderDataset(render, &error, {}), qPrintable(error));
        const QString dataset = QDir(render.outDir).filePath(QStringLiteral("dataset.xml"));
        const auto bank = [] {
            CascadeBank b;
            b.loadDirectory(QStringLiteral(TANDEM_CASCADES_DIR));
            return b;
        };
        DatasetEvaluationOptions o;
        const auto first = DatasetEvaluation::run(dataset, bank(), o, &error);
        QVERIFY2(first, qPrintable(error));
        QCOMPARE(first->frameCount(), 14);
        QCOMPARE(first->cascadeNames().size(), 5);
        // The replay at the run's own thresholds is the Detector's own decision.
        const DatasetScore own = first->score();
        for (int i = 0; i < 14; ++i) {
            const Decision& d = first->detections()[size_t(i)].decision;
            QCOMPARE(own.decisions[size_t(i)].hit, d.hit);
            QCOMPARE(own.decisions[size_t(i)].location, d.location);
        }
        // The rendered leaders are found at all (each frame on its own: random poses seldom
        // keep one cascade selected for more than half of ten frames).
        QVERIFY(first->score({3, 0.0, 10}).counts.truePositives > 0);

        int changed = 0;
        // Halfway up the neighbour counts some frames lose their hit.
        const int half = first->maxNeighbours() / 2;
        for (const DecisionOptions& t : {DecisionOptions{1, 50.0, 10}, DecisionOptions{8, 0.0, 10},
                 DecisionOptions{3, 70.0, 4}, DecisionOptions{half, 50.0, 10}}) {
            DatasetEvaluationOptions again = o;
            again.decision = t;
            const auto fresh = DatasetEvaluation::run(dataset, bank(), again, &error);
            QVERIFY2(fresh, qPrintable(error));
            const DatasetScore replayed = first->score(t);
            for (int i = 0; i < 14; ++i) {
                const Decision& f = fresh->detections()[size_t(i)].decision;
                const Decision& r = replayed.decisions[size_t(i)];
                QCOMPARE(r.selected, f.selected);
                QCOMPARE(r.hit, f.hit);
                QCOMPARE(r.location, f.location);
                QCOMPARE(r.sharePercent, f.sharePercent);
                QCOMPARE(r.viewClass, f.viewClass);
            }
            QCOMPARE(replayed.counts, fresh->score().counts);
            for (int i = 0; i < 14; ++i) {
                changed
                    += replayed.decisions[size_t(i)].hit == own.decisions[size_t(i)].hit ? 0 : 1;
            }
        }
        QVERIFY(changed > 0); // the thresholds tried do change decisions
        QVERIFY(first->isReplayExact());
    }

    void errorsNameTheFile()
    {
        QTemporaryDir dir;
        QString error;
        const QString missing = dir.filePath(QStringLiteral("none.xml"));
        CascadeBank bank;
        QVERIFY(bank.load(QStringLiteral(TANDEM_CASCADES_DIR "/wifi_all.xml")));
        QVERIFY(!DatasetEvaluation::run(missing, std::move(bank), {}, &error));
        QVERIFY2(error.contains(missing), qPrintable(error));

        ImglabDataset d;
        d.images.emplace_back().file = QStringLiteral("gone.png");
        const QString path = dir.filePath(QStringLiteral("d.xml"));
        QVERIFY(d.save(path, &error));
        CascadeBank one;
        one.load(QStringLiteral(TANDEM_CASCADES_DIR "/wifi_all.xml"));
        QVERIFY(!DatasetEvaluation::run(path, std::move(one), {}, &error));
        QVERIFY2(error.contains(dir.filePath(QStringLiteral("gone.png"))), qPrintable(error));

        QVERIFY(!DatasetEvaluation::run(path, CascadeBank(), {}, &error));
        QVERIFY(error.contains(QStringLiteral("no cascade")));
    }

    void cancelStopsWithoutAnError()
    {
        ImglabDataset d;
        d.images.emplace_back().file = QStringLiteral(TANDEM_OPENCV_DATA_DIR "/messi5.jpg");
        QTemporaryDir dir;
        QString error;
        const QString path = dir.filePath(QStringLiteral("d.xml"));
        QVERIFY(d.save(path, &error));
        CascadeBank bank;
        bank.load(QStringLiteral(TANDEM_CASCADES_DIR "/wifi_all.xml"));
        std::atomic<bool> cancel{true};
        QVERIFY(!DatasetEvaluation::run(path, std::move(bank), {}, &error, {}, &cancel));
        QVERIFY(error.isEmpty());
    }
};

QTEST_APPLESS_MAIN(TestDatasetEvaluation)
#include "testdatasetevaluation.moc"
