#include "detection/orientation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

namespace tandem {

namespace {

/** The window cut to the frame, in HSV; empty when they do not meet. */
cv::Mat windowHsv(const cv::Mat& frame, const cv::Rect& window)
{
    const cv::Rect inside = window & cv::Rect(0, 0, frame.cols, frame.rows);
    if (frame.empty() || frame.type() != CV_8UC3 || inside.area() <= 0) {
        return {};
    }
    cv::Mat hsv;
    cv::cvtColor(frame(inside), hsv, cv::COLOR_BGR2HSV);
    return hsv;
}

/** The folded-angle range of a class, in degrees (viewClassForYaw's bounds). */
void classRange(ViewClass c, double* lo, double* hi)
{
    switch (c) {
    case ViewClass::FrontBackExtreme:
        *lo = 0;
        *hi = 10;
        return;
    case ViewClass::FrontBack:
        *lo = 10;
        *hi = 40;
        return;
    case ViewClass::Side:
        *lo = 50;
        *hi = 80;
        return;
    case ViewClass::SideExtreme:
        *lo = 80;
        *hi = 90;
        return;
    case ViewClass::Unknown:
        break;
    }
    *lo = 40; // the diagonal between the groups
    *hi = 50;
}

/** What one HSV pixel is in the battery paints' bands. */
BatteryPixel batteryPixel(const cv::Vec3b& hsv, const BatteryColourOptions& o)
{
    const int h = hsv[0];
    if (hsv[1] < o.minSaturation || hsv[2] < o.minValue) {
        return BatteryPixel::None;
    }
    if (h <= o.redHueMax || h >= 180 - o.redHueMax) {
        return BatteryPixel::Red;
    }
    if (h >= o.greenHueMin && h <= o.greenHueMax) {
        return BatteryPixel::Green;
    }
    return BatteryPixel::None;
}

/** findBatteryColours() over a window already in HSV. */
BatteryColours coloursIn(const cv::Mat& hsv, const BatteryColourOptions& o)
{
    BatteryColours c;
    if (hsv.empty()) {
        return c;
    }
    double redSum = 0;
    double greenSum = 0;
    for (int y = 0; y < hsv.rows; ++y) {
        const cv::Vec3b* row = hsv.ptr<cv::Vec3b>(y);
        for (int x = 0; x < hsv.cols; ++x) {
            const BatteryPixel p = batteryPixel(row[x], o);
            if (p == BatteryPixel::Red) {
                ++c.redPixels;
                redSum += x;
            } else if (p == BatteryPixel::Green) {
                ++c.greenPixels;
                greenSum += x;
            }
        }
    }
    if (c.redPixels > 0) {
        c.redCentreX = (redSum / c.redPixels + 0.5) / hsv.cols;
    }
    if (c.greenPixels > 0) {
        c.greenCentreX = (greenSum / c.greenPixels + 0.5) / hsv.cols;
    }
    return c;
}

/** findWheelHubs() over a window already in HSV. */
WheelHubs hubsIn(const cv::Mat& hsv)
{
    WheelHubs hubs;
    if (hsv.empty()) {
        return hubs;
    }
    // The hubs are the window's brightest unsaturated pixels; a side in shadow shows them
    // darker, so the bar is set from the brightest grey pixel there is.
    cv::Mat unsaturated;
    cv::inRange(hsv, cv::Scalar(0, 0, 0), cv::Scalar(180, 40, 255), unsaturated);
    std::vector<cv::Mat> channels;
    cv::split(hsv, channels);
    double brightest = 0;
    cv::minMaxLoc(channels[2], nullptr, &brightest, nullptr, nullptr, unsaturated);
    cv::Mat white;
    cv::inRange(hsv, cv::Scalar(0, 0, std::max(100.0, std::min(170.0, 0.8 * brightest))),
        cv::Scalar(180, 40, 255), white);
    cv::Mat labels;
    cv::Mat stats;
    cv::Mat centroids;
    const int n = cv::connectedComponentsWithStats(white, labels, stats, centroids, 8, CV_32S);
    const double minArea = std::max(6.0, 0.003 * hsv.cols * hsv.rows);
    struct Blob
    {
        int area;
        double ratio;
        double centreX;
    };
    std::vector<Blob> blobs;
    for (int i = 1; i < n; ++i) {
        const int area = stats.at<int>(i, cv::CC_STAT_AREA);
        if (area < minArea) {
            continue;
        }
        // Second moments of the blob (within its bounding box): its width against its height.
        const cv::Rect box(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
            stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
        const cv::Moments m = cv::moments(labels(box) == i, true);
        if (m.m00 <= 0 || m.mu02 <= 0) {
            continue;
        }
        const double ratio = std::sqrt(m.mu20 / m.mu02);
        if (ratio > 1.3) {
            continue; // wider than tall: a highlight, not a hub
        }
        blobs.push_back({area, std::min(ratio, 1.0), centroids.at<double>(i, 0)});
    }
    std::sort(blobs.begin(), blobs.end(), [](const Blob& a, const Blob& b) {
        return a.area > b.area || (a.area == b.area && a.centreX < b.centreX);
    });
    hubs.count = std::min<int>(2, int(blobs.size()));
    for (int k = 0; k < hubs.count; ++k) {
        hubs.axisRatio += blobs[size_t(k)].ratio / hubs.count;
    }
    return hubs;
}

} // namespace

BatteryColours findBatteryColours(
    const cv::Mat& frame, const cv::Rect& window, const BatteryColourOptions& options)
{
    return coloursIn(windowHsv(frame, window), options);
}

cv::Mat findBatteryPixels(
    const cv::Mat& frame, const cv::Rect& window, const BatteryColourOptions& options)
{
    const cv::Mat hsv = windowHsv(frame, window);
    cv::Mat pixels(hsv.size(), CV_8U);
    for (int y = 0; y < hsv.rows; ++y) {
        const cv::Vec3b* row = hsv.ptr<cv::Vec3b>(y);
        uchar* out = pixels.ptr<uchar>(y);
        for (int x = 0; x < hsv.cols; ++x) {
            out[x] = uchar(batteryPixel(row[x], options));
        }
    }
    return pixels;
}

WheelHubs findWheelHubs(const cv::Mat& frame, const cv::Rect& window)
{
    return hubsIn(windowHsv(frame, window));
}

YawEstimate estimateYaw(
    ViewClass viewClass, const BatteryColours& colours, const WheelHubs& hubs, int windowArea)
{
    YawEstimate e;
    double lo = 0;
    double hi = 0;
    classRange(viewClass, &lo, &hi);
    double folded = 0.5 * (lo + hi);
    if (hubs.count > 0) {
        folded = std::asin(std::clamp(hubs.axisRatio, 0.0, 1.0)) * 180.0 / std::numbers::pi;
        folded = std::clamp(folded, std::max(0.0, lo - 15), std::min(90.0, hi + 15));
        e.fromHubs = true;
    }
    const int minPixels = std::max(4, int(0.002 * windowArea));
    const bool red = colours.redPixels >= minPixels;
    const bool green = colours.greenPixels >= minPixels;
    if (!red && !green) {
        return e; // no colour: front and back, left and right, cannot be told
    }
    const double sign = colours.greenPixels >= colours.redPixels ? 1.0 : -1.0;
    double yaw = 0;
    if (red && green) {
        bool back = false;
        if (std::abs(colours.greenCentreX - colours.redCentreX) >= 0.06) {
            back = colours.greenCentreX < colours.redCentreX;
        } else {
            // One behind the other: a side, the nearer colour shows.
            folded = 90;
            back = true;
        }
        yaw = back ? sign * folded : sign * (180.0 - folded);
    } else {
        folded = 90; // one colour alone: a side
        yaw = sign * 90.0;
    }
    if (yaw <= -180.0) {
        yaw += 360.0;
    }
    e.valid = true;
    e.yawDeg = yaw;
    e.foldedDeg = folded;
    return e;
}

YawEstimate estimateYaw(const cv::Mat& frame, const cv::Rect& window, ViewClass viewClass)
{
    return estimateYaw(
        viewClass, findBatteryColours(frame, window), findWheelHubs(frame, window), window.area());
}

double angleDifferenceDeg(double aDeg, double bDeg)
{
    const double d = std::fmod(std::abs(aDeg - bDeg), 360.0);
    return d > 180.0 ? 360.0 - d : d;
}

} // namespace tandem
