#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include "detection/detectorfactory.h"
#include "sim/simsession.h"
#include "sim/simulatedsource.h"
#include "testsupport.h"
#include "video/framesource.h"
#include "video/replaysource.h"
#include "video/sessiondetector.h"
#include "video/sessionrecorder.h"

using namespace tandem;

namespace {

SessionSettings someSettings()
{
    SessionSettings s;
    s.source = QStringLiteral("test");
    s.cascadeFiles << QStringLiteral(TANDEM_CASCADES_DIR "/wifi_all.xml");
    s.cascadeSha256 << fileSha256(s.cascadeFiles.first());
    s.search.minSize = {50, 22};
    s.decision.minPercentage = 42.5;
    s.fps = 15;
    return s;
}

// A row whose fields all differ from the defaults, so that a lost field shows.
TelemetryRow someRow(int step)
{
    TelemetryRow r;
    r.tS = step * 0.05;
    r.step = step;
    r.frameTimeS = r.tS - 0.25;
    r.leftCommand = -17 + step;
    r.rightCommand = 23;
    r.leftOdometry = 100000 + step;
    r.rightOdometry = -5;
    TelemetryDetection d;
    d.search = QStringLiteral("tracking");
    d.selected = 2;
    d.hit = true;
    d.viewClass = QStringLiteral("side");
    d.window = cv::Rect(10 + step, 20, 133, 58);
    d.cascadeHits = {{12, 7}, {0, 0}, {31, 30}, {1, 1}, {4, 2}};
    r.detection = d;
    r.rawDistanceCm = 161.25;
    r.ekfDistanceCm = 159.5;
    r.ekfOffsetCm = -3.125;
    r.trueDistanceCm = 160;
    r.trueOffsetCm = -2.5;
    return r;
}

// Renders of the simulated camera: real frames, every one different.
std::vector<cv::Mat> simFrames(int count)
{
    SimSession session{SimSession::Options{}};
    SimulatedSource source(session);
    std::vector<cv::Mat> frames;
    Frame frame;
    for (int i = 0; i < count; ++i) {
        source.read(frame);
        frames.push_back(frame.image.clone());
    }
    return frames;
}

QString record(const QString& dir, const std::vector<cv::Mat>& frames,
    const SessionSettings& settings = someSettings())
{
    QString error;
    auto recorder = SessionRecorder::create(dir, settings, &error);
    if (!recorder) {
        return error;
    }
    for (int i = 0; i < int(frames.size()); ++i) {
        if (i % 3 == 1 && !recorder->addRow(someRow(2 * i))) {
            return recorder->errorString();
        }
        if (!recorder->addFrame(frames[i], someRow(2 * i + 1))) {
            return recorder->errorString();
        }
    }
    return recorder->close() ? QString() : recorder->errorString();
}

bool same(const cv::Mat& a, const cv::Mat& b)
{
    return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

/** Rewrites the text file @p path as @p edit gives it. */
void rewriteFile(const QString& path, const std::function<QString(QString)>& edit)
{
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(file.readAll());
    file.close();
    QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
    file.write(edit(text).toUtf8());
}

void rewriteLine(const QString& path, int lineNumber, const std::function<QString(QString)>& edit)
{
    rewriteFile(path, [&](const QString& text) {
        QStringList lines = text.split(QLatin1Char('\n'));
        lines[lineNumber - 1] = edit(lines[lineNumber - 1]);
        return lines.join(QLatin1Char('\n'));
    });
}

/** Takes @p field out of @p dir's settings.json, as a session recorded before it existed. */
void removeFromSettings(const QString& dir, const QString& field)
{
    const QRegularExpression pattern(field);
    bool found = false;
    rewriteFile(QDir(dir).filePath(QStringLiteral("settings.json")), [&](QString text) {
        found = text.contains(pattern);
        return text.remove(pattern);
    });
    QVERIFY2(found, qPrintable(field));
}

} // namespace

class TestSession : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void framesAreStoredBitExact()
    {
        // Noise (the worst case for any codec), a photograph, renders, a grey-level ramp.
        std::vector<cv::Mat> frames = simFrames(3);
        cv::Mat noise(480, 640, CV_8UC3);
        cv::RNG(7).fill(noise, cv::RNG::UNIFORM, 0, 256);
        frames.push_back(noise);
        cv::Mat photo;
        cv::resize(test::readImage(QStringLiteral("messi5.jpg")), photo, {640, 480});
        frames.push_back(photo);
        cv::Mat ramp(480, 640, CV_8UC3);
        for (int y = 0; y < ramp.rows; ++y) {
            for (int x = 0; x < ramp.cols; ++x) {
                ramp.at<cv::Vec3b>(y, x) = cv::Vec3b(x % 256, y % 256, (x + y) % 256);
            }
        }
        frames.push_back(ramp);

