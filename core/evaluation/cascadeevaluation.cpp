#include "evaluation/cascadeevaluation.h"

#include <algorithm>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/objdetect.hpp>

#include <QDir>
#include <QFile>
#include <QTextStream>

namespace tandem {

double intersectionOverUnion(const cv::Rect& a, const cv::Rect& b)
{
    const double inter = (a & b).area();
    const double uni = double(a.area()) + double(b.area()) - inter;
    return uni > 0 ? inter / uni : 0.0;
}

FrameMatch matchDetections(
    const std::vector<cv::Rect>& truth, const std::vector<cv::Rect>& detections, double minIou)
{
    FrameMatch m;
    m.truths = int(truth.size());
    std::vector<bool> used(detections.size(), false);
    for (const cv::Rect& t : truth) {
        double best = 0;
        int bestIndex = -1;
        for (size_t d = 0; d < detections.size(); ++d) {
            const double iou = intersectionOverUnion(t, detections[d]);
            if (iou > best) {
                best = iou;
                bestIndex = int(d);
            }
        }
        m.bestIou.push_back(best);
        if (bestIndex >= 0 && best >= minIou) {
            ++m.found;
            used[size_t(bestIndex)] = true;
        }
    }
    // Detections overlapping a found leader well are not false positives either (a second
    // window on the same robot); the rest are.
    for (size_t d = 0; d < detections.size(); ++d) {
        if (used[d]) {
            continue;
        }
        bool onATruth = false;
        for (const cv::Rect& t : truth) {
            onATruth = onATruth || intersectionOverUnion(t, detections[d]) >= minIou;
        }
        m.falsePositives += onATruth ? 0 : 1;
    }
    return m;
}

bool evaluateCascade(const QString& cascadePath, const QString& dirPath,
    const CascadeEvaluationOptions& o, CascadeEvaluation* r, QString* error)
{
    cv::CascadeClassifier cascade;
    try {
        cascade.load(QFile::encodeName(cascadePath).toStdString());
    } catch (const cv::Exception& e) {
        *error = QStringLiteral("cascade '%1': %2").arg(cascadePath, QString::fromStdString(e.err));
        return false;
    }
    if (cascade.empty()) {
        *error = QStringLiteral("cascade '%1': cannot be loaded").arg(cascadePath);
        return false;
    }
    const QDir dir(dirPath);
    QFile csv(dir.filePath(QStringLiteral("truth.csv")));
    if (!csv.open(QIODevice::ReadOnly | QIODevice::Text)) {
        *error = QStringLiteral("%1: cannot be read").arg(csv.fileName());
        return false;
    }
    QTextStream in(&csv);
    const QStringList header = in.readLine().split(QLatin1Char(','));
    const auto column = [&](const char* name) { return header.indexOf(QLatin1String(name)); };
    const int cFile = column("file");
    const int cVisible = column("leader_visible");
    const int cDistance = column("distance_cm");
    const int cLeft = column("left");
    const int cInScene = column("leader_in_scene");
    if (cFile < 0 || cVisible < 0 || cDistance < 0 || cLeft < 0 || cInScene < 0) {
        *error = QStringLiteral("%1:1: not a Tandem truth.csv header").arg(csv.fileName());
        return false;
    }
    *r = {};
    double iouSum = 0;
    int line = 1;
    while (!in.atEnd() && (o.maxFrames < 0 || r->frames < o.maxFrames)) {
        ++line;
        const QStringList f = in.readLine().split(QLatin1Char(','));
        if (f.size() < header.size()) {
            *error = QStringLiteral("%1:%2: %3 fields, %4 expected")
                         .arg(csv.fileName())
                         .arg(line)
                         .arg(f.size())
                         .arg(header.size());
            return false;
        }
        const QString imagePath = dir.filePath(f[cFile]);
        const cv::Mat grey
            = cv::imread(QFile::encodeName(imagePath).toStdString(), cv::IMREAD_GRAYSCALE);
        if (grey.empty()) {
            *error = QStringLiteral("%1:%2: image '%3' cannot be read")
                         .arg(csv.fileName())
                         .arg(line)
                         .arg(imagePath);
            return false;
        }
        std::vector<cv::Rect> detections;
        cascade.detectMultiScale(grey, detections, o.scaleFactor, o.minNeighbours);
        ++r->frames;
        std::vector<cv::Rect> truth;
        if (f[cVisible] == QLatin1String("1")) {
            truth.emplace_back(
                f[cLeft].toInt(), f[cLeft + 1].toInt(), f[cLeft + 2].toInt(), f[cLeft + 3].toInt());
        }
        const FrameMatch m = matchDetections(truth, detections, o.minIou);
        r->falsePositives += m.falsePositives;
        if (f[cInScene] == QLatin1String("0")) {
            ++r->leaderFreeFrames;
            r->leaderFreeFalsePositives += int(detections.size());
        }
        if (!truth.empty()) {
            const cv::Rect& t = truth.front();
            const double distance = f[cDistance].toDouble();
            const bool whole = t.x > 0 && t.y > 0 && t.br().x < grey.cols && t.br().y < grey.rows;
            if (whole && distance >= o.minDistanceCm && distance <= o.maxDistanceCm) {
                ++r->leaders;
                r->found += m.found;
                if (m.bestIou.front() > 0.1) {
                    ++r->overlapping;
                    iouSum += m.bestIou.front();
                }
            }
        }
    }
    r->meanBestIou = r->overlapping ? iouSum / r->overlapping : 0.0;
    return true;
}

} // namespace tandem
