#include "boxpropagator.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/video/tracking.hpp>
#ifdef TANDEM_HAVE_OPENCV_TRACKING
#include <opencv2/tracking.hpp>
#endif

#include <QFile>

#include "detection/detector.h"

namespace tandem {

struct BoxTracker::Impl
{
    cv::Ptr<cv::Tracker> tracker;
};

BoxTracker::BoxTracker()
    : m_impl(new Impl)
{ }

BoxTracker::~BoxTracker()
{
    delete m_impl;
}

QString BoxTracker::name()
{
#ifdef TANDEM_HAVE_OPENCV_TRACKING
    return QStringLiteral("KCF");
#else
    return QStringLiteral("MIL");
#endif
}

bool BoxTracker::init(const cv::Mat& frame, const cv::Rect& box)
{
    const cv::Rect inside = box & cv::Rect(0, 0, frame.cols, frame.rows);
    if (frame.empty() || inside.width < 2 || inside.height < 2) {
        return false;
    }
#ifdef TANDEM_HAVE_OPENCV_TRACKING
    m_impl->tracker = cv::TrackerKCF::create();
#else
    m_impl->tracker = cv::TrackerMIL::create();
#endif
    m_impl->tracker->init(frame, inside);
    return true;
}

std::optional<cv::Rect> BoxTracker::update(const cv::Mat& frame)
{
    if (!m_impl->tracker || frame.empty()) {
        return std::nullopt;
    }
    cv::Rect box;
    if (!m_impl->tracker->update(frame, box)) {
        return std::nullopt;
    }
    box &= cv::Rect(0, 0, frame.cols, frame.rows);
    if (box.width < 2 || box.height < 2) {
        return std::nullopt;
    }
    return box;
}

namespace {

cv::Mat readFrame(const QString& path)
{
    return cv::imread(QFile::encodeName(path).toStdString(), cv::IMREAD_COLOR);
}

QString unreadable(const QString& path)
{
    return QStringLiteral("%1: cannot be read as an image").arg(path);
}

/** Runs @p step on each frame after the first, with the bookkeeping both propagations share. */
template <typename Step>
Propagation eachFollowingFrame(const QStringList& frames, const std::function<void(int)>& progress,
    const std::atomic_bool* cancel, Step step)
{
    Propagation result;
    for (int i = 1; i < frames.size(); ++i) {
        if (cancel && cancel->load()) {
            result.cancelled = true;
            break;
        }
        const cv::Mat frame = readFrame(frames[i]);
        if (frame.empty()) {
            result.error = unreadable(frames[i]);
            break;
        }
        result.boxes.push_back(step(frame));
        if (progress) {
            progress(i);
        }
    }
    return result;
}

} // namespace

Propagation propagateWithTracker(const QStringList& frames, const cv::Rect& box,
    const std::function<void(int)>& progress, const std::atomic_bool* cancel)
{
    Propagation result;
    if (frames.isEmpty()) {
        return result;
    }
    const cv::Mat first = readFrame(frames.first());
    if (first.empty()) {
        result.error = unreadable(frames.first());
        return result;
    }
    BoxTracker tracker;
    if (!tracker.init(first, box)) {
        result.error = QStringLiteral("%1: the box %2x%3 at (%4, %5) is not inside the frame")
                           .arg(frames.first())
                           .arg(box.width)
                           .arg(box.height)
                           .arg(box.x)
                           .arg(box.y);
        return result;
    }
    bool lost = false;
    return eachFollowingFrame(frames, progress, cancel, [&](const cv::Mat& frame) {
        // Once lost, the tracker's guesses mean nothing: the rest are none.
        std::optional<cv::Rect> next = lost ? std::nullopt : tracker.update(frame);
        lost = !next;
        return next;
    });
}

Propagation propagateWithDetector(Detector& detector, const QStringList& frames,
    const std::function<void(int)>& progress, const std::atomic_bool* cancel)
{
    detector.reset();
    return eachFollowingFrame(frames, progress, cancel, [&](const cv::Mat& frame) {
        const FrameDetection d = detector.detect(frame);
        return d.decision.hit ? d.decision.location : std::nullopt;
    });
}

} // namespace tandem
