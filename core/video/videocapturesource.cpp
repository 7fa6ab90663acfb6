#include "video/videocapturesource.h"

#include <cmath>

#include <QFile>

namespace tandem {

VideoCaptureSource::VideoCaptureSource(const QString& input, int timeoutMs)
    : m_input(input)
    , m_isStream(input.contains(QLatin1String("://")))
{
    const std::string name
        = m_isStream ? input.toStdString() : QFile::encodeName(input).toStdString();
    const std::vector<int> params{
        cv::CAP_PROP_OPEN_TIMEOUT_MSEC, timeoutMs, cv::CAP_PROP_READ_TIMEOUT_MSEC, timeoutMs};
    try {
        m_capture.open(name, cv::CAP_FFMPEG, params);
    } catch (const cv::Exception& e) {
        m_error = QStringLiteral("%1 '%2': %3")
                      .arg(m_isStream ? QStringLiteral("stream") : QStringLiteral("video"), input,
                          QString::fromStdString(e.err));
        return;
    }
    if (!m_capture.isOpened()) {
        m_error = m_isStream
            ? QStringLiteral("stream '%1': cannot be opened (no server, or not a video stream)")
                  .arg(input)
            : QStringLiteral("video '%1': cannot be opened (not a video file FFmpeg can decode)")
                  .arg(input);
        return;
    }
    if (!m_isStream) {
        readFps();
    }
}

void VideoCaptureSource::readFps()
{
    const double fps = m_capture.get(cv::CAP_PROP_FPS);
    m_fps = std::isfinite(fps) && fps > 0 && fps <= 1000 ? fps : 0.0;
}

VideoCaptureSource::VideoCaptureSource(int device)
    : m_input(QStringLiteral("camera:%1 (/dev/video%1)").arg(device))
    , m_isStream(true)
{
    try {
        m_capture.open(device, cv::CAP_V4L2);
    } catch (const cv::Exception& e) {
        m_error = QStringLiteral("%1: %2").arg(m_input, QString::fromStdString(e.err));
        return;
    }
    if (!m_capture.isOpened()) {
        m_error = QStringLiteral("%1: cannot be opened (no such camera, or busy)").arg(m_input);
        return;
    }
    readFps();
}

bool VideoCaptureSource::read(Frame& frame)
{
    if (!m_capture.isOpened()) {
        return false;
    }
    cv::Mat image;
    bool ok = false;
    try {
        ok = m_capture.read(image);
    } catch (const cv::Exception& e) {
        m_error = QStringLiteral("'%1': frame %2: %3")
                      .arg(m_input)
                      .arg(m_next)
                      .arg(QString::fromStdString(e.err));
        return false;
    }
    if (!ok || image.empty()) {
        // A file ends; a stream that stops has failed.
        if (m_next == 0) {
            m_error = QStringLiteral("'%1': no frame could be decoded").arg(m_input);
        } else if (m_isStream) {
            m_error = QStringLiteral("stream '%1': lost after %2 frames").arg(m_input).arg(m_next);
        }
        return false;
    }
    frame.image = image;
    frame.index = m_next;
    const double posMs = m_capture.get(cv::CAP_PROP_POS_MSEC);
    frame.timestampS = posMs > 0 ? posMs / 1000.0 : 0.0;
    frame.name.clear();
    ++m_next;
    return true;
}

} // namespace tandem
