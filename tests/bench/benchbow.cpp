// The BoW detector on 640x480 renders, in one run: the thesis-style baseline (every 80x80
// window at step 50: SIFT detect + compute on the crop, BOWImgDescriptorExtractor, the SVM),
// Tandem's full scan (dense SIFT once per scale, words once, windows from their cells), a
// tracking-sized scan (a region around the box, sizes within ±20 %) and a rendered drive with
// full search to acquire and tracking after. Prints the ratios at the end.
//
//   bench_bow [benchmark flags] [MODEL.yml]
// Without MODEL.yml it trains one first on 150 renders of seed 1501 (defaults, about a minute).
#include <cstdio>
#include <optional>

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include "annotation/imglabdataset.h"
#include "bow/bowkind.h"
#include "bow/bowscanner.h"
#include "detection/detector.h"
#include "detection/detectorfactory.h"
#include "bow/bowtrainer.h"
#include "ratioreporter.h"
#include "sim/datasetrenderer.h"
#include "sim/simworld.h"

using namespace tandem;

namespace {

std::optional<BowModel> g_model;
std::vector<cv::Mat> g_drive; ///< grey frames of a rendered drive

const cv::Mat& benchFrame()
{
    // The simulated leader 160 cm ahead, a little turned, in the simulated hall.
    static const cv::Mat frame = [] {
        SimWorld world(5);
        const Pose2D follower{0, 0, 0};
        const cv::Vec3d eye = world.camera().centre(follower);
        const Pose2D leader{eye[0] + 1.6, eye[1], 0.3};
        cv::Mat grey;
        cv::cvtColor(world.renderPoses(follower, &leader, 0).image, grey, cv::COLOR_BGR2GRAY);
        return grey;
    }();
    return frame;
}

void thesisStyle(benchmark::State& state)
{
    const BowModel& m = *g_model;
    cv::Ptr<cv::SIFT> sift = cv::SIFT::create();
    cv::BOWImgDescriptorExtractor bow(sift, cv::makePtr<cv::FlannBasedMatcher>());
    bow.setVocabulary(m.vocabulary);
    const cv::Mat& grey = benchFrame();
    // The thesis's SVM sees the K-bin histogram; the model's takes K·5, the rest left zero (the
    // SVM's cost is a dot product either way, nothing beside SIFT).
    cv::Mat feature = cv::Mat::zeros(1, m.featureLength(), CV_32F);
    for (auto _ : state) {
        int leaders = 0;
        for (int y = 0; y + 80 <= grey.rows; y += 50) {
            for (int x = 0; x + 80 <= grey.cols; x += 50) {
                const cv::Mat crop = grey(cv::Rect(x, y, 80, 80));
                std::vector<cv::KeyPoint> keypoints;
                sift->detect(crop, keypoints);
                cv::Mat histogram;
                bow.compute(crop, keypoints, histogram);
                if (!histogram.empty()) {
                    histogram.copyTo(feature.colRange(0, m.vocabularySize()));
                }
                leaders += m.svm->predict(feature) > 0 ? 1 : 0;
            }
        }
        benchmark::DoNotOptimize(leaders);
    }
    state.counters["windows"] = double(((grey.rows - 80) / 50 + 1) * ((grey.cols - 80) / 50 + 1));
}

void fullScan(benchmark::State& state)
{
    const BowScanner scanner(*g_model);
    size_t windows = 0;
    for (auto _ : state) {
        const auto hits = scanner.detect(benchFrame());
        benchmark::DoNotOptimize(hits.data());
    }
    windows = scanner.scan(benchFrame()).size();
    state.counters["windows"] = double(windows);
}

void trackingScan(benchmark::State& state)
{
    const BowScanner scanner(*g_model);
    const auto hits = scanner.detect(benchFrame());
    if (hits.empty()) {
        state.SkipWithError("the bench frame gave no hit to track");
        return;
    }
    // As the paper's tracking: the last box grown by half its size each side, sizes ±20 %.
    const cv::Rect last = hits.front().box;
    const cv::Rect region(
        last.x - last.width / 2, last.y - last.height / 2, 2 * last.width, 2 * last.height);
    const cv::Size minSize(int(last.width * 0.8), int(last.height * 0.8));
    const cv::Size maxSize(int(last.width * 1.2 + 0.5), int(last.height * 1.2 + 0.5));
    for (auto _ : state) {
        benchmark::DoNotOptimize(scanner.detect(benchFrame(), region, minSize, maxSize).data());
    }
    state.counters["windows"] = double(scanner.scan(benchFrame(), region, minSize, maxSize).size());
}

void driveWithTracking(benchmark::State& state)
{
    // The detector every caller runs (the seam's Detector around BowKind): full search until a
    // hit, then tracking around it (±20 % sizes), full search again after 5 misses.
    int tracked = 0;
    int frames = 0;
    for (auto _ : state) {
        DetectorSpec spec;
        spec.bowModel = QStringLiteral("bow"); // only its kind: the thesis's decision
        Detector detector(
            std::make_unique<BowKind>(*g_model, spec.bowModel), {}, spec.defaultDecision());
        for (const cv::Mat& grey : g_drive) {
            tracked += detector.detect(grey).mode == SearchMode::Tracking ? 1 : 0;
            ++frames;
        }
    }
    state.counters["frames"] = double(g_drive.size());
    state.counters["tracked_share"] = frames > 0 ? double(tracked) / frames : 0;
}

BENCHMARK(thesisStyle)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(fullScan)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(trackingScan)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(driveWithTracking)->Unit(benchmark::kMillisecond)->MinTime(3.0);

bool render(const QString& dir, int count, std::uint32_t seed, bool sequence)
{
    RenderDatasetOptions o;
    o.outDir = dir;
    o.count = count;
    o.seed = seed;
    o.sequence = sequence;
    o.leaderFree = sequence ? 0.0 : 0.2;
    QString error;
    if (!renderDataset(o, &error)) {
        std::fprintf(stderr, "%s\n", qPrintable(error));
        return false;
    }
    return true;
}

} // namespace

