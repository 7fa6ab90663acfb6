// The live plots' cost: one Estimates plot of a full 20 s window at 15 fps redrawn and painted
// as the window does it (EstimatePlot on Tandem's PlotCanvas) against the same plot in Qt Charts
// (one QXYSeries::replace() per series, the chart view painted: the plots before), and a long
// series (20 s at 1 kHz) drawn through min/max decimation against all its points. Prints the
// ratios at the end.
#include <cmath>
#include <cstdio>
#include <span>
#include <vector>

#include <benchmark/benchmark.h>

#include <QApplication>
#include <QChart>
#include <QChartView>
#include <QGraphicsLayout>
#include <QImage>
#include <QLineSeries>
#include <QPainter>
#include <QScatterSeries>
#include <QValueAxis>

#include "detection/detectionresult.h"
#include "detectionview.h"
#include "estimateplot.h"
#include "plotmath.h"
#include "ratioreporter.h"

using namespace tandem;

namespace {

constexpr int kWidth = 460; // an Estimates plot at 1600x1000
constexpr int kHeight = 300;
constexpr double kWindowS = 20;
constexpr double kFps = 15;

/** A distance-like signal in cm at @p tS: a slow wave, a faster one and a spike now and then. */
double signal(double tS)
{
    return 160 + 12 * std::sin(0.7 * tS) + 4 * std::sin(5.3 * tS)
        + (std::fmod(tS, 3.7) < 0.05 ? 25 : 0);
}

/** The frames of a full window, in the order EstimatePlot::addFrame() takes them. */
struct Frame
{
    double tS;
    std::optional<double> raw;
    double median;
    double ekf;
    double truth;
};

std::vector<Frame> frames(double fromS, double toS)
{
    std::vector<Frame> out;
    for (double t = fromS; t <= toS; t += 1 / kFps) {
        const int k = int(std::lround(t * kFps));
        out.push_back({t, k % 3 == 0 ? std::optional<double>(signal(t) + 6) : std::nullopt,
            signal(t) + 2, signal(t) + 1, signal(t)});
    }
    return out;
}

void estimatePlot(benchmark::State& state)
{
    EstimatePlot plot;
    plot.setQuantity(QStringLiteral("Distance"), QStringLiteral("cm"));
    plot.setAutoRedraw(false);
    plot.resize(kWidth, kHeight);
    for (const Frame& f : frames(0, kWindowS)) {
        plot.addFrame(f.tS, f.raw, f.median, f.ekf, f.truth);
    }
    QImage image(plot.size(), QImage::Format_ARGB32_Premultiplied);
    double t = kWindowS;
    for (auto _ : state) {
        t += 1 / kFps; // the window scrolls by a frame: the axes change, as they do live
        plot.addFrame(t, signal(t) + 6, signal(t) + 2, signal(t) + 1, signal(t));
        plot.redraw();
        plot.render(&image);
    }
}
BENCHMARK(estimatePlot)->Unit(benchmark::kMillisecond);

/** The same plot in Qt Charts, as Tandem drew it before (non-antialiased, light markers). */
void qtChartsPlot(benchmark::State& state)
{
    auto* chart = new QChart;
    chart->legend()->setAlignment(Qt::AlignRight);
    chart->layout()->setContentsMargins(0, 0, 0, 0);
    auto* x = new QValueAxis(chart);
    auto* y = new QValueAxis(chart);
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    auto* raw = new QScatterSeries(chart);
    raw->setMarkerSize(5);
    QImage dot(5, 5, QImage::Format_ARGB32_Premultiplied);
    dot.fill(Qt::red);
    raw->setLightMarker(dot);
    std::vector<QXYSeries*> lines;
    for (int i = 0; i < 3; ++i) {
        lines.push_back(new QLineSeries(chart));
    }
    for (QXYSeries* s : {lines[0], static_cast<QXYSeries*>(raw), lines[1], lines[2]}) {
        chart->addSeries(s);
        s->attachAxis(x);
        s->attachAxis(y);
    }
    QChartView view(chart);
    view.setRenderHint(QPainter::Antialiasing, false);
    view.resize(kWidth, kHeight);
    std::vector<Frame> window = frames(0, kWindowS);
    QImage image(view.size(), QImage::Format_ARGB32_Premultiplied);
    double t = kWindowS;
    for (auto _ : state) {
        t += 1 / kFps;
        window.erase(window.begin());
        window.push_back({t, signal(t) + 6, signal(t) + 2, signal(t) + 1, signal(t)});
        QList<QPointF> r, m, e, tr;
        for (const Frame& f : window) {
            if (f.raw) {
                r.append({f.tS, *f.raw});
            }
            m.append({f.tS, f.median});
            e.append({f.tS, f.ekf});
            tr.append({f.tS, f.truth});
        }
        lines[0]->replace(tr);
        raw->replace(r);
        lines[1]->replace(m);
        lines[2]->replace(e);
        x->setRange(t - kWindowS, t);
        y->setRange(120, 220);
        static_cast<QWidget&>(view).render(&image); // the widget, as it is painted on screen
    }
}
BENCHMARK(qtChartsPlot)->Unit(benchmark::kMillisecond);

/** 20 s at 1 kHz, x in pixels over kWidth. */
std::vector<QPointF> longSeries()
{
    std::vector<QPointF> out;
    for (int k = 0; k < 20000; ++k) {
        const double t = k / 1000.0;
        out.push_back({t, signal(t)});
    }
    return out;
}

void paintAllPoints(benchmark::State& state)
{
    const std::vector<QPointF> points = longSeries();
    QImage image(kWidth, kHeight, QImage::Format_ARGB32_Premultiplied);
    std::vector<QPointF> pixels(points.size());
    for (auto _ : state) {
        for (size_t i = 0; i < points.size(); ++i) {
            pixels[i] = {points[i].x() / kWindowS * kWidth, 400 - 2 * points[i].y()};
        }
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        painter.setPen(QPen(Qt::blue, 2));
        painter.drawPolyline(pixels.data(), int(pixels.size()));
    }
}
BENCHMARK(paintAllPoints)->Unit(benchmark::kMillisecond);

void paintDecimated(benchmark::State& state)
{
    const std::vector<QPointF> points = longSeries();
    QImage image(kWidth, kHeight, QImage::Format_ARGB32_Premultiplied);
    std::vector<QPointF> pixels;
    for (auto _ : state) {
        decimateMinMax(std::span<const QPointF>(points), 0, kWindowS, kWidth, pixels);
        for (QPointF& p : pixels) {
            p = {p.x() / kWindowS * kWidth, 400 - 2 * p.y()};
        }
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        painter.setPen(QPen(Qt::blue, 2));
        painter.drawPolyline(pixels.data(), int(pixels.size()));
    }
    state.counters["points"] = double(pixels.size());
}
BENCHMARK(paintDecimated)->Unit(benchmark::kMillisecond);

/** The live view's paint at 1600x1000: a 640x480 frame, 60 raw hits, scaled to fit. */
void detectionView(benchmark::State& state)
{
    DetectionView view;
    view.resize(1110, 530);
    QImage frame(640, 480, QImage::Format_RGB32);
    frame.fill(QColor(120, 120, 120));
    FrameDetection detection;
    CascadeDetection cascade;
    for (int i = 0; i < 60; ++i) {
        cascade.rawHits.push_back(cv::Rect(200 + i, 250 + i / 3, 190, 83));
    }
    detection.cascades.push_back(cascade);
    QImage image(view.size(), QImage::Format_ARGB32_Premultiplied);
    for (auto _ : state) {
        view.setImage(frame); // a new frame each time, as live
        view.setDetection(detection);
        view.render(&image);
    }
}
BENCHMARK(detectionView)->Unit(benchmark::kMillisecond);

} // namespace

int main(int argc, char** argv)
{
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    bench::RatioReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    const auto& t = reporter.times;
    if (t.count("qtChartsPlot") && t.count("estimatePlot")) {
        std::printf("Estimates plot redraw+paint, Qt Charts/PlotCanvas = %.1fx\n",
            t.at("qtChartsPlot") / t.at("estimatePlot"));
    }
    if (t.count("paintAllPoints") && t.count("paintDecimated")) {
        std::printf("20000 points, all/decimated = %.1fx\n",
            t.at("paintAllPoints") / t.at("paintDecimated"));
    }
    benchmark::Shutdown();
    return 0;
}
