#include <QAction>
#include <QCheckBox>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QSignalSpy>
#include <QSlider>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include "detection/cascadebank.h"
#include "evaluation/datasetevaluation.h"
#include "annotationeditor.h"
#include "evaluationpanel.h"
#include "mainwindow.h"
#include "prcurveplot.h"
#include "sim/datasetrenderer.h"
#include "testsupport.h"

using namespace tandem;

namespace {

QStringList shippedCascades()
{
    CascadeBank bank;
    bank.loadDirectory(QStringLiteral(TANDEM_CASCADES_DIR));
    QStringList files;
    for (int i = 0; i < bank.size(); ++i) {
        files << bank.info(i).path;
    }
    return files;
}

} // namespace

class TestEvaluationPanel : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_dataset;

private Q_SLOTS:
    void initTestCase()
    {
        RenderDatasetOptions render;
        render.outDir = m_dir.filePath(QStringLiteral("set"));
        // The README's screenshot takes a larger set than the test needs.
        render.count = qEnvironmentVariableIsSet("TANDEM_EVALUATION_SCREENSHOT") ? 60 : 12;
        render.seed = 4;
        render.leaderFree = 0.25;
        QString error;
        QVERIFY2(renderDataset(render, &error, {}), qPrintable(error));
        m_dataset = QDir(render.outDir).filePath(QStringLiteral("dataset.xml"));
    }

    void followsTheSlidersWithoutDetectingAgain()
    {
        MainWindow window;
        window.resize(1200, 800);
        window.show();
        QVERIFY(window.setCascades(shippedCascades()));
        EvaluationPanel* panel = window.evaluationPanel();
        QVERIFY(panel);
        window.minPercentageSlider()->setValue(0); // each frame decides on its own
        QSignalSpy finished(panel, &EvaluationPanel::finished);
        QSignalSpy curve(panel, &EvaluationPanel::curveReady);
        panel->setDataset(m_dataset);
        QVERIFY(panel->isBusy());
        QVERIFY(finished.wait(300000));
        QVERIFY(curve.count() == 1 || curve.wait(60000));
        QCOMPARE(finished.first().first().toBool(), true);
        QCOMPARE(panel->detectionRuns(), 1);

        // The dock's counts are the core's for the same cascades, search and thresholds.
        SearchOptions search = window.searchOptions();
        search.tracking = false;
        DatasetEvaluationOptions options;
        options.search = search;
        options.decision = window.decisionOptions();
        CascadeBank bank;
        bank.load(shippedCascades());
        QString error;
        const auto core = DatasetEvaluation::run(m_dataset, std::move(bank), options, &error);
        QVERIFY2(core, qPrintable(error));
        const DatasetScore expected = core->score(window.decisionOptions());
        QVERIFY(panel->score().counts == expected.counts);
        QVERIFY(panel->score().perCascade == expected.perCascade);
        const DetectionCounts& c = expected.counts;
        QVERIFY2(
            panel->countsLabel()->text().startsWith(QStringLiteral("TP %1, FP %2, FN %3, TN %4")
                                                        .arg(c.truePositives)
                                                        .arg(c.falsePositives)
                                                        .arg(c.falseNegatives)
                                                        .arg(c.trueNegatives)),
            qPrintable(panel->countsLabel()->text()));
        QCOMPARE(panel->cascadeTable()->rowCount(), 5);
        QCOMPARE(panel->cascadeTable()->item(0, 1)->text(),
            QString::number(expected.perCascade[0].truePositives));
        QCOMPARE(panel->errorList()->rowCount(), int(expected.errorFrames().size()));

        // The PR curve: one point per min_neighbours from 0 to the most neighbours seen + 1,
        // the current one marked.
        const auto points = panel->prCurve()->curvePoints();
        QCOMPARE(int(points.size()), std::min(core->maxNeighbours() + 1, 200) + 1);
        const int current = window.decisionOptions().minNeighbours;
        QCOMPARE(points[current].x(), c.recall());
        QCOMPARE(points[current].y(), c.precision());
        QVERIFY(panel->prCurve()->currentPoint());
        QCOMPARE(panel->prCurve()->currentPoint()->x(), c.recall());

        // TANDEM_EVALUATION_SCREENSHOT=FILE saves the window here (the README's picture).
        if (const QString shot = qEnvironmentVariable("TANDEM_EVALUATION_SCREENSHOT");
            !shot.isEmpty()) {
            auto* dock = qobject_cast<QDockWidget*>(panel->parentWidget());
            QVERIFY(dock);
            window.resize(1500, 1000);
            for (QDockWidget* other : window.findChildren<QDockWidget*>()) {
                if (other != dock && window.dockWidgetArea(other) == Qt::BottomDockWidgetArea) {
                    other->hide();
                }
            }
            dock->show();
            window.resizeDocks({dock}, {560}, Qt::Vertical);
            // The first frame in error open in the view, with its decision line.
            QSignalSpy shown(&window, &MainWindow::detectionShown);
            panel->showNextError();
            QVERIFY(shown.wait(60000));
            QTest::qWait(300);
            QVERIFY(window.grab().save(shot));
        }

        // Moving the slider re-decides from the kept votes: new counts, no new detection.
        int moved = -1;
        for (int n = 0; n <= 40 && moved < 0; ++n) {
            DecisionOptions o = window.decisionOptions();
            o.minNeighbours = n;
            if (!(core->score(o).counts == c)) {
                moved = n;
            }
        }
        QVERIFY(moved >= 0);
        window.minNeighboursSlider()->setValue(moved);
        QCOMPARE(window.decisionOptions().minNeighbours, moved);
        QVERIFY(!panel->isBusy());
        QCOMPARE(panel->detectionRuns(), 1);
        QVERIFY(panel->score().counts == core->score(window.decisionOptions()).counts);
        QVERIFY(!(panel->score().counts == c));
        QCOMPARE(panel->prCurve()->currentPoint()->x(), panel->score().counts.recall());
        QCOMPARE(panel->prCurve()->curvePoints().size(), points.size());
        QTest::qWait(100);
        QCOMPARE(curve.count(), 1); // min_neighbours moves only the point: the same sweep

        // Above every count every leader is missed: a frame in error to click.
        window.minNeighboursSlider()->setValue(200);
        QVERIFY(panel->errorList()->rowCount() > 0);
        QCOMPARE(panel->errorList()->rowCount(), int(panel->score().errorFrames().size()));
        const int first = panel->score().errorFrames().front();
        QSignalSpy activated(panel, &EvaluationPanel::frameActivated);
        QTableWidget* list = panel->errorList();
        QTest::mouseClick(
            list->viewport(), Qt::LeftButton, {}, list->visualItemRect(list->item(0, 1)).center());
        QCOMPARE(activated.count(), 1);
        QCOMPARE(activated.first().at(0).toInt(), first);
        const QString path = core->truth()[size_t(first)].path;
        QCOMPARE(activated.first().at(1).toString(), path);
        // The window opened it as the still image.
        QVERIFY2(window.windowTitle().contains(QFileInfo(path).fileName()),
            qPrintable(window.windowTitle()));
        QCOMPARE(panel->detectionRuns(), 1);

        // min_percentage is part of the sweep: a new curve, still no new detection.
        window.minPercentageSlider()->setValue(50);
        QVERIFY(curve.wait(60000));
        QCOMPARE(panel->detectionRuns(), 1);
        QVERIFY(panel->score().counts == core->score(window.decisionOptions()).counts);
    }

    void theEditorJumpsToTheDocksErrors()
    {
        // A copy of the set, annotated in the editor, evaluated from its Annotate menu.
        QTemporaryDir dir;
        const QString copy = dir.filePath(QStringLiteral("dataset.xml"));
        QVERIFY(QFile::copy(m_dataset, copy));
        QVERIFY(QFile::link(QFileInfo(m_dataset).absolutePath() + QStringLiteral("/images"),
            dir.filePath(QStringLiteral("images"))));
        MainWindow window;
        window.resize(1200, 800);
        window.show();
        QVERIFY(window.setCascades(shippedCascades()));
        // The history rule (min_percentage 50) over these unrelated frames leaves misses to
        // jump to; frame by frame (0) the shipped bank finds every leader of this set.
        window.minPercentageSlider()->setValue(50);
        QVERIFY(window.openDataset(copy));
        AnnotationEditor* editor = window.annotationEditor();
        QVERIFY(window.isAnnotating());

        // Before an evaluation, `n` says there is none.
        editor->showImage(0);
        QTest::keyClick(editor, Qt::Key_N);
        QCOMPARE(editor->currentIndex(), 0);
        QVERIFY2(editor->statusText().contains(QStringLiteral("No evaluation")),
            qPrintable(editor->statusText()));

        EvaluationPanel* panel = window.evaluationPanel();
        QSignalSpy finished(panel, &EvaluationPanel::finished);
        QAction* evaluate = nullptr;
        for (QAction* a : editor->menu()->actions()) {
            if (a->text() == QStringLiteral("&Evaluate This Dataset")) {
                evaluate = a;
            }
        }
        QVERIFY(evaluate);
        evaluate->trigger();
        QVERIFY(finished.wait(300000));
        QCOMPARE(
            QFileInfo(panel->datasetPath()).absoluteFilePath(), QFileInfo(copy).absoluteFilePath());
        const std::vector<int> errors = panel->score().errorFrames();
        QVERIFY2(!errors.empty(),
            "the set should have frames in error at min_neighbours 3, min_percentage 50");

        // `n`: the first frame in error after the current one, at the sliders' thresholds.
        editor->showImage(0);
        const int expected = panel->score().nextError(0);
        QTest::keyClick(editor, Qt::Key_N);
        QCOMPARE(editor->currentIndex(), expected < 0 ? 0 : expected);

        // A click in the dock's error list opens that frame in the editor, not as a still.
        const int row = panel->errorList()->rowCount() - 1;
        QVERIFY(row >= 0);
        QSignalSpy activated(panel, &EvaluationPanel::frameActivated);
        panel->errorList()->setCurrentCell(row, 0);
        Q_EMIT panel->errorList()->cellClicked(row, 0);
        QCOMPARE(activated.count(), 1);
        QVERIFY(window.isAnnotating());
        QCOMPARE(editor->currentIndex(), activated.first().first().toInt());
    }

    void trackingSaysTheReplayIsApproximate()
    {
        EvaluationPanel panel;
        panel.setSetupProvider([] {
            return EvaluationSetup{
                DetectorSpec::ofCascades(shippedCascades()), SearchOptions{}, DecisionOptions{}};
        });
        auto* note = panel.findChild<QLabel*>(QStringLiteral("evaluationNote"));
        QVERIFY(note);
        QVERIFY(note->isHidden());
        panel.trackingBox()->setChecked(true);
        QSignalSpy finished(&panel, &EvaluationPanel::finished);
        panel.setDataset(m_dataset);
        QVERIFY(finished.wait(300000));
        QCOMPARE(finished.first().first().toBool(), true);
        QVERIFY(panel.evaluation()->options().search.tracking);
        QVERIFY(!panel.evaluation()->isReplayExact());
        QVERIFY(!note->isHidden());
    }

    void aFailureIsAMessageNamingTheWork()
    {
        EvaluationPanel panel;
        panel.setSetupProvider([] {
            return EvaluationSetup{
                DetectorSpec::ofCascades(shippedCascades()), SearchOptions{}, DecisionOptions{}};
        });
        QSignalSpy finished(&panel, &EvaluationPanel::finished);
        const QString missing = m_dir.filePath(QStringLiteral("missing.xml"));
        panel.setDataset(missing);
        QVERIFY(finished.wait(60000));
        QCOMPARE(finished.first().first().toBool(), false);
        const QString status = panel.findChild<QLabel*>(QStringLiteral("evaluationStatus"))->text();
        QVERIFY2(status.contains(QStringLiteral("Evaluation of")) && status.contains(missing),
            qPrintable(status));
        QVERIFY(!panel.evaluation());

        // Without cascades nothing starts.
        EvaluationPanel empty;
        QSignalSpy none(&empty, &EvaluationPanel::finished);
        empty.setDataset(m_dataset);
        QCOMPARE(none.count(), 1);
        QVERIFY(!empty.isBusy());
    }

    void cancelStopsTheRun()
    {
        EvaluationPanel panel;
        panel.setSetupProvider([] {
            return EvaluationSetup{
                DetectorSpec::ofCascades(shippedCascades()), SearchOptions{}, DecisionOptions{}};
        });
        QSignalSpy finished(&panel, &EvaluationPanel::finished);
        panel.setDataset(m_dataset);
        panel.cancel();
        QVERIFY(finished.wait(60000));
        QCOMPARE(finished.first().first().toBool(), false);
        QVERIFY(panel.findChild<QLabel*>(QStringLiteral("evaluationStatus"))
                    ->text()
                    .contains(QStringLiteral("cancelled")));
    }
};

QTEST_MAIN(TestEvaluationPanel)
#include "testevaluationpanel.moc"