        QTemporaryDir dir;
        const QString problem = record(dir.path(), frames);
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
        const QString video = dir.filePath(QLatin1String(session::kFramesFile));
        QVERIFY(QFile::exists(video));
        QVERIFY(!QFile::exists(dir.filePath(QLatin1String(session::kFramesPartFile))));
        QVERIFY(!QFile::exists(dir.filePath(QLatin1String(session::kTelemetryPartFile))));

        // Straight through OpenCV: FFV1, and every pixel as written.
        cv::VideoCapture capture(QFile::encodeName(video).toStdString(), cv::CAP_FFMPEG);
        QVERIFY(capture.isOpened());
        QCOMPARE(
            int(capture.get(cv::CAP_PROP_FOURCC)), cv::VideoWriter::fourcc('F', 'F', 'V', '1'));
        for (const cv::Mat& expected : frames) {
            cv::Mat decoded;
            QVERIFY(capture.read(decoded));
            QVERIFY(same(decoded, expected));
        }

        // Through the replay, with each frame's row.
        QString error;
        auto replay = ReplaySource::open(dir.path(), &error);
        QVERIFY2(replay, qPrintable(error));
        QCOMPARE(replay->frameCount(), int(frames.size()));
        Frame frame;
        for (int i = 0; i < int(frames.size()); ++i) {
            QVERIFY2(replay->read(frame), qPrintable(replay->errorString()));
            QCOMPARE(frame.index, i);
            QVERIFY(same(frame.image, frames[i]));
            QCOMPARE(replay->row()->frame, i);
            QCOMPARE(replay->row()->frameHash, frameHash(frames[i]));
            QCOMPARE(replay->row()->step, 2 * i + 1);
        }
        QVERIFY(!replay->read(frame));
        QVERIFY(replay->errorString().isEmpty());
    }

    void telemetryAndSettingsRoundTrip()
    {
        QTemporaryDir dir;
        const auto frames = simFrames(4);
        const QString problem = record(dir.path(), frames);
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
        QString error;
        auto replay = ReplaySource::open(dir.path(), &error);
        QVERIFY2(replay, qPrintable(error));
        // 4 frames, and a frameless step before frames 1 (i % 3 == 1).
        QCOMPARE(int(replay->rows().size()), 5);
        const TelemetryRow& r = replay->rowOfFrame(2);
        TelemetryRow expected = someRow(5);
        expected.frame = 2;
        expected.frameHash = frameHash(frames[2]);
        QCOMPARE(formatTelemetryRow(r), formatTelemetryRow(expected));
        QVERIFY(r.detection == expected.detection);
        QCOMPARE(r.leftOdometry, std::int64_t(100005));
        QVERIFY(!r.rawOffsetCm);
        QCOMPARE(*r.ekfOffsetCm, -3.125);
        const TelemetryRow& frameless = replay->rows()[1];
        QCOMPARE(frameless.frame, -1);
        QVERIFY(!frameless.detection);
        QCOMPARE(frameless.step, 2);

        const SessionSettings& s = replay->settings();
        QCOMPARE(s.search.scaleFactor, 1.0 / 0.95); // exactly: the detector must search alike
        QCOMPARE(s.search.minSize, cv::Size(50, 22));
        QCOMPARE(s.decision.minPercentage, 42.5);
        QCOMPARE(s.cascadeFiles, someSettings().cascadeFiles);
        QCOMPARE(s.cascadeSha256.first().size(), 64);
    }

