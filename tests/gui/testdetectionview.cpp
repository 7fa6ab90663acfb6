#include <QAction>
#include <QApplication>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QTest>
#include <QWheelEvent>

#include "detectionview.h"
#include "estimation/profilefile.h"
#include "mainwindow.h"
#include "testsupport.h"

using namespace tandem;

namespace {

/** Pixels of @p image (within @p area, if given) for which @p match holds. */
template <typename Match> int countPixels(const QImage& image, Match match, QRect area = {})
{
    if (area.isNull()) {
        area = image.rect();
    }
    area &= image.rect();
    int count = 0;
    for (int y = area.top(); y <= area.bottom(); ++y) {
        for (int x = area.left(); x <= area.right(); ++x) {
            count += match(image.pixelColor(x, y)) ? 1 : 0;
        }
    }
    return count;
}

bool near(const QColor& c, int r, int g, int b, int tolerance = 25)
{
    return std::abs(c.red() - r) <= tolerance && std::abs(c.green() - g) <= tolerance
        && std::abs(c.blue() - b) <= tolerance;
}

int searchPixels(const QImage& i, QRect area = {})
{
    return countPixels(
        i, [](const QColor& c) { return near(c, 255, 200, 0); }, area);
}

int truthPixels(const QImage& i, QRect area = {})
{
    return countPixels(
        i, [](const QColor& c) { return near(c, 40, 230, 70, 12); }, area);
}

int whitePixels(const QImage& i)
{
    return countPixels(
        i, [](const QColor& c) { return c.red() > 235 && c.green() > 235 && c.blue() > 235; });
}

/** The battery markers' colours. */
int markerPixels(const QImage& i)
{
    return countPixels(
        i, [](const QColor& c) { return near(c, 255, 40, 40, 12) || near(c, 40, 255, 40, 12); });
}

const cv::Rect kWindow(100, 60, 100, 44); // the decided window, image pixels
const cv::Rect kRawHit(20, 150, 30, 14);  // a raw hit of its own, away from the window
const cv::Rect kTruth(96, 58, 110, 48);
const QPoint kMarked(150, 120); // a pixel of a colour of its own, outside every box

/**
 * A 320x240 grey frame with a red and a green patch (the batteries) in the decided window, one
 * marked pixel, and a detection: a hit of class Side at kWindow, tracking in a search region.
 */
QImage testImage()
{
    QImage image(320, 240, QImage::Format_RGB32);
    image.fill(QColor(120, 120, 120));
    for (int y = 75; y < 95; ++y) {
        for (int x = 110; x < 130; ++x) {
            image.setPixelColor(x, y, QColor(200, 30, 30));      // red battery, left
            image.setPixelColor(x + 50, y, QColor(30, 170, 40)); // green, right
        }
    }
    image.setPixelColor(kMarked, QColor(10, 200, 250));
    return image;
}

FrameDetection testDetection()
{
    FrameDetection d;
    CascadeDetection c;
    c.rawHits = {kWindow, cv::Rect(102, 62, 96, 40), cv::Rect(90, 50, 130, 60), kRawHit};
    c.neighbours = 4;
    c.representative = kWindow;
    // A second cascade, not selected, with a smaller window over the same place.
    CascadeDetection other;
    other.neighbours = 1;
    other.representative = cv::Rect(110, 70, 30, 30);
    d.cascades = {c, other};
    d.decision.selected = 0;
    d.decision.hit = true;
    d.decision.location = kWindow;
    d.decision.viewClass = ViewClass::FrontBack;
    d.mode = SearchMode::Tracking;
    d.searchRegion = cv::Rect(60, 30, 200, 120);
    return d;
}

QAction* actionWithShortcut(const QList<QAction*>& actions, Qt::Key key)
{
    for (QAction* a : actions) {
        if (a->shortcut() == QKeySequence(key)) {
            return a;
        }
    }
    return nullptr;
}

void sendMouse(QWidget* w, QEvent::Type type, QPointF at, Qt::MouseButtons buttons)
{
    const Qt::MouseButton button = type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton;
    QMouseEvent event(type, at, w->mapToGlobal(at), button, buttons, Qt::NoModifier);
    QApplication::sendEvent(w, &event);
}

} // namespace

