#include <cmath>

#include <QAction>
#include <QApplication>
#include <QMenuBar>
#include <QSignalSpy>
#include <QTest>

#include "estimateplot.h"
#include "estimation/profilefile.h"
#include "mainwindow.h"
#include "testsupport.h"

using namespace tandem;

using Path = EstimatePlot::Path;

class TestEstimatePlot : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void rmseAgainstTheTruthByHand()
    {
        EstimatePlot plot;
        plot.setQuantity(QStringLiteral("Distance"), QStringLiteral("cm"));
        plot.resize(600, 300);
        plot.show();
        // Truth 100 throughout; a measurement only at 0 s and 2 s.
        plot.addFrame(0, 110.0, 103, 101, 100.0);
        plot.addFrame(1, std::nullopt, 104, 99, 100.0);
        plot.addFrame(2, 96.0, 98, 101, 100.0);
        plot.addFrame(3, std::nullopt, 100, 99, 100.0);
        // No truth known: drawn, but left out of every RMSE.
        plot.addFrame(4, 300.0, 400, 500, std::nullopt);
        plot.redraw();

        // All at the frames with a measurement (0 s and 2 s): raw errors 10, -4; median 3,
        // -2; EKF 1, 1. The EKF's -1 at 1 s and 3 s and the median's 4 and 0 are not scored.
        QVERIFY(plot.rmse(Path::Raw));
        QVERIFY(std::abs(*plot.rmse(Path::Raw) - std::sqrt(58.0)) < 1e-9);
        QVERIFY(std::abs(*plot.rmse(Path::Median) - std::sqrt(13.0 / 2)) < 1e-9);
        QVERIFY(std::abs(*plot.rmse(Path::Ekf) - 1.0) < 1e-9);
        QVERIFY(!plot.rmse(Path::Truth));
        const QString text = plot.rmseText();
        QVERIFY2(text.contains(QStringLiteral("raw 7.6 cm"))
                && text.contains(QStringLiteral("median 2.5 cm"))
                && text.contains(QStringLiteral("EKF 1.0 cm")),
            qPrintable(text));

        // Raw points only where there was a measurement, at their times.
        const QList<QPointF> raw = plot.shownValues(Path::Raw);
        QCOMPARE(raw.size(), 3);
        QCOMPARE(raw[0], QPointF(0, 110));
        QCOMPARE(raw[1], QPointF(2, 96));
        QCOMPARE(raw[2], QPointF(4, 300));
        QCOMPARE(plot.shownPoints(Path::Median), 5);
        QCOMPARE(plot.shownPoints(Path::Ekf), 5);
        QCOMPARE(plot.shownPoints(Path::Truth), 4);
    }

    void noTruthNoRmse()
    {
        EstimatePlot plot;
        plot.addFrame(0, 50.0, 50, 50, std::nullopt);
        plot.redraw();
        QVERIFY(!plot.rmse(Path::Raw));
        QVERIFY(!plot.rmse(Path::Ekf));
        QCOMPARE(plot.shownPoints(Path::Truth), 0);
        QVERIFY(plot.rmseText().contains(QStringLiteral("no truth")));

        // The truth known but no detection yet: nothing scored, and it says so per path.
        EstimatePlot waiting;
        waiting.addFrame(0, std::nullopt, 50, 55, 60.0);
        waiting.redraw();
        QVERIFY(!waiting.rmse(Path::Ekf));
        QVERIFY2(waiting.rmseText().contains(QStringLiteral("raw -, median -, EKF -")),
            qPrintable(waiting.rmseText()));
    }

    void windowScrollsAndPauseHoldsIt()
    {
        EstimatePlot plot;
        plot.resize(600, 300);
        plot.show();
        plot.setWindowSeconds(10);
        // 30 s at 10 fps: the EKF 8 cm off for the first 20 s, 2 cm off after; raw every
        // other frame.
        for (int k = 0; k <= 300; ++k) {
            const double t = k / 10.0;
            const double ekf = t < 20 ? 108 : 102;
            plot.addFrame(t,
                k % 2 == 0 ? std::optional<double>(100 + (k % 4 == 0 ? 5 : -5)) : std::nullopt, 100,
                ekf, 100.0);
        }
        plot.redraw();
        QCOMPARE(plot.shownRange(), QPointF(20, 30));
        QCOMPARE(plot.shownPoints(Path::Ekf), 101); // 20.0 .. 30.0
        QCOMPARE(plot.shownPoints(Path::Raw), 51);
        // Over the window only: the older, worse frames do not count.
        QVERIFY(std::abs(*plot.rmse(Path::Ekf) - 2.0) < 1e-9);
        QVERIFY(std::abs(*plot.rmse(Path::Raw) - 5.0) < 1e-9);
        QCOMPARE(*plot.rmse(Path::Median), 0.0);

        // Paused, new frames wait, through batches; resumed, they show.
        plot.setPaused(true);
        for (int k = 301; k <= 350; ++k) {
            plot.addFrame(k / 10.0, 100.0, 100, 130, 100.0);
        }
        QTest::qWait(500); // longer than a batch
        QCOMPARE(plot.shownRange(), QPointF(20, 30));
        QVERIFY(std::abs(*plot.rmse(Path::Ekf) - 2.0) < 1e-9);
        plot.setPaused(false);
        QCOMPARE(plot.shownRange(), QPointF(25, 35));
        QVERIFY(*plot.rmse(Path::Ekf) > 20);

        // Not paused, the batch timer redraws on its own.
        plot.addFrame(40, std::nullopt, 100, 100, 100.0);
        QTRY_COMPARE(plot.shownRange(), QPointF(30, 40));
    }

    void liveViewFeedsTheEstimatesDock()
    {
        QString error;
        const auto world = test::simulatedWorld(60, &error);
        QVERIFY2(world, qPrintable(error));
        const FollowSimulationOptions& o = *world;
        MainWindow window;
        window.resize(1200, 800);
        window.show();
        window.setSimulationOptions(o);
        QVERIFY(window.startSimulation());
        EstimatePlot* distance = window.distancePlot();
        EstimatePlot* offset = window.offsetPlot();
        QVERIFY(distance && offset && distance != offset);
        // Fed by every frame, redrawn in the window's batches, truth known in the simulation.
        QTRY_VERIFY_WITH_TIMEOUT(distance->shownPoints(Path::Truth) >= 5, 60000);
        QTRY_VERIFY_WITH_TIMEOUT(distance->shownPoints(Path::Raw) >= 1, 60000);
        QTRY_VERIFY_WITH_TIMEOUT(offset->shownPoints(Path::Ekf) >= 5, 60000);
        QVERIFY(distance->rmse(Path::Ekf));
        QVERIFY(offset->rmse(Path::Median));
        // The leader starts about a metre or more ahead: the truth is a distance in cm.
        QVERIFY(distance->shownValues(Path::Truth).last().y() > 50);

        // View > Pause Plots holds the estimates too.
        QAction* pause = nullptr;
        for (QAction* a : window.menuBar()->findChildren<QAction*>()) {
            if (a->text() == QStringLiteral("&Pause Plots")) {
                pause = a;
            }
        }
        QVERIFY(pause);
        pause->setChecked(true);
        QVERIFY(distance->isPaused() && offset->isPaused());
        const double lastS = distance->shownValues(Path::Truth).last().x();
        const double lastOffsetS = offset->shownValues(Path::Truth).last().x();
        const int frames = window.liveStats().frames;
        QTRY_VERIFY_WITH_TIMEOUT(window.liveStats().frames >= frames + 5, 60000);
        QCOMPARE(distance->shownValues(Path::Truth).last().x(), lastS);
        QCOMPARE(offset->shownValues(Path::Truth).last().x(), lastOffsetS);
        pause->setChecked(false);
        QVERIFY(distance->shownValues(Path::Truth).last().x() > lastS);
        QVERIFY(offset->shownValues(Path::Truth).last().x() > lastOffsetS);
        window.stopLive();
    }
};

QTEST_MAIN(TestEstimatePlot)
#include "testestimateplot.moc"
