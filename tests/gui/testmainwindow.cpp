#include <QAction>
#include <QCheckBox>
#include <QMenuBar>
#include <QSignalSpy>
#include <QSlider>
#include <QStatusBar>
#include <QTableWidget>
#include <QTimer>
#include <QApplication>
#include <QTemporaryDir>
#include <QTest>

#include "detectionview.h"
#include "estimation/profilefile.h"
#include "mainwindow.h"
#include "neighbourplot.h"
#include "sim/datasetrenderer.h"
#include "thresholdspanel.h"
#include "testsupport.h"

using namespace tandem;

namespace {

/** Pixels of @p image for which @p match holds. */
template <typename Match> int countPixels(const QImage& image, Match match)
{
    int count = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            count += match(image.pixelColor(x, y)) ? 1 : 0;
        }
    }
    return count;
}

/** Pixels that are clearly the overlay's red (raw hits). */
int redPixels(const QImage& image)
{
    return countPixels(
        image, [](const QColor& c) { return c.red() > 180 && c.green() < 90 && c.blue() < 90; });
}

/** Pixels that are clearly the overlay's blue (representative windows). */
int bluePixels(const QImage& image)
{
    return countPixels(
        image, [](const QColor& c) { return c.blue() > 200 && c.red() < 90 && c.green() < 130; });
}

} // namespace