class TestDetectionView : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void eachOverlayToggleChangesThePicture()
    {
        DetectionView view;
        view.resize(640, 480); // fits at 2x
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        view.setImage(testImage());
        view.setTrueBox(kTruth);
        view.setEstimatedYaw(-170.0);
        view.setDetection(testDetection());
        const QList<QAction*> actions = view.overlayActions();
        QAction* search = actionWithShortcut(actions, Qt::Key_S);
        QAction* label = actionWithShortcut(actions, Qt::Key_L);
        QAction* batteries = actionWithShortcut(actions, Qt::Key_C);
        QAction* truth = actionWithShortcut(actions, Qt::Key_T);
        QVERIFY(search && label && batteries && truth);
        QVERIFY(!batteries->isChecked());
        batteries->trigger();
        QVERIFY(view.showBatteryColours());
        const QImage all = view.grab().toImage();

        search->trigger();
        QVERIFY(!view.showSearchRegion());
        const QImage noSearch = view.grab().toImage();
        QVERIFY2(searchPixels(all) > 300, qPrintable(QString::number(searchPixels(all))));
        QCOMPARE(searchPixels(noSearch), 0);
        search->trigger();

        truth->trigger();
        QVERIFY(!view.showTruth());
        const QImage noTruth = view.grab().toImage();
        QVERIFY2(truthPixels(all) > 300, qPrintable(QString::number(truthPixels(all))));
        QCOMPARE(truthPixels(noTruth), 0);
        truth->trigger();

        label->trigger();
        QVERIFY(!view.showDecisionLabel());
        const QImage noLabel = view.grab().toImage();
        QVERIFY2(whitePixels(all) > 40, qPrintable(QString::number(whitePixels(all))));
        QCOMPARE(whitePixels(noLabel), 0);
        label->trigger();

        batteries->trigger();
        QVERIFY(!view.showBatteryColours());
        const QImage noBatteries = view.grab().toImage();
        // Both 20x20 patches, 2x: 3200 marked screen pixels, with the dotted boxes around.
        QVERIFY2(markerPixels(all) >= 3200, qPrintable(QString::number(markerPixels(all))));
        QCOMPARE(markerPixels(noBatteries), 0);
        // The setters keep the actions' check marks.
        view.setShowTruth(false);
        QVERIFY(!truth->isChecked());
    }

    void labelShowsTheClassAndTheYaw()
    {
        // The label's text differs with the yaw: given, or estimated from the colours (red
        // left of green: a front view) when none is given.
        DetectionView view;
        view.resize(640, 480);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        view.setImage(testImage());
        view.setDetection(testDetection());
        const QImage estimated = view.grab().toImage();
        view.setEstimatedYaw(std::nullopt); // given as unknown
        const QImage unknown = view.grab().toImage();
        QVERIFY(whitePixels(unknown) != whitePixels(estimated));
        view.setShowDecisionLabel(false);
        QCOMPARE(whitePixels(view.grab().toImage()), 0);
    }

    void agentsAreDrawnAndAClickPicksOne()
    {
        DetectionView view;
        view.resize(640, 480);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        view.setImage(testImage()); // 320x240 at scale 2
        view.setDetection(testDetection());
        TrackedAgent leader;
        leader.id = 0;
        leader.seen = true;
        leader.box = cv::Rect(20, 20, 60, 30);
        leader.ranged = true;
        leader.distanceCm = 161.6;
        leader.yawDeg = 64.6;
        TrackedAgent other = leader;
        other.id = 3;
        other.box = cv::Rect(200, 150, 80, 36);
        other.distanceCm = 253;
        other.yawDeg.reset();
        TrackedAgent tentative = leader;
        tentative.id = -1;
        tentative.box = cv::Rect(100, 100, 40, 20);
        const QImage before = view.grab().toImage();
        view.setAgents({leader, other, tentative}, 0);
        QCOMPARE(DetectionView::agentLabel(leader), QStringLiteral("#0 162 cm, yaw 65°"));
        QCOMPARE(DetectionView::agentLabel(other), QStringLiteral("#3 253 cm, yaw unknown"));
        const QImage after = view.grab().toImage();
        // The followed agent's window in orange at its place (image (20, 20) is (40, 40)).
        QCOMPARE(after.pixelColor(QPoint(41, 60)), QColor(255, 140, 0));
        QVERIFY(before != after);

        QSignalSpy clicked(&view, &DetectionView::agentClicked);
        // A click inside agent 3, one inside the tentative agent (no identity: nothing), one
        // on no agent, and a drag across agent 0 (a pan, not a click).
        for (const QPointF at : {QPointF(480, 340), QPointF(240, 220), QPointF(620, 20)}) {
            sendMouse(&view, QEvent::MouseButtonPress, at, Qt::LeftButton);
            sendMouse(&view, QEvent::MouseButtonRelease, at, Qt::NoButton);
        }
        sendMouse(&view, QEvent::MouseButtonPress, QPointF(60, 60), Qt::LeftButton);
        sendMouse(&view, QEvent::MouseMove, QPointF(90, 70), Qt::LeftButton);
        sendMouse(&view, QEvent::MouseButtonRelease, QPointF(90, 70), Qt::NoButton);
        QCOMPARE(clicked.count(), 1);
        QCOMPARE(clicked.at(0).at(0).toInt(), 3);
        // A new frame forgets the agents.
        view.setImage(testImage());
        QVERIFY(view.agents().empty());
    }

    void zoomAboutAPointPanAndFit()
    {
        DetectionView view;
        view.resize(640, 480);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        view.setImage(testImage());
        QVERIFY(view.isFit());
        QCOMPARE(view.scale(), 2.0);
        QCOMPARE(view.imageToWidget(QPointF(150, 120)), QPointF(300, 240));
        const QColor marked(10, 200, 250);
        const auto colourAt
            = [&](QPointF widget) { return view.grab().toImage().pixelColor(widget.toPoint()); };

        // The image point under the zoom's centre stays there; the others move away from it.
        const QPointF at(300, 240);
        view.zoomAt(at, 4.0);
        QVERIFY(!view.isFit());
        QCOMPARE(view.scale(), 8.0);
        QCOMPARE(view.widgetToImage(at), QPointF(150, 120));
        QCOMPARE(view.imageToWidget(QPointF(151, 121)), QPointF(308, 248));
        QCOMPARE(view.imageToWidget(QPointF(0, 0)), QPointF(300 - 1200, 240 - 960));
        // The drawn pixel is where the mapping says: pixel (150, 120) covers [300, 308).
        QCOMPARE(colourAt(at + QPointF(1, 1)), marked);
        QCOMPARE(colourAt(at + QPointF(6, 6)), marked);
        QVERIFY(colourAt(at + QPointF(9, 9)) != marked);
        QVERIFY(colourAt(at - QPointF(2, 2)) != marked);
        QCOMPARE(view.readoutAt(at + QPointF(7.5, 7.5)).pixel, kMarked);

        view.panBy(QPointF(40, -24));
        QCOMPARE(view.imageToWidget(QPointF(150, 120)), QPointF(340, 216));
        QCOMPARE(colourAt(QPointF(342, 218)), marked);

        // A frame of the same size keeps the zoom; fit goes back.
        view.setImage(testImage());
        QCOMPARE(view.scale(), 8.0);
        QCOMPARE(view.imageToWidget(QPointF(150, 120)), QPointF(340, 216));
        view.fitToWindow();
        QVERIFY(view.isFit());
        QCOMPARE(view.scale(), 2.0);
        QCOMPARE(view.imageToWidget(QPointF(0, 0)), QPointF(0, 0));
        QCOMPARE(colourAt(QPointF(301, 241)), marked);

        // The wheel zooms about the cursor, a drag pans, the keys zoom and fit.
        QWheelEvent wheel(QPointF(100, 80), view.mapToGlobal(QPointF(100, 80)), QPoint(),
            QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(&view, &wheel);
        QCOMPARE(view.scale(), 2.5);
        QCOMPARE(view.widgetToImage(QPointF(100, 80)), QPointF(50, 40));
        sendMouse(&view, QEvent::MouseButtonPress, QPointF(100, 80), Qt::LeftButton);
        sendMouse(&view, QEvent::MouseMove, QPointF(130, 70), Qt::LeftButton);
        sendMouse(&view, QEvent::MouseMove, QPointF(150, 60), Qt::LeftButton);
        sendMouse(&view, QEvent::MouseButtonRelease, QPointF(150, 60), Qt::NoButton);
        QCOMPARE(view.widgetToImage(QPointF(150, 60)), QPointF(50, 40));
        QTest::keyClick(&view, Qt::Key_Plus);
        QCOMPARE(view.scale(), 2.5 * 1.25);
        QTest::keyClick(&view, Qt::Key_Minus);
        QCOMPARE(view.scale(), 2.5);
        QTest::keyClick(&view, Qt::Key_0);
        QVERIFY(view.isFit());

        // The menu's actions do the same; a frame of another size is shown whole.
        const QList<QAction*> zoom = view.zoomActions();
        QCOMPARE(zoom.size(), 3);
        zoom[0]->trigger();
        QCOMPARE(view.scale(), 2.5);
        zoom[1]->trigger();
        zoom[1]->trigger();
        QCOMPARE(view.scale(), 2.0 / 1.25);
        zoom[2]->trigger();
        QVERIFY(view.isFit());
        view.zoomAt(at, 3.0);
        view.setImage(testImage().scaled(160, 120));
        QVERIFY(view.isFit());
        QCOMPARE(view.scale(), 4.0);
    }

    void readoutGivesThePixelItsColourAndTheBox()
    {
        DetectionView view;
        view.resize(640, 480);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        view.setImage(testImage());
        view.setDetection(testDetection());
        view.zoomAt(QPointF(0, 0), 1.5); // 3x

        // In the battery patch: the frame's colour, the decided representative's size (not
        // the smaller one of the other cascade).
        const QPointF red = view.imageToWidget(QPointF(115.5, 80.5));
        PixelReadout r = view.readoutAt(red);
        QVERIFY(r.inside);
        QCOMPARE(r.pixel, QPoint(115, 80));
        QCOMPARE(r.colour, QColor(200, 30, 30));
        QVERIFY(r.box && r.representative);
        QCOMPARE(r.box->width, kWindow.width);
        QCOMPARE(r.box->height, kWindow.height);
        // Without the representatives: the smallest raw hit there.
        view.setShowRepresentatives(false);
        r = view.readoutAt(red);
        QVERIFY(r.box && !r.representative);
        QCOMPARE(*r.box, cv::Rect(102, 62, 96, 40));
        view.setShowRepresentatives(true);
        // The lone raw hit; a pixel in no box; off the image.
        r = view.readoutAt(view.imageToWidget(QPointF(kRawHit.x + 3.5, kRawHit.y + 2.5)));
        QVERIFY(r.box && !r.representative);
        QCOMPARE(r.box->width, kRawHit.width);
        r = view.readoutAt(view.imageToWidget(QPointF(kMarked) + QPointF(0.5, 0.5)));
        QVERIFY(r.inside && !r.box);
        QCOMPARE(r.colour, QColor(10, 200, 250));
        QVERIFY(!view.readoutAt(view.imageToWidget(QPointF(-3, 10))).inside);
        view.setShowRawHits(false);
        QVERIFY(!view.readoutAt(view.imageToWidget(QPointF(kRawHit.x + 3.5, kRawHit.y + 2.5))).box);

        // The mouse moving over it emits the readout; describe() words it.
        QSignalSpy hovered(&view, &DetectionView::pixelHovered);
        sendMouse(&view, QEvent::MouseMove, red, Qt::NoButton);
        QCOMPARE(hovered.count(), 1);
        const auto got = hovered.takeFirst().at(0).value<PixelReadout>();
        QCOMPARE(got.pixel, QPoint(115, 80));
        const QString text = DetectionView::describe(got);
        QVERIFY2(text.contains(QStringLiteral("115"))
                && text.contains(QStringLiteral("200, 30, 30"))
                && text.contains(QStringLiteral("100x44")),
            qPrintable(text));
        QVERIFY(DetectionView::describe(PixelReadout{}).isEmpty());
    }

    void liveTruthBoxMeetsTheRepresentative()
    {
        // The simulated world's true box of the leader is drawn, where the cascades find it;
        // the pixel readout reaches the status bar.
        QString error;
        const auto world = test::simulatedWorld(60, &error);
        QVERIFY2(world, qPrintable(error));
        const FollowSimulationOptions& o = *world;
        MainWindow window;
        window.resize(1000, 600);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        window.setSimulationOptions(o);
        DetectionView* view = window.view();
        int met = 0;
        double bestIou = 0;
        QImage on;
        QRect onScreen;
        connect(&window, &MainWindow::detectionShown, this, [&] {
            const auto& d = window.lastDetection();
            if (!d || !d->decision.hit || !view->trueBox() || !on.isNull()) {
                return;
            }
            const cv::Rect t = *view->trueBox();
            const cv::Rect r = *d->decision.location;
            const double iou = double((t & r).area()) / (t | r).area();
            bestIou = std::max(bestIou, iou);
            if (iou > 0.4 && ++met >= 3) {
                on = view->grab().toImage();
                const QPointF a = view->imageToWidget(QPointF(t.x, t.y));
                const QPointF b = view->imageToWidget(QPointF(t.br().x, t.br().y));
                onScreen = QRectF(a, b).toAlignedRect().adjusted(-3, -3, 3, 3);
            }
        });
        QVERIFY(window.startSimulation());
        QTRY_VERIFY2_WITH_TIMEOUT(!on.isNull(),
            qPrintable(QStringLiteral("best IoU %1 in %2 frames")
                           .arg(bestIou)
                           .arg(window.liveStats().frames)),
            60000);
        const int drawn = truthPixels(on, onScreen);
        QVERIFY2(drawn > 40, qPrintable(QString::number(drawn)));
        view->setShowTruth(false);
        const QImage off = view->grab().toImage();
        QVERIFY2(truthPixels(off, onScreen) < drawn / 4,
            qPrintable(QStringLiteral("%1 of %2").arg(truthPixels(off, onScreen)).arg(drawn)));

        auto* readout = window.findChild<QLabel*>(QStringLiteral("pixelReadout"));
        QVERIFY(readout);
        sendMouse(view, QEvent::MouseMove, view->imageToWidget(QPointF(10.5, 20.5)), Qt::NoButton);
        QVERIFY2(
            readout->text().startsWith(QStringLiteral("x 10, y 20")), qPrintable(readout->text()));
        window.stopLive();

        // The View menu holds the view's toggles and zoom actions.
        QList<QAction*> menu;
        for (QAction* a : window.menuBar()->actions()) {
            if (a->menu()) {
                menu += a->menu()->actions();
            }
        }
        for (QAction* a : view->overlayActions() + view->zoomActions()) {
            QVERIFY2(menu.contains(a), qPrintable(a->text()));
        }
    }
};

QTEST_MAIN(TestDetectionView)
#include "testdetectionview.moc"
