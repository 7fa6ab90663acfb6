#include "evaluation/cascadeevaluation.h"

#include <algorithm>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/objdetect.hpp>

#include <QDir>
#include <QFile>
#include <QTextStream>

#include "detection/autogain.h"
#include "detection/orientation.h"
#include "detection/viewclass.h"
#include "estimation/orderstatistics.h"
#include "sim/lighting.h"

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

bool loadCascadeFile(const QString& path, cv::CascadeClassifier* cascade, QString* error)
{
    try {
        cascade->load(QFile::encodeName(path).toStdString());
    } catch (const cv::Exception& e) {
        *error = QStringLiteral("cascade '%1': %2").arg(path, QString::fromStdString(e.err));
        return false;
    }
    if (cascade->empty()) {
        *error = QStringLiteral("cascade '%1': cannot be loaded").arg(path);
        return false;
    }
    return true;
}

namespace {

/** The grey image of a truth row (brightened with @p gain); the error names truth.csv's line. */
cv::Mat readRowImage(const QString& dirPath, const TruthRow& row, QString* error, bool gain,
    cv::ImreadModes mode = cv::IMREAD_GRAYSCALE)
{
    cv::Mat grey = cv::imread(QFile::encodeName(row.imagePath).toStdString(), mode);
    if (grey.empty()) {
        *error = QStringLiteral("%1/truth.csv:%2: image '%3' cannot be read")
                     .arg(dirPath)
                     .arg(row.line)
                     .arg(row.imagePath);
        return grey;
    }
    return gain && grey.type() == CV_8UC1 ? autoGained(grey) : grey;
}

/** Whether a row's leader is one to count: wholly in the image, in view, in range. */
bool counted(const TruthRow& row, const cv::Size& image, const CascadeEvaluationOptions& o)
{
    const cv::Rect& t = row.window;
    return row.visible && (t & cv::Rect(0, 0, image.width, image.height)) == t
        && row.visibleFraction >= o.minVisibleFraction && row.distanceCm >= o.minDistanceCm
        && row.distanceCm <= o.maxDistanceCm
        && (o.viewClasses.isEmpty() || o.viewClasses.contains(row.viewClass));
}

// options.progress with the frame @p index (1-based) taken up of @p rows, maxFrames at most.
void reportRow(const CascadeEvaluationOptions& o, int index, std::size_t rows)
{
    if (o.progress) {
        const int total = o.maxFrames >= 0 ? std::min(int(rows), o.maxFrames) : int(rows);
        o.progress(std::min(index, total), total);
    }
}

} // namespace

bool readTruthTable(const QString& dirPath, std::vector<TruthRow>* rows, QString* error)
{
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
    const int cYaw = column("yaw_deg");
    const int cOffset = column("offset_cm");
    const int cClass = column("view_class");
    const int cInScene = column("leader_in_scene");
    const int cWindow = column("window_left");
    const int cFraction = column("visible_fraction");
    const int cLight = column("light"); // since the light levels; -1 before
    const int cRobot = column("robot"); // since several robots; -1 before
    if (cFile < 0 || cVisible < 0 || cDistance < 0 || cYaw < 0 || cOffset < 0 || cClass < 0
        || cInScene < 0) {
        *error = QStringLiteral("%1:1: not a Tandem truth.csv header").arg(csv.fileName());
        return false;
    }
    if (cWindow < 0 || cFraction < 0) {
        *error = QStringLiteral("%1:1: no window_left or visible_fraction column: rendered by an "
                                "older tandem-cli, render the data set again")
                     .arg(csv.fileName());
        return false;
    }
    rows->clear();
    int line = 1;
    while (!in.atEnd()) {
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
        TruthRow row;
        row.line = line;
        row.imagePath = dir.filePath(f[cFile]);
        row.inScene = f[cInScene] == QLatin1String("1");
        row.visible = f[cVisible] == QLatin1String("1");
        row.distanceCm = f[cDistance].toDouble();
        row.yawDeg = f[cYaw].toDouble();
        row.offsetCm = f[cOffset].toDouble();
        row.viewClass = f[cClass];
        if (row.visible) {
            row.window = cv::Rect(f[cWindow].toInt(), f[cWindow + 1].toInt(),
                f[cWindow + 2].toInt(), f[cWindow + 3].toInt());
            row.visibleFraction = f[cFraction].toDouble();
        }
        if (cRobot >= 0) {
            bool ok = false;
            row.robot = f[cRobot].toInt(&ok);
            if (ok && row.robot > 0) {
                *error = QStringLiteral("%1:%2: a render of several robots (robot %3): the "
                                        "evaluations take one robot per frame, render with "
                                        "--robots 1")
                             .arg(csv.fileName())
                             .arg(line)
                             .arg(row.robot);
                return false;
            }
            if (!ok || row.robot < 0) {
                *error = QStringLiteral("%1:%2: robot '%3' is not a robot number")
                             .arg(csv.fileName())
                             .arg(line)
                             .arg(f[cRobot]);
                return false;
            }
        }
        if (cLight >= 0) {
            row.light = f[cLight];
            if (!lightConditionFromName(row.light) || row.light == QLatin1String("mixed")) {
                *error = QStringLiteral("%1:%2: light '%3' is not normal, dim, bright or backlit")
                             .arg(csv.fileName())
                             .arg(line)
                             .arg(row.light);
                return false;
            }
        }
        rows->push_back(row);
    }
    return true;
}

