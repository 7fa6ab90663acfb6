#include <QTest>

#include "evaluation/cascadeevaluation.h"

using namespace tandem;

class TestEvaluation : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void iou()
    {
        QCOMPARE(intersectionOverUnion({0, 0, 10, 10}, {0, 0, 10, 10}), 1.0);
        // 5x10 overlap of two 10x10: 50 / 150.
        QCOMPARE(intersectionOverUnion({0, 0, 10, 10}, {5, 0, 10, 10}), 50.0 / 150.0);
        QCOMPARE(intersectionOverUnion({0, 0, 10, 10}, {20, 20, 5, 5}), 0.0);
        QCOMPARE(intersectionOverUnion({0, 0, 0, 0}, {0, 0, 0, 0}), 0.0);
    }

    void matching()
    {
        const std::vector<cv::Rect> truth{{100, 100, 40, 20}};
        // One good hit, a second window on the same robot, one far away, one half on it.
        const std::vector<cv::Rect> detections{
            {102, 101, 40, 20}, {100, 100, 38, 19}, {300, 50, 40, 20}, {120, 100, 40, 20}};
        const FrameMatch m = matchDetections(truth, detections, 0.5);
        QCOMPARE(m.truths, 1);
        QCOMPARE(m.found, 1);
        // The far one, and the one overlapping by 20x20 / 1200 = 1/3 < 0.5.
        QCOMPARE(m.falsePositives, 2);
        QVERIFY(m.bestIou[0] > 0.85);

        const FrameMatch none = matchDetections(truth, {{300, 50, 40, 20}}, 0.5);
        QCOMPARE(none.found, 0);
        QCOMPARE(none.falsePositives, 1);
        QCOMPARE(none.bestIou[0], 0.0);
        const FrameMatch empty = matchDetections({}, {{1, 1, 5, 5}}, 0.5);
        QCOMPARE(empty.falsePositives, 1);
    }
};

QTEST_APPLESS_MAIN(TestEvaluation)
#include "testevaluation.moc"
