#include "training/cascademodel.h"

#include <opencv2/core.hpp>

#include <QFile>

namespace tandem {

namespace {

bool sameFeature(const HaarFeature& a, const HaarFeature& b)
{
    if (a.tilted != b.tilted || a.count != b.count) {
        return false;
    }
    for (int k = 0; k < 3; ++k) {
        if (a.rect[k] != b.rect[k] || a.weight[k] != b.weight[k]) {
            return false;
        }
    }
    return true;
}

} // namespace

int TrainedCascade::addFeature(const HaarFeature& f)
{
    for (int i = 0; i < int(features.size()); ++i) {
        if (sameFeature(features[size_t(i)], f)) {
            return i;
        }
    }
    features.push_back(f);
    return int(features.size()) - 1;
}

double TrainedCascade::stageSum(const SampleSet& samples, int i, int s) const
{
    double sum = 0;
    for (const WeakStump& w : stages[size_t(s)].weaks) {
        const float v = samples.value(features[size_t(w.feature)], i);
        sum += double(v < w.threshold ? w.left : w.right);
    }
    return sum;
}

bool TrainedCascade::accepts(const SampleSet& samples, int i, int stageCount) const
{
    if (samples.isFlat(i)) {
        return false;
    }
    const int n = stageCount < 0 ? int(stages.size()) : stageCount;
    for (int s = 0; s < n; ++s) {
        // OpenCV lowers each stage threshold by 1e-5 on load; accept as it will.
        if (stageSum(samples, i, s) < double(stages[size_t(s)].threshold - 1e-5f)) {
            return false;
        }
    }
    return true;
}

bool TrainedCascade::save(const QString& path, QString* error) const
{
    const QString temporary = path + QStringLiteral(".part.xml");
    try {
        cv::FileStorage fs(QFile::encodeName(temporary).toStdString(), cv::FileStorage::WRITE);
        if (!fs.isOpened()) {
            *error = QStringLiteral("%1: cannot be written").arg(temporary);
            return false;
        }
        fs << "cascade"
           << "{";
        fs << "stageType"
           << "BOOST";
        fs << "featureType"
           << "HAAR";
        fs << "height" << window.height;
        fs << "width" << window.width;
        fs << "stageParams"
           << "{"
           << "boostType"
           << "GAB"
           << "minHitRate" << minHitRate << "maxFalseAlarm" << maxFalseAlarm << "weightTrimRate"
           << 0.95 << "maxDepth" << 1 << "maxWeakCount" << maxWeakCount << "}";
        fs << "featureParams"
           << "{"
           << "maxCatCount" << 0 << "featSize" << 1 << "mode" << haarModeName(mode).toStdString()
           << "}";
        fs << "stageNum" << int(stages.size());
        fs << "stages"
           << "[";
        for (const TrainedStage& s : stages) {
            fs << "{"
               << "maxWeakCount" << int(s.weaks.size()) << "stageThreshold" << s.threshold;
            fs << "weakClassifiers"
               << "[";
            for (const WeakStump& w : s.weaks) {
                fs << "{"
                   << "internalNodes"
                   << "[:" << 0 << -1 << w.feature << w.threshold << "]";
                fs << "leafValues"
                   << "[:" << w.left << w.right << "]"
                   << "}";
            }
            fs << "]"
               << "}";
        }
        fs << "]";
        fs << "features"
           << "[";
        for (const HaarFeature& f : features) {
            fs << "{"
               << "rects"
               << "[";
            for (int k = 0; k < f.count; ++k) {
                const cv::Rect& r = f.rect[k];
                fs << "[:" << r.x << r.y << r.width << r.height << f.weight[k] << "]";
            }
            fs << "]"
               << "tilted" << (f.tilted ? 1 : 0) << "}";
        }
        fs << "]";
        fs << "}";
        fs.release();
    } catch (const cv::Exception& e) {
        *error = QStringLiteral("%1: %2").arg(temporary, QString::fromStdString(e.err));
        return false;
    }
    QFile::remove(path);
    if (!QFile::rename(temporary, path)) {
        *error = QStringLiteral("%1: cannot be renamed to %2").arg(temporary, path);
        return false;
    }
    return true;
}

std::optional<TrainedCascade> TrainedCascade::load(const QString& path, QString* error)
{
    TrainedCascade c;
    try {
        cv::FileStorage fs(QFile::encodeName(path).toStdString(), cv::FileStorage::READ);
        if (!fs.isOpened()) {
            *error = QStringLiteral("%1: cannot be opened").arg(path);
            return std::nullopt;
        }
        const cv::FileNode root = fs["cascade"];
        if (root.empty() || (std::string)root["featureType"] != "HAAR") {
            *error = QStringLiteral("%1: not a HAAR cascade written by Tandem").arg(path);
            return std::nullopt;
        }
        c.window = cv::Size((int)root["width"], (int)root["height"]);
        haarModeFromName(
            QString::fromStdString((std::string)root["featureParams"]["mode"]), &c.mode);
        c.minHitRate = (double)root["stageParams"]["minHitRate"];
        c.maxFalseAlarm = (double)root["stageParams"]["maxFalseAlarm"];
        c.maxWeakCount = (int)root["stageParams"]["maxWeakCount"];
        for (const cv::FileNode& s : root["stages"]) {
            TrainedStage stage;
            stage.threshold = (float)s["stageThreshold"];
            for (const cv::FileNode& w : s["weakClassifiers"]) {
                cv::FileNodeIterator it = w["internalNodes"].begin();
                ++it;
                ++it;
                WeakStump stump;
                stump.feature = (int)*it;
                ++it;
                stump.threshold = (float)*it;
                cv::FileNodeIterator leaf = w["leafValues"].begin();
                stump.left = (float)*leaf;
                ++leaf;
                stump.right = (float)*leaf;
                stage.weaks.push_back(stump);
            }
            c.stages.push_back(stage);
        }
        for (const cv::FileNode& f : root["features"]) {
            HaarFeature feature;
            for (const cv::FileNode& r : f["rects"]) {
                if (feature.count == 3 || r.size() != 5) {
                    *error = QStringLiteral("%1: feature %2: a rectangle too many or malformed")
                                 .arg(path)
                                 .arg(c.features.size());
                    return std::nullopt;
                }
                cv::FileNodeIterator it = r.begin();
                cv::Rect& rect = feature.rect[feature.count];
                rect.x = (int)*it;
                ++it;
                rect.y = (int)*it;
                ++it;
                rect.width = (int)*it;
                ++it;
                rect.height = (int)*it;
                ++it;
                feature.weight[feature.count] = (float)*it;
                ++feature.count;
            }
            feature.tilted = (int)f["tilted"] != 0;
            c.features.push_back(feature);
        }
        for (const TrainedStage& stage : c.stages) {
            for (const WeakStump& w : stage.weaks) {
                if (w.feature < 0 || w.feature >= int(c.features.size())) {
                    *error = QStringLiteral("%1: a weak classifier names feature %2 of %3")
                                 .arg(path)
                                 .arg(w.feature)
                                 .arg(c.features.size());
                    return std::nullopt;
                }
            }
        }
    } catch (const cv::Exception& e) {
        *error = QStringLiteral("%1: %2").arg(path, QString::fromStdString(e.err));
        return std::nullopt;
    }
    return c;
}

} // namespace tandem