int main(int argc, char** argv)
{
    benchmark::Initialize(&argc, argv);
    cv::setNumThreads(1); // as the figures: one thread
    QTemporaryDir dir;
    QString error;
    if (argc > 1) {
        g_model = BowModel::load(QString::fromLocal8Bit(argv[1]), &error);
    } else {
        const QString train = dir.filePath(QStringLiteral("train"));
        std::fprintf(stderr, "training a model on 150 renders of seed 1501...\n");
        if (render(train, 150, 1501, false)) {
            g_model = BowTrainer::train(
                QDir(train).filePath(QStringLiteral("dataset.xml")), {}, &error);
        }
    }
    if (!g_model) {
        std::fprintf(stderr, "no model: %s\n", qPrintable(error));
        return 1;
    }
    const QString drive = dir.filePath(QStringLiteral("drive"));
    if (!render(drive, 60, 7, true)) {
        return 1;
    }
    const auto dataset
        = ImglabDataset::load(QDir(drive).filePath(QStringLiteral("dataset.xml")), &error);
    for (const ImglabImage& image : dataset->images) {
        g_drive.push_back(
            cv::imread(QFile::encodeName(QDir(drive).filePath(image.file)).toStdString(),
                cv::IMREAD_GRAYSCALE));
    }
    std::printf("model: %d words, window %dx%d, cell %d, patch %d, pyramid levels %d\n",
        g_model->vocabularySize(), g_model->geometry.window.width, g_model->geometry.window.height,
        g_model->geometry.cell, g_model->geometry.patch, g_model->geometry.pyramidLevels);
    bench::RatioReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    const auto& t = reporter.times;
    if (t.count("thesisStyle") && t.count("fullScan")) {
        std::printf("full_scan/thesis_style = %.3f (target <= 0.5)\n",
            t.at("fullScan") / t.at("thesisStyle"));
    }
    if (t.count("thesisStyle") && t.count("trackingScan")) {
        std::printf(
            "tracking_scan/thesis_style = %.3f\n", t.at("trackingScan") / t.at("thesisStyle"));
    }
    if (t.count("driveWithTracking")) {
        std::printf("drive_with_tracking = %.2f ms per frame (target <= 20)\n",
            t.at("driveWithTracking") / double(g_drive.size()));
    }
    benchmark::Shutdown();
    return 0;
}