    void settingsChangesRoundTrip()
    {
        QTemporaryDir dir;
        const auto frames = simFrames(3);
        QString error;
        auto recorder = SessionRecorder::create(dir.path(), someSettings(), &error);
        QVERIFY2(recorder, qPrintable(error));
        DetectionOptions changed{someSettings().search, someSettings().decision};
        changed.search.scaleFactor = 1.0 / 0.9; // not short in decimal: must come back exact
        changed.search.tracking = false;
        changed.search.maxSize = {400, 176};
        changed.decision.minNeighbours = 7;
        QVERIFY(someSettings().decision.historyCount == HistoryCount::Detected);
        changed.decision.historyCount = HistoryCount::Selected; // a word, not a number
        QVERIFY(recorder->addFrame(frames[0], someRow(0)));
        recorder->noteSettingsChange(changed);
        QVERIFY(recorder->addRow(someRow(1))); // a frameless row does not take it
        QVERIFY(recorder->addFrame(frames[1], someRow(2)));
        QVERIFY(recorder->addFrame(frames[2], someRow(3)));
        QVERIFY(recorder->close());
        auto replay = ReplaySource::open(dir.path(), &error);
        QVERIFY2(replay, qPrintable(error));
        QVERIFY(!replay->rowOfFrame(0).settingsChange);
        QVERIFY(!replay->rows()[1].settingsChange);
        QVERIFY(replay->rowOfFrame(1).settingsChange);
        QVERIFY(*replay->rowOfFrame(1).settingsChange == changed);
        QVERIFY(!replay->rowOfFrame(2).settingsChange);

        // A recording made before the column existed is still read.
        const QString telemetry = dir.filePath(QStringLiteral("telemetry.csv"));
        QFile file(telemetry);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QStringList lines = QString::fromUtf8(file.readAll()).split(QLatin1Char('\n'));
        file.close();
        for (QString& line : lines) {
            if (!line.isEmpty()) {
                line.truncate(line.lastIndexOf(QLatin1Char(',')));
            }
        }
        QCOMPARE(lines.first(), telemetryHeaderWithoutSettings());
        QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
        file.write(lines.join(QLatin1Char('\n')).toUtf8());
        file.close();
        replay = ReplaySource::open(dir.path(), &error);
        QVERIFY2(replay, qPrintable(error));
        QCOMPARE(replay->frameCount(), 3);
        QVERIFY(!replay->rowOfFrame(1).settingsChange);
    }

    void historyCountOfOlderSessions()
    {
        // Sessions recorded before decision.history_count counted the frames of selection.
        QTemporaryDir dir;
        const QString problem = record(dir.path(), simFrames(2));
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
        QString error;
        auto replay = ReplaySource::open(dir.path(), &error);
        QVERIFY2(replay, qPrintable(error));
        QVERIFY(replay->settings().decision.historyCount == HistoryCount::Detected);
        removeFromSettings(dir.path(), QStringLiteral("\"history_count\": *\"detected\",?"));
        replay = ReplaySource::open(dir.path(), &error);
        QVERIFY2(replay, qPrintable(error));
        QVERIFY(replay->settings().decision.historyCount == HistoryCount::Selected);
    }

    void autoGainOfOlderSessions()
    {
        // search.auto_gain round-trips; sessions recorded before it detected without the gain.
        QTemporaryDir dir;
        SessionSettings settings = someSettings();
        settings.search.autoGain = true;
        const QString problem = record(dir.path(), simFrames(2), settings);
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
        QString error;
        auto replay = ReplaySource::open(dir.path(), &error);
        QVERIFY2(replay, qPrintable(error));
        QVERIFY(replay->settings().search.autoGain);
        removeFromSettings(dir.path(), QStringLiteral("\"auto_gain\": *true,?"));
        replay = ReplaySource::open(dir.path(), &error);
        QVERIFY2(replay, qPrintable(error));
        QVERIFY(!replay->settings().search.autoGain);
    }

