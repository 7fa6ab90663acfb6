#include <algorithm>
#include <cmath>
#include <numeric>

#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include <QTest>

#include "detection/neighbours.h"
#include "testsupport.h"

using namespace tandem;

namespace {

/** An independent clustering: O(n^2) union-find with the similarity rule written out again. */
struct Reference
{
    int largest = 0;
    cv::Rect mean;
};

Reference referenceGrouping(const std::vector<cv::Rect>& rects, double eps)
{
    const int n = int(rects.size());
    std::vector<int> parent(static_cast<size_t>(n));
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int i) {
        while (parent[size_t(i)] != i) {
            i = parent[size_t(i)];
        }
        return i;
    };
    for (int i = 0; i < n; ++i) {
        for (int j = i + 1; j < n; ++j) {
            const cv::Rect& a = rects[size_t(i)];
            const cv::Rect& b = rects[size_t(j)];
            const double d = eps * (std::min(a.width, b.width) + std::min(a.height, b.height)) / 2;
            const bool similar = std::abs(a.x - b.x) <= d && std::abs(a.y - b.y) <= d
                && std::abs(a.br().x - b.br().x) <= d && std::abs(a.br().y - b.br().y) <= d;
            if (similar) {
                parent[size_t(find(j))] = find(i);
            }
        }
    }
    std::vector<int> count(size_t(n), 0);
    for (int i = 0; i < n; ++i) {
        ++count[size_t(find(i))];
    }
    // The largest cluster; ties to the cluster whose first member comes first.
    int bestRoot = -1;
    for (int i = 0; i < n; ++i) {
        const int root = find(i);
        if (bestRoot < 0 || count[size_t(root)] > count[size_t(bestRoot)]) {
            bestRoot = root;
        }
    }
    Reference ref;
    if (bestRoot < 0) {
        return ref;
    }
    ref.largest = count[size_t(bestRoot)];
    long sx = 0, sy = 0, sw = 0, sh = 0;
    for (int i = 0; i < n; ++i) {
        if (find(i) == bestRoot) {
            sx += rects[size_t(i)].x;
            sy += rects[size_t(i)].y;
            sw += rects[size_t(i)].width;
            sh += rects[size_t(i)].height;
        }
    }
    const double k = ref.largest;
    ref.mean = cv::Rect(int(std::lround(sx / k)), int(std::lround(sy / k)),
        int(std::lround(sw / k)), int(std::lround(sh / k)));
    return ref;
}

std::vector<cv::Rect> rawHits(const QString& image, const QString& cascade)
{
    cv::Mat grey;
    cv::cvtColor(test::readImage(image), grey, cv::COLOR_BGR2GRAY);
    cv::CascadeClassifier classifier(test::stockCascade(cascade).toStdString());
    std::vector<cv::Rect> hits;
    classifier.detectMultiScale(grey, hits, 1.1, 0);
    return test::sorted(hits);
}

} // namespace

class TestNeighbours : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void similarityRule()
    {
        // delta = 0.2 * (20 + 20) / 2 = 4 pixels
        QVERIFY(areNeighbours({100, 100, 20, 20}, {104, 96, 20, 20}, 0.2));
        QVERIFY(!areNeighbours({100, 100, 20, 20}, {105, 100, 20, 20}, 0.2));
        // Same corner, but the far corner moves by 5 > delta = 0.2 * (20 + 20) / 2
        QVERIFY(!areNeighbours({100, 100, 20, 20}, {100, 100, 25, 20}, 0.2));
        QVERIFY(areNeighbours({100, 100, 20, 20}, {100, 100, 24, 20}, 0.2));
    }

    void emptyInput()
    {
        const NeighbourGroup g = groupNeighbours({});
        QCOMPARE(g.neighbours, 0);
        QVERIFY(!g.representative);
        QCOMPARE(g.largestLabel, -1);
    }

    void transitiveClusters()
    {
        // A~B and B~C but not A~C: one cluster of three. D, E: a second cluster of two.
        const std::vector<cv::Rect> hits{{100, 100, 20, 20}, {104, 100, 20, 20}, {300, 300, 40, 40},
            {108, 100, 20, 20}, {302, 301, 40, 40}};
        QVERIFY(!areNeighbours(hits[0], hits[3], 0.2));
        const NeighbourGroup g = groupNeighbours(hits);
        QCOMPARE(g.neighbours, 3);
        QCOMPARE(*g.representative, cv::Rect(104, 100, 20, 20));
        QCOMPARE(g.labels[0], g.labels[3]);
        QVERIFY(g.labels[0] != g.labels[2]);
        QCOMPARE(g.labels[2], g.labels[4]);
    }

    void tiesGoToTheFirstCluster()
    {
        const std::vector<cv::Rect> hits{
            {300, 300, 40, 40}, {10, 10, 20, 20}, {301, 300, 40, 40}, {11, 10, 20, 20}};
        const NeighbourGroup g = groupNeighbours(hits);
        QCOMPARE(g.neighbours, 2);
        QCOMPARE(*g.representative, cv::Rect(300, 300, 40, 40)); // 300.5 rounds to even
    }

    void realImagesMatchAnIndependentComputation_data()
    {
        QTest::addColumn<QString>("image");
        QTest::addColumn<QString>("cascade");
        QTest::newRow("messi5 default") << QStringLiteral("messi5.jpg")
                                        << QStringLiteral("haarcascade_frontalface_default.xml");
        QTest::newRow("messi5 alt2")
            << QStringLiteral("messi5.jpg") << QStringLiteral("haarcascade_frontalface_alt2.xml");
        QTest::newRow("left01 alt2")
            << QStringLiteral("left01.jpg") << QStringLiteral("haarcascade_frontalface_alt2.xml");
        QTest::newRow("basketball1 default") << QStringLiteral(
            "basketball1.png") << QStringLiteral("haarcascade_frontalface_default.xml");
        QTest::newRow("ml eye") << QStringLiteral("ml.png")
                                << QStringLiteral("haarcascade_eye.xml");
    }
    void realImagesMatchAnIndependentComputation()
    {
        QFETCH(QString, image);
        QFETCH(QString, cascade);
        const std::vector<cv::Rect> hits = rawHits(image, cascade);
        QVERIFY2(hits.size() >= 5, "the fixture must give the grouping something to do");

        const NeighbourGroup g = groupNeighbours(hits, 0.2);
        const Reference ref = referenceGrouping(hits, 0.2);
        QCOMPARE(g.neighbours, ref.largest);
        QVERIFY(g.representative);
        // lround rounds halves away from zero, OpenCV to even: at most one pixel apart.
        QVERIFY2(test::maxCornerDistance(*g.representative, ref.mean) <= 1,
            qPrintable(QStringLiteral("representative %1,%2 vs reference %3,%4")
                           .arg(g.representative->x)
                           .arg(g.representative->y)
                           .arg(ref.mean.x)
                           .arg(ref.mean.y)));

        // OpenCV's own grouping keeps the same cluster with the same mean and weight.
        std::vector<cv::Rect> grouped = hits;
        std::vector<int> weights;
        cv::groupRectangles(grouped, weights, 1, 0.2);
        bool found = false;
        for (size_t i = 0; i < grouped.size(); ++i) {
            if (grouped[i] == *g.representative) {
                QCOMPARE(weights[i], g.neighbours);
                found = true;
            }
            QVERIFY(weights[i] <= g.neighbours);
        }
        QVERIFY2(found, "cv::groupRectangles has no cluster equal to the representative");
    }
};

QTEST_APPLESS_MAIN(TestNeighbours)
#include "testneighbours.moc"
