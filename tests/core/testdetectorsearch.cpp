// The search's speed and edge options on the shipped Wifibot cascades and rendered frames: the
// gated bank search (SearchOptions::gatedBank) and windows past the frame's edge
// (SearchOptions::edgeReach) on a seeded circle drive whose leader leaves the picture, and the
// agents' near search between full searches (SearchOptions::agentNearWidth).
#include <algorithm>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "detection/detector.h"
#include "detection/stumpcascade.h"
#include "evaluation/cascadeevaluation.h"
#include "sim/datasetrenderer.h"
#include "sim/simworld.h"
#include "testsupport.h"

using namespace tandem;

namespace {

CascadeBank shippedBank()
{
    CascadeBank bank;
    const QDir dir(QStringLiteral(TANDEM_CASCADES_DIR));
    for (const QString& name : wifiCascadeNames()) {
        bank.load(dir.filePath(name + QStringLiteral(".xml")));
    }
    return bank;
}

/** One frame of a rendered drive: its image and the leader's window box (empty: none). */
struct DriveFrame
{
    QString image;
    cv::Rect window;
};

/** truth.csv of tandem-cli render: the image and window_left..window_height of each frame. */
std::vector<DriveFrame> readTruth(const QString& dir)
{
    QFile file(QDir(dir).filePath(QStringLiteral("truth.csv")));
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) {
        return {};
    }
    const QStringList lines = QString::fromUtf8(file.readAll()).trimmed().split(u'\n');
    const QStringList header = lines.value(0).split(u',');
    const auto column
        = [&](const char* name) { return int(header.indexOf(QString::fromLatin1(name))); };
    const int x = column("window_left");
    const int y = column("window_top");
    const int w = column("window_width");
    const int h = column("window_height");
    std::vector<DriveFrame> frames;
    for (qsizetype i = 1; i < lines.size(); ++i) {
        const QStringList f = lines[i].split(u',');
        DriveFrame d;
        d.image = QDir(dir).filePath(f.value(0));
        if (!f.value(w).isEmpty()) {
            d.window = cv::Rect(
                f.value(x).toInt(), f.value(y).toInt(), f.value(w).toInt(), f.value(h).toInt());
        }
        frames.push_back(d);
    }
    return frames;
}

/** tandem-cli render's frames of @p render into @p dir, with their truth (empty on failure,
 *  said in @p error). */
std::vector<DriveFrame> renderFrames(
    const QTemporaryDir& dir, RenderDatasetOptions render, QString* error)
{
    render.outDir = dir.path();
    if (!dir.isValid() || !renderDataset(render, error)) {
        return {};
    }
    return readTruth(dir.path());
}

/** Share of a box inside a 640x480 picture. */
double insideShare(const cv::Rect& box)
{
    return box.area() > 0 ? double((box & cv::Rect(0, 0, 640, 480)).area()) / box.area() : 0.0;
}

struct DriveScore
{
    int eligible = 0; ///< frames whose window box is at least half inside
    int hits = 0;     ///< of those, frames with a hit
    int partial = 0;  ///< hits marked partial, all frames
    int fullFrames = 0;
};

DriveScore runDrive(const std::vector<DriveFrame>& frames, const SearchOptions& search,
    const DecisionOptions& decision = {})
{
    Detector detector(shippedBank(), search, decision);
    DriveScore s;
    const cv::Rect whole(0, 0, 640, 480);
    for (const DriveFrame& f : frames) {
        const FrameDetection d = detector.detect(cv::imread(f.image.toStdString()));
        s.fullFrames += d.mode == SearchMode::Full ? 1 : 0;
        if (d.decision.hit) {
            // partial exactly when the decided window reaches past the frame.
            const bool outside = (*d.decision.location & whole) != *d.decision.location;
            if (outside != d.decision.partial) {
                qWarning("partial flag %d for window outside %d", d.decision.partial, outside);
                return {};
            }
            s.partial += d.decision.partial ? 1 : 0;
        }
        if (insideShare(f.window) >= 0.5) {
            ++s.eligible;
            s.hits += d.decision.hit ? 1 : 0;
        }
    }
    return s;
}

} // namespace

