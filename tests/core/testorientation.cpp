#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

#include <QTest>

#include "detection/orientation.h"
#include "sim/renderer.h"
#include "sim/scene.h"
#include "sim/simworld.h"

using namespace tandem;

namespace {

/** The leader @p distanceM ahead of the follower's camera at relative heading @p yawDeg, in a
 *  furnished room: its frame, its window box and its true relative yaw. */
struct Posed
{
    cv::Mat image;
    cv::Rect window;
    double trueYawDeg = 0;
    ViewClass viewClass = ViewClass::Unknown;
};

Posed render(double distanceM, double yawDeg)
{
    SoftwareRenderer renderer;
    SceneStyle style;
    style.textureSeed = 5;
    style.roomHalfSizeM = 6.0;
    style.lightAzimuth = 2.3;
    style.lightElevation = 0.8;
    const Pose2D follower{0, 0, 0};
    const cv::Vec3d eye = renderer.camera().centre(follower);
    const Pose2D leader{eye[0] + distanceM, eye[1], yawDeg * std::numbers::pi / 180.0};
    const auto mesh = wifibotMesh(leader).triangles();
    Posed p;
    p.image = renderer.render(follower, mesh, style);
    LeaderTruth truth = renderer.leaderTruth();
    renderer.measureBody(follower, mesh, &truth);
    p.window = truth.windowBox;
    const LeaderGeometry g = leaderGeometry(renderer.camera(), follower, leader);
    p.trueYawDeg = g.yawDeg;
    p.viewClass = g.viewClass;
    return p;
}

} // namespace

class TestOrientation : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void batteryOrderTellsFrontFromBack()
    {
        // Seen from behind the green (left) battery is on the image's left; from the front the
        // red one is.
        const Posed back = render(1.8, 0);
        const BatteryColours b = findBatteryColours(back.image, back.window);
        QVERIFY(b.redPixels > 50 && b.greenPixels > 50);
        QVERIFY2(b.greenCentreX < b.redCentreX,
            qPrintable(QStringLiteral("%1 %2").arg(b.greenCentreX).arg(b.redCentreX)));
        const Posed front = render(1.8, 180);
        const BatteryColours f = findBatteryColours(front.image, front.window);
        QVERIFY(f.redPixels > 50 && f.greenPixels > 50);
        QVERIFY(f.redCentreX < f.greenCentreX);
        // A side shows one colour far more than the other.
        const Posed left = render(1.8, 90);
        const BatteryColours l = findBatteryColours(left.image, left.window);
        QVERIFY2(l.greenPixels > 4 * l.redPixels,
            qPrintable(QStringLiteral("%1 %2").arg(l.greenPixels).arg(l.redPixels)));
    }

    void batteryPixelsAreTheOnesCounted()
    {
        // The map the frame view marks holds exactly the pixels findBatteryColours() counts,
        // the red ones left of the green ones seen from the front.
        const Posed front = render(1.8, 180);
        const BatteryColours c = findBatteryColours(front.image, front.window);
        const cv::Mat pixels = findBatteryPixels(front.image, front.window);
        const cv::Rect inside = front.window & cv::Rect(0, 0, front.image.cols, front.image.rows);
        QCOMPARE(pixels.size(), inside.size());
        QCOMPARE(pixels.type(), CV_8U);
        QCOMPARE(cv::countNonZero(pixels == int(BatteryPixel::Red)), c.redPixels);
        QCOMPARE(cv::countNonZero(pixels == int(BatteryPixel::Green)), c.greenPixels);
        const cv::Moments red = cv::moments(pixels == int(BatteryPixel::Red), true);
        const cv::Moments green = cv::moments(pixels == int(BatteryPixel::Green), true);
        QVERIFY(red.m10 / red.m00 < green.m10 / green.m00);
        QVERIFY(findBatteryPixels(front.image, cv::Rect(-50, -50, 10, 10)).empty());
    }

    void hubsGiveTheAngleOfASide()
    {
        // Axis ratio f = sin(a), a the angle from the long axis.
        for (double yaw : {90.0, 60.0, -70.0}) {
            const Posed p = render(1.6, yaw);
            const WheelHubs h = findWheelHubs(p.image, p.window);
            QVERIFY2(h.count >= 1, qPrintable(QString::number(yaw)));
            const double expected = std::sin(std::abs(p.trueYawDeg) * std::numbers::pi / 180.0);
            QVERIFY2(std::abs(h.axisRatio - expected) < 0.2,
                qPrintable(QStringLiteral("yaw %1: f %2, sin a %3")
                               .arg(p.trueYawDeg)
                               .arg(h.axisRatio)
                               .arg(expected)));
        }
    }

    void yawFromClassColoursAndHubs_data()
    {
        QTest::addColumn<double>("yaw");
        QTest::addColumn<double>("distanceM");
        for (double yaw :
            {0.0, 25.0, -25.0, 65.0, -65.0, 90.0, -90.0, 120.0, -120.0, 155.0, -155.0, 180.0}) {
            for (double d : {1.5, 2.5}) {
                QTest::addRow("yaw %.0f at %.1f m", yaw, d) << yaw << d;
            }
        }
    }
    void yawFromClassColoursAndHubs()
    {
        QFETCH(double, yaw);
        QFETCH(double, distanceM);
        const Posed p = render(distanceM, yaw);
        const YawEstimate e = estimateYaw(p.image, p.window, p.viewClass);
        QVERIFY(e.valid);
        QVERIFY(e.yawDeg > -180.0 && e.yawDeg <= 180.0);
        QVERIFY2(angleDifferenceDeg(e.yawDeg, p.trueYawDeg) <= 30.0,
            qPrintable(QStringLiteral("true %1, estimated %2 (folded %3, hubs %4)")
                           .arg(p.trueYawDeg)
                           .arg(e.yawDeg)
                           .arg(e.foldedDeg)
                           .arg(e.fromHubs)));
    }

    void noColourNoYaw()
    {
        // A grey camera (or a leader without its paint): front and back cannot be told.
        const Posed p = render(1.8, 30);
        cv::Mat grey;
        cv::cvtColor(p.image, grey, cv::COLOR_BGR2GRAY);
        cv::cvtColor(grey, grey, cv::COLOR_GRAY2BGR);
        QVERIFY(!estimateYaw(grey, p.window, p.viewClass).valid);
        // A window off the image is no crash and no estimate.
        QVERIFY(!estimateYaw(p.image, cv::Rect(-500, -500, 50, 22), p.viewClass).valid);
    }

    void angleArithmetic()
    {
        QCOMPARE(angleDifferenceDeg(170, -170), 20.0);
        QCOMPARE(angleDifferenceDeg(-90, 90), 180.0);
        QCOMPARE(angleDifferenceDeg(10, 370), 0.0);
    }
};

QTEST_APPLESS_MAIN(TestOrientation)
#include "testorientation.moc"