namespace {

/** The counts of @p light in @p byLight, added in lightConditionNames() order when new. */
LightEvaluation& lightCounts(std::vector<LightEvaluation>& byLight, const QString& light)
{
    for (LightEvaluation& l : byLight) {
        if (l.light == light) {
            return l;
        }
    }
    const QStringList order = lightConditionNames();
    auto at = std::find_if(byLight.begin(), byLight.end(),
        [&](const LightEvaluation& l) { return order.indexOf(l.light) > order.indexOf(light); });
    return *byLight.insert(at, LightEvaluation{light});
}

} // namespace

bool evaluateCascade(const QString& cascadePath, const QString& dirPath,
    const CascadeEvaluationOptions& o, CascadeEvaluation* r, QString* error)
{
    cv::CascadeClassifier cascade;
    std::vector<TruthRow> rows;
    if (!loadCascadeFile(cascadePath, &cascade, error) || !readTruthTable(dirPath, &rows, error)) {
        return false;
    }
    *r = {};
    double iouSum = 0;
    int taken = 0;
    for (const TruthRow& row : rows) {
        reportRow(o, ++taken, rows.size());
        if (o.maxFrames >= 0 && r->frames >= o.maxFrames) {
            break;
        }
        const cv::Mat grey = readRowImage(dirPath, row, error, o.autoGain);
        if (grey.empty()) {
            return false;
        }
        std::vector<cv::Rect> detections;
        cascade.detectMultiScale(grey, detections, o.scaleFactor, o.minNeighbours);
        ++r->frames;
        std::vector<cv::Rect> truth;
        if (row.visible) {
            truth.push_back(row.window);
        }
        const FrameMatch m = matchDetections(truth, detections, o.minIou);
        r->falsePositives += m.falsePositives;
        if (!row.inScene) {
            ++r->leaderFreeFrames;
            r->leaderFreeFalsePositives += int(detections.size());
        }
        LightEvaluation* light = nullptr;
        if (!row.light.isEmpty()) {
            light = &lightCounts(r->byLight, row.light);
            ++light->frames;
            light->falsePositives += m.falsePositives;
        }
        if (counted(row, grey.size(), o)) {
            ++r->leaders;
            r->found += m.found;
            if (light) {
                ++light->leaders;
                light->found += m.found;
            }
            if (m.bestIou.front() > 0.1) {
                ++r->overlapping;
                iouSum += m.bestIou.front();
            }
        }
    }
    r->meanBestIou = r->overlapping ? iouSum / r->overlapping : 0.0;
    return true;
}

bool collectCalibrationPairs(const QString& cascadePath, const QString& dirPath,
    const CascadeEvaluationOptions& o, std::vector<CalibrationPair>* pairs, QString* error)
{
    cv::CascadeClassifier cascade;
    std::vector<TruthRow> rows;
    if ((!cascadePath.isEmpty() && !loadCascadeFile(cascadePath, &cascade, error))
        || !readTruthTable(dirPath, &rows, error)) {
        return false;
    }
    pairs->clear();
    cv::Size frame; // the data set's frame size, read off its first image
    int taken = 0;
    for (const TruthRow& row : rows) {
        reportRow(o, ++taken, rows.size());
        if (!row.visible) {
            continue;
        }
        if (frame.empty()) {
            const cv::Mat first = readRowImage(dirPath, row, error, o.autoGain);
            if (first.empty()) {
                return false;
            }
            frame = first.size();
        }
        if (cascadePath.isEmpty() && !counted(row, frame, o)) {
            continue;
        }
        const auto pair = [&](const cv::Rect& r) {
            return CalibrationPair{double(r.width), r.x + r.width / 2.0 - frame.width / 2.0,
                row.distanceCm, row.offsetCm, row.viewClass, r.y + r.height / 2.0};
        };
        if (cascadePath.isEmpty()) {
            pairs->push_back(pair(row.window));
            continue;
        }
        const cv::Mat grey = readRowImage(dirPath, row, error, o.autoGain);
        if (grey.empty()) {
            return false;
        }
        if (!counted(row, grey.size(), o)) {
            continue;
        }
        std::vector<cv::Rect> found;
        cascade.detectMultiScale(grey, found, o.scaleFactor, o.minNeighbours);
        double best = 0;
        const cv::Rect* match = nullptr;
        for (const cv::Rect& r : found) {
            const double iou = intersectionOverUnion(r, row.window);
            if (iou >= o.minIou && iou > best) {
                best = iou;
                match = &r;
            }
        }
        if (match) {
            pairs->push_back(pair(*match));
        }
    }
    return true;
}

