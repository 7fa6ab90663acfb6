#pragma once

#include <memory>

#include <opencv2/core/mat.hpp>

#include <QString>
#include <QStringList>

namespace tandem {

/**
 * @brief One frame of a source: the image, its place in the sequence and its time.
 */
struct Frame
{
    cv::Mat image;         ///< 8-bit BGR (or grey)
    int index = 0;         ///< 0-based position in the source
    double timestampS = 0; ///< seconds since the source's first frame (0 for stills)
    QString name;          ///< file name for images, empty for video
};

/**
 * @brief A sequence of frames: images, a folder, a video file, a stream URL, a camera...
 *
 * read() returns false at the end or on an error; errorString() is empty at a clean end and
 * names the file or URL and the problem otherwise.
 */
class FrameSource
{
public:
    virtual ~FrameSource() = default;

    /** @brief The next frame; false at the end or on an error. */
    virtual bool read(Frame& frame) = 0;
    /** @brief Why the last open or read failed; empty when nothing failed. */
    virtual QString errorString() const = 0;
    /** @brief What this source reads, for messages and titles. */
    virtual QString description() const = 0;
    /** @brief The frame rate the source states (a video file's, a camera's, a recording's);
     *         0 when it states none (a stream, stills). */
    virtual double nominalFps() const { return 0.0; }
};

/** @brief File endings read as still images. */
QStringList imageFileSuffixes();

/**
 * @brief Opens INPUT as the CLI and the GUI understand it.
 *
 * A session folder (one holding telemetry.csv, see SessionRecorder) is replayed as a
 * ReplaySource; any other folder is read as its images sorted by name. A file with an image
 * ending is one image; any other file a video, read in order. Live sources run on their own
 * thread through a ThreadedCapture (newest frame wins): `camera:N` or `/dev/videoN`, a camera
 * device, and `scheme://...`, a stream (MJPEG over HTTP, RTSP...).
 *
 * @param input path or URL
 * @param error set to a message naming @p input and the problem when the result is null
 */
std::unique_ptr<FrameSource> openFrameSource(const QString& input, QString* error);

} // namespace tandem
