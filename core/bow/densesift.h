#pragma once

#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace tandem {

/**
 * @brief The shape of a BoW window: its sampling resolution, the grid of dense SIFT descriptors
 *        inside it and the layout of its histogram.
 *
 * A window of `window` pixels (its own pixels, whatever its size in the frame) is cut into
 * `window / cell` cells; one upright SIFT descriptor sits at the centre of each cell and covers
 * `patch` pixels (cv::SIFT's descriptor spans 6 keypoint sizes, so its size is patch / 6). Every
 * descriptor counts once in the window's histogram of visual words. The spatial pyramid of
 * Lazebnik et al. (2006, the thesis's reference for spatial BoW) adds, with `pyramidLevels` 2,
 * one histogram per quadrant of the window, and with 3 also one per block of a 4x4 grid, so
 * the feature has K·(1 + 4) or K·(1 + 4 + 16) entries instead of K.
 */
struct BowGeometry
{
    cv::Size window{32, 32}; ///< window pixels: multiples of @ref cell
    int cell = 8;            ///< descriptor grid spacing, window pixels
    int patch = 24;          ///< descriptor side, window pixels
    int step = 8;            ///< window step in the scan, window pixels: a multiple of @ref cell
    int pyramidLevels = 2;   ///< 1: the plain BoW histogram; 2: plus 2x2 quadrants; 3: plus 4x4

    int cellColumns() const { return window.width / cell; }
    int cellRows() const { return window.height / cell; }
    int cellsPerWindow() const { return cellColumns() * cellRows(); }
    int stepCells() const { return step / cell; }
    /** @brief Histogram length for a vocabulary of @p words words. */
    int featureLength(int words) const
    {
        return words * (pyramidLevels >= 3 ? 21 : pyramidLevels == 2 ? 5 : 1);
    }
    /** @brief Which of the four quadrants cell (@p row, @p col) of a window belongs to. */
    int quadrant(int row, int col) const
    {
        return (row >= cellRows() / 2 ? 2 : 0) + (col >= cellColumns() / 2 ? 1 : 0);
    }
    /** @brief Which block of the 4x4 grid (level 3) cell (@p row, @p col) belongs to. */
    int block(int row, int col) const
    {
        return (row * 4 / cellRows()) * 4 + col * 4 / cellColumns();
    }
    /**
     * @brief The feature entries cell (@p row, @p col) of a window adds its word to, after the
     *        word's own: 0 to 2 offsets (multiples of K) into the feature.
     */
    std::vector<int> cellOffsets(int row, int col, int words) const
    {
        std::vector<int> offsets{0};
        if (pyramidLevels >= 2) {
            offsets.push_back(words * (1 + quadrant(row, col)));
        }
        if (pyramidLevels >= 3) {
            offsets.push_back(words * (5 + block(row, col)));
        }
        return offsets;
    }
};

/**
 * @brief One scale of a scan: a grid of cells laid on the frame, in frame pixels.
 *
 * Cell (r, c) covers `[origin + (c, r)·cellPx, + cellPx)`; the window at cell (r, c) covers
 * `cellColumns × cellRows` cells from there. The grid may reach past the frame: what lies
 * outside is the frame mirrored at its edge (BORDER_REFLECT_101), for the scanner and the
 * trainer alike.
 */
struct BowLevel
{
    cv::Point2d origin; ///< frame coordinates of cell (0, 0)'s top-left corner
    double cellPx = 0;  ///< cell side in frame pixels
    int rows = 0;       ///< cells
    int columns = 0;    ///< cells

    /** @brief Frame pixels per window pixel at this level. */
    double frameScale(const BowGeometry& g) const { return cellPx / g.cell; }
    /** @brief The frame rectangle of the window whose top-left cell is (@p row, @p col). */
    cv::Rect2d window(const BowGeometry& g, int row, int col) const
    {
        return {origin.x + col * cellPx, origin.y + row * cellPx, g.cellColumns() * cellPx,
            g.cellRows() * cellPx};
    }
};

/**
 * @brief Upright SIFT descriptors (cv::SIFT::compute on given keypoints) at every cell centre of
 *        @p level, computed on @p grey resized so that a cell is `geometry.cell` pixels.
 * @param grey 8-bit single-channel frame
 * @return `rows·columns` × 128 CV_32F, row-major over the cells
 */
cv::Mat denseSiftDescriptors(
    const cv::Mat& grey, const BowLevel& level, const BowGeometry& geometry);

/**
 * @brief Each descriptor's nearest visual word (cv::BFMatcher, L2), as a `rows × columns` CV_32S
 *        grid.
 * @param vocabulary K × 128 CV_32F
 */
cv::Mat assignWords(const cv::Mat& descriptors, const cv::Mat& vocabulary, int rows, int columns);

/**
 * @brief The BoW feature of the window at cell (@p row, @p col) of a word grid: the histogram
 *        of its cells' words divided by the number of cells (so it sums to 1 per pyramid
 *        level), and with `pyramidLevels` 2 the four quadrants' histograms after it, divided by
 *        the same number. The one histogram of Tandem's BoW: the trainer's samples, and what the
 *        scanner's scores equal.
 * @param words the grid assignWords() made
 * @return 1 × featureLength(K) CV_32F
 */
cv::Mat windowHistogram(
    const cv::Mat& words, int row, int col, const BowGeometry& geometry, int vocabularySize);

} // namespace tandem
