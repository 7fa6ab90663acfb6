#include "bow/bowscanner.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "evaluation/cascadeevaluation.h"

namespace tandem {

namespace {

cv::Rect rounded(const cv::Rect2d& r)
{
    const int x = int(std::lround(r.x));
    const int y = int(std::lround(r.y));
    return {x, y, int(std::lround(r.x + r.width)) - x, int(std::lround(r.y + r.height)) - y};
}

} // namespace

std::vector<ScoredWindow> nonMaximumSuppression(std::vector<ScoredWindow> windows, double maxIou)
{
    // Ties by position, so the result does not depend on the scan's order.
    std::sort(windows.begin(), windows.end(), [](const ScoredWindow& a, const ScoredWindow& b) {
        if (a.score != b.score) {
            return a.score > b.score;
        }
        return std::tie(a.box.y, a.box.x, a.box.width, a.box.height)
            < std::tie(b.box.y, b.box.x, b.box.width, b.box.height);
    });
    std::vector<ScoredWindow> kept;
    for (const ScoredWindow& w : windows) {
        const bool suppressed = std::any_of(kept.begin(), kept.end(),
            [&](const ScoredWindow& k) { return intersectionOverUnion(k.box, w.box) > maxIou; });
        if (!suppressed) {
            kept.push_back(w);
        }
    }
    return kept;
}

void voteBoxes(std::vector<ScoredWindow>& kept, const std::vector<ScoredWindow>& windows,
    double minIou, double threshold, const BowModel& model)
{
    for (ScoredWindow& k : kept) {
        double weight = 0;
        cv::Vec4d sum(0, 0, 0, 0);
        for (const ScoredWindow& w : windows) {
            const bool self = w.box == k.box;
            if (!self && (w.score <= threshold || intersectionOverUnion(w.box, k.box) <= minIou)) {
                continue;
            }
            const double v = std::max(w.score - threshold, 1e-9);
            weight += v;
            sum += v * cv::Vec4d(w.box.x, w.box.y, w.box.x + w.box.width, w.box.y + w.box.height);
        }
        if (weight <= 0) {
            continue;
        }
        const cv::Vec4d m = sum / weight;
        const cv::Rect2d box(m[0], m[1], m[2] - m[0], m[3] - m[1]);
        k.box = rounded(box);
        k.window = rounded(model.windowForBox(box));
    }
}

BowScanner::BowScanner(BowModel model)
    : m_model(std::move(model))
{
    CV_Assert(m_model.svm && m_model.svm->isTrained());
    const BowGeometry& g = m_model.geometry;
    const int words = m_model.vocabularySize();
    // OpenCV's linear SVM keeps one compressed support vector: raw = alpha (sv . h) - rho.
    cv::Mat alpha, index;
    const double rho = m_model.svm->getDecisionFunction(0, alpha, index);
    cv::Mat sv = m_model.svm->getSupportVectors();
    CV_Assert(sv.rows == 1 && sv.cols == m_model.featureLength());
    sv.convertTo(sv, CV_64F);
    alpha.convertTo(alpha, CV_64F);
    const double a = alpha.at<double>(0);
    const double* w = sv.ptr<double>();
    // score = -raw: leader positive.
    m_bias = rho;
    const double perCell = -a / g.cellsPerWindow();
    // One table per cell of the window, row-major: each word's weight summed over the
    // pyramid's entries that cell feeds.
    for (int rr = 0; rr < g.cellRows(); ++rr) {
        for (int cc = 0; cc < g.cellColumns(); ++cc) {
            const std::vector<int> offsets = g.cellOffsets(rr, cc, words);
            for (int k = 0; k < words; ++k) {
                double v = 0;
                for (int offset : offsets) {
                    v += w[offset + k];
                }
                m_cellWeights.push_back(float(v * perCell));
            }
        }
    }
}

double BowScanner::windowScore(const cv::Mat& words, int row, int col) const
{
    const BowGeometry& g = m_model.geometry;
    const size_t vocabulary = size_t(m_model.vocabularySize());
    double sum = m_bias;
    const float* table = m_cellWeights.data();
    for (int rr = 0; rr < g.cellRows(); ++rr) {
        const int* cell = words.ptr<int>(row + rr) + col;
        for (int cc = 0; cc < g.cellColumns(); ++cc, table += vocabulary) {
            sum += table[cell[cc]];
        }
    }
    return sum;
}

double BowScanner::score(const cv::Mat& feature) const
{
    return -double(m_model.svm->predict(feature, cv::noArray(), cv::ml::StatModel::RAW_OUTPUT));
}

BowLevel windowLevel(const BowModel& model, const cv::Rect2d& window)
{
    BowLevel level;
    level.origin = window.tl();
    level.cellPx = window.width / model.geometry.cellColumns();
    level.rows = model.geometry.cellRows();
    level.columns = model.geometry.cellColumns();
    return level;
}

std::vector<BowLevel> scanLevels(const BowModel& model, cv::Size frameSize, const cv::Rect& region,
    cv::Size minSize, cv::Size maxSize)
{
    const cv::Rect frame(0, 0, frameSize.width, frameSize.height);
    const cv::Rect r = region.empty() ? frame : (region & frame);
    if (r.empty()) {
        return {};
    }
    const BowGeometry& g = model.geometry;
    const cv::Rect2d& b = model.boxInWindow;
    const double aspect = double(g.window.height) / g.window.width;
    // Window widths whose boxes fit the size range and the region.
    double lo = model.minWindowPx;
    if (minSize.width > 0 || minSize.height > 0) {
        lo = std::max(minSize.width / b.width, minSize.height / (b.height * aspect));
    }
    double hi = std::min(r.width / b.width, r.height / (b.height * aspect));
    if (model.maxWindowPx > 0) {
        hi = std::min(hi, model.maxWindowPx);
    }
    if (maxSize.width > 0 && maxSize.height > 0) {
        hi = std::min(hi, std::min(maxSize.width / b.width, maxSize.height / (b.height * aspect)));
    }
    if (lo > hi) {
        return {};
    }
    // Scales spread evenly (in log) from lo to hi, at most scaleFactor apart; a narrow range
    // (tracking's ±20 %) still gets its two ends and its middle.
    int count = 1;
    if (hi / lo > 1.0001) {
        count = std::max(3, int(std::ceil(std::log(hi / lo) / std::log(model.scaleFactor))) + 1);
    }
    std::vector<BowLevel> levels;
    for (int i = 0; i < count; ++i) {
        const double width = count == 1 ? lo : lo * std::pow(hi / lo, double(i) / (count - 1));
        if (const std::optional<BowLevel> level = regionLevel(model, r, width)) {
            levels.push_back(*level);
        }
    }
    return levels;
}

std::optional<BowLevel> regionLevel(const BowModel& model, const cv::Rect& region, double width)
{
    const BowGeometry& g = model.geometry;
    const cv::Rect2d& b = model.boxInWindow;
    BowLevel level;
    level.cellPx = width / g.cellColumns();
    const double height = width * double(g.window.height) / g.window.width;
    // Windows whose box starts at the region's left edge, up to those whose box ends at its
    // right edge.
    level.origin = {region.x - b.x * width, region.y - b.y * height};
    const double x1 = region.x + region.width + (1 - b.x - b.width) * width;
    const double y1 = region.y + region.height + (1 - b.y - b.height) * height;
    level.columns = int(std::floor((x1 - level.origin.x) / level.cellPx + 1e-6));
    level.rows = int(std::floor((y1 - level.origin.y) / level.cellPx + 1e-6));
    if (level.columns < g.cellColumns() || level.rows < g.cellRows()) {
        return std::nullopt;
    }
    return level;
}

cv::Mat BowScanner::words(const cv::Mat& grey, const BowLevel& level) const
{
    const cv::Mat descriptors = denseSiftDescriptors(grey, level, m_model.geometry);
    return assignWords(descriptors, m_model.vocabulary, level.rows, level.columns);
}

void BowScanner::scoreLevels(const cv::Mat& grey, const std::vector<BowLevel>& levels,
    int firstLevel, std::vector<ScoredWindow>& out) const
{
    const BowGeometry& g = m_model.geometry;
    const int cellRows = g.cellRows();
    const int cellColumns = g.cellColumns();
    const int stride = std::max(1, g.stepCells());
    for (size_t li = 0; li < levels.size(); ++li) {
        const BowLevel& level = levels[li];
        const cv::Mat w = words(grey, level);
        for (int row = 0; row + cellRows <= level.rows; row += stride) {
            for (int col = 0; col + cellColumns <= level.columns; col += stride) {
                const cv::Rect2d window = level.window(g, row, col);
                out.push_back({rounded(m_model.boxForWindow(window)), rounded(window),
                    windowScore(w, row, col), firstLevel + int(li)});
            }
        }
    }
}

std::vector<ScoredWindow> BowScanner::scan(
    const cv::Mat& grey, const cv::Rect& region, cv::Size minSize, cv::Size maxSize) const
{
    CV_Assert(grey.type() == CV_8UC1);
    std::vector<ScoredWindow> out;
    scoreLevels(grey, scanLevels(m_model, grey.size(), region, minSize, maxSize), 0, out);
    return out;
}

std::vector<BowLevel> BowScanner::refineLevels(const cv::Rect& box, cv::Size frameSize,
    const cv::Rect& region, cv::Size minSize, cv::Size maxSize) const
{
    const cv::Rect frame(0, 0, frameSize.width, frameSize.height);
    const int dx = (box.width + 3) / 4;
    cv::Rect around
        = cv::Rect(box.x - dx, box.y - box.height, box.width + 2 * dx, 3 * box.height) & frame;
    if (!region.empty()) {
        around &= region;
    }
    std::vector<BowLevel> levels;
    if (around.empty()) {
        return levels;
    }
    // The box's own scale and one fine step either side, as far as the caller's sizes allow.
    const double step = std::sqrt(m_model.scaleFactor);
    const double width = m_model.windowForBox(box).width;
    for (const double f : {1 / step, 1.0, step}) {
        const double boxWidth = box.width * f;
        if (boxWidth < minSize.width - 0.5
            || (maxSize.width > 0 && boxWidth > maxSize.width + 0.5)) {
            continue;
        }
        if (const std::optional<BowLevel> level = regionLevel(m_model, around, width * f)) {
            levels.push_back(*level);
        }
    }
    return levels;
}

BowScanner::Search BowScanner::search(
    const cv::Mat& grey, const cv::Rect& region, cv::Size minSize, cv::Size maxSize) const
{
    CV_Assert(grey.type() == CV_8UC1);
    Search s;
    const std::vector<BowLevel> levels = scanLevels(m_model, grey.size(), region, minSize, maxSize);
    std::vector<ScoredWindow> scanned;
    scoreLevels(grey, levels, 0, scanned);
    appendAbove(scanned, s.above);
    const std::vector<ScoredWindow> coarse = nonMaximumSuppression(s.above, m_model.nmsIou);
    const size_t refined = std::min(coarse.size(), size_t(std::max(m_model.refineWindows, 0)));
    std::vector<ScoredWindow> fine;
    for (size_t i = 0; i < refined; ++i) {
        scoreLevels(grey, refineLevels(coarse[i].box, grey.size(), region, minSize, maxSize),
            int(levels.size()), fine);
    }
    appendAbove(fine, s.above);
    s.kept = nonMaximumSuppression(s.above, m_model.nmsIou);
    s.unvoted = s.kept;
    voteBoxes(s.kept, s.above, m_model.nmsIou, m_model.scoreThreshold, m_model);
    return s;
}

std::vector<ScoredWindow> BowScanner::detect(
    const cv::Mat& frame, const cv::Rect& region, cv::Size minSize, cv::Size maxSize) const
{
    cv::Mat grey = frame;
    if (frame.channels() == 3) {
        cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
    } else if (frame.channels() == 4) {
        cv::cvtColor(frame, grey, cv::COLOR_BGRA2GRAY);
    }
    return search(grey, region, minSize, maxSize).kept;
}

void BowScanner::appendAbove(
    const std::vector<ScoredWindow>& windows, std::vector<ScoredWindow>& out) const
{
    for (const ScoredWindow& w : windows) {
        if (w.score > m_model.scoreThreshold) {
            out.push_back(w);
        }
    }
}

std::vector<ScoredWindow> BowScanner::scanAbove(
    const cv::Mat& grey, const cv::Rect& region, cv::Size minSize, cv::Size maxSize) const
{
    std::vector<ScoredWindow> above;
    appendAbove(scan(grey, region, minSize, maxSize), above);
    return above;
}

} // namespace tandem
