#pragma once

#include <optional>

#include <QString>

#include "detection/viewclass.h"
#include "estimation/distancemodel.h"
#include "estimation/rowprofile.h"

namespace tandem {

/**
 * @brief A camera's whole calibration: the distance profile over every view, one per group of
 *        views where the leader's window has its own width (front/back and side), and the
 *        offset constant.
 */
struct DistanceCalibration
{
    DistanceProfile profile;                  ///< every view
    std::optional<DistanceProfile> frontBack; ///< fb_extreme and front_back views
    std::optional<DistanceProfile> side;      ///< side and side_extreme views
    /** Δx = Δpix · robotWidthCm / w, w read by `profile` (the paper's 37 cm). */
    double robotWidthCm = 37.0;
    /** Ground-plane ranging from the window centre's row; not valid when not calibrated. */
    RowProfile row;
    std::optional<RowProfile> rowFrontBack; ///< the row profile of front/back views
    std::optional<RowProfile> rowSide;      ///< the row profile of side views

    /**
     * @brief The width a window of @p widthPx, seen in view class @p viewClass, has under the
     *        every-view profile at the same distance (the width itself without a profile of
     *        that view's group).
     */
    double standardWidth(double widthPx, ViewClass viewClass) const;
    /** @brief The same for a window centre's row under the every-view row profile. */
    double standardRow(double rowPx, ViewClass viewClass) const;
};

/**
 * @brief Writes @p calibration as JSON through a temporary file renamed into place:
 *        `{"a1": ..., "b1": ..., "a2": ..., "b2": ..., "robot_width_cm": ...,
 *        "front_back": {"a1": ...}, "side": {...}, "row": {"k": ..., "y0": ..., "c": ...,
 *        "front_back": {"k": ...}, "side": {...}}, "comment": ...}`.
 */
bool saveDistanceCalibration(const QString& path, const DistanceCalibration& calibration,
    const QString& comment, QString* error);

/** @brief Reads a calibration; a file with only a1..b2 gives those with 37 cm. */
std::optional<DistanceCalibration> loadDistanceCalibration(const QString& path, QString* error);

/** @brief The every-view profile of a calibration file; the error names file and field. */
std::optional<DistanceProfile> loadDistanceProfile(const QString& path, QString* error);

} // namespace tandem
