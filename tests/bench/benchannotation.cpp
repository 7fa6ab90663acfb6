// The annotation editor on a dataset of 10 000 images: opening it (the XML read, the image list
// filled, the first frame read off the GUI thread and shown) and scrolling the whole list,
// against a naive list that asks every image file for its size. Prints the ratio at the end.
//
// The images are 10 000 symbolic links to one 640x480 PNG (a render of the simulated leader):
// every file exists and reads as a frame, without 3 GB of copies.
#include <cstdio>
#include <map>

#include <benchmark/benchmark.h>
#include <opencv2/imgcodecs.hpp>

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QImageReader>
#include <QListView>
#include <QScrollBar>
#include <QTemporaryDir>
#include <QWindow>

#include "annotation/datasetdocument.h"
#include "annotation/imglabdataset.h"
#include "annotationeditor.h"
#include "annotationview.h"
#include "datasetimagemodel.h"
#include "framecache.h"
#include "sim/simworld.h"
#include "ratioreporter.h"

using namespace tandem;

namespace {

constexpr int kImages = 10000;

/** Shows @p w and waits until its window is on screen (a paint before then paints nothing). */
void showExposed(QWidget& w)
{
    w.resize(1200, 800);
    w.show();
    while (!w.windowHandle() || !w.windowHandle()->isExposed()) {
        QApplication::processEvents(QEventLoop::WaitForMoreEvents, 5);
    }
}

struct BenchDataset
{
    QTemporaryDir dir;
    QString path;
    QStringList files;
};

const BenchDataset& dataset()
{
    static BenchDataset* d = [] {
        auto* b = new BenchDataset;
        SimWorld world(5);
        const Pose2D follower{0, 0, 0};
        const cv::Vec3d eye = world.camera().centre(follower);
        const Pose2D leader{eye[0] + 1.6, eye[1], 0.3};
        const QString frame = b->dir.filePath(QStringLiteral("frame.png"));
        cv::imwrite(frame.toStdString(), world.renderPoses(follower, &leader, 0).image);
        QDir(b->dir.path()).mkdir(QStringLiteral("images"));
        ImglabDataset data;
        data.name = QStringLiteral("bench");
        for (int i = 0; i < kImages; ++i) {
            const QString file = QStringLiteral("images/%1.png").arg(i, 6, 10, QLatin1Char('0'));
            QFile::link(frame, b->dir.filePath(file));
            b->files << b->dir.filePath(file);
            ImglabImage image;
            image.file = file;
            ImglabBox box;
            box.rect = cv::Rect(200 + i % 50, 220, 133, 58);
            box.label = QStringLiteral("front_back");
            image.boxes.push_back(box);
            if (i % 3 == 0) {
                box.rect.x += 150;
                box.ignore = true;
                image.boxes.push_back(box);
            }
            data.images.push_back(image);
        }
        b->path = b->dir.filePath(QStringLiteral("dataset.xml"));
        QString error;
        if (!data.save(b->path, &error)) {
            std::fprintf(stderr, "%s\n", qPrintable(error));
            std::abort();
        }
        return b;
    }();
    return *d;
}

/** Opening: from the file to the first frame on screen. */
void editorOpen(benchmark::State& state)
{
    const BenchDataset& d = dataset();
    int reads = 0;
    for (auto _ : state) {
        state.PauseTiming();
        AnnotationEditor editor;
        showExposed(editor);
        state.ResumeTiming();
        QString error;
        if (!editor.openDataset(d.path, &error)) {
            state.SkipWithError(qPrintable(error));
            return;
        }
        while (editor.view()->image().isNull()) {
            QApplication::processEvents(QEventLoop::WaitForMoreEvents, 5);
        }
        editor.repaint();
        reads = editor.frameCache()->readCount();
        benchmark::DoNotOptimize(editor.model()->rowCount());
        state.PauseTiming();
        editor.closeDataset();
        state.ResumeTiming();
    }
    state.counters["images"] = kImages;
    state.counters["frames_read"] = reads;
}

/** Scrolling the open list from top to bottom, a page at a time, each page painted. */
void editorScroll(benchmark::State& state)
{
    const BenchDataset& d = dataset();
    AnnotationEditor editor;
    showExposed(editor);
    QString error;
    editor.openDataset(d.path, &error);
    QScrollBar* bar = editor.imageList()->verticalScrollBar();
    for (auto _ : state) {
        for (int v = 0; v <= bar->maximum(); v += std::max(1, bar->pageStep())) {
            bar->setValue(v);
            editor.imageList()->viewport()->repaint();
        }
        bar->setValue(0);
    }
    state.counters["pages"] = double(bar->maximum()) / std::max(1, bar->pageStep());
    state.counters["frames_read"] = editor.frameCache()->readCount();
}

/** The naive list: every image file asked for its size (a header read each). */
void naiveReadEverySize(benchmark::State& state)
{
    const BenchDataset& d = dataset();
    for (auto _ : state) {
        qint64 pixels = 0;
        for (const QString& file : d.files) {
            pixels += QImageReader(file).size().width();
        }
        benchmark::DoNotOptimize(pixels);
    }
}

/** Decoding a frame, as the editor does for each one shown (on its reading thread). */
void decodeOneFrame(benchmark::State& state)
{
    const BenchDataset& d = dataset();
    int i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(QImageReader(d.files[i++ % kImages]).read());
    }
}

BENCHMARK(editorOpen)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(editorScroll)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(naiveReadEverySize)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(decodeOneFrame)->Unit(benchmark::kMillisecond)->MinTime(1.0);

} // namespace

int main(int argc, char** argv)
{
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    dataset();
    bench::RatioReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    const auto& t = reporter.times;
    if (t.count("editorOpen")) {
        std::printf("open %d images to the first frame shown: %.0f ms (target < 2000)\n", kImages,
            t.at("editorOpen"));
    }
    if (t.count("editorOpen") && t.count("naiveReadEverySize")) {
        std::printf("naive/open = %.1fx\n", t.at("naiveReadEverySize") / t.at("editorOpen"));
    }
    benchmark::Shutdown();
    return 0;
}