class TestDetectorSearch : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void gatedSearchRunsTheOthersOnlyAroundWifiAll()
    {
        CascadeBank probe = shippedBank();
        QCOMPARE(probe.size(), 5);
        SearchOptions every;
        every.tracking = false;
        every.edgeReach = 0;
        every.gatedBank = false;
        SearchOptions gated = every;
        gated.gatedBank = true;
        Detector a(shippedBank(), every);
        Detector b(shippedBank(), gated);
        const auto* kind = dynamic_cast<const CascadeKind*>(&b.kind());
        QVERIFY(kind);
        QCOMPARE(kind->gateIndex(), 0);

        SimWorld world(41);
        int hitsBoth = 0;
        int othersOutsideEvery = 0;
        for (int k = 0; k < 8; ++k) {
            const cv::Mat image = world.renderRandom(0.25).image;
            a.reset();
            b.reset();
            const FrameDetection full = a.detect(image);
            const FrameDetection fast = b.detect(image);
            // Wifi_All searches alone the same whole frame.
            QCOMPARE(fast.cascades[0].rawHits, full.cascades[0].rawHits);
            const auto regions = CascadeKind::gateRegions(
                full.cascades[0].rawHits, cv::Rect(0, 0, image.cols, image.rows), gated);
            const auto inARegion = [&](const cv::Rect& r) {
                for (const auto& g : regions) {
                    if ((r & g.region) == r && r.width >= g.minSize.width
                        && r.width <= g.maxSize.width) {
                        return true;
                    }
                }
                return false;
            };
            for (int i = 1; i < 5; ++i) {
                for (const cv::Rect& r : fast.cascades[size_t(i)].rawHits) {
                    QVERIFY2(inARegion(r), "a gated cascade's hit outside every gate region");
                }
                for (const cv::Rect& r : full.cascades[size_t(i)].rawHits) {
                    othersOutsideEvery += inARegion(r) ? 0 : 1;
                }
            }
            if (full.decision.hit && fast.decision.hit) {
                ++hitsBoth;
                // The leader's window, found both ways, within a few pixels.
                const cv::Rect& p = *full.decision.location;
                const cv::Rect& q = *fast.decision.location;
                QVERIFY((p & q).area() > 0.7 * p.area());
            }
        }
        QVERIFY2(hitsBoth >= 3, qPrintable(QString::number(hitsBoth)));
        // The option has an effect: searching every cascade everywhere finds hits the gated
        // search never looks for.
        QVERIFY2(othersOutsideEvery > 0, "no oriented hit outside the gate regions");
    }

    void sharedPyramidGivesTheSameHits()
    {
        // The gated search's one pyramid per region for the four others against one each, with
        // windows past the edges: the same raw hits, cascade by cascade.
        SearchOptions one;
        one.tracking = false;
        one.sharedPyramid = false;
        SearchOptions shared = one;
        shared.sharedPyramid = true;
        Detector a(shippedBank(), one);
        Detector b(shippedBank(), shared);
        SimWorld world(43);
        int othersHits = 0;
        for (int k = 0; k < 6; ++k) {
            const cv::Mat image = world.renderRandom(0.2).image;
            const FrameDetection x = a.detect(image);
            const FrameDetection y = b.detect(image);
            for (size_t i = 0; i < 5; ++i) {
                QCOMPARE(y.cascades[i].rawHits, x.cascades[i].rawHits);
                othersHits += i > 0 ? int(x.cascades[i].rawHits.size()) : 0;
            }
            QCOMPARE(y.decision.location, x.decision.location);
        }
        // 41 measured (the regions of disjoint window sizes searched apart; 50 and more when
        // they were merged): enough that the comparison compares something.
        QVERIFY2(othersHits > 30, qPrintable(QString::number(othersHits)));

        // And a pyramid scanned by a cascade reads as that cascade's own detection.
        const CascadeBank bank = shippedBank();
        const StumpCascade* builder = bank.ownEvaluator(1);
        QVERIFY(builder);
        cv::Mat grey;
        cv::cvtColor(world.renderRandom(0.2).image, grey, cv::COLOR_BGR2GRAY);
        EdgePad pad;
        pad.reach = 0.5;
        pad.left = pad.bottom = true;
        StumpPyramid pyramid;
        builder->buildPyramid(
            grey, 1 / 0.95, cv::Size(60, 26), cv::Size(300, 132), pad, true, pyramid);
        QVERIFY(pyramid.layers() > 10);
        for (int i = 1; i < 5; ++i) {
            const StumpCascade* c = bank.ownEvaluator(i);
            QVERIFY(c && c->canScan(pyramid));
            std::vector<cv::Rect> fromPyramid;
            for (const auto& w : c->scanPyramid(pyramid)) {
                fromPyramid.push_back(w.rect);
            }
            QCOMPARE(fromPyramid,
                c->detectRaw(grey, 1 / 0.95, cv::Size(60, 26), cv::Size(300, 132), pad));
        }
        // Without tilted integrals a cascade that reads them refuses it.
        builder->buildPyramid(
            grey, 1 / 0.95, cv::Size(60, 26), cv::Size(300, 132), pad, false, pyramid);
        QVERIFY(bank.ownEvaluator(0)->needsTilted());
        QVERIFY(!bank.ownEvaluator(0)->canScan(pyramid));
    }

    void gateRegionsMergeAndClip()
    {
        SearchOptions o;
        o.gateMargin = 0.5;
        o.gateSizeTolerance = 0.2;
        // Two clusters side by side (their grown boxes overlap) and one far away.
        const std::vector<cv::Rect> hits{cv::Rect(10, 10, 50, 22), cv::Rect(12, 10, 50, 22),
            cv::Rect(70, 12, 50, 22), cv::Rect(400, 300, 100, 44)};
        const auto regions = CascadeKind::gateRegions(hits, cv::Rect(0, 0, 640, 480), o);
        QCOMPARE(int(regions.size()), 2);
        QCOMPARE(regions[0].region, cv::Rect(0, 0, 145, 45)); // 10-25 .. 120+25, clipped at 0
        QCOMPARE(regions[0].minSize, cv::Size(40, 17));
        QCOMPARE(regions[0].maxSize, cv::Size(60, 27));
        QCOMPARE(regions[1].region, cv::Rect(350, 278, 200, 88));
        QVERIFY(CascadeKind::gateRegions({}, cv::Rect(0, 0, 640, 480), o).empty());
    }

    void leaderCutByTheEdgeStaysTracked()
    {
        // The circle drive of issue 17: the leader leaves the picture on the left from frame
        // 87 and comes back from frame 171 (seed 17). Measured with the shipped cascades: hits
        // in 127 of the 135 frames whose window box is at least half inside (94.1 %) with the
        // default edge reach and history; 105 (77.8 %) when the history counts the frames of
        // selection (Wifi_All and Side take turns in a side view).
        QTemporaryDir dir;
        RenderDatasetOptions render;
        render.count = 200;
        render.seed = 17;
        render.sequence = true;
        render.trajectory = TrajectoryKind::Circle;
        QString error;
        const std::vector<DriveFrame> frames = renderFrames(dir, render, &error);
        QVERIFY2(frames.size() == 200, qPrintable(error));

        const DriveScore edge = runDrive(frames, SearchOptions{});
        SearchOptions inside;
        inside.edgeReach = 0;
        const DriveScore clipped = runDrive(frames, inside);
        DecisionOptions bySelection;
        bySelection.historyCount = HistoryCount::Selected;
        const DriveScore selected = runDrive(frames, SearchOptions{}, bySelection);
        qInfo("edge reach 0.5: %d of %d frames (%d partial, %d full searches); 0: %d of %d; "
              "history of selection: %d",
            edge.hits, edge.eligible, edge.partial, edge.fullFrames, clipped.hits, clipped.eligible,
            selected.hits);
        QVERIFY(edge.eligible >= 120);
        QCOMPARE(clipped.eligible, edge.eligible);
        QVERIFY2(edge.hits >= 0.9 * edge.eligible, qPrintable(QString::number(edge.hits)));
        QVERIFY2(edge.hits >= selected.hits + 10, qPrintable(QString::number(selected.hits)));
        QVERIFY2(edge.hits >= clipped.hits + 7, qPrintable(QString::number(clipped.hits)));
        QVERIFY(edge.partial >= 10);
        QCOMPARE(clipped.partial, 0);
    }

    void nearSearchFindsARobotBetweenFullSearches()
    {
        // Agents tracked, no full search due: a robot far in one frame (its agent's region at
        // its sizes) and near in the next, as a robot crossing close in front comes into
        // view. Only the near search (SearchOptions::agentNearWidth) looks for its large
        // windows then.
        QTemporaryDir dir;
        RenderDatasetOptions render;
        render.count = 120;
        render.seed = 23;
        QString error;
        const std::vector<DriveFrame> frames = renderFrames(dir, render, &error);
        QVERIFY2(frames.size() == 120, qPrintable(error));
        SearchOptions tracked;
        tracked.agents = true;
        tracked.agentFullSearchEvery = 100;
        SearchOptions near = tracked;
        near.agentNearWidth = 0.5;
        const auto found = [](const FrameDetection& d, const cv::Rect& box) {
            return std::any_of(d.agents.begin(), d.agents.end(), [&](const AgentDetection& a) {
                return intersectionOverUnion(a.location, box) >= 0.5;
            });
        };
        // A far robot the full search finds, then a near one (over half the frame wide) it
        // finds too. Without tracking every frame is a full search of its own.
        SearchOptions everyFrame;
        everyFrame.agents = true;
        everyFrame.tracking = false;
        Detector full(shippedBank(), everyFrame, {});
        const DriveFrame* far = nullptr;
        const DriveFrame* close = nullptr;
        for (const DriveFrame& f : frames) {
            if (insideShare(f.window) < 1.0) {
                continue;
            }
            const bool small = f.window.width <= 160;
            const bool large = f.window.width >= 360;
            if ((small && !far) || (large && !close)) {
                if (found(full.detect(cv::imread(f.image.toStdString())), f.window)) {
                    (small ? far : close) = &f;
                }
            }
        }
        QVERIFY2(far && close, "the render holds a far and a near robot the cascades find");
        const cv::Mat first = cv::imread(far->image.toStdString());
        const cv::Mat second = cv::imread(close->image.toStdString());
        Detector without(shippedBank(), tracked, {});
        Detector with(shippedBank(), near, {});
        for (Detector* d : {&without, &with}) {
            const FrameDetection a = d->detect(first);
            QVERIFY(a.mode == SearchMode::Full);
            QVERIFY(found(a, far->window));
        }
        const FrameDetection plain = without.detect(second);
        const FrameDetection searched = with.detect(second);
        QVERIFY(plain.mode == SearchMode::Tracking && searched.mode == SearchMode::Tracking);
        QVERIFY2(!found(plain, close->window), "the far robot's region has no window its size");
        QVERIFY(found(searched, close->window));
    }
};

QTEST_APPLESS_MAIN(TestDetectorSearch)
#include "testdetectorsearch.moc"
