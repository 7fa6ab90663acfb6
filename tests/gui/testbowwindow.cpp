// The window with a BoW detector (issue 16): File > Open Detector Model..., the windows drawn
// with their SVM scores, the SVM threshold's slider, a bad model refused, a BoW recording that
// replays with --check. A real model, trained here by tandem-cli on a small render.
#include <QAction>
#include <QApplication>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMenuBar>
#include <QMessageBox>
#include <QPointer>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>

#include "bow/bowmodel.h"
#include "cascadespanel.h"
#include "detection/viewclass.h"
#include "detectionview.h"
#include "evaluationpanel.h"
#include "imagetablepanel.h"
#include "liverun.h"
#include "mainwindow.h"
#include "testsupport.h"
#include "thresholdspanel.h"
#include "video/replaysource.h"
#include "video/sessionformat.h"

using namespace tandem;

namespace {

test::ProcessRun cli(const QStringList& args)
{
    return test::runProcess(QStringLiteral(TANDEM_CLI), args, 600000);
}

/** The File menu's action named @p text (without its '&'). */
QAction* fileAction(MainWindow& window, const QString& text)
{
    for (QAction* menu : window.menuBar()->actions()) {
        if (!menu->menu()) {
            continue;
        }
        for (QAction* a : menu->menu()->actions()) {
            if (a->text().remove(QLatin1Char('&')) == text) {
                return a;
            }
        }
    }
    return nullptr;
}

} // namespace

