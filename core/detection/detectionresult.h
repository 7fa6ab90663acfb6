#pragma once

#include <optional>
#include <vector>

#include <opencv2/core/types.hpp>

#include "detection/decision.h"

namespace tandem {

/** @brief Whether a frame was searched whole or only around the last hit. */
enum class SearchMode
{
    Full,
    Tracking
};

/** @brief `full` or `tracking`. */
const char* searchModeName(SearchMode mode);

/**
 * @brief One cascade's output in one frame.
 */
struct CascadeDetection
{
    /** Every raw hit (`minNeighbors = 0`), in frame pixels, sorted by (y, x, width, height). */
    std::vector<cv::Rect> rawHits;
    /** Size of the largest cluster of raw hits. */
    int neighbours = 0;
    /** Mean window of that cluster. */
    std::optional<cv::Rect> representative;
    /** The kind's score of each raw hit (the BoW detector's SVM scores); empty for cascades. */
    std::vector<double> scores;
    /** The representative's score, where the kind scores windows. */
    std::optional<double> score;
};

/**
 * @brief Everything the detection core knows of one frame.
 */
struct FrameDetection
{
    /** One entry per cascade, in bank order. */
    std::vector<CascadeDetection> cascades;
    Decision decision;
    SearchMode mode = SearchMode::Full;
    /** The part of the frame searched (the whole frame in full search); while tracking it may
     *  reach past the frame's edge (SearchOptions::edgeReach). */
    cv::Rect searchRegion;
    /** Window sizes searched; 0x0 means the cascade's own limits. */
    cv::Size minSize;
    cv::Size maxSize;
    /** Size of the frame searched (a decided window reaching past it is partial). */
    cv::Size frameSize;
    /** Wall time of the detection itself (all cascades, grouping, decision), in ms. */
    double detectMs = 0.0;
    /** With SearchOptions::agents: every robot of the frame, most neighbours first. */
    std::vector<AgentDetection> agents;
    /** With SearchOptions::agents while tracking: the regions searched, one per agent (merged
     *  where they overlap); searchRegion is then their bounding box. */
    std::vector<cv::Rect> searchRegions;
};

} // namespace tandem
