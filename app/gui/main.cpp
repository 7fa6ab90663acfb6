// tandem: the desktop workbench.
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>

#include <opencv2/core/utils/logger.hpp>

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QLibraryInfo>
#include <QSettings>
#include <QTimer>
#include <QTranslator>

#include "annotationeditor.h"
#include "appsettings.h"
#include "detection/viewclass.h"
#include "estimation/profilefile.h"
#include "install/datapaths.h"
#include "sim/crossingrobots.h"
#include "mainwindow.h"

namespace {

/** The shipped cascades when they exist, else a few of OpenCV's stock face cascades. */
QStringList defaultCascades()
{
    QStringList files;
    const QDir shipped(tandem::dataPath(QStringLiteral("cascades")));
    for (const QString& name : tandem::wifiCascadeNames()) {
        if (shipped.exists(name + QStringLiteral(".xml"))) {
            files << shipped.filePath(name + QStringLiteral(".xml"));
        }
    }
    if (!files.isEmpty()) {
        return files;
    }
    const QDir stock(QStringLiteral(TANDEM_STOCK_CASCADES_DIR));
    for (const char* name :
        {"haarcascade_frontalface_default.xml", "haarcascade_frontalface_alt2.xml",
            "haarcascade_profileface.xml", "haarcascade_eye.xml"}) {
        const QString path = stock.filePath(QString::fromLatin1(name));
        if (QFileInfo::exists(path)) {
            files << path;
        }
    }
    return files;
}

/** The shipped simulated world: the five cascades and the simulated camera's profile. */
std::optional<tandem::FollowSimulationOptions> shippedWorld(QString* error)
{
    const QDir shipped(tandem::dataPath(QStringLiteral("cascades")));
    for (const QString& name : tandem::wifiCascadeNames()) {
        if (!shipped.exists(name + QStringLiteral(".xml"))) {
            *error = QStringLiteral("%1: no %2.xml").arg(shipped.path(), name);
            return std::nullopt;
        }
    }
    const auto calibration = tandem::loadDistanceCalibration(
        shipped.filePath(QStringLiteral("sim-distance-profile.json")), error);
    if (!calibration) {
        return std::nullopt;
    }
    tandem::FollowSimulationOptions o;
    o.cascadeDir = shipped.path();
    o.durationS = 365.0 * 24 * 3600; // until the window closes
    o.follow.calibration = *calibration;
    // The simulated follower is an ideal differential drive: c = 1/track.
    o.follow.offsetRotationGain = 1.0 / o.follow.trackCm;
    return o;
}

} // namespace

