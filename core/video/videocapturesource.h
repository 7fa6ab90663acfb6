#pragma once

#include <opencv2/videoio.hpp>

#include "video/framesource.h"

namespace tandem {

/**
 * @brief A video file or a stream URL read through OpenCV's `VideoCapture` (FFmpeg backend),
 *        or a camera device (V4L2 backend).
 */
class VideoCaptureSource final : public FrameSource
{
public:
    /**
     * @param input file path or URL
     * @param timeoutMs how long opening and each read may block on a stream
     */
    explicit VideoCaptureSource(const QString& input, int timeoutMs = 5000);

    /**
     * @brief A camera device, `/dev/videoN` (Video4Linux).
     * @param device N
     */
    explicit VideoCaptureSource(int device);

    /** @brief True when the file or stream opened; errorString() says why not. */
    bool isOpen() const { return m_capture.isOpened(); }

    bool read(Frame& frame) override;
    QString errorString() const override { return m_error; }
    QString description() const override { return m_input; }
    /** @brief A file's or a camera's CAP_PROP_FPS; 0 for a stream URL, whose FFmpeg rate is a
     *         guess. */
    double nominalFps() const override { return m_fps; }

private:
    QString m_input;
    cv::VideoCapture m_capture;
    QString m_error;
    int m_next = 0;
    bool m_isStream = false;
    double m_fps = 0;
    void readFps();
};

} // namespace tandem
