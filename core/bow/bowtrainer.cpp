#include "bow/bowtrainer.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/ml.hpp>

#include <QFile>

#include "annotation/imglabdataset.h"
#include "bow/bowscanner.h"
#include "evaluation/cascadeevaluation.h"

namespace tandem {

namespace {

struct TrainImage
{
    QString path;
    cv::Mat grey;
    std::vector<cv::Rect> positives; ///< boxes without ignore
    std::vector<cv::Rect> boxes;     ///< every box, ignored ones too
    std::vector<BowLevel> levels;    ///< the full scan's grids
};

/** A window of one image to learn from: in the image, or in its mirror image. */
struct PositiveWindow
{
    cv::Rect2d window;
    bool mirrored = false;
};

bool awayFromBoxes(const cv::Rect& box, const std::vector<cv::Rect>& boxes, double maxIou)
{
    return std::all_of(boxes.begin(), boxes.end(),
        [&](const cv::Rect& b) { return intersectionOverUnion(box, b) < maxIou; });
}

cv::Rect roundedBox(const BowModel& model, const cv::Rect2d& window)
{
    const cv::Rect2d b = model.boxForWindow(window);
    const int x = int(std::lround(b.x));
    const int y = int(std::lround(b.y));
    return {x, y, int(std::lround(b.x + b.width)) - x, int(std::lround(b.y + b.height)) - y};
}

/** Rows @p rows of @p from appended to @p to. */
void appendRows(cv::Mat& to, const cv::Mat& from, const std::vector<int>& rows)
{
    for (int r : rows) {
        to.push_back(from.row(r));
    }
}

/** Up to @p count distinct indices of [0, n), drawn with @p rng, in increasing order. */
std::vector<int> drawIndices(int n, int count, cv::RNG& rng)
{
    std::vector<int> all(size_t(std::max(0, n)));
    for (int i = 0; i < n; ++i) {
        all[size_t(i)] = i;
    }
    if (count >= n) {
        return all;
    }
    for (int i = 0; i < count; ++i) { // a partial Fisher-Yates shuffle
        std::swap(all[size_t(i)], all[size_t(i + rng.uniform(0, n - i))]);
    }
    all.resize(size_t(count));
    std::sort(all.begin(), all.end());
    return all;
}

cv::Ptr<cv::ml::SVM> trainSvm(const cv::Mat& samples, const cv::Mat& labels, double c)
{
    cv::Ptr<cv::ml::SVM> svm = cv::ml::SVM::create();
    svm->setType(cv::ml::SVM::C_SVC);
    svm->setKernel(cv::ml::SVM::LINEAR);
    svm->setC(c);
    svm->setTermCriteria(
        cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 100000, 1e-6));
    svm->train(cv::ml::TrainData::create(samples, cv::ml::ROW_SAMPLE, labels));
    return svm;
}

} // namespace

