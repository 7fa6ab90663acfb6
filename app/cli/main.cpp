// tandem-cli: Tandem's command-line tool. One subcommand per job; see `tandem-cli --help`.
#include <new>

#include <opencv2/core.hpp>
#include <opencv2/core/utils/logger.hpp>

#include <QCoreApplication>

#include "cliutil.h"
#include "datasetcommand.h"
#include "detectcommand.h"
#include "drivecommand.h"
#include "evaluatecommand.h"
#include "followcommand.h"
#include "posturescommand.h"
#include "rendercommand.h"
#include "replaycommand.h"
#include "simservecommand.h"
#include "trainbowcommand.h"
#include "traincommand.h"

namespace {

const char* const overview
    = "Usage: tandem-cli COMMAND [OPTIONS]\n"
      "\n"
      "Commands:\n"
      "  detect     run cascades over an image, folder, video or stream\n"
      "  render     write a data set of simulated Wifibot renders\n"
      "  sim-serve  the simulated follower: Wifibot TCP protocol and MJPEG camera\n"
      "  train      train a Haar cascade (traincascade's job) from renders or crops\n"
      "  train-bow  train a SIFT + Bag-of-Words + SVM detector from an imglab dataset\n"
      "  evaluate   a cascade's (or the bank's) hit rate on rendered frames\n"
      "  postures   the paper's Fig. 15a table for the five cascades\n"
      "  calibrate  fit the distance profile d(w) from rendered frames\n"
      "  dataset    check, count and convert imglab datasets; make one from a video\n"
      "  follow     the closed follow loop in the simulated world (--sim)\n"
      "  drive      drive a Wifibot (or sim-serve) at given wheel speeds, then stop\n"
      "  replay     replay a recorded session through the detector (--check compares)\n"
      "\n"
      "'tandem-cli COMMAND --help' describes a command.\n";

} // namespace

int main(int argc, char* argv[])
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("tandem-cli"));
    QCoreApplication::setApplicationVersion(QStringLiteral(TANDEM_VERSION));
    // Tandem reports every failure itself, naming the file; OpenCV's own warnings only repeat it.
    cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);

    const QStringList args = QCoreApplication::arguments();
    using namespace tandem::cli;
    if (args.size() < 2 || args[1] == QLatin1String("--help") || args[1] == QLatin1String("help")) {
        (args.size() < 2 ? err() : out()) << overview;
        return args.size() < 2 ? ExitUsage : ExitOk;
    }
    if (args[1] == QLatin1String("--version")) {
        out() << "tandem-cli " << TANDEM_VERSION << "\n";
        return ExitOk;
    }
    const QString command = args[1];
    // The commands report their own errors; what escapes them still ends as one clear line.
    try {
        if (command == QLatin1String("detect")) {
            return runDetect(args);
        }
        if (command == QLatin1String("evaluate")) {
            return runEvaluate(args);
        }
        if (command == QLatin1String("dataset")) {
            return runDataset(args);
        }
        if (command == QLatin1String("drive")) {
            return runDrive(args);
        }
        if (command == QLatin1String("follow")) {
            return runFollow(args);
        }
        if (command == QLatin1String("calibrate")) {
            return runCalibrate(args);
        }
        if (command == QLatin1String("postures")) {
            return runPostures(args);
        }
        if (command == QLatin1String("replay")) {
            return runReplay(args);
        }
        if (command == QLatin1String("render")) {
            return runRender(args);
        }
        if (command == QLatin1String("sim-serve")) {
            return runSimServe(args);
        }
        if (command == QLatin1String("train")) {
            return runTrain(args);
        }
        if (command == QLatin1String("train-bow")) {
            return runTrainBow(args);
        }
    } catch (const std::bad_alloc&) {
        err() << "tandem-cli " << command << ": out of memory\n";
        return ExitFailure;
    } catch (const cv::Exception& e) {
        err() << "tandem-cli " << command << ": OpenCV: " << QString::fromStdString(e.err) << "\n";
        return ExitFailure;
    } catch (const std::exception& e) {
        err() << "tandem-cli " << command << ": " << e.what() << "\n";
        return ExitFailure;
    }
    err() << "tandem-cli: unknown command '" << command << "'\n\n" << overview;
    return ExitUsage;
}
