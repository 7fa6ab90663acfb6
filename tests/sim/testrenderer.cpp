#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

#include <QTest>

#include "detection/viewclass.h"
#include "sim/simworld.h"

using namespace tandem;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/** A leader @p depthM ahead of the camera on its axis, at relative yaw @p yawDeg. */
Pose2D leaderAhead(const PinholeCamera& cam, double depthM, double yawDeg)
{
    const cv::Vec3d eye = cam.centre({0, 0, 0});
    return {eye[0] + depthM, eye[1], yawDeg * kDeg};
}

SceneStyle plainStyle()
{
    SceneStyle s;
    s.shadowStrength = 0;
    return s;
}

} // namespace

class TestRenderer : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void batteriesHaveTheSameGreyLevel()
    {
        const WifibotColours c;
        cv::Mat pixels(1, 2, CV_8UC3);
        pixels.at<cv::Vec3b>(0, 0) = cv::Vec3b(uchar(c.red[0]), uchar(c.red[1]), uchar(c.red[2]));
        pixels.at<cv::Vec3b>(0, 1)
            = cv::Vec3b(uchar(c.green[0]), uchar(c.green[1]), uchar(c.green[2]));
        cv::Mat grey;
        cv::cvtColor(pixels, grey, cv::COLOR_BGR2GRAY);
        QCOMPARE(int(grey.at<uchar>(0, 0)), int(grey.at<uchar>(0, 1)));
        QVERIFY(c.red[2] > 2 * c.red[1] && c.green[1] > 2 * c.green[2]); // still red and green
    }

    void truthBoxIsTheSilhouette()
    {
        // The leader's silhouette: where a frame with it differs from the same frame without.
        SoftwareRenderer renderer;
        const Pose2D follower{0, 0, 0};
        for (double yaw : {0.0, 35.0, 90.0, 150.0}) {
            const Pose2D leader = leaderAhead(renderer.camera(), 1.8, yaw);
            const cv::Mat empty = renderer.render(follower, {}, plainStyle());
            const cv::Mat with
                = renderer.render(follower, wifibotMesh(leader).triangles(), plainStyle());
            const LeaderTruth truth = renderer.leaderTruth();
            cv::Mat diff;
            cv::absdiff(empty, with, diff);
            cv::cvtColor(diff, diff, cv::COLOR_BGR2GRAY);
            const cv::Rect silhouette = cv::boundingRect(diff > 0);
            QVERIFY(truth.visible);
            QVERIFY2(std::abs(silhouette.x - truth.box.x) <= 1
                    && std::abs(silhouette.y - truth.box.y) <= 1
                    && std::abs(silhouette.br().x - truth.box.br().x) <= 1
                    && std::abs(silhouette.br().y - truth.box.br().y) <= 1,
                qPrintable(QStringLiteral("yaw %1").arg(yaw)));
        }
    }

    void windowBoxHoldsTheBody()
    {
        // The window box has the cascade window's aspect, holds the body (all but the mast),
        // and with nothing in the way all of the body is in view.
        SoftwareRenderer renderer;
        const Pose2D follower{0, 0, 0};
        for (double yaw : {0.0, 45.0, 90.0, 170.0}) {
            const Pose2D leader = leaderAhead(renderer.camera(), 2.0, yaw);
            const std::vector<Triangle> mesh = wifibotMesh(leader).triangles();
            renderer.render(follower, mesh, plainStyle());
            LeaderTruth truth = renderer.leaderTruth();
            renderer.measureBody(follower, mesh, &truth);
            const QString where = QStringLiteral("yaw %1").arg(yaw);
            QVERIFY2(truth.visibleFraction > 0.99, qPrintable(where));
            QVERIFY2(std::abs(truth.windowBox.width * 22.0 / 50.0 - truth.windowBox.height) <= 1.0,
                qPrintable(where));
            cv::Mat body = (renderer.idBuffer() >= uchar(SurfaceId::LeaderBody))
                & (renderer.idBuffer() != uchar(SurfaceId::LeaderMast));
            const cv::Rect seen = cv::boundingRect(body);
            QVERIFY2((seen & truth.windowBox) == seen, qPrintable(where));
            // The tight body box and the projected one agree to a pixel or two.
            QVERIFY2(std::abs(seen.width - truth.bodyBox.width) <= 2
                    && std::abs(seen.height - truth.bodyBox.height) <= 2,
                qPrintable(where));
            // Centred on the body, and as tight as the aspect allows on one axis.
            QVERIFY(std::abs(truth.windowBox.width - truth.bodyBox.width) <= 1
                || std::abs(truth.windowBox.height - truth.bodyBox.height) <= 1);
        }
    }

    void occlusionLowersTheVisibleFraction()
    {
        // A box between camera and leader hiding its left half.
        SoftwareRenderer renderer;
        const Pose2D follower{0, 0, 0};
        const Pose2D leader = leaderAhead(renderer.camera(), 2.0, 0.0);
        Mesh scene;
        const cv::Vec3d eye = renderer.camera().centre(follower);
        scene.addBox(Pose2D{eye[0] + 1.0, eye[1] + 0.1, 0}, {0, 0, 0.25}, {0.05, 0.2, 0.5},
            cv::Vec3f(90, 90, 90), SurfaceId::Clutter);
        const std::vector<Triangle> mesh = wifibotMesh(leader).triangles();
        scene.append(wifibotMesh(leader));
        renderer.render(follower, scene.triangles(), plainStyle());
        LeaderTruth truth = renderer.leaderTruth();
        renderer.measureBody(follower, mesh, &truth);
        QVERIFY2(truth.visibleFraction > 0.2 && truth.visibleFraction < 0.8,
            qPrintable(QString::number(truth.visibleFraction)));
        // The window box is where the whole body would be, not only the part in view.
        QVERIFY(truth.box.width < truth.windowBox.width * 0.8);
    }

    void windowAroundKeepsTheCentre()
    {
        const cv::Rect tall = windowAround(cv::Rect(100, 100, 40, 40), cv::Size(50, 22));
        QCOMPARE(tall, cv::Rect(75, 100, 91, 40));
        const cv::Rect wide = windowAround(cv::Rect(0, 0, 100, 10), cv::Size(50, 22));
        QCOMPARE(wide, cv::Rect(0, -17, 100, 44));
    }

    void sizeMatchesThePinholeCamera()
    {
        // Seen from behind at 160 cm the robot's ~36 cm width spans about 575 * 0.36 / 1.5 px
        // (its rear tyres are nearer than its centre): the paper's 133 px give or take 10 %.
        SoftwareRenderer renderer;
        const Pose2D leader = leaderAhead(renderer.camera(), 1.6, 0);
        renderer.render({0, 0, 0}, wifibotMesh(leader).triangles(), plainStyle());
        const LeaderTruth truth = renderer.leaderTruth();
        QVERIFY2(truth.box.width >= 125 && truth.box.width <= 146,
            qPrintable(QString::number(truth.box.width)));
        // Twice as far: about half as wide.
        renderer.render({0, 0, 0}, wifibotMesh(leaderAhead(renderer.camera(), 3.2, 0)).triangles(),
            plainStyle());
        const int far = renderer.leaderTruth().box.width;
        QVERIFY(std::abs(2 * far - truth.box.width) <= 0.12 * truth.box.width);
    }

    void batteryOrderTellsFrontFromBack()
    {
        SoftwareRenderer renderer;
        auto truthAt = [&](double yaw) {
            renderer.render({0, 0, 0},
                wifibotMesh(leaderAhead(renderer.camera(), 1.5, yaw)).triangles(), plainStyle());
            return renderer.leaderTruth();
        };
        const LeaderTruth back = truthAt(0);
        QVERIFY(back.redVisible && back.greenVisible);
        QVERIFY(back.greenCentroidX < back.redCentroidX); // green-red: back
        const LeaderTruth front = truthAt(180);
        QVERIFY(front.redVisible && front.greenVisible);
        QVERIFY(front.redCentroidX < front.greenCentroidX); // red-green: front
        const LeaderTruth left = truthAt(90);
        QVERIFY(left.greenVisible && left.greenPixels > 4 * left.redPixels);
        const LeaderTruth right = truthAt(-90);
        QVERIFY(right.redVisible && right.redPixels > 4 * right.greenPixels);
    }

    void geometryAndViewClasses()
    {
        const PinholeCamera cam;
        const Pose2D follower{0, 0, 0};
        const LeaderGeometry back = leaderGeometry(cam, follower, leaderAhead(cam, 1.6, 0));
        QVERIFY(std::fabs(back.distanceCm - 160.0) < 1e-9);
        QVERIFY(std::fabs(back.offsetCm) < 1e-9);
        QVERIFY(std::fabs(back.yawDeg) < 1e-9);
        QCOMPARE(back.viewClass, ViewClass::FrontBackExtreme);
        // 50 cm to the camera's right (the world's -y for a follower facing +x).
        Pose2D right = leaderAhead(cam, 2.0, 0);
        right.y -= 0.5;
        const LeaderGeometry g = leaderGeometry(cam, follower, right);
        QVERIFY(std::fabs(g.offsetCm - 50.0) < 1e-9);
        QVERIFY(std::fabs(g.yawDeg - std::atan2(0.5, 2.0) / kDeg) < 1e-9);

        QCOMPARE(viewClassForYaw(0), ViewClass::FrontBackExtreme);
        QCOMPARE(viewClassForYaw(-175), ViewClass::FrontBackExtreme);
        QCOMPARE(viewClassForYaw(25), ViewClass::FrontBack);
        QCOMPARE(viewClassForYaw(-155), ViewClass::FrontBack);
        QCOMPARE(viewClassForYaw(45), ViewClass::Unknown);
        QCOMPARE(viewClassForYaw(65), ViewClass::Side);
        QCOMPARE(viewClassForYaw(-95), ViewClass::SideExtreme);
        QVERIFY(roleCovers(CascadeRole::FrontBack, ViewClass::FrontBackExtreme));
        QVERIFY(!roleCovers(CascadeRole::SideExtreme, ViewClass::Side));
    }

    void deterministicForASeed()
    {
        SimWorld a(11);
        SimWorld b(11);
        SimWorld c(12);
        for (int i = 0; i < 3; ++i) {
            const SimFrame fa = a.renderRandom(0.2);
            const SimFrame fb = b.renderRandom(0.2);
            const SimFrame fc = c.renderRandom(0.2);
            QCOMPARE(cv::norm(fa.image, fb.image, cv::NORM_INF), 0.0);
            QCOMPARE(fa.truth.box, fb.truth.box);
            QVERIFY(cv::norm(fa.image, fc.image, cv::NORM_L1) > 0);
        }
    }

    void randomPosesSpanTheRanges()
    {
        SimWorld world(21);
        int visible = 0;
        int free = 0;
        double nearest = 1e9;
        double farthest = 0;
        bool partlyOutside = false;
        for (int i = 0; i < 60; ++i) {
            const SimFrame f = world.renderRandom(0.25);
            if (!f.leaderInScene) {
                ++free;
                QVERIFY(!f.truth.visible);
                continue;
            }
            nearest = std::min(nearest, f.geometry.distanceCm);
            farthest = std::max(farthest, f.geometry.distanceCm);
            if (f.truth.visible) {
                ++visible;
                partlyOutside
                    = partlyOutside || f.truth.box.x == 0 || f.truth.box.br().x == f.image.cols;
            }
        }
        QVERIFY(free >= 5 && free <= 30);
        QVERIFY(visible >= 25);
        QVERIFY(nearest >= 60 && nearest < 120);
        QVERIFY(farthest <= 450 && farthest > 350);
        QVERIFY(partlyOutside);
    }
};

QTEST_APPLESS_MAIN(TestRenderer)
#include "testrenderer.moc"
