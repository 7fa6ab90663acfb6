#include <opencv2/imgcodecs.hpp>

#include <QTemporaryDir>
#include <QTest>

#include "annotation/boxpropagator.h"
#include "annotation/imglabdataset.h"
#include "detection/detector.h"
#include "evaluation/cascadeevaluation.h"
#include "sim/datasetrenderer.h"
#include "testsupport.h"

using namespace tandem;

namespace {

/** A rendered drive: its frames and their truth boxes (none where the leader is not seen). */
struct Drive
{
    QStringList frames;
    std::vector<std::optional<cv::Rect>> truth;
};

Drive renderDrive(const QString& dir, int count)
{
    RenderDatasetOptions o;
    o.outDir = dir;
    o.count = count;
    o.sequence = true;
    o.seed = 7;
    QString error;
    if (!renderDataset(o, &error)) {
        qWarning("%s", qPrintable(error));
        return {};
    }
    const QString xml = dir + QStringLiteral("/dataset.xml");
    const auto dataset = ImglabDataset::load(xml, &error);
    if (!dataset) {
        qWarning("%s", qPrintable(error));
        return {};
    }
    Drive d;
    for (const ImglabImage& image : dataset->images) {
        d.frames << ImglabDataset::resolve(xml, image.file);
        std::optional<cv::Rect> box;
        for (const ImglabBox& b : image.boxes) {
            if (!b.ignore) {
                box = b.rect;
            }
        }
        d.truth.push_back(box);
    }
    return d;
}

} // namespace

class TestBoxPropagator : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void trackerFollowsTheRenderedLeader()
    {
        QTemporaryDir dir;
        const Drive drive = renderDrive(dir.path(), 16);
        QCOMPARE(drive.frames.size(), 16);
        QVERIFY2(drive.truth.front().has_value(), "the leader is not seen in the first frame");
        const Propagation p = propagateWithTracker(drive.frames, *drive.truth.front());
        QVERIFY2(p.error.isEmpty(), qPrintable(p.error));
        QCOMPARE(int(p.boxes.size()), 15);
        int compared = 0;
        int overlapping = 0;
        double worst = 1.0;
        for (int k = 0; k < 15; ++k) {
            const auto& truth = drive.truth[size_t(k + 1)];
            if (!truth) {
                continue;
            }
            ++compared;
            const double iou
                = p.boxes[size_t(k)] ? intersectionOverUnion(*p.boxes[size_t(k)], *truth) : 0.0;
            worst = std::min(worst, iou);
            overlapping += iou >= 0.5 ? 1 : 0;
        }
        QVERIFY(compared >= 10);
        // The leader drives on while the tracker follows it: every frame's box on it.
        QVERIFY2(overlapping == compared,
            qPrintable(QStringLiteral("%1 of %2 at IoU >= 0.5, worst %3")
                           .arg(overlapping)
                           .arg(compared)
                           .arg(worst)));
    }

    void trackerFollowsAPanAcrossARealPhoto()
    {
        // A camera panning over a real photograph: each frame a window 4 px right and 2 px
        // down of the last, so the content (and its truth box) moves 4 px left, 2 px up.
        QTemporaryDir dir;
        const cv::Mat photo = test::readImage(QStringLiteral("messi5.jpg"));
        QVERIFY(!photo.empty());
        QStringList paths;
        const int frames = 12;
        for (int i = 0; i < frames; ++i) {
            paths << dir.filePath(QStringLiteral("%1.png").arg(i));
            QVERIFY(
                cv::imwrite(paths.last().toStdString(), photo(cv::Rect(4 * i, 2 * i, 400, 300))));
        }
        const cv::Rect start(180, 80, 100, 44);
        const Propagation p = propagateWithTracker(paths, start);
        QVERIFY(p.error.isEmpty());
        QCOMPARE(int(p.boxes.size()), frames - 1);
        for (int k = 0; k < frames - 1; ++k) {
            const int i = k + 1;
            const cv::Rect truth = start - cv::Point(4 * i, 2 * i);
            QVERIFY2(p.boxes[size_t(k)].has_value(), qPrintable(QString::number(i)));
            const double iou = intersectionOverUnion(*p.boxes[size_t(k)], truth);
            QVERIFY2(iou >= 0.7, qPrintable(QStringLiteral("frame %1: IoU %2").arg(i).arg(iou)));
        }
    }

    void unreadableFramesAreNamed()
    {
        QTemporaryDir dir;
        const QString first = dir.filePath(QStringLiteral("a.png"));
        QVERIFY(cv::imwrite(first.toStdString(), test::readImage(QStringLiteral("messi5.jpg"))));
        const QString missing = dir.filePath(QStringLiteral("missing.png"));
        const Propagation p = propagateWithTracker({first, missing}, cv::Rect(100, 100, 50, 22));
        QVERIFY(p.boxes.empty());
        QVERIFY2(p.error.contains(missing), qPrintable(p.error));
        const Propagation outside
            = propagateWithTracker({first, first}, cv::Rect(5000, 5000, 50, 22));
        QVERIFY(outside.error.contains(QStringLiteral("not inside")));
    }

    void detectorProposesItsDecidedWindows()
    {
        QTemporaryDir dir;
        const Drive drive = renderDrive(dir.path(), 6);
        CascadeBank bank;
        for (const QString& name : wifiCascadeNames()) {
            QVERIFY(bank.load(QStringLiteral(TANDEM_CASCADES_DIR "/%1.xml").arg(name)));
        }
        Detector detector(std::move(bank));
        const Propagation p = propagateWithDetector(detector, drive.frames);
        QCOMPARE(int(p.boxes.size()), 5);
        // The same frames through the same detector, as a sequence: the same windows.
        CascadeBank again;
        for (const QString& name : wifiCascadeNames()) {
            again.load(QStringLiteral(TANDEM_CASCADES_DIR "/%1.xml").arg(name));
        }
        Detector reference(std::move(again));
        int hits = 0;
        for (int i = 1; i < drive.frames.size(); ++i) {
            const FrameDetection d = reference.detect(cv::imread(drive.frames[i].toStdString()));
            const std::optional<cv::Rect> expected
                = d.decision.hit ? d.decision.location : std::nullopt;
            QCOMPARE(p.boxes[size_t(i - 1)].has_value(), expected.has_value());
            if (expected) {
                QCOMPARE(*p.boxes[size_t(i - 1)], *expected);
                ++hits;
                if (drive.truth[size_t(i)]) {
                    QVERIFY(intersectionOverUnion(*expected, *drive.truth[size_t(i)]) > 0.3);
                }
            }
        }
        QVERIFY2(hits >= 3, qPrintable(QString::number(hits)));
    }
};

QTEST_APPLESS_MAIN(TestBoxPropagator)
#include "testboxpropagator.moc"