class TestMainWindow : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void opensAnImageAndDrawsTheWindows()
    {
        MainWindow window;
        window.resize(1000, 600);
        window.show();
        QSignalSpy shown(&window, &MainWindow::detectionShown);
        window.setCascades({test::stockCascade(QStringLiteral("haarcascade_frontalface_alt2.xml")),
            test::stockCascade(QStringLiteral("haarcascade_eye.xml"))});
        QVERIFY(window.openImage(test::opencvData(QStringLiteral("messi5.jpg"))));
        QVERIFY(shown.wait(60000));
        QVERIFY(window.lastDetection());
        const FrameDetection& d = *window.lastDetection();
        QCOMPARE(int(d.cascades.size()), 2);
        QVERIFY(d.decision.hit);
        QCOMPARE(d.decision.selected, 0);

        auto* table = window.findChild<QTableWidget*>();
        QVERIFY(table);
        QCOMPARE(table->rowCount(), 2);
        QCOMPARE(table->item(0, 0)->text(), QStringLiteral("haarcascade_frontalface_alt2"));
        QCOMPARE(table->item(0, 2)->text(), QString::number(d.cascades[0].neighbours));

        // Raw hits are red, representatives blue; the View menu toggles each. The photo has
        // red and blue of its own: count what the overlays add to the bare image.
        DetectionView* view = window.view();
        const QImage both = view->grab().toImage();
        QAction* raw = nullptr;
        QAction* reps = nullptr;
        for (QAction* a : window.findChildren<QAction*>()) {
            if (a->shortcut() == QKeySequence(Qt::Key_R)) {
                raw = a;
            }
            if (a->shortcut() == QKeySequence(Qt::Key_B)) {
                reps = a;
            }
        }
        QVERIFY(raw && reps);
        raw->trigger();
        QVERIFY(!view->showRawHits());
        const QImage repsOnly = view->grab().toImage();
        reps->trigger();
        QVERIFY(!view->showRepresentatives());
        const QImage bare = view->grab().toImage();
        raw->trigger();
        const QImage rawOnly = view->grab().toImage();

        QVERIFY(redPixels(both) - redPixels(bare) > 200);
        QVERIFY(bluePixels(both) - bluePixels(bare) > 100);
        QVERIFY(redPixels(repsOnly) <= redPixels(bare));
        QVERIFY(bluePixels(repsOnly) - bluePixels(bare) > 100);
        QVERIFY(redPixels(rawOnly) - redPixels(bare) > 200);
        QVERIFY(bluePixels(rawOnly) <= bluePixels(bare));
    }

    void badImageKeepsTheOldOne()
    {
        MainWindow window;
        QSignalSpy shown(&window, &MainWindow::detectionShown);
        window.setCascades({test::stockCascade(QStringLiteral("haarcascade_eye.xml"))});
        QVERIFY(window.openImage(test::opencvData(QStringLiteral("messi5.jpg"))));
        QVERIFY(shown.wait(60000));
        const QImage before = window.view()->image();
        // The warning box is modal; close it as soon as it appears.
        QTimer::singleShot(0, [] {
            for (QWidget* w : QApplication::topLevelWidgets()) {
                if (w->inherits("QMessageBox")) {
                    w->close();
                }
            }
        });
        QVERIFY(!window.openImage(test::testData(QStringLiteral("not_an_image.png"))));
        QCOMPARE(window.view()->image(), before);
    }

    void thresholdSliderChangesTheDecisionAtOnce()
    {
        // A still image: moving min_neighbours past the face's neighbours takes the hit away,
        // moving it back brings it back, from the cached raw hits (no new detection).
        MainWindow window;
        window.resize(1000, 600);
        window.show();
        QSignalSpy shown(&window, &MainWindow::detectionShown);
        window.setCascades(
            {test::stockCascade(QStringLiteral("haarcascade_frontalface_alt2.xml"))});
        QVERIFY(window.openImage(test::opencvData(QStringLiteral("messi5.jpg"))));
        QVERIFY(shown.wait(60000));
        QTRY_VERIFY(!window.isBusy());
        QVERIFY(window.lastDetection() && window.lastDetection()->decision.hit);
        const int neighbours = window.lastDetection()->cascades[0].neighbours;
        const auto rawBefore = window.lastDetection()->cascades[0].rawHits;
        const int before = shown.count();
        window.minNeighboursSlider()->setValue(neighbours); // a hit needs more than this
        QCOMPARE(shown.count(), before + 1);                // at once, not after a detection
        QVERIFY(!window.lastDetection()->decision.hit);
        QCOMPARE(window.lastDetection()->cascades[0].rawHits, rawBefore);
        QCOMPARE(window.decisionOptions().minNeighbours, neighbours);
        window.minNeighboursSlider()->setValue(neighbours - 1);
        QVERIFY(window.lastDetection()->decision.hit);
        // The share must exceed min_percentage: 100 % never does, 99 % does for a still image
        // whose only frame had the face as its candidate.
        window.minPercentageSlider()->setValue(100);
        QVERIFY(!window.lastDetection()->decision.hit);
        window.minPercentageSlider()->setValue(99);
        QVERIFY(window.lastDetection()->decision.hit);
    }

    void autoGainCheckFindsTheDimLeader()
    {
        // The README's dim set (seed 9100), frame 35: a leader head-on at 240 cm that the
        // Wifibot cascades miss in dim light and find once the grey frame is brightened. The
        // check box searches the still image again, at once; unchecked, the miss again.
        QTemporaryDir dir;
        RenderDatasetOptions o;
        o.outDir = dir.path();
        o.count = 36;
        o.seed = 9100;
        o.leaderFree = 0.2;
        o.light.condition = LightCondition::Dim;
        QString error;
        QVERIFY2(renderDataset(o, &error), qPrintable(error));
        MainWindow window;
        window.resize(1000, 600);
        window.show();
        QSignalSpy shown(&window, &MainWindow::detectionShown);
        QVERIFY(window.setCascades(test::shippedCascades()));
        QCheckBox* gain = window.thresholdsPanel()->autoGainCheck();
        QVERIFY(gain && !gain->isChecked());
        QVERIFY(window.openImage(dir.filePath(QStringLiteral("images/000035.png"))));
        QTRY_VERIFY_WITH_TIMEOUT(shown.count() > 0 && !window.isBusy(), 60000);
        QVERIFY(window.lastDetection());
        QVERIFY(!window.lastDetection()->decision.hit);
        const int plain = int(shown.count());
        gain->setChecked(true);
        QVERIFY(window.searchOptions().autoGain);
        QTRY_VERIFY_WITH_TIMEOUT(shown.count() > plain && !window.isBusy(), 60000);
        QVERIFY(window.lastDetection()->decision.hit);
        const int gained = int(shown.count());
        gain->setChecked(false);
        QTRY_VERIFY_WITH_TIMEOUT(shown.count() > gained && !window.isBusy(), 60000);
        QVERIFY(!window.lastDetection()->decision.hit);
    }

    void neighbourPlotScrollsPausesAndFollowsTheSlider()
    {
        NeighbourPlot plot;
        plot.resize(600, 300);
        plot.show();
        plot.setCascadeNames({QStringLiteral("a"), QStringLiteral("b")});
        plot.setWindowSeconds(10);
        // 30 s at 15 fps; cascade a a hit every third frame.
        for (int k = 0; k < 450; ++k) {
            plot.addFrame(k / 15.0, {10 + k % 7, 2}, 0, k % 3 == 0);
        }
        plot.redraw();
        // The last 10 s only: 150 or 151 frames, 50 or 51 hits.
        QVERIFY2(plot.shownPoints(0) >= 150 && plot.shownPoints(0) <= 151,
            qPrintable(QString::number(plot.shownPoints(0))));
        QCOMPARE(plot.shownPoints(1), plot.shownPoints(0));
        QVERIFY(plot.shownHits() >= 50 && plot.shownHits() <= 51);
        // Paused, new frames wait; resumed, they show.
        plot.setPaused(true);
        for (int k = 450; k < 465; ++k) {
            plot.addFrame(k / 15.0, {10, 2}, -1, false);
        }
        const int hitsPaused = plot.shownHits();
        QTest::qWait(500); // longer than a batch
        QCOMPARE(plot.shownHits(), hitsPaused);
        plot.setPaused(false);
        QVERIFY(plot.shownHits() < hitsPaused); // the window moved on past older hits
        plot.setMinNeighbours(7);
        QCOMPARE(plot.shownMinNeighbours(), 7.0);

        // The window's slider moves the plot's line too.
        MainWindow window;
        window.minNeighboursSlider()->setValue(12);
        QCOMPARE(window.neighbourPlot()->shownMinNeighbours(), 12.0);
    }

    void openingAnImageEndsTheLiveViewForGood()
    {
        // Live frames queued before the simulation stopped must not land on the still image,
        // and the table goes back to the still image's cascades.
        QString error;
        const auto world = test::simulatedWorld(60, &error);
        QVERIFY2(world, qPrintable(error));
        const FollowSimulationOptions& o = *world;
        MainWindow window;
        window.resize(1000, 600);
        window.show();
        const QString face = test::stockCascade(QStringLiteral("haarcascade_frontalface_alt2.xml"));
        window.setCascades({face});
        window.setSimulationOptions(o);
        QVERIFY(window.startSimulation());
        QTRY_VERIFY_WITH_TIMEOUT(window.liveStats().frames >= 3, 60000);
        QSignalSpy shown(&window, &MainWindow::detectionShown);
        const QImage photo(test::opencvData(QStringLiteral("messi5.jpg")));
        QVERIFY(window.openImage(test::opencvData(QStringLiteral("messi5.jpg"))));
        QVERIFY(!window.isLive());
        QTRY_VERIFY_WITH_TIMEOUT(!window.isBusy() && shown.count() >= 1, 60000);
        QTest::qWait(300); // time for anything the simulation had queued
        QCOMPARE(window.view()->image().size(), photo.size());
        auto* table = window.findChild<QTableWidget*>();
        QVERIFY(table && table->rowCount() == 1);
        QCOMPARE(table->item(0, 0)->text(), QStringLiteral("haarcascade_frontalface_alt2"));
    }

    void recordAndFollowActionsKeepTheirMenusAndStates()
    {
        // File > Record and Robot > Follow with the Robot belong to their own classes now;
        // the window still puts them in its menus, and they follow the live run.
        QString error;
        const auto world = test::simulatedWorld(60, &error);
        QVERIFY2(world, qPrintable(error));
        MainWindow window;
        window.show();
        const auto menuAction = [&window](const QString& menu, const QString& text) {
            for (QAction* m : window.menuBar()->actions()) {
                if (m->menu() && m->text() == menu) {
                    for (QAction* a : m->menu()->actions()) {
                        if (a->text() == text) {
                            return a;
                        }
                    }
                }
            }
            return static_cast<QAction*>(nullptr);
        };
        QAction* record = menuAction(QStringLiteral("&File"), QStringLiteral("&Record"));
        QAction* follow
            = menuAction(QStringLiteral("&Robot"), QStringLiteral("&Follow with the Robot"));
        QVERIFY(record && follow);
        QCOMPARE(record->shortcut(), QKeySequence(Qt::Key_F9));
        QCOMPARE(follow->shortcut(), QKeySequence(Qt::Key_F6));
        QVERIFY(record->isCheckable() && follow->isCheckable());
        QVERIFY(!record->isEnabled()); // nothing runs live

        // The simulation is no camera: following refuses, says why and unticks itself.
        window.setSimulationOptions(*world);
        QVERIFY(window.startSimulation());
        QVERIFY(record->isEnabled());
        follow->trigger();
        QVERIFY(!follow->isChecked());
        QVERIFY2(window.statusBar()->currentMessage().contains(QStringLiteral("open its camera")),
            qPrintable(window.statusBar()->currentMessage()));
        window.stopLive();
        QVERIFY(!record->isEnabled() && !record->isChecked());
    }
};

QTEST_MAIN(TestMainWindow)
#include "testmainwindow.moc"
