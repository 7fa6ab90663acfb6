#pragma once

#include <optional>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include <QProcess>
#include <QString>
#include <QStringList>

#include "sim/followsimulation.h"

namespace tandem::test {

/** @brief A file of the opencv-doc examples (messi5.jpg, vtest.avi...). */
QString opencvData(const QString& name);
/** @brief A stock OpenCV Haar cascade (haarcascade_*.xml). */
QString stockCascade(const QString& name);
/** @brief The five shipped Wifibot cascades' files, in the paper's order
 *         (DetectorSpec::wifiCascades()). */
QStringList shippedCascades();
/** @brief A file of tests/data. */
QString testData(const QString& name);

/** @brief An image of the opencv-doc examples, as OpenCV reads it (BGR). */
cv::Mat readImage(const QString& name);
/** @brief The first @p count frames of an opencv-doc video. */
std::vector<cv::Mat> readFrames(const QString& name, int count);

/** @brief Rectangles sorted by (y, x, width, height), for comparing hit lists. */
std::vector<cv::Rect> sorted(std::vector<cv::Rect> rects);

/** @brief The outcome of running a program: exit, streams; exitCode -1 when it timed out. */
struct ProcessRun
{
    int exitCode = -1;
    bool crashed = true; ///< killed by a signal or timed out
    QString out;
    QString err;
};

/** @brief Runs @p program with @p args and waits for it at most @p timeoutMs. */
ProcessRun runProcess(const QString& program, const QStringList& args, int timeoutMs = 120000);

/**
 * @brief Empty when @p run was refused as a bad input should be: a normal exit, a non-zero
 *        code and @p mention in its stderr; otherwise what went wrong.
 */
QString refusalProblem(const ProcessRun& run, const QString& mention);

/** @brief The ports a started `tandem-cli sim-serve` listens on, read off its banner. */
struct SimServePorts
{
    quint16 protocol = 0; ///< 0 when the banner did not come within 10 s
    quint16 camera = 0;
    QByteArray banner; ///< what it printed until then
};
SimServePorts waitForSimServe(QProcess& process);
/**
 * @brief Starts `@p cli sim-serve` on free loopback ports for @p quitAfterS seconds (with
 *        @p extra arguments) and waits for its banner.
 */
SimServePorts startSimServe(
    QProcess& process, const QString& cli, int quitAfterS, const QStringList& extra = {});

/**
 * @brief The shipped simulated world: the five cascades and the simulated camera's profile,
 *        for @p durationS seconds; none (with @p error naming the profile) when it cannot be read.
 */
std::optional<FollowSimulationOptions> simulatedWorld(double durationS, QString* error);

/** @brief Largest absolute coordinate difference between two rectangles. */
int maxCornerDistance(const cv::Rect& a, const cv::Rect& b);

/**
 * @brief A training object: a dark plate with a bright bar and two bright dots, at @p size, with
 *        the variation real samples have (contrast, a pixel of shift, blur, noise).
 */
cv::Mat pattern(cv::Size size, cv::RNG& rng);
/** @brief Real photographs (OpenCV's samples) without the pattern, grey: backgrounds. */
std::vector<cv::Mat> patternBackgrounds();
/**
 * @brief A dataset of @p count images under @p dir (`dataset.xml`), the pattern boxed in each
 *        (label `plate`), and patternBackgrounds() as an image folder `DIR/bg`.
 * @return the dataset's path, empty when it could not be written
 */
QString writePatternDataset(const QString& dir, int count);

} // namespace tandem::test
