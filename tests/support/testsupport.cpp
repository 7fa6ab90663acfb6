#include "testsupport.h"

#include <algorithm>
#include <cstdlib>
#include <tuple>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>

#include "annotation/imglabdataset.h"
#include "detection/detectorfactory.h"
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

QStringList shippedCascades()
{
    return DetectorSpec::wifiCascades(QStringLiteral(TANDEM_CASCADES_DIR)).cascadeFiles;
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

/** The object: a dark plate with a bright bar and two bright dots, at @p size, with the
 *  variation real samples have (contrast, a pixel of shift, blur, noise). */
cv::Mat pattern(cv::Size size, cv::RNG& rng)
{
    cv::Mat p(96, 192, CV_8U);
    const int dark = rng.uniform(20, 90);
    const int bright = rng.uniform(std::min(250, dark + 90), 255);
    p.setTo(dark);
    const cv::Point shift(rng.uniform(-6, 7), rng.uniform(-6, 7));
    cv::rectangle(
        p, cv::Rect(cv::Point(24, 36) + shift, cv::Size(144, 20)), cv::Scalar(bright), cv::FILLED);
    cv::circle(p, cv::Point(40, 76) + shift, 10, cv::Scalar(bright), cv::FILLED);
    cv::circle(p, cv::Point(152, 76) + shift, 10, cv::Scalar(bright), cv::FILLED);
    cv::GaussianBlur(p, p, cv::Size(0, 0), 0.5 + rng.uniform(0.0, 6.0));
    cv::Mat out;
    cv::resize(p, out, size, 0, 0, cv::INTER_AREA);
    cv::Mat noisy;
    out.convertTo(noisy, CV_16S);
    cv::Mat noise(out.size(), CV_16S);
    rng.fill(noise, cv::RNG::NORMAL, 0, rng.uniform(2.0, 10.0));
    noisy += noise;
    noisy.convertTo(out, CV_8U);
    return out;
}

std::vector<cv::Mat> patternBackgrounds()
{
    std::vector<cv::Mat> out;
    for (const char* name : {"baboon.jpg", "building.jpg", "fruits.jpg", "home.jpg", "board.jpg",
             "pic1.png", "pic3.png", "pic5.png", "leuvenA.jpg", "stuff.jpg", "aero1.jpg",
             "apple.jpg", "butterfly.jpg", "orange.jpg", "graf1.png", "smarties.png",
             "rubberwhale1.png", "starry_night.jpg", "squirrel_cls.jpg", "left.jpg", "right03.jpg",
             "chicky_512.png", "blox.jpg", "HappyFish.jpg"}) {
        cv::Mat g;
        cv::cvtColor(readImage(QString::fromLatin1(name)), g, cv::COLOR_BGR2GRAY);
        out.push_back(g);
    }
    return out;
}

/** A dataset of @p count images under @p dir, the pattern boxed in each; the backgrounds as an
 *  image folder `bg`. */
QString writePatternDataset(const QString& dir, int count)
{
    cv::RNG rng(5);
    ImglabDataset dataset;
    QDir().mkpath(dir + QStringLiteral("/bg"));
    for (int i = 0; i < count; ++i) {
        cv::Mat image(96, 160, CV_8U, cv::Scalar(rng.uniform(90, 200)));
        const cv::Rect box(rng.uniform(0, 160 - 72), rng.uniform(0, 96 - 36), 72, 36);
        pattern(box.size(), rng).copyTo(image(box));
        const QString name = QStringLiteral("image%1.png").arg(i, 3, 10, QLatin1Char('0'));
        cv::imwrite((dir + QLatin1Char('/') + name).toStdString(), image);
        ImglabImage entry;
        entry.file = name;
        ImglabBox b;
        b.rect = box;
        b.label = QStringLiteral("plate");
        entry.boxes.push_back(b);
        dataset.images.push_back(entry);
    }
    int n = 0;
    for (const cv::Mat& bg : patternBackgrounds()) {
        cv::imwrite(QStringLiteral("%1/bg/%2.png").arg(dir).arg(n++).toStdString(), bg);
    }
    const QString path = dir + QStringLiteral("/dataset.xml");
    QString error;
    return dataset.save(path, &error) ? path : QString();
}

} // namespace tandem::test
