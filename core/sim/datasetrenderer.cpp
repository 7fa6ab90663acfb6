#include "sim/datasetrenderer.h"

#include <cmath>
#include <numbers>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <QDir>
#include <QFile>
#include <QSaveFile>
#include <QTextStream>

#include "annotation/datasetimport.h"
#include "annotation/imglabdataset.h"
#include "detection/viewclass.h"
#include "sim/crossingrobots.h"
#include "sim/simworld.h"
#include "video/framesource.h"

namespace tandem {

QString truthCsvHeader()
{
    return QStringLiteral(
        "file,leader_visible,distance_cm,offset_cm,yaw_deg,view_class,left,top,"
        "width,height,visible_pixels,red_visible,green_visible,leader_in_scene,"
        "window_left,window_top,window_width,window_height,visible_fraction,light,"
        "light_level,robot");
}

QString datasetLabel(int viewClass)
{
    const auto c = ViewClass(viewClass);
    return c == ViewClass::Unknown ? QStringLiteral("diagonal") : viewClassName(c);
}

QStringList datasetLabelsForRole(CascadeRole role)
{
    QStringList labels;
    for (ViewClass c : {ViewClass::FrontBack, ViewClass::Side, ViewClass::FrontBackExtreme,
             ViewClass::SideExtreme, ViewClass::Unknown}) {
        if (roleCovers(role, c)) {
            labels << datasetLabel(int(c));
        }
    }
    return labels;
}

namespace {

bool loadBackdrops(const QString& dir, std::vector<cv::Mat>* out, QString* error)
{
    QString why;
    auto source = openFrameSource(dir, &why);
    if (!source) {
        *error = QStringLiteral("--backgrounds: %1").arg(why);
        return false;
    }
    Frame frame;
    while (source->read(frame)) {
        out->push_back(frame.image);
    }
    if (!source->errorString().isEmpty()) {
        *error = QStringLiteral("--backgrounds: %1").arg(source->errorString());
        return false;
    }
    return true;
}

QString number(double v)
{
    return QString::number(v, 'f', 2);
}

} // namespace

cv::Mat renderContactSheet(std::uint32_t seed)
{
    SoftwareRenderer renderer;
    SceneStyle style;
    style.textureSeed = seed;
    style.roomHalfSizeM = 6.0;
    style.lightAzimuth = 2.3;
    style.lightElevation = 0.8;
    const Pose2D follower{0, 0, 0};
    const cv::Vec3d eye = renderer.camera().centre(follower);
    std::vector<cv::Mat> rows;
    for (double distance : {1.0, 1.6, 3.0}) {
        std::vector<cv::Mat> tiles;
        for (double yaw : {0.0, 45.0, 90.0, 135.0, 180.0}) {
            const Pose2D leader{eye[0] + distance, eye[1], yaw * std::numbers::pi / 180.0};
            cv::Mat image = renderer.render(follower, wifibotMesh(leader).triangles(), style);
            LeaderTruth truth = renderer.leaderTruth();
            renderer.measureBody(follower, wifibotMesh(leader).triangles(), &truth);
            const LeaderGeometry g = leaderGeometry(renderer.camera(), follower, leader);
            cv::rectangle(image, truth.box, cv::Scalar(0, 230, 255), 1);
            cv::rectangle(image, truth.windowBox, cv::Scalar(255, 160, 0), 1);
            const std::string label = cv::format("%.0f cm, yaw %.0f, %s, w %d px", g.distanceCm,
                g.yawDeg, datasetLabel(int(g.viewClass)).toStdString().c_str(), truth.box.width);
            cv::rectangle(
                image, cv::Rect(0, 0, image.cols, 34), cv::Scalar(30, 30, 30), cv::FILLED);
            cv::putText(image, label, cv::Point(10, 24), cv::FONT_HERSHEY_SIMPLEX, 0.7,
                cv::Scalar(255, 255, 255), 2, cv::LINE_AA);
            cv::resize(image, image, cv::Size(320, 240), 0, 0, cv::INTER_AREA);
            tiles.push_back(image);
        }
        cv::Mat row;
        cv::hconcat(tiles, row);
        rows.push_back(row);
    }
    cv::Mat sheet;
    cv::vconcat(rows, sheet);
    return sheet;
}

bool renderDataset(
    const RenderDatasetOptions& o, QString* error, const std::function<void(int, int)>& progress)
{
    const QDir out(o.outDir);
    if (!out.mkpath(QStringLiteral("images"))) {
        *error = QStringLiteral("%1: cannot create the folder")
                     .arg(out.filePath(QStringLiteral("images")));
        return false;
    }
    SimWorld world(o.seed);
    world.setViewClasses(o.viewClasses);
    world.setLight(o.light);
    if (!o.backgroundsDir.isEmpty()) {
        std::vector<cv::Mat> backdrops;
        if (!loadBackdrops(o.backgroundsDir, &backdrops, error)) {
            return false;
        }
        world.setBackdrops(std::move(backdrops));
    }

    QSaveFile truthFile(out.filePath(QStringLiteral("truth.csv")));
    if (!truthFile.open(QIODevice::WriteOnly | QIODevice::Text)) {
        *error = QStringLiteral("%1: cannot be written: %2")
                     .arg(truthFile.fileName(), truthFile.errorString());
        return false;
    }
    QTextStream truth(&truthFile);
    truth << truthCsvHeader() << "\n";

    ImglabDataset dataset;
    dataset.name = QStringLiteral("Tandem simulated Wifibot renders");
    dataset.comment = QStringLiteral("seed %1, %2 frames, %3")
                          .arg(o.seed)
                          .arg(o.count)
                          .arg(o.sequence ? QStringLiteral("sequence, trajectory ")
                                      + trajectoryName(o.trajectory)
                                          : QStringLiteral("random poses"));

    // A sequence: the follower stands still, the leader starts 1.6 m ahead, back to the camera.
    const PinholeCamera& camera = world.camera();
    const Pose2D follower{0, 0, 0};
    const cv::Vec3d eye = camera.centre(follower);
    DiffDrive leader(WifibotModel{}, Pose2D{eye[0] + 1.6, eye[1], 0.0});
    const LeaderTrajectory trajectory(o.trajectory, o.seed);
    CrossingRobots others(o.sequence ? o.robots : 1, o.seed);
    const double dt = 1.0 / o.fps;

    for (int i = 0; i < o.count; ++i) {
        SimFrame frame;
        if (o.sequence) {
            const Pose2D pose = leader.pose();
            if (others.count() == 0) {
                frame = world.renderPoses(follower, &pose, i);
            } else {
                others.update(i * dt, follower, pose);
                std::vector<Pose2D> robots{pose};
                robots.insert(robots.end(), others.poses().begin(), others.poses().end());
                frame = world.renderRobots(follower, robots, i);
            }
            const auto [l, r]
                = LeaderTrajectory::wheelSpeeds(trajectory.at(i * dt), leader.model().trackM);
            leader.step(l, r, dt);
        } else {
            frame = world.renderRandom(o.leaderFree);
        }
        const QString file = QStringLiteral("images/%1.png").arg(i, 6, 10, QLatin1Char('0'));
        if (!writeImageFile(out.filePath(file), frame.image, error)) {
            return false;
        }
        // A leader-free frame still has its row, of robot 0, not in the scene.
        std::vector<RobotInFrame> robots = frame.robots;
        if (robots.empty()) {
            robots.push_back({0, frame.truth, frame.geometry});
        }
        ImglabImage image{file, {}};
        for (const RobotInFrame& robot : robots) {
            const LeaderTruth& t = robot.truth;
            const bool visible = frame.leaderInScene && t.visible;
            const cv::Rect& b = t.box;
            truth << file << ',' << (visible ? 1 : 0) << ',';
            if (frame.leaderInScene) {
                const LeaderGeometry& g = robot.geometry;
                truth << number(g.distanceCm) << ',' << number(g.offsetCm) << ','
                      << number(g.yawDeg) << ',' << datasetLabel(int(g.viewClass)) << ',';
            } else {
                truth << ",,,,";
            }
            if (visible) {
                truth << b.x << ',' << b.y << ',' << b.width << ',' << b.height << ',';
            } else {
                truth << ",,,,";
            }
            truth << t.visiblePixels << ',' << (t.redVisible ? 1 : 0) << ','
                  << (t.greenVisible ? 1 : 0) << ',' << (frame.leaderInScene ? 1 : 0);
            const cv::Rect& w = t.windowBox;
            if (visible) {
                truth << ',' << w.x << ',' << w.y << ',' << w.width << ',' << w.height << ','
                      << number(t.visibleFraction);
            } else {
                truth << ",,,,,";
            }
            truth << ',' << lightConditionName(frame.light.condition) << ','
                  << number(frame.light.level) << ',' << robot.robot << "\n";

            if (visible) {
                ImglabBox box;
                box.rect = t.windowBox;
                box.label = datasetLabel(int(robot.geometry.viewClass));
                // A robot cut by the frame's edge or hidden in part is marked ignore: neither a
                // positive to train on nor a miss to count against a detector.
                box.ignore = boxIgnored(t, frame.image.size());
                image.boxes.push_back(box);
            }
        }
        dataset.images.push_back(image);
        if (progress) {
            progress(i + 1, o.count);
        }
    }
    truth.flush();
    if (truthFile.error() != QFileDevice::NoError || !truthFile.commit()) {
        *error = QStringLiteral("%1: write failed: %2")
                     .arg(truthFile.fileName(), truthFile.errorString());
        return false;
    }
    return dataset.save(out.filePath(QStringLiteral("dataset.xml")), error);
}

} // namespace tandem
