#include "video/sessionrecorder.h"

#include <utility>

#include <QDir>
#include <QFileInfo>

namespace tandem {

namespace {

QString inDir(const QString& dir, const char* name)
{
    return QDir(dir).filePath(QLatin1String(name));
}

} // namespace

SessionRecorder::SessionRecorder(QString dir, double fps)
    : m_dir(std::move(dir))
    , m_fps(fps)
{ }

SessionRecorder::~SessionRecorder()
{
    // An unclosed recording keeps its part names: replay reports it as unfinished.
    m_writer.release();
}

std::unique_ptr<SessionRecorder> SessionRecorder::create(
    const QString& dir, const SessionSettings& settings, QString* error)
{
    if (!QDir().mkpath(dir)) {
        *error = QStringLiteral("session folder '%1': cannot be created").arg(dir);
        return nullptr;
    }
    for (const char* name : {session::kTelemetryFile, session::kTelemetryPartFile,
             session::kFramesFile, session::kFramesPartFile}) {
        if (QFileInfo::exists(inDir(dir, name))) {
            *error = QStringLiteral("session folder '%1': already holds a recording (%2); "
                                    "choose another folder")
                         .arg(dir, QLatin1String(name));
            return nullptr;
        }
    }
    if (settings.fps <= 0) {
        *error = QStringLiteral("session folder '%1': frame rate %2 is not positive")
                     .arg(dir)
                     .arg(settings.fps);
        return nullptr;
    }
    if (!saveSessionSettings(inDir(dir, session::kSettingsFile), settings, error)) {
        return nullptr;
    }
    std::unique_ptr<SessionRecorder> recorder(new SessionRecorder(dir, settings.fps));
    recorder->m_telemetry.setFileName(inDir(dir, session::kTelemetryPartFile));
    if (!recorder->m_telemetry.open(QIODevice::WriteOnly | QIODevice::Text)) {
        *error = QStringLiteral("%1: cannot be written: %2")
                     .arg(recorder->m_telemetry.fileName(), recorder->m_telemetry.errorString());
        return nullptr;
    }
    if (recorder->m_telemetry.write((telemetryHeader() + QLatin1Char('\n')).toUtf8()) < 0
        || !recorder->m_telemetry.flush()) {
        *error = QStringLiteral("%1: write failed: %2")
                     .arg(recorder->m_telemetry.fileName(), recorder->m_telemetry.errorString());
        return nullptr;
    }
    return recorder;
}

bool SessionRecorder::writeRow(const TelemetryRow& row)
{
    if (m_closed) {
        m_error = QStringLiteral("session '%1': recording already closed").arg(m_dir);
        return false;
    }
    const QByteArray line = (formatTelemetryRow(row) + QLatin1Char('\n')).toUtf8();
    if (m_telemetry.write(line) != line.size() || !m_telemetry.flush()) {
        m_error = QStringLiteral("%1: write failed: %2")
                      .arg(m_telemetry.fileName(), m_telemetry.errorString());
        return false;
    }
    return true;
}

bool SessionRecorder::addFrame(const cv::Mat& image, TelemetryRow row)
{
    if (m_closed) {
        m_error = QStringLiteral("session '%1': recording already closed").arg(m_dir);
        return false;
    }
    const QString framesPath = inDir(m_dir, session::kFramesPartFile);
    if (image.empty() || image.depth() != CV_8U
        || (image.channels() != 3 && image.channels() != 1)) {
        m_error = QStringLiteral("%1: frame %2 is not an 8-bit BGR or grey image")
                      .arg(framesPath)
                      .arg(m_frames);
        return false;
    }
    if (!m_writer.isOpened()) {
        const auto& c = session::kFramesFourcc;
        try {
            m_writer.open(QFile::encodeName(framesPath).toStdString(), cv::CAP_FFMPEG,
                cv::VideoWriter::fourcc(c[0], c[1], c[2], c[3]), m_fps, image.size(),
                image.channels() == 3);
        } catch (const cv::Exception& e) {
            m_error = QStringLiteral("%1: %2").arg(framesPath, QString::fromStdString(e.err));
            return false;
        }
        if (!m_writer.isOpened()) {
            m_error = QStringLiteral("%1: cannot be written (OpenCV's FFmpeg has no %2 encoder?)")
                          .arg(framesPath, QLatin1String(session::kFramesFourcc));
            return false;
        }
        m_frameSize = image.size();
        m_frameType = image.type();
    }
    if (image.size() != m_frameSize || image.type() != m_frameType) {
        m_error = QStringLiteral("%1: frame %2 is %3x%4, the first was %5x%6 (or of another type)")
                      .arg(framesPath)
                      .arg(m_frames)
                      .arg(image.cols)
                      .arg(image.rows)
                      .arg(m_frameSize.width)
                      .arg(m_frameSize.height);
        return false;
    }
    m_writer.write(image);
    row.frame = m_frames++;
    row.frameHash = frameHash(image);
    if (m_settingsChange) {
        row.settingsChange = std::exchange(m_settingsChange, std::nullopt);
    }
    return writeRow(row);
}

bool SessionRecorder::addRow(const TelemetryRow& row)
{
    TelemetryRow withoutFrame = row;
    withoutFrame.frame = -1;
    withoutFrame.frameHash = 0;
    withoutFrame.detection.reset();
    withoutFrame.settingsChange.reset();
    return writeRow(withoutFrame);
}

bool SessionRecorder::close()
{
    if (m_closed) {
        return m_error.isEmpty();
    }
    m_closed = true;
    m_writer.release();
    m_telemetry.close();
    if (m_telemetry.error() != QFileDevice::NoError) {
        m_error = QStringLiteral("%1: write failed: %2")
                      .arg(m_telemetry.fileName(), m_telemetry.errorString());
        return false;
    }
    // Frames first: a folder with telemetry.csv is a finished recording.
    const auto rename = [&](const char* from, const char* to) {
        const QString source = inDir(m_dir, from);
        const QString target = inDir(m_dir, to);
        if (!QFile::rename(source, target)) {
            m_error = QStringLiteral("%1: cannot be renamed to %2").arg(source, target);
            return false;
        }
        return true;
    };
    if (m_frames > 0 && !rename(session::kFramesPartFile, session::kFramesFile)) {
        return false;
    }
    return rename(session::kTelemetryPartFile, session::kTelemetryFile);
}

} // namespace tandem
