// tandem: the desktop workbench.
#include <opencv2/core/utils/logger.hpp>

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QLibraryInfo>
#include <QLocale>
#include <QTimer>
#include <QTranslator>

#include "detection/viewclass.h"
#include "mainwindow.h"

namespace {

/** The shipped cascades when they exist, else a few of OpenCV's stock face cascades. */
QStringList defaultCascades()
{
    QStringList files;
    const QDir shipped(QStringLiteral(TANDEM_CASCADES_DIR));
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
        {QStringLiteral("lang"), QStringLiteral("User interface language: en, hr or fr."),
            QStringLiteral("LANG")},
        {QStringLiteral("screenshot"),
            QStringLiteral("Save the window to FILE once the first detection is shown, then quit."),
            QStringLiteral("FILE")},
    });
    parser.addPositionalArgument(QStringLiteral("IMAGE"), QStringLiteral("Image to open."));
    parser.process(app);

    const QString lang = parser.isSet(QStringLiteral("lang"))
        ? parser.value(QStringLiteral("lang"))
        : QLocale::system().name().section(QLatin1Char('_'), 0, 0);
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
    window.resize(1200, 700);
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
    const QStringList images = parser.positionalArguments();
    // Without an image: a render of the simulated leader for the Wifibot cascades, a photo
    // for OpenCV's face cascades.
    const bool wifibot
        = QDir(QStringLiteral(TANDEM_CASCADES_DIR)).exists(QStringLiteral("wifi_all.xml"));
    const QString fallback
        = wifibot ? QStringLiteral(TANDEM_SIM_IMAGE) : QStringLiteral(TANDEM_DEFAULT_IMAGE);
    window.openImage(images.isEmpty() ? fallback : images.first());

    const QString screenshot = parser.value(QStringLiteral("screenshot"));
    if (!screenshot.isEmpty()) {
        QObject::connect(&window, &tandem::MainWindow::detectionShown, &app, [&] {
            QTimer::singleShot(200, &app, [&] {
                const bool saved = window.grab().save(screenshot);
                QApplication::exit(saved ? 0 : 1);
            });
        });
    }
    return app.exec();
}
