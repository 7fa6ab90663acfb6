#include "video/replaysource.h"

#include <algorithm>

#include <QDir>
#include <QFile>
#include <QFileInfo>

namespace tandem {

namespace {

// How far decoding forward beats a container seek.
constexpr int kDecodeAheadFrames = 30;

} // namespace

bool ReplaySource::isSessionFolder(const QString& dir)
{
    const QDir d(dir);
    return QFileInfo(dir).isDir()
        && (d.exists(QLatin1String(session::kTelemetryFile))
            || d.exists(QLatin1String(session::kTelemetryPartFile)));
}

std::unique_ptr<ReplaySource> ReplaySource::open(const QString& dirPath, QString* error)
{
    const QDir dir(dirPath);
    if (!QFileInfo(dirPath).isDir()) {
        *error = QStringLiteral("session folder '%1': no such folder").arg(dirPath);
        return nullptr;
    }
    const QString telemetryPath = dir.filePath(QLatin1String(session::kTelemetryFile));
    if (!QFileInfo::exists(telemetryPath)) {
        *error = dir.exists(QLatin1String(session::kTelemetryPartFile))
            ? QStringLiteral("session folder '%1': %2 missing, only %3: the recording did not "
                             "finish")
                  .arg(dirPath, QLatin1String(session::kTelemetryFile),
                      QLatin1String(session::kTelemetryPartFile))
            : QStringLiteral("session folder '%1': %2 missing (not a recorded session)")
                  .arg(dirPath, QLatin1String(session::kTelemetryFile));
        return nullptr;
    }
    std::unique_ptr<ReplaySource> source(new ReplaySource);
    source->m_dir = dirPath;
    const auto settings
        = loadSessionSettings(dir.filePath(QLatin1String(session::kSettingsFile)), error);
    if (!settings) {
        return nullptr;
    }
    source->m_settings = *settings;
    if (!readTelemetry(telemetryPath, &source->m_rows, error)) {
        return nullptr;
    }
    for (int i = 0; i < int(source->m_rows.size()); ++i) {
        const TelemetryRow& row = source->m_rows[i];
        if (row.frame < 0) {
            continue;
        }
        const int expected = int(source->m_frameRows.size());
        if (row.frame != expected) {
            *error = QStringLiteral("%1 line %2: field 'frame': %3, expected %4 (frames are "
                                    "numbered in order from 0)")
                         .arg(telemetryPath)
                         .arg(i + 2)
                         .arg(row.frame)
                         .arg(expected);
            return nullptr;
        }
        if (!source->m_frameRows.empty() && row.tS < source->rowOfFrame(expected - 1).tS) {
            *error = QStringLiteral("%1 line %2: field 't_s': %3, earlier than frame %4's")
                         .arg(telemetryPath)
                         .arg(i + 2)
                         .arg(row.tS)
                         .arg(expected - 1);
            return nullptr;
        }
        source->m_frameRows.push_back(i);
    }
    source->m_framesPath = dir.filePath(QLatin1String(session::kFramesFile));
    if (source->m_frameRows.empty()) {
        return source;
    }
    if (!QFileInfo::exists(source->m_framesPath)) {
        *error = QStringLiteral("%1: missing, %2 names %3 frames")
                     .arg(source->m_framesPath, telemetryPath)
                     .arg(source->m_frameRows.size());
        return nullptr;
    }
    if (!source->reopen()) {
        *error = source->m_error;
        return nullptr;
    }
    const int count = int(source->m_capture.get(cv::CAP_PROP_FRAME_COUNT));
    if (count > 0 && count != source->frameCount()) {
        *error = QStringLiteral("%1: holds %2 frames, %3 names %4")
                     .arg(source->m_framesPath)
                     .arg(count)
                     .arg(telemetryPath)
                     .arg(source->frameCount());
        return nullptr;
    }
    return source;
}

QString ReplaySource::description() const
{
    return QStringLiteral("session '%1'").arg(m_dir);
}

bool ReplaySource::reopen()
{
    m_capture.release();
    try {
        m_capture.open(QFile::encodeName(m_framesPath).toStdString(), cv::CAP_FFMPEG);
    } catch (const cv::Exception& e) {
        m_error = QStringLiteral("%1: %2").arg(m_framesPath, QString::fromStdString(e.err));
        return false;
    }
    if (!m_capture.isOpened()) {
        m_error = QStringLiteral("%1: cannot be opened (not a video FFmpeg can decode)")
                      .arg(m_framesPath);
        return false;
    }
    m_decoderNext = 0;
    return true;
}

bool ReplaySource::decode(int index, cv::Mat* image)
{
    const auto readOne = [&]() {
        cv::Mat decoded;
        if (!m_capture.read(decoded) || decoded.empty()) {
            m_error = QStringLiteral("%1: frame %2 cannot be decoded").arg(m_framesPath).arg(index);
            return false;
        }
        ++m_decoderNext;
        *image = decoded;
        return true;
    };
    const auto decodeForward = [&]() {
        while (m_decoderNext < index) {
            if (!m_capture.grab()) {
                m_error = QStringLiteral("%1: ends at frame %2, before frame %3")
                              .arg(m_framesPath)
                              .arg(m_decoderNext)
                              .arg(index);
                return false;
            }
            ++m_decoderNext;
        }
        return readOne();
    };
    const std::uint64_t expected = rowOfFrame(index).frameHash;
    if (index >= m_decoderNext && index - m_decoderNext <= kDecodeAheadFrames) {
        if (!decodeForward()) {
            return false;
        }
    } else {
        // FFV1 frames are all key frames, so the container's seek lands on the frame itself;
        // the hash tells when it did not, and then the frames are decoded from the start.
        bool ok = m_capture.set(cv::CAP_PROP_POS_FRAMES, index);
        if (ok) {
            m_decoderNext = index;
            ok = readOne() && frameHash(*image) == expected;
        }
        if (!ok) {
            m_error.clear();
            if (!reopen() || !decodeForward()) {
                return false;
            }
        }
    }
    const std::uint64_t actual = frameHash(*image);
    if (actual != expected) {
        m_error = QStringLiteral("%1: frame %2 is not the recorded one (hash %3, telemetry "
                                 "says %4)")
                      .arg(m_framesPath)
                      .arg(index)
                      .arg(actual, 16, 16, QLatin1Char('0'))
                      .arg(expected, 16, 16, QLatin1Char('0'));
        return false;
    }
    return true;
}

bool ReplaySource::step(Frame& frame)
{
    if (!m_error.isEmpty() || m_next >= frameCount()) {
        return false;
    }
    cv::Mat image;
    if (!decode(m_next, &image)) {
        return false;
    }
    const TelemetryRow& row = rowOfFrame(m_next);
    m_currentFrame.image = image;
    m_currentFrame.index = m_next;
    m_currentFrame.timestampS = row.tS;
    m_currentFrame.name.clear();
    m_current = m_next++;
    frame = m_currentFrame;
    return true;
}

bool ReplaySource::read(Frame& frame)
{
    if (m_paused && m_current >= 0 && m_next == m_current + 1) {
        frame = m_currentFrame;
        return m_error.isEmpty();
    }
    return step(frame);
}

bool ReplaySource::seek(int index)
{
    if (index < 0 || index >= frameCount()) {
        return false;
    }
    m_next = index;
    return true;
}

bool ReplaySource::seekToTime(double timeS)
{
    if (m_frameRows.empty()) {
        return false;
    }
    // Step times grow with the frame index: the last frame at or before timeS.
    const auto after = std::upper_bound(m_frameRows.begin(), m_frameRows.end(), timeS,
        [&](double t, int row) { return t < m_rows[row].tS; });
    return seek(std::max(0, int(after - m_frameRows.begin()) - 1));
}

const TelemetryRow* ReplaySource::row() const
{
    return m_current >= 0 ? &rowOfFrame(m_current) : nullptr;
}

} // namespace tandem
