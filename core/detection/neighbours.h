#pragma once

#include <optional>
#include <vector>

#include <opencv2/core/types.hpp>

namespace tandem {

/** @brief One cluster of raw hits: its size and its mean rectangle. */
struct NeighbourCluster
{
    int neighbours = 0;
    cv::Rect representative;
};

/**
 * @brief The neighbour group of one cascade in one frame (paper §3.3, Fig. 8).
 */
struct NeighbourGroup
{
    /** Size of the largest cluster of raw hits: the cascade's neighbour count. */
    int neighbours = 0;
    /** Mean rectangle of that cluster (blue in Fig. 8); empty when there are no raw hits. */
    std::optional<cv::Rect> representative;
    /** Cluster label of every raw hit, in the order of the input. */
    std::vector<int> labels;
    /** Label of the largest cluster, -1 without hits. */
    int largestLabel = -1;
    /** Every cluster, indexed by label (in the order of their first hits): the several robots
     *  of a frame are several clusters. */
    std::vector<NeighbourCluster> clusters;
};

/**
 * @brief Two raw hits are neighbours when every side differs by at most
 *        \f$\delta = \varepsilon \cdot (\min(w_1, w_2) + \min(h_1, h_2)) / 2\f$.
 *
 * This is OpenCV's `SimilarRects` rule, the one `cv::groupRectangles` uses.
 */
bool areNeighbours(const cv::Rect& a, const cv::Rect& b, double eps);

/**
 * @brief Clusters raw hits transitively with the `SimilarRects` rule and picks the largest cluster.
 *
 * Ties between clusters of equal size go to the one whose first hit comes first in @p rawHits.
 * The representative is the mean of the cluster's rectangles, each coordinate rounded to the
 * nearest integer as `cv::groupRectangles` does.
 *
 * @param rawHits the cascade's hits with `minNeighbors = 0`
 * @param eps relative tolerance of the similarity rule (default 0.2, as in OpenCV)
 * @return neighbour count, representative window and every hit's cluster label
 */
NeighbourGroup groupNeighbours(const std::vector<cv::Rect>& rawHits, double eps = 0.2);

} // namespace tandem