int main(int argc, char* argv[])
{
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("Tandem"));
    QApplication::setOrganizationName(QStringLiteral("Tandem"));
    QApplication::setApplicationVersion(QStringLiteral(TANDEM_VERSION));
    cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Tandem workbench"));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addOptions({
        {QStringLiteral("cascade"), QStringLiteral("Cascade XML file (repeatable)."),
            QStringLiteral("FILE")},
        {QStringLiteral("cascades-dir"), QStringLiteral("Load every *.xml of DIR."),
            QStringLiteral("DIR")},
        {QStringLiteral("model"),
            QStringLiteral("Detect with the BoW model FILE (tandem-cli train-bow's) instead of "
                           "the cascades, as File > Open Detector Model... does."),
            QStringLiteral("FILE")},
        {QStringLiteral("lang"), QStringLiteral("User interface language: en, hr or fr."),
            QStringLiteral("LANG")},
        {QStringLiteral("screenshot"),
            QStringLiteral("Save the window to FILE once the first detection is shown (in the "
                           "simulated world 3 s later), then quit."),
            QStringLiteral("FILE")},
        {QStringLiteral("profile"),
            QStringLiteral("Distance profile (tandem-cli calibrate's JSON) of the camera of live "
                           "sources and of following with a robot; the simulated world keeps "
                           "its own."),
            QStringLiteral("FILE")},
        {QStringLiteral("annotate"),
            QStringLiteral("Open the annotation editor on the imglab dataset FILE (created when it "
                           "does not exist)."),
            QStringLiteral("FILE")},
        {QStringLiteral("images"),
            QStringLiteral("With --annotate, a new dataset holds the images of DIR."),
            QStringLiteral("DIR")},
        {QStringLiteral("recover"),
            QStringLiteral("With --annotate, recover the dataset's unsaved edits without asking.")},
        {QStringLiteral("no-recover"),
            QStringLiteral("With --annotate, drop the dataset's unsaved edits without asking.")},
        {QStringLiteral("source"),
            QStringLiteral("Run INPUT live through the cascades at start, as Sources opens it: an "
                           "image folder, a video, a recording, camera:N or an MJPEG URL."),
            QStringLiteral("INPUT")},
        {QStringLiteral("record"),
            QStringLiteral("Record the live run (the simulated world or --source) from the start "
                           "into the session folder DIR."),
            QStringLiteral("DIR")},
        {QStringLiteral("robots"),
            QStringLiteral("Robots in the simulated world, the leader included (1-4; default 1): "
                           "every robot is found and shown with its identity; click one to "
                           "follow it."),
            QStringLiteral("N")},
        {QStringLiteral("quit-after"),
            QStringLiteral("Quit after SECONDS, printing frames=N dropped=M detect_ms_p50=X "
                           "gui_ms_p95=Y."),
            QStringLiteral("SECONDS")},
    });
    parser.addPositionalArgument(QStringLiteral("IMAGE"),
        QStringLiteral("Image to open; without one (and without --cascade) Tandem opens on the "
                       "simulated world."));
    parser.process(app);
    const QString annotate = parser.value(QStringLiteral("annotate"));
    if (annotate.isEmpty()
        && (parser.isSet(QStringLiteral("images")) || parser.isSet(QStringLiteral("recover"))
            || parser.isSet(QStringLiteral("no-recover")))) {
        std::fprintf(stderr, "tandem: --images, --recover and --no-recover go with --annotate\n");
        return 2;
    }
    std::optional<double> quitAfterS;
    if (parser.isSet(QStringLiteral("quit-after"))) {
        bool ok = false;
        quitAfterS = parser.value(QStringLiteral("quit-after")).toDouble(&ok);
        // QTimer counts int milliseconds: refuse what it cannot hold rather than overflow.
        if (!ok || !(*quitAfterS >= 0) || *quitAfterS > 2'000'000) {
            std::fprintf(stderr, "tandem: --quit-after: '%s' is not a number of seconds\n",
                qPrintable(parser.value(QStringLiteral("quit-after"))));
            return 2;
        }
    }

    int robots = 1;
    if (parser.isSet(QStringLiteral("robots"))) {
        bool ok = false;
        robots = parser.value(QStringLiteral("robots")).toInt(&ok);
        if (!ok || robots < 1 || robots > tandem::CrossingRobots::kMaxRobots) {
            std::fprintf(stderr, "tandem: --robots: '%s' is not 1-%d\n",
                qPrintable(parser.value(QStringLiteral("robots"))),
                tandem::CrossingRobots::kMaxRobots);
            return 2;
        }
    }

    // --lang, else Settings > Language, else the system's.
    std::optional<tandem::DistanceCalibration> sourceProfile;
    if (parser.isSet(QStringLiteral("profile"))) {
        QString error;
        sourceProfile
            = tandem::loadDistanceCalibration(parser.value(QStringLiteral("profile")), &error);
        if (!sourceProfile) {
            std::fprintf(stderr, "tandem: --profile: %s\n", qPrintable(error));
            return 2;
        }
    }
    const QString lang
        = tandem::appsettings::chooseLanguage(QSettings(), parser.value(QStringLiteral("lang")));
    QTranslator translator;
    QTranslator qtTranslator;
    if (lang != QLatin1String("en")
        && translator.load(QStringLiteral(":/i18n/tandem_%1.qm").arg(lang))) {
        QApplication::installTranslator(&translator);
        if (qtTranslator.load(QStringLiteral("qtbase_%1").arg(lang),
                QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
            QApplication::installTranslator(&qtTranslator);
        }
    }

    tandem::MainWindow window;
    if (!QSettings().contains(QString::fromLatin1(tandem::appsettings::kGeometry))) {
        window.resize(1280, 800); // the first start; later ones restore the last geometry
    }
    window.show();

    QStringList cascades = parser.values(QStringLiteral("cascade"));
    if (parser.isSet(QStringLiteral("cascades-dir"))) {
        const QDir dir(parser.value(QStringLiteral("cascades-dir")));
        for (const QString& name :
            dir.entryList({QStringLiteral("*.xml")}, QDir::Files, QDir::Name)) {
            cascades << dir.filePath(name);
        }
    }
    if (cascades.isEmpty()) {
        cascades = defaultCascades();
    }
    window.setCascades(cascades);
    if (const QString model = parser.value(QStringLiteral("model")); !model.isEmpty()) {
        if (!window.openDetectorModel(model)) {
            std::fprintf(stderr, "tandem: --model: %s: not a detector model\n", qPrintable(model));
            return 1;
        }
    }
    const QStringList images = parser.positionalArguments();
    QString worldError;
    auto world = shippedWorld(&worldError);
    if (!world) {
        std::fprintf(stderr, "tandem: no simulated world: %s\n", qPrintable(worldError));
    }
    if (world) {
        world->robots = robots;
        window.setSimulationOptions(*world);
    }
    if (sourceProfile) {
        window.setSourceCalibration(*sourceProfile);
    }
    // Without an image or cascades of one's own: the simulated world, live. Otherwise (or
    // without the shipped cascades) a still image: a render of the simulated leader for the
    // Wifibot cascades, a photo for OpenCV's face cascades.
    const QString source = parser.value(QStringLiteral("source"));
    const bool live = images.isEmpty() && !parser.isSet(QStringLiteral("cascade"))
        && !parser.isSet(QStringLiteral("cascades-dir")) && !parser.isSet(QStringLiteral("model"))
        && world && annotate.isEmpty() && source.isEmpty();
    if (!source.isEmpty() && (!annotate.isEmpty() || !images.isEmpty())) {
        std::fprintf(stderr, "tandem: --source goes with neither --annotate nor an IMAGE\n");
        return 2;
    }
    if (!source.isEmpty()) {
        if (!window.openSource(source)) {
            std::fprintf(stderr, "tandem: --source: %s: no cascades to run it through\n",
                qPrintable(source));
            return 1;
        }
    } else if (!annotate.isEmpty()) {
        tandem::AnnotationEditor* editor = window.annotationEditor();
        if (parser.isSet(QStringLiteral("recover"))) {
            editor->setRecoverAnswer(tandem::AnnotationEditor::Answer::Yes);
        } else if (parser.isSet(QStringLiteral("no-recover"))) {
            editor->setRecoverAnswer(tandem::AnnotationEditor::Answer::No);
        }
        QString error;
        if (!editor->openOrCreate(annotate, parser.value(QStringLiteral("images")), &error)) {
            std::fprintf(stderr, "tandem: --annotate: %s\n", qPrintable(error));
            return 1;
        }
        window.setAnnotating(true);
        editor->setRecoverAnswer(tandem::AnnotationEditor::Answer::Ask);
    } else if (live) {
        window.startSimulation();
    } else {
        const bool wifibot = QDir(tandem::dataPath(QStringLiteral("cascades")))
                                 .exists(QStringLiteral("wifi_all.xml"));
        const QString fallback = wifibot ? tandem::dataPath(QStringLiteral("sim-leader.png"))
                                         : QStringLiteral(TANDEM_DEFAULT_IMAGE);
        window.openImage(images.isEmpty() ? fallback : images.first());
    }

    if (const QString record = parser.value(QStringLiteral("record")); !record.isEmpty()) {
        QString error;
        if (!window.recordInto(record, &error)) {
            std::fprintf(stderr, "tandem: --record: %s\n", qPrintable(error));
            return 1;
        }
    }

    const QString screenshot = parser.value(QStringLiteral("screenshot"));
    if (!screenshot.isEmpty() && !annotate.isEmpty()) {
        // The editor shows its first frame as soon as it is read: a second is plenty.
        QTimer::singleShot(
            1000, &app, [&] { QApplication::exit(window.grab().save(screenshot) ? 0 : 1); });
    } else if (!screenshot.isEmpty()) {
        auto once = std::make_shared<QMetaObject::Connection>();
        *once = QObject::connect(&window, &tandem::MainWindow::detectionShown, &app, [&, once] {
            QObject::disconnect(*once);
            QTimer::singleShot(live ? 3000 : 200, &app, [&] {
                const bool saved = window.grab().save(screenshot);
                window.stopLive();
                QApplication::exit(saved ? 0 : 1);
            });
        });
    }
    if (quitAfterS) {
        const double seconds = *quitAfterS;
        QTimer::singleShot(int(seconds * 1000), &app, [&] {
            const tandem::LiveStats s = window.liveStats();
            window.stopLive();
            std::printf("frames=%d dropped=%d detect_ms_p50=%.2f gui_ms_p95=%.2f\n", s.frames,
                s.dropped, s.detectMsP50, s.guiMsP95);
            std::fflush(stdout);
            QApplication::exit(0);
        });
    }
    const int code = app.exec();
    window.stopLive();
    if (window.hasRunsEnding()) {
        // A source's thread is still held (a stalled stream's read): the recording is closed and
        // nothing is left to save, so leave without waiting for it or tearing down under it.
        std::fflush(stdout);
        std::fflush(stderr);
        std::_Exit(code);
    }
    return code;
}
