#include <algorithm>
#include <cmath>
#include <vector>

#include <QPointF>
#include <QTest>

#include "plotmath.h"

using namespace tandem;

class TestPlotMath : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void minMaxPerColumnKeepsEveryExtreme()
    {
        // 10 000 samples over 100 columns, a one-sample spike up and one down among them.
        std::vector<QPointF> points;
        for (int k = 0; k < 10000; ++k) {
            points.push_back({k / 1000.0, std::sin(k * 0.37) * 10 + (k % 7)});
        }
        points[4321].setY(1000);
        points[8765].setY(-1000);
        std::vector<QPointF> out;
        decimateMinMax(points, 0, 10, 100, out);
        QVERIFY(out.size() <= 200);
        QVERIFY(std::is_sorted(out.begin(), out.end(),
            [](const QPointF& a, const QPointF& b) { return a.x() < b.x(); }));
        QVERIFY(std::find(out.begin(), out.end(), points[4321]) != out.end());
        QVERIFY(std::find(out.begin(), out.end(), points[8765]) != out.end());
        // Each column's lowest and highest sample is there, by hand per column.
        for (int c = 0; c < 100; ++c) {
            double lo = 1e9;
            double hi = -1e9;
            for (const QPointF& p : points) {
                if (int(p.x() * 10) == c) {
                    lo = std::min(lo, p.y());
                    hi = std::max(hi, p.y());
                }
            }
            const auto inColumn = [&](double y) {
                return std::any_of(out.begin(), out.end(),
                    [&](const QPointF& p) { return int(p.x() * 10) == c && p.y() == y; });
            };
            QVERIFY2(inColumn(lo) && inColumn(hi), qPrintable(QString::number(c)));
        }
    }

    void outputBoundedByTheWidth()
    {
        std::vector<QPointF> points;
        for (int k = 0; k < 1000000; ++k) {
            points.push_back({k * 1e-6, double((qint64(k) * 7919) % 1000)});
        }
        std::vector<QPointF> out;
        decimateMinMax(points, 0, 1, 640, out);
        QVERIFY(out.size() <= 2 * 640);
        QVERIFY(out.size() >= 640); // every column has points, and its min differs from its max
    }

    void sparsePointsPassUnchangedAndTheRangeCuts()
    {
        // Fewer points than columns: each alone in its column, all kept as they are.
        const std::vector<QPointF> points{{-1, 5}, {0, 1}, {2.5, 3}, {7, -2}, {10, 4}, {11, 9}};
        std::vector<QPointF> out;
        decimateMinMax(points, 0, 10, 400, out);
        const std::vector<QPointF> inside{{0, 1}, {2.5, 3}, {7, -2}, {10, 4}}; // x1 is the last
        QCOMPARE(out, inside);
        decimateMinMax(points, 0, 10, 0, out);
        QVERIFY(out.empty());
        decimateMinMax(points, 5, 5, 10, out);
        QVERIFY(out.empty());
        // A column of equal values gives one point, not two.
        decimateMinMax(std::vector<QPointF>{{0.1, 2}, {0.2, 2}, {0.3, 2}}, 0, 1, 1, out);
        QCOMPARE(out.size(), size_t(1));
    }

    void niceTickSteps()
    {
        QCOMPARE(niceTickStep(100, 5), 20.0);
        QCOMPARE(niceTickStep(20, 5), 5.0); // 4 is nearer 5 than 2
        QCOMPARE(niceTickStep(7, 5), 1.0);  // 1.4
        QCOMPARE(niceTickStep(0.3, 5), 0.05);
        QCOMPARE(niceTickStep(900, 5), 200.0); // 180
        QCOMPARE(niceTickStep(0, 5), 1.0);
        QCOMPARE(niceTickStep(-3, 5), 1.0);
    }
};

QTEST_APPLESS_MAIN(TestPlotMath)
#include "testplotmath.moc"