std::optional<BowModel> BowTrainer::train(const QString& datasetPath,
    const BowTrainingOptions& options, QString* error, const Progress& progress)
{
    const auto report = [&](const char* phase, int done, int total) {
        if (progress) {
            progress(QString::fromLatin1(phase), done, total);
        }
    };
    const BowGeometry& g = options.geometry;
    if (g.cell < 1 || g.window.width % g.cell != 0 || g.window.height % g.cell != 0
        || g.cellRows() < 2 || g.cellColumns() < 2) {
        *error = QStringLiteral("the window (%1x%2) must be at least two cells of %3 pixels "
                                "each way, and a whole number of them")
                     .arg(g.window.width)
                     .arg(g.window.height)
                     .arg(g.cell);
        return std::nullopt;
    }
    if (g.pyramidLevels < 1 || g.pyramidLevels > 3
        || (g.pyramidLevels == 3 && (g.cellRows() < 4 || g.cellColumns() < 4))) {
        *error = QStringLiteral("pyramid levels must be 1, 2, or 3 with at least 4x4 cells");
        return std::nullopt;
    }
    if (g.step < g.cell || g.step % g.cell != 0) {
        *error = QStringLiteral("the step (%1) must be a multiple of the cell (%2)")
                     .arg(g.step)
                     .arg(g.cell);
        return std::nullopt;
    }
    if (options.dictionarySize < 2) {
        *error = QStringLiteral("the dictionary needs at least 2 words");
        return std::nullopt;
    }
    const std::optional<ImglabDataset> dataset = ImglabDataset::load(datasetPath, error);
    if (!dataset) {
        return std::nullopt;
    }

    // The images, their boxes, and the model's shape from the positives.
    std::vector<TrainImage> images;
    std::vector<double> aspects;
    const int total = int(dataset->images.size());
    for (int i = 0; i < total; ++i) {
        const ImglabImage& image = dataset->images[size_t(i)];
        TrainImage t;
        t.path = ImglabDataset::resolve(datasetPath, image.file);
        t.grey = cv::imread(QFile::encodeName(t.path).toStdString(), cv::IMREAD_GRAYSCALE);
        if (t.grey.empty()) {
            *error = QStringLiteral("%1: cannot be read (image %2 of %3)")
                         .arg(t.path)
                         .arg(i + 1)
                         .arg(datasetPath);
            return std::nullopt;
        }
        if (t.grey.cols < g.window.width || t.grey.rows < g.window.height) {
            *error = QStringLiteral("%1: the image (%2x%3) is smaller than the window (%4x%5)")
                         .arg(t.path)
                         .arg(t.grey.cols)
                         .arg(t.grey.rows)
                         .arg(g.window.width)
                         .arg(g.window.height);
            return std::nullopt;
        }
        for (const ImglabBox& box : image.boxes) {
            t.boxes.push_back(box.rect);
            if (!box.ignore && box.rect.width > 0 && box.rect.height > 0) {
                t.positives.push_back(box.rect);
                aspects.push_back(double(box.rect.width) / box.rect.height);
            }
        }
        images.push_back(std::move(t));
        report("reading images", i + 1, total);
    }
    if (aspects.empty()) {
        *error = QStringLiteral("%1: no positives: no box without ignore='1' in %2 images")
                     .arg(datasetPath)
                     .arg(total);
        return std::nullopt;
    }

    BowModel model;
    model.geometry = g;
    model.scaleFactor = options.scaleFactor;
    model.c = options.c;
    model.seed = options.seed;
    model.dataset = datasetPath;
    // The reported box: the positives' median aspect, centred in the window.
    std::nth_element(aspects.begin(), aspects.begin() + long(aspects.size() / 2), aspects.end());
    const double boxAspect = aspects[aspects.size() / 2];
    const double windowAspect = double(g.window.width) / g.window.height;
    if (boxAspect >= windowAspect) {
        const double h = windowAspect / boxAspect;
        model.boxInWindow = {0, (1 - h) / 2, 1, h};
    } else {
        const double w = boxAspect / windowAspect;
        model.boxInWindow = {(1 - w) / 2, 0, w, 1};
    }
    // The smallest scale: the smallest leaders but a few (2nd percentile), a quarter scale below
    // (the smallest scale is the dearest: it holds most of a scan's descriptors).
    std::vector<double> widths;
    for (const TrainImage& t : images) {
        for (const cv::Rect& box : t.positives) {
            widths.push_back(model.windowForBox(box).width);
        }
    }
    std::sort(widths.begin(), widths.end());
    model.minWindowPx = std::max(g.window.width / 2.0,
        widths[size_t(double(widths.size() - 1) * 0.02)] / std::pow(options.scaleFactor, 0.25));
    model.maxWindowPx = std::max(model.minWindowPx, widths.back() * std::sqrt(options.scaleFactor));

    // Negatives must exist: windows of the scan away from every box.
    long negativeWindows = 0;
    for (TrainImage& t : images) {
        t.levels = scanLevels(model, t.grey.size(), {}, {}, {});
        for (const BowLevel& level : t.levels) {
            for (int r = 0; r + g.cellRows() <= level.rows; r += g.stepCells()) {
                for (int c = 0; c + g.cellColumns() <= level.columns; c += g.stepCells()) {
                    const cv::Rect box = roundedBox(model, level.window(g, r, c));
                    negativeWindows += awayFromBoxes(box, t.boxes, options.negativeIou) ? 1 : 0;
                }
            }
        }
    }
    if (negativeWindows == 0) {
        *error = QStringLiteral("%1: no negatives: every window of every image overlaps a box "
                                "(IoU >= %2) and no image is without boxes")
                     .arg(datasetPath)
                     .arg(options.negativeIou);
        return std::nullopt;
    }

    cv::RNG rng(options.seed);
    cv::theRNG().state = options.seed; // k-means++ draws from OpenCV's own generator

    // The positives' windows: each box's own window, jittered ones, and their mirror images.
    std::vector<std::vector<PositiveWindow>> positiveWindows(images.size());
    for (size_t i = 0; i < images.size(); ++i) {
        const int width = images[i].grey.cols;
        for (const cv::Rect& box : images[i].positives) {
            const cv::Rect2d exact = model.windowForBox(box);
            std::vector<cv::Rect2d> windows{exact};
            for (int j = 0; j < options.positiveJitters; ++j) {
                // As a scan meets it: off by up to half a step, up to half a scale.
                const double cellPx = exact.width / g.cellColumns();
                const double s = std::pow(options.scaleFactor, rng.uniform(-0.5, 0.5));
                const double cx
                    = exact.x + exact.width / 2 + rng.uniform(-0.5, 0.5) * cellPx * g.stepCells();
                const double cy
                    = exact.y + exact.height / 2 + rng.uniform(-0.5, 0.5) * cellPx * g.stepCells();
                windows.push_back({cx - exact.width * s / 2, cy - exact.height * s / 2,
                    exact.width * s, exact.height * s});
            }
            for (const cv::Rect2d& w : windows) {
                positiveWindows[i].push_back({w, false});
                if (options.mirror) {
                    positiveWindows[i].push_back(
                        {cv::Rect2d(width - w.x - w.width, w.y, w.width, w.height), true});
                }
            }
        }
    }

    // Pass 1: descriptors for the vocabulary, half from the positives, half from the scans.
    const int perSide = std::max(options.dictionarySize, options.vocabularyDescriptors / 2);
    const int backgroundPerImage = std::max(1, (perSide + total - 1) / total);
    std::vector<cv::Mat> positiveDescriptors(images.size()); // kept for pass 2, per image
    cv::Mat backgroundSample;
    for (size_t i = 0; i < images.size(); ++i) {
        const TrainImage& t = images[i];
        cv::Mat mirrored;
        if (!positiveWindows[i].empty() && options.mirror) {
            cv::flip(t.grey, mirrored, 1);
        }
        for (const PositiveWindow& p : positiveWindows[i]) {
            positiveDescriptors[i].push_back(denseSiftDescriptors(
                p.mirrored ? mirrored : t.grey, windowLevel(model, p.window), g));
        }
        cv::Mat scanned;
        for (const BowLevel& level : t.levels) {
            scanned.push_back(denseSiftDescriptors(t.grey, level, g));
        }
        appendRows(backgroundSample, scanned, drawIndices(scanned.rows, backgroundPerImage, rng));
        report("descriptors", int(i) + 1, total);
    }
    cv::Mat positiveSample;
    {
        cv::Mat all;
        for (const cv::Mat& d : positiveDescriptors) {
            all.push_back(d);
        }
        appendRows(positiveSample, all, drawIndices(all.rows, perSide, rng));
    }
    report("vocabulary", 0, 1);
    cv::BOWKMeansTrainer kmeans(options.dictionarySize,
        cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 100, 0.001), 1,
        cv::KMEANS_PP_CENTERS);
    kmeans.add(positiveSample);
    kmeans.add(backgroundSample);
    if (kmeans.descriptorsCount() < options.dictionarySize) {
        *error = QStringLiteral("%1: %2 descriptors are too few for a dictionary of %3 words")
                     .arg(datasetPath)
                     .arg(kmeans.descriptorsCount())
                     .arg(options.dictionarySize);
        return std::nullopt;
    }
    model.vocabulary = kmeans.cluster();
    report("vocabulary", 1, 1);

    // Pass 2: features. Positives from their kept descriptors; negatives drawn from the scans'
    // word grids, which are kept for the hard negatives.
    const int words = options.dictionarySize;
    cv::Mat samples;
    cv::Mat labels;
    std::vector<std::vector<cv::Mat>> grids(images.size());
    int positives = 0;
    for (size_t i = 0; i < images.size(); ++i) {
        const TrainImage& t = images[i];
        const cv::Mat& d = positiveDescriptors[i];
        const int perWindow = g.cellsPerWindow();
        for (int p = 0; p * perWindow < d.rows; ++p) {
            const cv::Mat w = assignWords(d.rowRange(p * perWindow, (p + 1) * perWindow),
                model.vocabulary, g.cellRows(), g.cellColumns());
            samples.push_back(windowHistogram(w, 0, 0, g, words));
            labels.push_back(1);
            ++positives;
        }
        std::vector<std::array<int, 3>> candidates; // level, row, column
        for (size_t l = 0; l < t.levels.size(); ++l) {
            const BowLevel& level = t.levels[l];
            grids[i].push_back(assignWords(denseSiftDescriptors(t.grey, level, g), model.vocabulary,
                level.rows, level.columns));
            for (int r = 0; r + g.cellRows() <= level.rows; r += g.stepCells()) {
                for (int c = 0; c + g.cellColumns() <= level.columns; c += g.stepCells()) {
                    if (awayFromBoxes(roundedBox(model, level.window(g, r, c)), t.boxes,
                            options.negativeIou)) {
                        candidates.push_back({int(l), r, c});
                    }
                }
            }
        }
        for (int k : drawIndices(int(candidates.size()), options.negativesPerImage, rng)) {
            const auto& [l, r, c] = candidates[size_t(k)];
            samples.push_back(windowHistogram(grids[i][size_t(l)], r, c, g, words));
            labels.push_back(-1);
        }
        report("features", int(i) + 1, total);
    }

    report("svm", 0, 1);
    model.svm = trainSvm(samples, labels, options.c);
    report("svm", 1, 1);

    // Hard negatives: the windows away from the boxes that the model so far scores best.
    for (int round = 0; round < options.hardNegativeRounds; ++round) {
        const BowScanner scanner(model);
        int added = 0;
        for (size_t i = 0; i < images.size(); ++i) {
            const TrainImage& t = images[i];
            std::vector<std::pair<double, std::array<int, 3>>> scored;
            for (size_t l = 0; l < t.levels.size(); ++l) {
                const BowLevel& level = t.levels[l];
                for (int r = 0; r + g.cellRows() <= level.rows; r += g.stepCells()) {
                    for (int c = 0; c + g.cellColumns() <= level.columns; c += g.stepCells()) {
                        const double s = scanner.windowScore(grids[i][l], r, c);
                        // Inside the margin or beyond: what the SVM still gets wrong.
                        if (s > -1
                            && awayFromBoxes(roundedBox(model, level.window(g, r, c)), t.boxes,
                                options.negativeIou)) {
                            scored.push_back({s, {int(l), r, c}});
                        }
                    }
                }
            }
            const size_t keep = std::min(scored.size(), size_t(options.hardNegativesPerImage));
            std::partial_sort(scored.begin(), scored.begin() + long(keep), scored.end(),
                [](const auto& a, const auto& b) { return a.first > b.first; });
            for (size_t k = 0; k < keep; ++k) {
                const auto& [l, r, c] = scored[k].second;
                samples.push_back(windowHistogram(grids[i][size_t(l)], r, c, g, words));
                labels.push_back(-1);
                ++added;
            }
            report("hard negatives", int(i) + 1, total);
        }
        if (added == 0) {
            break;
        }
        report("svm", 0, 1);
        model.svm = trainSvm(samples, labels, options.c);
        report("svm", 1, 1);
    }
    model.positives = positives;
    model.negatives = samples.rows - positives;
    return model;
}

} // namespace tandem
