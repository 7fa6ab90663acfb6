#include "bow/densesift.h"

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

namespace tandem {

cv::Mat denseSiftDescriptors(
    const cv::Mat& grey, const BowLevel& level, const BowGeometry& geometry)
{
    CV_Assert(grey.type() == CV_8UC1 && !grey.empty() && level.cellPx > 0);
    const double scale = geometry.cell / level.cellPx; // work pixels per frame pixel
    // Room around the grid for the outer descriptors' patches and SIFT's blur.
    const double marginPx = (geometry.patch / 2.0 + 4.0) / scale;
    const int x0 = int(std::floor(level.origin.x - marginPx));
    const int y0 = int(std::floor(level.origin.y - marginPx));
    const int x1 = int(std::ceil(level.origin.x + level.columns * level.cellPx + marginPx));
    const int y1 = int(std::ceil(level.origin.y + level.rows * level.cellPx + marginPx));
    const cv::Rect wanted(x0, y0, x1 - x0, y1 - y0);
    const cv::Rect inside = wanted & cv::Rect(0, 0, grey.cols, grey.rows);
    CV_Assert(!inside.empty());
    // The frame's part resized, then mirrored at the frame's edge where the grid reaches past it
    // (padding after the resize: a large window's margin would otherwise be resized too).
    const auto toWork
        = [&](int frameCoordinate) { return int(std::lround(frameCoordinate * scale)); };
    const int left = toWork(inside.x) - toWork(wanted.x);
    const int top = toWork(inside.y) - toWork(wanted.y);
    const cv::Size insideSize(std::max(1, toWork(inside.br().x) - toWork(inside.x)),
        std::max(1, toWork(inside.br().y) - toWork(inside.y)));
    cv::Mat resized;
    cv::resize(
        grey(inside), resized, insideSize, 0, 0, scale < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
    cv::Mat work;
    cv::copyMakeBorder(resized, work, top,
        std::max(0, toWork(wanted.br().y) - toWork(inside.br().y)), left,
        std::max(0, toWork(wanted.br().x) - toWork(inside.br().x)), cv::BORDER_REFLECT_101);
    // Work coordinates of a frame point: the resized part's own scale (it was rounded).
    const double sx = double(insideSize.width) / inside.width;
    const double sy = double(insideSize.height) / inside.height;

    std::vector<cv::KeyPoint> keypoints;
    keypoints.reserve(size_t(level.rows) * size_t(level.columns));
    const float size = float(geometry.patch) / 6.0f; // SIFT's descriptor spans 6 sizes
    for (int r = 0; r < level.rows; ++r) {
        for (int c = 0; c < level.columns; ++c) {
            const double fx = level.origin.x + (c + 0.5) * level.cellPx - inside.x;
            const double fy = level.origin.y + (r + 0.5) * level.cellPx - inside.y;
            keypoints.emplace_back(
                cv::Point2f(float(left + fx * sx), float(top + fy * sy)), size, 0.0f);
        }
    }
    // One octave layer: a given keypoint at octave 0 reads only the first blurred image, so
    // the others need not be built. One instance per thread (compute keeps no state, but
    // OpenCV does not promise it).
    thread_local const cv::Ptr<cv::SIFT> sift = cv::SIFT::create(0, 1);
    cv::Mat descriptors;
    sift->compute(work, keypoints, descriptors);
    CV_Assert(descriptors.rows == level.rows * level.columns);
    return descriptors;
}

cv::Mat assignWords(const cv::Mat& descriptors, const cv::Mat& vocabulary, int rows, int columns)
{
    CV_Assert(descriptors.rows == rows * columns && vocabulary.type() == CV_32F);
    cv::Mat words(rows, columns, CV_32S);
    if (descriptors.empty()) {
        return words;
    }
    std::vector<cv::DMatch> matches;
    cv::BFMatcher(cv::NORM_L2).match(descriptors, vocabulary, matches);
    CV_Assert(int(matches.size()) == descriptors.rows);
    int* w = words.ptr<int>();
    for (const cv::DMatch& m : matches) {
        w[m.queryIdx] = m.trainIdx;
    }
    return words;
}

cv::Mat windowHistogram(
    const cv::Mat& words, int row, int col, const BowGeometry& geometry, int vocabularySize)
{
    CV_Assert(row >= 0 && col >= 0 && row + geometry.cellRows() <= words.rows
        && col + geometry.cellColumns() <= words.cols);
    cv::Mat h = cv::Mat::zeros(1, geometry.featureLength(vocabularySize), CV_32F);
    float* v = h.ptr<float>();
    const float unit = 1.0f / float(geometry.cellsPerWindow());
    for (int r = 0; r < geometry.cellRows(); ++r) {
        const int* w = words.ptr<int>(row + r) + col;
        for (int c = 0; c < geometry.cellColumns(); ++c) {
            for (int offset : geometry.cellOffsets(r, c, vocabularySize)) {
                v[offset + w[c]] += unit;
            }
        }
    }
    return h;
}

} // namespace tandem