bool evaluateOrientation(const QString& cascadeDir, const QString& dirPath,
    const CascadeEvaluationOptions& o, OrientationEvaluation* r, QString* error)
{
    const QDir cascades(cascadeDir);
    struct Oriented
    {
        ViewClass viewClass;
        cv::CascadeClassifier cascade;
    };
    std::vector<Oriented> oriented;
    for (const QString& name : wifiCascadeNames()) {
        const CascadeRole role = cascadeRoleFromName(name);
        if (!isOriented(role)) {
            continue;
        }
        Oriented c{viewClassOf(role), {}};
        if (!loadCascadeFile(cascades.filePath(name + QStringLiteral(".xml")), &c.cascade, error)) {
            return false;
        }
        oriented.push_back(std::move(c));
    }
    std::vector<TruthRow> rows;
    if (!readTruthTable(dirPath, &rows, error)) {
        return false;
    }
    *r = {};
    std::vector<double> yawErrors;
    int taken = 0;
    for (const TruthRow& row : rows) {
        reportRow(o, ++taken, rows.size());
        if (o.maxFrames >= 0 && r->frames >= o.maxFrames) {
            break;
        }
        ++r->frames;
        if (!row.visible) {
            continue;
        }
        const ViewClass truth = viewClassFromName(row.viewClass);
        const bool frontBack = roleCovers(CascadeRole::FrontBack, truth);
        const bool side = roleCovers(CascadeRole::Side, truth);
        // The same grey image as the other evaluations read (imread's own conversion); the
        // colour one only for a leader to estimate the yaw of.
        const cv::Mat grey = readRowImage(dirPath, row, error, o.autoGain);
        if (grey.empty()) {
            return false;
        }
        if (!counted(row, grey.size(), o)) {
            continue;
        }
        // Each group's strength: the most neighbours any of its cascades gathers on the leader;
        // the strongest cascade's window and class go to the yaw estimate.
        int frontBackScore = 0;
        int sideScore = 0;
        int strongest = 0;
        ViewClass decided = ViewClass::Unknown;
        cv::Rect decidedWindow;
        for (Oriented& c : oriented) {
            std::vector<cv::Rect> found;
            std::vector<int> neighbours;
            c.cascade.detectMultiScale(grey, found, neighbours, o.scaleFactor, o.minNeighbours);
            int best = 0;
            for (size_t i = 0; i < found.size(); ++i) {
                if (intersectionOverUnion(found[i], row.window) >= o.minIou
                    && neighbours[i] > best) {
                    best = neighbours[i];
                    if (best > strongest) {
                        strongest = best;
                        decided = c.viewClass;
                        decidedWindow = found[i];
                    }
                }
            }
            const bool fb = roleCovers(CascadeRole::FrontBack, c.viewClass);
            int& score = fb ? frontBackScore : sideScore;
            score = std::max(score, best);
        }
        if (strongest > 0) {
            ++r->yawLeaders;
            const cv::Mat frame = readRowImage(dirPath, row, error, false, cv::IMREAD_COLOR);
            if (frame.empty()) {
                return false;
            }
            const YawEstimate yaw = estimateYaw(frame, decidedWindow, decided);
            if (yaw.valid) {
                yawErrors.push_back(angleDifferenceDeg(yaw.yawDeg, row.yawDeg));
            }
        }
        if (!frontBack && !side) {
            continue; // a diagonal: no group is right
        }
        ++r->leaders;
        (frontBack ? r->frontBackLeaders : r->sideLeaders) += 1;
        if (frontBackScore == 0 && sideScore == 0) {
            ++r->undecided;
        } else if (frontBack ? frontBackScore > sideScore : sideScore > frontBackScore) {
            ++r->correct;
            (frontBack ? r->frontBackCorrect : r->sideCorrect) += 1;
        }
    }
    r->yawEstimated = int(yawErrors.size());
    r->medianYawErrorDeg = median(yawErrors);
    r->yawWithin30 = int(
        std::count_if(yawErrors.begin(), yawErrors.end(), [](double e) { return e <= 30.0; }));
    return true;
}

} // namespace tandem
