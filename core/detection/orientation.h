#pragma once

#include <vector>

#include <opencv2/core/mat.hpp>

#include "detection/viewclass.h"

namespace tandem {

/**
 * @brief Where the two batteries show in a detection window (BRIEF §1, paper §3.4).
 *
 * The leader's batteries are painted red (its right) and green (its left) in colours of
 * equal grey level, so only colour tells front from back: red–green from the image's left is a
 * front view, green–red a back view, one colour alone a side. Pixels are classified in HSV.
 */
struct BatteryColours
{
    int redPixels = 0;
    int greenPixels = 0;
    double redCentreX = -1;   ///< mean column of the red pixels, 0-1 across the window; -1 none
    double greenCentreX = -1; ///< the same for green
};

/** @brief The HSV bands of the battery paints (OpenCV's H in 0-180). */
struct BatteryColourOptions
{
    int redHueMax = 8; ///< red: H <= this or H >= 180 - this
    int greenHueMin = 45;
    int greenHueMax = 80;
    int minSaturation = 110;
    int minValue = 40;
};

/** @brief The battery colours inside @p window of the 8-bit BGR @p frame. */
BatteryColours findBatteryColours(
    const cv::Mat& frame, const cv::Rect& window, const BatteryColourOptions& options = {});

/** @brief What findBatteryPixels() makes of a pixel. */
enum class BatteryPixel : unsigned char
{
    None = 0,
    Red = 1,
    Green = 2
};

/**
 * @brief The pixels findBatteryColours() counts, one BatteryPixel value each (CV_8U), over
 *        @p window cut to the frame; empty when they do not meet.
 */
cv::Mat findBatteryPixels(
    const cv::Mat& frame, const cv::Rect& window, const BatteryColourOptions& options = {});

/**
 * @brief The white elliptic wheel hubs in a detection window.
 *
 * A hub is a disc on a wheel's outer face; seen at an angle a from the robot's long axis it
 * shows as an ellipse of axis ratio f = width / height = sin a, so the hubs fix the angle of
 * view more finely than the cascade class.
 */
struct WheelHubs
{
    int count = 0;        ///< hubs found (the largest two blobs that look like hubs)
    double axisRatio = 0; ///< mean f of the hubs found, 0-1
};

/** @brief Finds bright, unsaturated, hub-shaped blobs inside @p window of the BGR @p frame. */
WheelHubs findWheelHubs(const cv::Mat& frame, const cv::Rect& window);

/** @brief The leader's relative yaw as the image tells it. */
struct YawEstimate
{
    bool valid = false;
    double yawDeg = 0;     ///< in (-180, 180]: 0 its back, +-180 its front, +-90 a side
    double foldedDeg = 0;  ///< angle from the nearest front/back axis, 0-90
    bool fromHubs = false; ///< the folded angle came from the hubs, not the class alone
};

/**
 * @brief Combines the cascade's class, the battery colours and the hubs into a yaw.
 *
 * The class gives the folded angle's range; the hubs, when found, place it within (clamped to
 * the range widened by 15 degrees); without hubs it is the range's middle. Both colours seen
 * apart tell back (green left) from front (red left), and which one shows more tells the sign:
 * the leader turned to positive yaw shows its left, green side. One colour alone is a side.
 * No colour at all leaves the sign unknown: the estimate is then not valid.
 */
YawEstimate estimateYaw(
    ViewClass viewClass, const BatteryColours& colours, const WheelHubs& hubs, int windowArea);

/** @brief estimateYaw() over the colours and hubs found in @p window of @p frame. */
YawEstimate estimateYaw(const cv::Mat& frame, const cv::Rect& window, ViewClass viewClass);

/** @brief |a - b| folded to [0, 180]. */
double angleDifferenceDeg(double aDeg, double bDeg);

} // namespace tandem