class TestBowWindow : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_model;
    QString m_image; ///< a render with the leader in it

    QString path(const char* name) const { return m_dir.filePath(QString::fromLatin1(name)); }

    /** Opens the model and the leader image; waits for the first BoW detection. */
    bool showModelOnImage(MainWindow& window)
    {
        QSignalSpy shown(&window, &MainWindow::detectionShown);
        if (!window.openImage(m_image) || !window.openDetectorModel(m_model)) {
            return false;
        }
        // The detection of the model, not the cascades' one that may still come in.
        return QTest::qWaitFor(
            [&] {
                return !window.isBusy() && window.lastDetection()
                    && window.lastDetection()->cascades.size() == 1;
            },
            120000);
    }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        QSettings().clear();
        const test::ProcessRun render
            = cli({QStringLiteral("render"), QStringLiteral("--out"), path("renders"),
                QStringLiteral("--count"), QStringLiteral("60"), QStringLiteral("--seed"),
                QStringLiteral("5"), QStringLiteral("--leader-free"), QStringLiteral("0.3")});
        QVERIFY2(render.exitCode == 0, qPrintable(render.err));
        m_model = path("model.yml");
        const test::ProcessRun train = cli({QStringLiteral("train-bow"),
            QStringLiteral("--dataset"), path("renders/dataset.xml"), QStringLiteral("--out"),
            m_model, QStringLiteral("--dictionary-size"), QStringLiteral("50")});
        QVERIFY2(train.exitCode == 0, qPrintable(train.err + train.out));
        // An image the model finds the leader in (each detected on its own, as the still view
        // does): the slider's test needs windows above the model's threshold.
        const test::ProcessRun detect
            = cli({QStringLiteral("detect"), QStringLiteral("--detector"), QStringLiteral("bow"),
                QStringLiteral("--model"), m_model, QStringLiteral("--no-tracking"),
                QStringLiteral("--format"), QStringLiteral("json"), path("renders/images")});
        QVERIFY2(detect.exitCode == 0, qPrintable(detect.err));
        for (const QString& line : detect.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts)) {
            const QJsonObject frame = QJsonDocument::fromJson(line.toUtf8()).object();
            if (frame.value(QStringLiteral("decision"))
                    .toObject()
                    .value(QStringLiteral("hit"))
                    .toBool()) {
                m_image
                    = QDir(path("renders/images"))
                          .filePath(
                              QFileInfo(frame.value(QStringLiteral("file")).toString()).fileName());
                break;
            }
        }
        QVERIFY2(!m_image.isEmpty(), "the model finds the leader in none of the renders");
    }

    void theMenuOpensAModelAndTheWindowsShowTheirScores()
    {
        MainWindow window;
        window.resize(1400, 900);
        window.show();
        QVERIFY(window.setCascades(test::shippedCascades()));
        QAction* open = fileAction(window, QStringLiteral("Open Detector Model..."));
        QVERIFY(open);
        QVERIFY(showModelOnImage(window));

        // One detector spec, the model's, for every run and dock.
        QCOMPARE(window.detectorSpec().bowModel, QFileInfo(m_model).absoluteFilePath());
        QVERIFY(window.cascadeFiles().isEmpty());
        const FrameDetection& d = *window.lastDetection();
        const CascadeDetection& c = d.cascades.front();
        QVERIFY(!c.rawHits.empty());
        QCOMPARE(c.scores.size(), c.rawHits.size());
        QVERIFY(d.decision.hit);
        QVERIFY(c.score);
        // Every window drawn with its score, two decimals; the representative's in bold.
        const std::vector<ScoreLabel> labels = window.view()->scoreLabels();
        QVERIFY(!labels.empty());
        int representatives = 0;
        for (const ScoreLabel& l : labels) {
            if (l.representative) {
                ++representatives;
                QCOMPARE(l.window, *c.representative);
                QCOMPARE(l.text, QString::number(*c.score, 'f', 2));
                continue;
            }
            const auto it = std::find(c.rawHits.begin(), c.rawHits.end(), l.window);
            QVERIFY(it != c.rawHits.end());
            QCOMPARE(l.text, QString::number(c.scores[size_t(it - c.rawHits.begin())], 'f', 2));
        }
        QCOMPARE(representatives, 1);
        // The labels are painted: a grab with them differs from one without the raw hits'.
        const QImage with = window.view()->grab().toImage();
        window.view()->setShowRawHits(false);
        window.view()->setShowRepresentatives(false);
        QVERIFY(window.view()->scoreLabels().empty());
        QVERIFY(window.view()->grab().toImage() != with);
        window.view()->setShowRawHits(true);
        window.view()->setShowRepresentatives(true);

        // The Cascades dock names the model; the Thresholds dock has its SVM threshold.
        const QString about = window.cascadesPanel()->modelDescription();
        QVERIFY2(about.contains(QFileInfo(m_model).fileName()), qPrintable(about));
        QVERIFY2(about.contains(fileSha256(m_model)), qPrintable(about));
        QVERIFY2(about.contains(QStringLiteral("50 visual words")), qPrintable(about));
        ThresholdsPanel* t = window.thresholdsPanel();
        QVERIFY(t->hasScoreThreshold());
        QVERIFY(t->scoreThresholdSlider()->isVisibleTo(t));
        QString error;
        const auto model = BowModel::load(m_model, &error);
        QVERIFY2(model, qPrintable(error));
        QCOMPARE(t->scoreThresholdSpin()->value(), model->scoreThreshold);
        QVERIFY(!t->scaleStepSpin()->isEnabled()); // cascade-only
        // The thesis's decision: any window above the threshold.
        QCOMPARE(window.decisionOptions().minNeighbours, 0);
        QCOMPARE(window.decisionOptions().minPercentage, 0.0);

        // Cascades again: the model's controls go, the cascades' thresholds come back.
        QVERIFY(window.setCascades(test::shippedCascades()));
        QVERIFY(window.detectorSpec().bowModel.isEmpty());
        QCOMPARE(window.cascadeFiles().size(), 5);
        QVERIFY(!t->hasScoreThreshold());
        QVERIFY(!t->scoreThresholdSlider()->isVisibleTo(t));
        QVERIFY(t->scaleStepSpin()->isEnabled());
        QCOMPARE(window.decisionOptions(), DecisionOptions{});
        QVERIFY(window.cascadesPanel()->modelDescription().isEmpty());
        QVERIFY(!window.searchOptions().scoreThreshold);
    }

    void theSliderChangesWhatIsDecided()
    {
        MainWindow window;
        window.show();
        QVERIFY(window.setCascades(test::shippedCascades()));
        QVERIFY(showModelOnImage(window));
        const CascadeDetection first = window.lastDetection()->cascades.front();
        QVERIFY(first.score);
        const double best = *std::max_element(first.scores.begin(), first.scores.end());
        QSlider* slider = window.thresholdsPanel()->scoreThresholdSlider();
        QSignalSpy shown(&window, &MainWindow::detectionShown);
        // Above the best window: nothing is a candidate, no hit (a new detection at once).
        slider->setValue(int(std::ceil(best * 100)) + 5);
        QCOMPARE(*window.searchOptions().scoreThreshold, slider->value() / 100.0);
        QTRY_VERIFY_WITH_TIMEOUT(!window.isBusy() && window.lastDetection()
                && window.lastDetection()->cascades.front().rawHits.empty(),
            120000);
        QVERIFY(!window.lastDetection()->decision.hit);
        QVERIFY(window.view()->scoreLabels().empty());
        // Just below it: the best window alone, a hit again.
        slider->setValue(int(std::floor(best * 100)) - 1);
        QTRY_VERIFY_WITH_TIMEOUT(!window.isBusy() && window.lastDetection()
                && !window.lastDetection()->cascades.front().rawHits.empty(),
            120000);
        QVERIFY(window.lastDetection()->decision.hit);
        const CascadeDetection& again = window.lastDetection()->cascades.front();
        QVERIFY(again.rawHits.size() <= first.rawHits.size());
        for (double s : again.scores) {
            QVERIFY(s > slider->value() / 100.0);
        }
        QVERIFY(shown.count() >= 2);
    }

    void aBadModelIsRefusedAndTheCascadesStay()
    {
        MainWindow window;
        window.show();
        QVERIFY(window.setCascades(test::shippedCascades()));
        const QStringList before = window.cascadeFiles();
        const QString bad = path("bad.yml");
        QFile file(bad);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("%YAML:1.0\nnot: a model\n");
        file.close();
        QVERIFY(!window.openDetectorModel(bad));
        // Told in a box naming the file and why (the factory's error), the window going on.
        QMessageBox* box = nullptr;
        QTRY_VERIFY((box = window.findChild<QMessageBox*>()) != nullptr);
        QVERIFY2(box->text().contains(bad), qPrintable(box->text()));
        QStringList errors;
        QVERIFY(!loadDetectorKind(DetectorSpec{{}, {}, bad, {}}, &errors));
        QVERIFY(!errors.isEmpty());
        QVERIFY2(box->text().contains(errors.first()), qPrintable(box->text()));
        QPointer<QMessageBox> closed(box);
        box->close();
        QTRY_VERIFY(!closed); // it goes once read
        QCOMPARE(window.cascadeFiles(), before);
        QVERIFY(window.detectorSpec().bowModel.isEmpty());
        QVERIFY(!window.thresholdsPanel()->hasScoreThreshold());
        QCOMPARE(window.cascadesPanel()->modelDescription(), QString());
        // A missing file too.
        QVERIFY(!window.openDetectorModel(path("missing.yml")));
        QTRY_VERIFY((box = window.findChild<QMessageBox*>()) != nullptr);
        QVERIFY2(box->text().contains(path("missing.yml")), qPrintable(box->text()));
        closed = box;
        box->close();
        QTRY_VERIFY(!closed);
        QCOMPARE(window.cascadeFiles(), before);
        // With a model in use, a bad one leaves it in use.
        QVERIFY(window.openDetectorModel(m_model));
        QVERIFY(!window.openDetectorModel(bad));
        QCOMPARE(window.detectorSpec().bowModel, QFileInfo(m_model).absoluteFilePath());
        QVERIFY(window.thresholdsPanel()->hasScoreThreshold());
        QVERIFY(!window.cascadesPanel()->modelDescription().isEmpty());
        QTRY_VERIFY((box = window.findChild<QMessageBox*>()) != nullptr);
        box->close();
    }

    void theDocksAndTheSimulationDetectWithTheModel()
    {
        MainWindow window;
        window.show();
        QVERIFY(window.setCascades(test::shippedCascades()));
        QVERIFY(window.openDetectorModel(m_model));
        const QStringList model{QFileInfo(m_model).completeBaseName()};
        // Folder into Table: one column, the model's.
        QSignalSpy table(window.imageTable(), &ImageTablePanel::finished);
        QVERIFY(window.openImages({m_image, path("renders/images/000000.png")}));
        QTRY_VERIFY_WITH_TIMEOUT(table.count() == 1, 120000);
        QVERIFY(table.first().first().toBool());
        QCOMPARE(window.imageTable()->table().cascades, model);
        QVERIFY(window.imageTable()->table().rows.front().decision.hit); // as detect found
        // The Evaluation dock: the dataset against the model.
        QSignalSpy evaluated(window.evaluationPanel(), &EvaluationPanel::finished);
        window.evaluationPanel()->setDataset(path("renders/dataset.xml"));
        QTRY_VERIFY_WITH_TIMEOUT(evaluated.count() == 1, 240000);
        QVERIFY(evaluated.first().first().toBool());
        QCOMPARE(window.evaluationPanel()->evaluation()->cascadeNames(), model);
        // The simulated world's follower detects with it too.
        QString error;
        const auto world = test::simulatedWorld(600, &error);
        QVERIFY2(world, qPrintable(error));
        window.setSimulationOptions(*world);
        QVERIFY(window.startSimulation());
        QTRY_VERIFY_WITH_TIMEOUT(window.liveStats().frames >= 3, 120000);
        QVERIFY(window.lastDetection());
        QCOMPARE(int(window.lastDetection()->cascades.size()), 1);
        window.stopLive();
    }

    void aBowRecordingReplaysWithCheck()
    {
        // The renders through the window's BoW model, recorded with the SVM threshold moved on
        // the way: settings.json names the model, the telemetry the change, replay matches.
        QTemporaryDir parent;
        MainWindow window;
        window.show();
        QVERIFY(window.setCascades(test::shippedCascades()));
        QVERIFY(window.openDetectorModel(m_model));
        QVERIFY(window.openSource(path("renders/images")));
        QTRY_VERIFY_WITH_TIMEOUT(window.liveRun()->produced() >= 2, 60000);
        const QString dir = window.startRecording(parent.path());
        QVERIFY(!dir.isEmpty());
        const int produced = window.liveRun()->produced();
        QTRY_VERIFY_WITH_TIMEOUT(window.liveRun()->produced() >= produced + 4, 120000);
        QSlider* slider = window.thresholdsPanel()->scoreThresholdSlider();
        slider->setValue(slider->value() + 30);
        QTRY_VERIFY_WITH_TIMEOUT(window.liveRun()->produced() >= produced + 8, 120000);
        QVERIFY(window.stopRecording());
        window.stopLive();

        QString error;
        const auto settings
            = loadSessionSettings(QDir(dir).filePath(QStringLiteral("settings.json")), &error);
        QVERIFY2(settings, qPrintable(error));
        QCOMPARE(settings->bowModel, QFileInfo(m_model).absoluteFilePath());
        QCOMPARE(settings->bowModelSha256, fileSha256(m_model));
        QVERIFY(settings->cascadeFiles.isEmpty());
        QVERIFY(settings->search.scoreThreshold);
        const auto replay = ReplaySource::open(dir, &error);
        QVERIFY2(replay, qPrintable(error));
        int changes = 0;
        for (const TelemetryRow& row : replay->rows()) {
            if (row.settingsChange) {
                ++changes;
                QVERIFY(row.settingsChange->search.scoreThreshold);
                QCOMPARE(*row.settingsChange->search.scoreThreshold, slider->value() / 100.0);
            }
        }
        QCOMPARE(changes, 1);
        const test::ProcessRun run
            = cli({QStringLiteral("replay"), dir, QStringLiteral("--check")});
        QVERIFY2(run.exitCode == 0, qPrintable(run.err + run.out));
        QVERIFY2(run.out.contains(QStringLiteral("matched=")), qPrintable(run.out));
        // A replay with another threshold would not match: the check can fail.
        QVERIFY(settings->search.scoreThreshold);
        SessionSettings other = *settings;
        other.search.scoreThreshold = *settings->search.scoreThreshold + 5.0;
        QVERIFY(saveSessionSettings(
            QDir(dir).filePath(QStringLiteral("settings.json")), other, &error));
        const test::ProcessRun mismatch
            = cli({QStringLiteral("replay"), dir, QStringLiteral("--check")});
        QCOMPARE(mismatch.exitCode, 1);
        QVERIFY2(mismatch.err.contains(QStringLiteral("first mismatch")), qPrintable(mismatch.err));
    }
};

QTEST_MAIN(TestBowWindow)
#include "testbowwindow.moc"