    void seekStepAndPause()
    {
        QTemporaryDir dir;
        const auto frames = simFrames(70);
        const QString problem = record(dir.path(), frames);
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
        QString error;
        auto replay = ReplaySource::open(dir.path(), &error);
        QVERIFY2(replay, qPrintable(error));
        Frame frame;
        const auto expectFrame = [&](int index) {
            QCOMPARE(frame.index, index);
            QVERIFY(same(frame.image, frames[index]));
            QCOMPARE(replay->row()->frame, index);
            QCOMPARE(frame.timestampS, replay->rowOfFrame(index).tS);
        };

        QVERIFY(replay->read(frame));
        expectFrame(0);
        // Paused: the same frame again; step moves on anyway.
        replay->setPaused(true);
        QVERIFY(replay->read(frame));
        expectFrame(0);
        QVERIFY(replay->read(frame));
        expectFrame(0);
        QVERIFY(replay->step(frame));
        expectFrame(1);
        QVERIFY(replay->read(frame));
        expectFrame(1);
        // Seek while paused: the next read gives the frame sought, and then holds it.
        QVERIFY(replay->seek(60)); // far ahead: the container's seek
        QVERIFY(replay->read(frame));
        expectFrame(60);
        QVERIFY(replay->read(frame));
        expectFrame(60);
        QVERIFY(replay->seek(3)); // backwards
        QVERIFY(replay->read(frame));
        expectFrame(3);
        replay->setPaused(false);
        QVERIFY(replay->read(frame));
        expectFrame(4);
        QVERIFY(replay->seek(10)); // a little ahead: decoded forward
        QVERIFY(replay->read(frame));
        expectFrame(10);

        // By time: the last frame at or before it.
        const double t = replay->rowOfFrame(42).tS;
        QVERIFY(replay->seekToTime(t + 0.01));
        QVERIFY(replay->read(frame));
        expectFrame(42);
        QVERIFY(replay->seekToTime(-5));
        QVERIFY(replay->read(frame));
        expectFrame(0);
        QVERIFY(replay->seekToTime(1e9));
        QVERIFY(replay->read(frame));
        expectFrame(69);
        QVERIFY(!replay->read(frame));
        QVERIFY(replay->errorString().isEmpty());
        QVERIFY(!replay->seek(70));
        QVERIFY(!replay->seek(-1));
        QVERIFY(replay->seek(69));
        QVERIFY(replay->step(frame));
        expectFrame(69);
    }

    void openFrameSourceReplaysASessionFolder()
    {
        QTemporaryDir dir;
        const auto frames = simFrames(2);
        QVERIFY(record(dir.path(), frames).isEmpty());
        QString error;
        auto source = openFrameSource(dir.path(), &error);
        QVERIFY2(source, qPrintable(error));
        QVERIFY(dynamic_cast<ReplaySource*>(source.get()));
        Frame frame;
        QVERIFY(source->read(frame));
        QVERIFY(same(frame.image, frames[0]));
    }

    void recorderRefusesAnExistingSession()
    {
        QTemporaryDir dir;
        QVERIFY(record(dir.path(), simFrames(1)).isEmpty());
        QString error;
        QVERIFY(!SessionRecorder::create(dir.path(), someSettings(), &error));
        QVERIFY2(error.contains(QStringLiteral("already holds a recording")), qPrintable(error));
        QVERIFY2(error.contains(dir.path()), qPrintable(error));
    }

