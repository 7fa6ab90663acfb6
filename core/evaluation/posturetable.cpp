#include "evaluation/posturetable.h"

#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include <QDir>

#include "detection/viewclass.h"
#include "evaluation/cascadeevaluation.h"
#include "sim/datasetrenderer.h"
#include "sim/simworld.h"

namespace tandem {

bool runPostureTable(const PostureTableOptions& o, PostureTable* table, QString* error,
    const std::function<void(int, int)>& progress)
{
    const QDir dir(o.cascadeDir);
    std::vector<cv::CascadeClassifier> cascades;
    table->cascades.clear();
    table->cases.clear();
    for (const QString& name : wifiCascadeNames()) {
        const QString path = dir.filePath(name + QStringLiteral(".xml"));
        cv::CascadeClassifier c;
        if (!loadCascadeFile(path, &c, error)) {
            return false;
        }
        cascades.push_back(c);
        table->cascades << name;
    }
    const int total = int(o.yawsDeg.size() * o.distancesCm.size());
    int image = 0;
    for (double yaw : o.yawsDeg) {
        for (double distance : o.distancesCm) {
            ++image;
            // A world of its own per case: its room, clutter and light.
            SimWorld world(o.seed * 1000u + std::uint32_t(image));
            const Pose2D follower{0, 0, 0};
            const cv::Vec3d eye = world.camera().centre(follower);
            const Pose2D leader{eye[0] + distance / 100.0, eye[1], yaw * std::numbers::pi / 180.0};
            PostureCase c;
            c.image = image;
            std::vector<int> hits(cascades.size(), 0);
            for (int f = 0; f < o.frames; ++f) {
                const SimFrame frame = world.renderPoses(follower, &leader, f);
                c.yawDeg = frame.geometry.yawDeg;
                c.distanceCm = frame.geometry.distanceCm;
                c.viewClass = datasetLabel(int(frame.geometry.viewClass));
                cv::Mat grey;
                cv::cvtColor(frame.image, grey, cv::COLOR_BGR2GRAY);
                for (size_t k = 0; k < cascades.size(); ++k) {
                    std::vector<cv::Rect> found;
                    cascades[k].detectMultiScale(grey, found, o.scaleFactor, o.minNeighbours);
                    for (const cv::Rect& r : found) {
                        if (intersectionOverUnion(r, frame.truth.windowBox) >= o.minIou) {
                            ++hits[k];
                            break;
                        }
                    }
                }
            }
            for (int h : hits) {
                c.detectedPercent.push_back(o.frames ? 100.0 * h / o.frames : 0.0);
            }
            table->cases.push_back(c);
            if (progress) {
                progress(image, total);
            }
        }
    }
    return true;
}

QString PostureTable::markdown() const
{
    QString s = QStringLiteral("| image | yaw | distance | class |");
    QString rule = QStringLiteral("|---|---|---|---|");
    for (const QString& name : cascades) {
        s += QLatin1Char(' ') + name + QStringLiteral(" |");
        rule += QStringLiteral("---|");
    }
    s += QLatin1Char('\n') + rule + QLatin1Char('\n');
    const int frontBack = int(cascades.indexOf(QStringLiteral("wifi_front_back")));
    const int side = int(cascades.indexOf(QStringLiteral("wifi_side")));
    const int fbExtreme = int(cascades.indexOf(QStringLiteral("wifi_fb_extreme")));
    const int sideExtreme = int(cascades.indexOf(QStringLiteral("wifi_side_extreme")));
    for (const PostureCase& c : cases) {
        s += QStringLiteral("| %1 | %2° | %3 cm | %4 |")
                 .arg(c.image)
                 .arg(c.yawDeg, 0, 'f', 0)
                 .arg(c.distanceCm, 0, 'f', 0)
                 .arg(c.viewClass);
        for (int k = 0; k < int(c.detectedPercent.size()); ++k) {
            const double p = c.detectedPercent[size_t(k)];
            int rival = -1;
            if (k == frontBack || k == side) {
                rival = k == frontBack ? side : frontBack;
            } else if (k == fbExtreme || k == sideExtreme) {
                rival = k == fbExtreme ? sideExtreme : fbExtreme;
            }
            const bool dominant = rival >= 0 && p > c.detectedPercent[size_t(rival)];
            const QString cell = QString::number(p, 'f', 1) + QStringLiteral(" %");
            s += QLatin1Char(' ') + (dominant ? QStringLiteral("**%1**").arg(cell) : cell)
                + QStringLiteral(" |");
        }
        s += QLatin1Char('\n');
    }
    return s;
}

QString PostureTable::csv() const
{
    QString s = QStringLiteral("image,yaw_deg,distance_cm,view_class");
    for (const QString& name : cascades) {
        s += QLatin1Char(',') + name;
    }
    s += QLatin1Char('\n');
    for (const PostureCase& c : cases) {
        s += QStringLiteral("%1,%2,%3,%4")
                 .arg(c.image)
                 .arg(c.yawDeg, 0, 'f', 1)
                 .arg(c.distanceCm, 0, 'f', 1)
                 .arg(c.viewClass);
        for (double p : c.detectedPercent) {
            s += QLatin1Char(',') + QString::number(p, 'f', 1);
        }
        s += QLatin1Char('\n');
    }
    return s;
}

} // namespace tandem
