#include <cmath>
#include <vector>

#include <QImage>
#include <QPen>
#include <QTest>

#include "plotcanvas.h"

using namespace tandem;

namespace {

const QColor kLine(30, 80, 230);
const QColor kDots(220, 30, 30);

/** A canvas with a line and a dot series, 20 s wide, shown. */
void setUp(PlotCanvas& canvas)
{
    canvas.resize(420, 260);
    canvas.addSeries(QStringLiteral("line"), PlotCanvas::Style::Line, QPen(kLine, 2));
    canvas.addSeries(QStringLiteral("dots"), PlotCanvas::Style::Dots, QPen(kDots, 5));
    canvas.setXTitle(QStringLiteral("Time (s)"));
    canvas.setYTitle(QStringLiteral("Value"));
    canvas.setYRange(0, 100, 20);
    canvas.show();
}

QPointF sample(int k)
{
    const double t = k / 15.0;
    return {t, 50 + 30 * std::sin(0.9 * t) + (k % 23 == 0 ? 15 : 0)};
}

/** Pixels of @p image within @p tolerance of @p colour in every channel. */
int pixelsNear(const QImage& image, const QColor& colour, int tolerance)
{
    int n = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            if (std::abs(c.red() - colour.red()) <= tolerance
                && std::abs(c.green() - colour.green()) <= tolerance
                && std::abs(c.blue() - colour.blue()) <= tolerance) {
                ++n;
            }
        }
    }
    return n;
}

} // namespace

class TestPlotCanvas : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void scrolledLayerMatchesAWholeDraw()
    {
        // Fed as the live plots feed it: a few frames at a time, the window moving on, a
        // paint after each; the layer is drawn whole once and scrolled after.
        PlotCanvas live;
        setUp(live);
        int k = 0;
        for (int step = 0; step < 60; ++step) {
            std::vector<QPointF> line;
            std::vector<QPointF> dots;
            for (int i = 0; i < 3; ++i, ++k) {
                line.push_back(sample(k));
                if (k % 2 == 0) {
                    dots.push_back(sample(k) + QPointF(0, 8));
                }
            }
            live.appendPoints(0, line);
            live.appendPoints(1, dots);
            const double end = std::max(20.0, line.back().x());
            live.trimBefore(end - 20);
            live.setXRange(end - 20, end);
            live.grab(); // a paint
        }
        QCOMPARE(live.layerRedraws(), 1);
        const QImage scrolled = live.grab().toImage().convertToFormat(QImage::Format_RGB32);

        // The same points at once.
        PlotCanvas whole;
        setUp(whole);
        whole.setPoints(0, live.points(0));
        whole.setPoints(1, live.points(1));
        whole.setXRange(live.xRange().x(), live.xRange().y());
        const QImage drawn = whole.grab().toImage().convertToFormat(QImage::Format_RGB32);
        QCOMPARE(scrolled.size(), drawn.size());
        int differing = 0;
        for (int y = 0; y < drawn.height(); ++y) {
            for (int x = 0; x < drawn.width(); ++x) {
                const QColor a = scrolled.pixelColor(x, y);
                const QColor b = drawn.pixelColor(x, y);
                if (std::abs(a.red() - b.red()) + std::abs(a.green() - b.green())
                        + std::abs(a.blue() - b.blue())
                    > 24) {
                    ++differing;
                }
            }
        }
        QVERIFY2(differing <= 10, qPrintable(QString::number(differing)));
        // And there is something to compare: the line and the dots are drawn.
        QVERIFY(pixelsNear(drawn, kLine, 20) > 300);
        QVERIFY(pixelsNear(drawn, kDots, 20) > 100);
    }

    void aNewYRangeOrHiddenSeriesDrawsTheLayerWhole()
    {
        PlotCanvas canvas;
        setUp(canvas);
        std::vector<QPointF> line;
        for (int k = 0; k < 300; ++k) {
            line.push_back(sample(k));
        }
        canvas.appendPoints(0, line);
        canvas.setXRange(0, 20);
        canvas.grab();
        QCOMPARE(canvas.layerRedraws(), 1);
        canvas.setYRange(0, 200, 50);
        QCOMPARE(canvas.yTickStep(), 50.0);
        canvas.grab();
        QCOMPARE(canvas.layerRedraws(), 2);
        // Hidden: not drawn at all.
        QVERIFY(pixelsNear(canvas.grab().toImage(), kLine, 20) > 300);
        canvas.setSeriesVisible(0, false);
        QCOMPARE(pixelsNear(canvas.grab().toImage(), kLine, 20), 0);
        QCOMPARE(canvas.layerRedraws(), 3);
        // The buffer trims at the front, appends at the end.
        canvas.trimBefore(10);
        QVERIFY(canvas.points(0).front().x() >= 10);
        QCOMPARE(canvas.points(0).back(), line.back());
    }

    void levelsAreDrawnAcross()
    {
        PlotCanvas canvas;
        canvas.resize(300, 200);
        const QColor grey(90, 90, 90);
        const int level = canvas.addSeries(
            QStringLiteral("min"), PlotCanvas::Style::Level, QPen(grey, 1.5, Qt::DashLine));
        canvas.setYRange(0, 10);
        canvas.setXRange(0, 20);
        canvas.setLevel(level, 3);
        QCOMPARE(canvas.level(level), 3.0);
        canvas.show();
        QVERIFY(pixelsNear(canvas.grab().toImage(), grey, 30) > 60); // dashed, about 200 px
    }
};

QTEST_MAIN(TestPlotCanvas)
#include "testplotcanvas.moc"
