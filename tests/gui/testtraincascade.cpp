#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenuBar>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include "mainwindow.h"
#include "testsupport.h"
#include "traincascadepanel.h"
#include "training/trainingjob.h"

using namespace tandem;

class TestTrainCascade : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    /** The path: a dataset with the user's own label, trained in the window, cancelled
     *  after a stage, resumed, measured on the held-out part and loaded into the bank. */
    void trainCancelResumeEvaluateLoad()
    {
        QTemporaryDir dir;
        const QString dataset = test::writePatternDataset(dir.path(), 48);
        QVERIFY(!dataset.isEmpty());
        MainWindow window;
        window.show();
        window.setCascades({QStringLiteral(TANDEM_CASCADES_DIR "/wifi_all.xml")});

        // Tools > Train Cascade... shows the dock.
        QAction* open = nullptr;
        for (QAction* menu : window.menuBar()->actions()) {
            for (QAction* a : menu->menu() ? menu->menu()->actions() : QList<QAction*>{}) {
                if (a->text() == QStringLiteral("&Train Cascade...")) {
                    open = a;
                }
            }
        }
        QVERIFY(open);
        open->trigger();
        TrainCascadePanel* panel = window.trainPanel();
        QTRY_VERIFY(panel->isVisible());

        panel->setDataset(dataset);
        QCOMPARE(panel->outputEdit()->text(),
            QDir::toNativeSeparators(dir.filePath(QStringLiteral("cascade.xml"))));
        panel->boxesCombo()->setCurrentIndex(1); // the user's own labels
        QVERIFY(panel->labelsEdit()->isEnabled());
        panel->labelsEdit()->setText(QStringLiteral("plate"));
        panel->widthSpin()->setValue(24);
        panel->heightSpin()->setValue(12);
        panel->stagesSpin()->setValue(4);
        panel->positivesSpin()->setValue(200);
        panel->negativesSpin()->setValue(400);
        panel->datasetNegativesBox()->setChecked(false); // every image has a box
        panel->backgroundList()->addItem(dir.filePath(QStringLiteral("bg")));
        const TrainingJob job = panel->job();
        QCOMPARE(job.labels, QStringList{QStringLiteral("plate")});
        QCOMPARE(job.heldOutFraction, 0.2);

        // Cancelled once the first stage is in the table: the checkpoint stays, Resume is on.
        QSignalSpy finished(panel, &TrainCascadePanel::finished);
        QVERIFY(panel->train());
        QVERIFY(panel->isBusy());
        QVERIFY(!panel->resumeButton()->isEnabled());
        QTRY_VERIFY_WITH_TIMEOUT(panel->stageTable()->rowCount() >= 1, 120000);
        QVERIFY(panel->progressBar()->value() >= 1);
        QVERIFY2(panel->progressBar()->format().contains(QStringLiteral("stages")),
            qPrintable(panel->progressBar()->format()));
        panel->cancelButton()->click();
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 120000);
        QCOMPARE(finished.at(0).at(0).toBool(), false);
        QVERIFY(!panel->isBusy());
        const QString cascade = dir.filePath(QStringLiteral("cascade.xml"));
        QVERIFY(!QFile::exists(cascade));
        QVERIFY(QFile::exists(trainingCheckpointPath(cascade)));
        QVERIFY(panel->resumeButton()->isEnabled());
        QVERIFY(!panel->loadButton()->isEnabled());
        QVERIFY2(panel->resultLabel()->text().contains(QStringLiteral("cancelled")),
            qPrintable(panel->resultLabel()->text()));

        // Resumed: the finished stages come back from the checkpoint, the rest are trained,
        // and the cascade is measured on the images it never saw.
        panel->resumeButton()->click();
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 2, 300000);
        QCOMPARE(finished.at(1).at(0).toBool(), true);
        QCOMPARE(panel->trainedCascade(), cascade);
        QVERIFY(QFile::exists(cascade));
        QCOMPARE(panel->stageTable()->rowCount(), 4);
        QCOMPARE(panel->stageTable()->item(0, 2)->text(), QStringLiteral("resumed"));
        QVERIFY(panel->heldOutScore());
        const DetectionCounts& c = panel->heldOutScore()->counts;
        QVERIFY(c.frames >= 2 && c.frames <= 20);
        QVERIFY2(c.recall() >= 0.5, qPrintable(panel->resultLabel()->text()));
        QVERIFY2(panel->resultLabel()->text().contains(QStringLiteral("held-out")),
            qPrintable(panel->resultLabel()->text()));

        // The README's screenshot: TANDEM_TRAIN_SCREENSHOT=FILE.
        if (const QString shot = qEnvironmentVariable("TANDEM_TRAIN_SCREENSHOT"); !shot.isEmpty()) {
            window.resize(1600, 1000);
            QTest::qWait(300);
            QVERIFY(window.grab().save(shot));
        }

        // One click puts it into the bank beside the cascade there.
        QVERIFY(panel->loadButton()->isEnabled());
        panel->loadButton()->click();
        QCOMPARE(window.cascadeFiles().size(), 2);
        QCOMPARE(window.cascadeFiles().last(), cascade);
    }

    void anIncompleteFormIsRefusedWithItsReason()
    {
        TrainCascadePanel panel;
        QVERIFY(!panel.train());
        QVERIFY(panel.resultLabel()->text().contains(QStringLiteral("dataset")));
        panel.setDataset(QStringLiteral("/nonexistent/set.xml"));
        QSignalSpy finished(&panel, &TrainCascadePanel::finished);
        QVERIFY(panel.train());
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 30000);
        QCOMPARE(finished.at(0).at(0).toBool(), false);
        QVERIFY2(panel.resultLabel()->text().contains(QStringLiteral("/nonexistent/set.xml")),
            qPrintable(panel.resultLabel()->text()));
    }
};

QTEST_MAIN(TestTrainCascade)
#include "testtraincascade.moc"
