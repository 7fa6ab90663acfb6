#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include <QString>
#include <QStringList>

namespace tandem {

class Detector;

/**
 * @brief One box followed through frames by an OpenCV visual tracker: KCF (opencv_tracking)
 *        where this OpenCV has it, else MIL (opencv_video). Both are in Debian's OpenCV 4.6.
 */
class BoxTracker
{
public:
    BoxTracker();
    ~BoxTracker();

    /** @brief The tracker's name ("KCF" or "MIL"). */
    static QString name();

    /** @brief Starts on @p box of @p frame (8-bit BGR or grey); false when the box is empty. */
    bool init(const cv::Mat& frame, const cv::Rect& box);
    /** @brief The box in the next frame, clipped to it; none when the tracker lost it. */
    std::optional<cv::Rect> update(const cv::Mat& frame);

private:
    struct Impl;
    Impl* m_impl;
};

/** @brief What a propagation found: one entry per frame after the first. */
struct Propagation
{
    /** For each frame after the start, the proposed box; none when nothing was found. */
    std::vector<std::optional<cv::Rect>> boxes;
    /** Empty when every frame was read; else "<file>: cannot be read" (the frames before it
     *  are in @ref boxes). */
    QString error;
    bool cancelled = false;
};

/**
 * @brief Carries @p box from the image @p frames[0] through the following ones with a
 *        BoxTracker, until it is lost (the rest are then none).
 * @param progress called after each frame with the frames done; returning false cancels
 * @param cancel, when set, stops the work between frames (from another thread)
 */
Propagation propagateWithTracker(const QStringList& frames, const cv::Rect& box,
    const std::function<void(int)>& progress = {}, const std::atomic_bool* cancel = nullptr);

/**
 * @brief The decided window of @p detector in each frame after @p frames[0], the frames run as
 *        a sequence (full search, then tracking as the detector's options say) from a reset.
 */
Propagation propagateWithDetector(Detector& detector, const QStringList& frames,
    const std::function<void(int)>& progress = {}, const std::atomic_bool* cancel = nullptr);

} // namespace tandem
