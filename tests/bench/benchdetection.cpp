// Five cascades on a 640x480 frame, in one run: the naive baseline (five full detectMultiScale
// calls in turn, minNeighbors 0, scale 0.95), Tandem's full search with its defaults (the gated
// bank search, windows past the edges), the full search of every cascade over the frame as it
// was before (gatedBank off, edgeReach 0), the gated search without edge windows, the gated
// search with one pyramid per cascade instead of one shared (sharedPyramid off), the gated
// search with the wider window sizes of before (gateSizeTolerance 0.5), and Tandem's tracking.
// Prints the naive, full and tracking times and their ratios at the end.
//
// The five cascades are the shipped cascades/wifi_*.xml when they are there, on a frame with the
// leader; until then five stock OpenCV cascades on a frame with a face.
#include <map>

#include <benchmark/benchmark.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include <QDir>

#include "detection/detector.h"
#include "sim/simworld.h"
#include "testsupport.h"
#include "ratioreporter.h"

using namespace tandem;

namespace {

QStringList cascadeFiles()
{
    QStringList files;
    const QDir shipped(QStringLiteral(TANDEM_CASCADES_DIR));
    for (const char* n : {"wifi_all.xml", "wifi_front_back.xml", "wifi_side.xml",
             "wifi_fb_extreme.xml", "wifi_side_extreme.xml"}) {
        if (shipped.exists(QString::fromLatin1(n))) {
            files << shipped.filePath(QString::fromLatin1(n));
        }
    }
    if (files.size() == 5) {
        return files;
    }
    files.clear();
    // Stump-based like the cascades Tandem trains (alt2 is tree-based and runs in OpenCV).
    for (const char* n : {"haarcascade_frontalface_default.xml", "haarcascade_frontalface_alt.xml",
             "haarcascade_profileface.xml", "haarcascade_eye.xml", "haarcascade_fullbody.xml"}) {
        files << test::stockCascade(QString::fromLatin1(n));
    }
    return files;
}

/**
 * A 640x480 frame. With the Wifibot cascades: the simulated leader 160 cm ahead, a little
 * turned, in the simulated hall. With the stock ones: the first vtest.avi frame with
 * messi5.jpg's face region pasted in.
 */
const cv::Mat& benchFrame()
{
    static const cv::Mat frame = [] {
        if (cascadeFiles().front().endsWith(QStringLiteral("wifi_all.xml"))) {
            SimWorld world(5);
            const Pose2D follower{0, 0, 0};
            const cv::Vec3d eye = world.camera().centre(follower);
            const Pose2D leader{eye[0] + 1.6, eye[1], 0.3};
            return world.renderPoses(follower, &leader, 0).image;
        }
        cv::Mat background = test::readFrames(QStringLiteral("vtest.avi"), 1).front();
        cv::resize(background, background, cv::Size(640, 480));
        const cv::Mat messi = test::readImage(QStringLiteral("messi5.jpg"));
        messi(cv::Rect(150, 0, 300, 240)).copyTo(background(cv::Rect(200, 150, 300, 240)));
        return background;
    }();
    return frame;
}

CascadeBank loadBank()
{
    CascadeBank bank;
    bank.load(cascadeFiles());
    return bank;
}

void naive(benchmark::State& state)
{
    std::vector<cv::CascadeClassifier> cascades;
    for (const QString& f : cascadeFiles()) {
        cascades.emplace_back(f.toStdString());
    }
    const cv::Mat& frame = benchFrame();
    for (auto _ : state) {
        cv::Mat grey;
        cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
        size_t hits = 0;
        for (auto& c : cascades) {
            std::vector<cv::Rect> raw;
            c.detectMultiScale(grey, raw, 1.0 / 0.95, 0);
            hits += raw.size();
        }
        benchmark::DoNotOptimize(hits);
    }
}

void fullSearch(benchmark::State& state, SearchOptions search)
{
    search.tracking = false;
    Detector detector(loadBank(), search);
    for (auto _ : state) {
        benchmark::DoNotOptimize(detector.detect(benchFrame()));
    }
}

void tandemFullSearch(benchmark::State& state)
{
    fullSearch(state, SearchOptions{});
}

void tandemFullEvery(benchmark::State& state)
{
    SearchOptions search;
    search.gatedBank = false;
    search.edgeReach = 0;
    fullSearch(state, search);
}

void tandemFullGatedInside(benchmark::State& state)
{
    SearchOptions search;
    search.edgeReach = 0;
    fullSearch(state, search);
}

void tandemFullOwnPyramids(benchmark::State& state)
{
    SearchOptions search;
    search.sharedPyramid = false;
    fullSearch(state, search);
}

void tandemFullWideGate(benchmark::State& state)
{
    SearchOptions search;
    search.gateSizeTolerance = 0.5; // the default before issue 17's second round
    fullSearch(state, search);
}

void tandemTracking(benchmark::State& state)
{
    Detector detector(loadBank());
    detector.detect(benchFrame()); // acquire
    if (detector.mode() != SearchMode::Tracking) {
        state.SkipWithError("the bench frame gave no hit to track");
        return;
    }
    for (auto _ : state) {
        benchmark::DoNotOptimize(detector.detect(benchFrame()));
    }
    state.counters["tracking"] = detector.mode() == SearchMode::Tracking ? 1 : 0;
}

BENCHMARK(naive)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(tandemFullSearch)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(tandemFullEvery)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(tandemFullGatedInside)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(tandemFullOwnPyramids)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(tandemFullWideGate)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(tandemTracking)->Unit(benchmark::kMillisecond)->MinTime(3.0);

} // namespace

int main(int argc, char** argv)
{
    benchmark::Initialize(&argc, argv);
    std::printf("cascades: %s\n", qPrintable(cascadeFiles().join(QStringLiteral(", "))));
    bench::RatioReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    const auto& t = reporter.times;
    const auto ms = [&t](const char* name) { return t.count(name) ? t.at(name) : 0.0; };
    const double naiveMs = ms("naive");
    std::printf("naive_ms=%.1f full_ms=%.1f full_every_ms=%.1f full_gated_inside_ms=%.1f "
                "tracking_ms=%.2f\n",
        naiveMs, ms("tandemFullSearch"), ms("tandemFullEvery"), ms("tandemFullGatedInside"),
        ms("tandemTracking"));
    if (naiveMs > 0) {
        std::printf("full/naive = %.3f (target <= 0.15)\n", ms("tandemFullSearch") / naiveMs);
        std::printf("full_every/naive = %.3f\n", ms("tandemFullEvery") / naiveMs);
        std::printf("full_gated_inside/naive = %.3f\n", ms("tandemFullGatedInside") / naiveMs);
        std::printf("full_own_pyramids/naive = %.3f\n", ms("tandemFullOwnPyramids") / naiveMs);
        std::printf("full_wide_gate/naive = %.3f\n", ms("tandemFullWideGate") / naiveMs);
        if (ms("tandemTracking") > 0) {
            std::printf("tracking/naive = %.4f (naive/tracking = %.1fx)\n",
                ms("tandemTracking") / naiveMs, naiveMs / ms("tandemTracking"));
        }
    }
    benchmark::Shutdown();
    return 0;
}