    void unfinishedRecordingIsNamed()
    {
        QTemporaryDir dir;
        QString error;
        {
            auto recorder = SessionRecorder::create(dir.path(), someSettings(), &error);
            QVERIFY2(recorder, qPrintable(error));
            QVERIFY(recorder->addFrame(simFrames(1)[0], someRow(0)));
            // Never closed: a crash, as far as the folder can tell.
        }
        QVERIFY(QFile::exists(dir.filePath(QLatin1String(session::kTelemetryPartFile))));
        QVERIFY(!ReplaySource::open(dir.path(), &error));
        QVERIFY2(error.contains(QStringLiteral("did not finish")), qPrintable(error));
        QVERIFY(ReplaySource::isSessionFolder(dir.path()));
        QVERIFY(!openFrameSource(dir.path(), &error));
        QVERIFY2(error.contains(QStringLiteral("telemetry.csv missing")), qPrintable(error));
    }

    void bowSettingsRoundTrip()
    {
        // A BoW recording: the model instead of cascades, its SVM threshold in the search
        // settings and in a settings change; a cascade recording keeps no score threshold.
        QTemporaryDir dir;
        SessionSettings s = someSettings();
        DetectorSpec spec;
        spec.bowModel = QStringLiteral(TANDEM_CASCADES_DIR "/wifi_all.xml"); // any file: a hash
        spec.bowScoreThreshold = -0.375;
        setSessionDetector(&s, spec);
        QVERIFY(s.cascadeFiles.isEmpty());
        QCOMPARE(s.bowModel, QFileInfo(spec.bowModel).absoluteFilePath());
        QCOMPARE(s.bowModelSha256, fileSha256(spec.bowModel));
        QCOMPARE(*s.search.scoreThreshold, -0.375);
        const QString path = dir.filePath(QStringLiteral("settings.json"));
        QString error;
        QVERIFY2(saveSessionSettings(path, s, &error), qPrintable(error));
        const auto back = loadSessionSettings(path, &error);
        QVERIFY2(back, qPrintable(error));
        QCOMPARE(back->bowModel, s.bowModel);
        QCOMPARE(back->bowModelSha256, s.bowModelSha256);
        QVERIFY(back->cascadeFiles.isEmpty());
        QVERIFY(back->search == s.search);

        const auto frames = simFrames(2);
        const QString rec = dir.filePath(QStringLiteral("rec"));
        auto recorder = SessionRecorder::create(rec, s, &error);
        QVERIFY2(recorder, qPrintable(error));
        DetectionOptions changed{s.search, s.decision};
        changed.search.scoreThreshold = 0.8125;
        QVERIFY(recorder->addFrame(frames[0], someRow(0)));
        recorder->noteSettingsChange(changed);
        QVERIFY(recorder->addFrame(frames[1], someRow(1)));
        QVERIFY(recorder->close());
        const auto replay = ReplaySource::open(rec, &error);
        QVERIFY2(replay, qPrintable(error));
        QVERIFY(replay->rowOfFrame(1).settingsChange);
        QCOMPARE(*replay->rowOfFrame(1).settingsChange->search.scoreThreshold, 0.8125);
        QVERIFY(*replay->rowOfFrame(1).settingsChange == changed);

        // Neither a model nor cascades: refused, naming the field.
        SessionSettings none = someSettings();
        none.cascadeFiles.clear();
        none.cascadeSha256.clear();
        QVERIFY(saveSessionSettings(path, none, &error));
        QVERIFY(!loadSessionSettings(path, &error));
        QVERIFY2(error.contains(QStringLiteral("field 'cascades'")), qPrintable(error));
        // Cascades: no score_threshold written, none read.
        SessionSettings cascades = someSettings();
        setSessionDetector(&cascades, DetectorSpec::ofCascades(cascades.cascadeFiles));
        QVERIFY(saveSessionSettings(path, cascades, &error));
        const auto old = loadSessionSettings(path, &error);
        QVERIFY2(old, qPrintable(error));
        QVERIFY(!old->search.scoreThreshold);
        QVERIFY(old->bowModel.isEmpty());
        QCOMPARE(old->cascadeFiles, someSettings().cascadeFiles);
    }

