#include "testsupport.h"

#include <algorithm>
#include <cstdlib>
#include <tuple>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>

#include "estimation/profilefile.h"

namespace tandem::test {

QString opencvData(const QString& name)
{
    return QDir(QStringLiteral(TANDEM_OPENCV_DATA_DIR)).filePath(name);
}

QString stockCascade(const QString& name)
{
    return QDir(QStringLiteral(TANDEM_STOCK_CASCADES_DIR)).filePath(name);
}

QString testData(const QString& name)
{
    return QDir(QStringLiteral(TANDEM_TEST_DATA_DIR)).filePath(name);
}

cv::Mat readImage(const QString& name)
{
    return cv::imread(QFile::encodeName(opencvData(name)).toStdString(), cv::IMREAD_COLOR);
}

std::vector<cv::Mat> readFrames(const QString& name, int count)
{
    cv::VideoCapture capture(QFile::encodeName(opencvData(name)).toStdString());
    std::vector<cv::Mat> frames;
    cv::Mat frame;
    while (int(frames.size()) < count && capture.read(frame)) {
        frames.push_back(frame.clone());
    }
    return frames;
}

std::vector<cv::Rect> sorted(std::vector<cv::Rect> rects)
{
    std::sort(rects.begin(), rects.end(), [](const cv::Rect& a, const cv::Rect& b) {
        return std::tie(a.y, a.x, a.width, a.height) < std::tie(b.y, b.x, b.width, b.height);
    });
    return rects;
}

ProcessRun runProcess(const QString& program, const QStringList& args, int timeoutMs)
{
    QProcess p;
    p.start(program, args);
    ProcessRun r;
    if (!p.waitForFinished(timeoutMs)) {
        p.kill();
        p.waitForFinished();
    } else {
        r.exitCode = p.exitCode();
        r.crashed = p.exitStatus() != QProcess::NormalExit;
    }
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

QString refusalProblem(const ProcessRun& run, const QString& mention)
{
    if (run.crashed) {
        return QStringLiteral("crashed or timed out; stderr: ") + run.err;
    }
    if (run.exitCode == 0) {
        return QStringLiteral("exited 0; stdout: ") + run.out;
    }
    if (!run.err.contains(mention)) {
        return QStringLiteral("stderr does not mention '%1': %2").arg(mention, run.err);
    }
    return {};
}

int maxCornerDistance(const cv::Rect& a, const cv::Rect& b)
{
    return std::max({std::abs(a.x - b.x), std::abs(a.y - b.y),
        std::abs(a.x + a.width - b.x - b.width), std::abs(a.y + a.height - b.y - b.height)});
}

SimServePorts waitForSimServe(QProcess& process)
{
    SimServePorts ports;
    QElapsedTimer t;
    t.start();
    while (!ports.banner.contains("Ctrl+C") && t.elapsed() < 10000) {
        process.waitForReadyRead(100);
        ports.banner += process.readAllStandardOutput();
    }
    static const QRegularExpression protocolLine(
        QStringLiteral("Wifibot protocol on 127\\.0\\.0\\.1:(\\d+)"));
    static const QRegularExpression cameraLine(
        QStringLiteral("camera on http://127\\.0\\.0\\.1:(\\d+)/\\?action=stream"));
    const QString text = QString::fromUtf8(ports.banner);
    if (const auto m = protocolLine.match(text); m.hasMatch()) {
        ports.protocol = quint16(m.captured(1).toInt());
    }
    if (const auto m = cameraLine.match(text); m.hasMatch()) {
        ports.camera = quint16(m.captured(1).toInt());
    }
    return ports;
}

SimServePorts startSimServe(
    QProcess& process, const QString& cli, int quitAfterS, const QStringList& extra)
{
    process.start(cli,
        QStringList{QStringLiteral("sim-serve"), QStringLiteral("--port"), QStringLiteral("0"),
            QStringLiteral("--camera-port"), QStringLiteral("0"), QStringLiteral("--quit-after"),
            QString::number(quitAfterS)}
            + extra);
    if (!process.waitForStarted()) {
        return {};
    }
    return waitForSimServe(process);
}

std::optional<FollowSimulationOptions> simulatedWorld(double durationS, QString* error)
{
    const auto calibration = loadDistanceCalibration(
        QStringLiteral(TANDEM_CASCADES_DIR "/sim-distance-profile.json"), error);
    if (!calibration) {
        return std::nullopt;
    }
    FollowSimulationOptions o;
    o.cascadeDir = QStringLiteral(TANDEM_CASCADES_DIR);
    o.durationS = durationS;
    o.follow.calibration = *calibration;
    return o;
}

} // namespace tandem::test
