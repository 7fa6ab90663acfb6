#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <opencv2/core/mat.hpp>

#include <QString>
#include <QStringList>

#include "detection/viewclass.h"
#include "sim/kinematics.h"
#include "sim/lighting.h"
#include "sim/renderer.h"

namespace tandem {

/**
 * @brief What `tandem-cli render` writes: random poses, or a sequence of a drive.
 */
struct RenderDatasetOptions
{
    QString outDir;
    int count = 100;
    std::uint32_t seed = 1;
    double leaderFree = 0.0; ///< share of random frames without a leader
    bool sequence = false;   ///< consecutive frames of a drive instead of random poses
    TrajectoryKind trajectory = TrajectoryKind::Circle;
    double fps = 15.0;      ///< frame rate of a sequence
    QString backgroundsDir; ///< photographs for the walls; empty: none
    /** Random frames: only leaders of these view classes; empty for any. */
    std::vector<ViewClass> viewClasses;
    LightOptions light; ///< the light of the frames (`--light`, `--light-level`)
    /** A sequence's robots, the leader (robot 0) included; the others cross the line of sight
     *  (CrossingRobots). truth.csv has one row per robot per frame. */
    int robots = 1;
};

/**
 * @brief A labelled grid of renders: the leader at yaws 0, 45, 90, 135, 180 degrees (columns)
 *        and 100, 160, 300 cm (rows), in one room with light and shadows, each tile 320x240.
 */
cv::Mat renderContactSheet(std::uint32_t seed);

/** @brief Below this share of its body in view a leader's box is marked ignore. */
inline constexpr double kMinVisibleFraction = 0.9;

/**
 * @brief Whether a robot's box is marked ignore in a data set: cut by the edge of a frame of
 *        @p frameSize, or hidden in part (below kMinVisibleFraction in view).
 */
inline bool boxIgnored(const LeaderTruth& truth, cv::Size frameSize)
{
    const cv::Rect whole(0, 0, frameSize.width, frameSize.height);
    return (truth.windowBox & whole) != truth.windowBox
        || truth.visibleFraction < kMinVisibleFraction;
}

/** @brief The header of truth.csv; its first ten columns are a stable interface, and new
 *         columns only ever come at its end (the last: `robot`, 0 for the leader). */
QString truthCsvHeader();

/** @brief The label a dataset box carries for a view class (`diagonal` for 40-50 degrees). */
QString datasetLabel(int viewClass);

/** @brief The labels of the view classes a cascade of @p role is trained on (roleCovers()). */
QStringList datasetLabelsForRole(CascadeRole role);

/**
 * @brief Renders a data set: PNG frames in `images/`, `dataset.xml` (imglab, one box per visible
 *        robot labelled with its view class) and `truth.csv` (one row per robot per frame).
 *
 * Every file is written to a temporary name first and renamed into place.
 *
 * @param progress called after each frame with (done, total); may be empty
 * @param error set to a message naming the file or folder on failure
 */
bool renderDataset(const RenderDatasetOptions& options, QString* error,
    const std::function<void(int, int)>& progress = {});

} // namespace tandem