    void badSessionsAreNamed_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("line");
        QTest::addColumn<QString>("replacement"); // %1: the line as it was
        QTest::addColumn<QString>("problem");
        QTest::newRow("not a number") << "telemetry.csv" << 4 << "SECTION:5:abc"
                                      << "telemetry.csv line 4: field 'left_command': 'abc' is "
                                         "not a whole number";
        QTest::newRow("cut field") << "telemetry.csv" << 3 << "CHOP"
                                   << "telemetry.csv line 3: 24 fields, the header has 25";
        QTest::newRow("bad hash") << "telemetry.csv" << 2 << "SECTION:4:xyz"
                                  << "telemetry.csv line 2: field 'frame_hash': 'xyz' is not 16 "
                                     "hex digits";
        QTest::newRow("bad hits") << "telemetry.csv" << 5 << "SECTION:17:12-7"
                                  << "telemetry.csv line 5: field 'cascade_hits': '12-7' is not";
        QTest::newRow("bad class") << "telemetry.csv" << 5 << "SECTION:12:sideways"
                                   << "telemetry.csv line 5: field 'view_class': 'sideways'";
        QTest::newRow("frame order") << "telemetry.csv" << 5 << "SECTION:2:7"
                                     << "telemetry.csv line 5: field 'frame': 7, expected 2";
        QTest::newRow("header") << "telemetry.csv" << 1 << "SECTION:0:time"
                                << "telemetry.csv line 1: not the telemetry header";
        QTest::newRow("settings JSON") << "settings.json" << 3 << "REPLACE:nope"
                                       << "settings.json line 3: not valid JSON";
        QTest::newRow("settings field")
            << "settings.json" << 0 << "FIELD:\"scale_factor\":"
            << "settings.json: field 'search.scale_factor': missing or not a number";
        QTest::newRow("scale factor below 1")
            << "settings.json" << 0 << "VALUE:scale_factor:0.95"
            << "settings.json: field 'search.scale_factor': 0.95 is not above 1";
        QTest::newRow("neighbours out of int range")
            << "settings.json" << 0 << "VALUE:min_neighbours:1e10"
            << "settings.json: field 'decision.min_neighbours': 1e+10 is not at least 0 and at "
               "most 1e+06";
        QTest::newRow("history not whole")
            << "settings.json" << 0 << "VALUE:history_length:2.5"
            << "settings.json: field 'decision.history_length': missing or not a whole number";
        QTest::newRow("history count unknown")
            << "settings.json" << 0 << "VALUE:history_count:\"sometimes\""
            << "settings.json: field 'decision.history_count': missing or not 'detected' or "
               "'selected'";
        QTest::newRow("percentage above 100")
            << "settings.json" << 0 << "VALUE:min_percentage:150"
            << "settings.json: field 'decision.min_percentage': 150 is not at least 0 and at "
               "most 100";
        QTest::newRow("step out of int range")
            << "telemetry.csv" << 3 << "SECTION:1:99999999999"
            << "telemetry.csv line 3: field 'step': '99999999999' is not a whole number in range";
        QTest::newRow("settings change")
            << "telemetry.csv" << 3 << "SECTION:24:search.scale_factor=0.5"
            << "telemetry.csv line 3: field 'settings_change': "
               "'search.scale_factor=0.5' is not the detector's "
               "settings (field 'search.scale_factor': 0.5 is not "
               "above 1 and at most 10)";
        QTest::newRow("settings change pair") << "telemetry.csv" << 3 << "SECTION:24:tracking"
                                              << "'tracking' is not search.KEY=VALUE";
        QTest::newRow("time not finite") << "telemetry.csv" << 3 << "SECTION:0:nan"
                                         << "telemetry.csv line 3: field 't_s': 'nan' is not";
    }
    void badSessionsAreNamed()
    {
        QFETCH(QString, file);
        QFETCH(int, line);
        QFETCH(QString, replacement);
        QFETCH(QString, problem);
        QTemporaryDir dir;
        QVERIFY(record(dir.path(), simFrames(4)).isEmpty());
        const QString path = dir.filePath(file);
        if (replacement.startsWith(QLatin1String("FIELD:"))) {
            // Rename a key wherever it is.
            QFile f(path);
            QVERIFY(f.open(QIODevice::ReadOnly));
            QString text = QString::fromUtf8(f.readAll());
            f.close();
            QVERIFY(text.contains(replacement.mid(6)));
            text.replace(replacement.mid(6), QStringLiteral("\"scale\":"));
            QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
            f.write(text.toUtf8());
        } else if (replacement.startsWith(QLatin1String("VALUE:"))) {
            // A key's value replaced by another.
            const QStringList parts = replacement.split(QLatin1Char(':'));
            QFile f(path);
            QVERIFY(f.open(QIODevice::ReadOnly));
            QString text = QString::fromUtf8(f.readAll());
            f.close();
            const QRegularExpression value(
                QStringLiteral("\"%1\": *[^,\n}]+").arg(QRegularExpression::escape(parts[1])));
            QVERIFY(text.contains(value));
            text.replace(value, QStringLiteral("\"%1\": %2").arg(parts[1], parts[2]));
            QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
            f.write(text.toUtf8());
        } else {
            rewriteLine(path, line, [&](QString text) {
                if (replacement == QLatin1String("CHOP")) {
                    return text.left(text.lastIndexOf(QLatin1Char(',')));
                }
                if (replacement.startsWith(QLatin1String("REPLACE:"))) {
                    return replacement.mid(8);
                }
                const QStringList parts = replacement.split(QLatin1Char(':'));
                QStringList fields = text.split(QLatin1Char(','));
                fields[parts[1].toInt()] = parts[2];
                return fields.join(QLatin1Char(','));
            });
        }
        QString error;
        QVERIFY(!ReplaySource::open(dir.path(), &error));
        QVERIFY2(error.contains(dir.filePath(file)), qPrintable(error));
        QVERIFY2(error.contains(problem), qPrintable(error));
    }

    void missingOrForeignFramesAreNamed()
    {
        QTemporaryDir dir;
        QVERIFY(record(dir.path(), simFrames(3)).isEmpty());
        const QString video = dir.filePath(QLatin1String(session::kFramesFile));
        QString error;

        // Another video in its place: as many frames, other pixels.
        QTemporaryDir other;
        auto frames = simFrames(4);
        frames.erase(frames.begin());
        QVERIFY(record(other.path(), frames).isEmpty());
        QVERIFY(QFile::remove(video));
        QVERIFY(QFile::copy(other.filePath(QLatin1String(session::kFramesFile)), video));
        auto replay = ReplaySource::open(dir.path(), &error);
        QVERIFY2(replay, qPrintable(error));
        Frame frame;
        QVERIFY(!replay->read(frame));
        QVERIFY2(replay->errorString().contains(QStringLiteral("frame 0 is not the recorded one")),
            qPrintable(replay->errorString()));

        // Fewer frames than the telemetry names.
        QTemporaryDir shorter;
        QVERIFY(record(shorter.path(), simFrames(2)).isEmpty());
        QVERIFY(QFile::remove(video));
        QVERIFY(QFile::copy(shorter.filePath(QLatin1String(session::kFramesFile)), video));
        QVERIFY(!ReplaySource::open(dir.path(), &error));
        QVERIFY2(error.contains(QStringLiteral("holds 2 frames")), qPrintable(error));

        QVERIFY(QFile::remove(video));
        QVERIFY(!ReplaySource::open(dir.path(), &error));
        QVERIFY2(error.contains(video), qPrintable(error));
        QVERIFY2(error.contains(QStringLiteral("missing")), qPrintable(error));
    }
};

QTEST_APPLESS_MAIN(TestSession)
#include "testsession.moc"
