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

QString featureTypeName(FeatureType type)
{
    return type == FeatureType::Lbp ? QStringLiteral("LBP") : QStringLiteral("HAAR");
}

bool featureTypeFromName(const QString& name, FeatureType* type)
{
    for (FeatureType t : {FeatureType::Haar, FeatureType::Lbp}) {
        if (name.compare(featureTypeName(t), Qt::CaseInsensitive) == 0) {
            *type = t;
            return true;
        }
    }
    return false;
}

int TrainedCascade::addFeature(const LbpFeature& f)
{
    for (int i = 0; i < int(lbpFeatures.size()); ++i) {
        if (lbpFeatures[size_t(i)].block == f.block) {
            return i;
        }
    }
    lbpFeatures.push_back(f);
    return int(lbpFeatures.size()) - 1;
}

float TrainedCascade::weakOutput(const WeakStump& w, const SampleSet& samples, int i) const
{
    if (featureType == FeatureType::Lbp) {
        const int c = samples.lbpCode(lbpFeatures[size_t(w.feature)], i);
        return (w.subset[size_t(c >> 5)] & (1 << (c & 31))) != 0 ? w.left : w.right;
    }
    return samples.value(features[size_t(w.feature)], i) < w.threshold ? w.left : w.right;
}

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
        sum += double(weakOutput(w, samples, i));
    }
    return sum;
}

bool TrainedCascade::accepts(const SampleSet& samples, int i, int stageCount) const
{
    if (featureType == FeatureType::Haar && samples.isFlat(i)) {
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
        const bool lbp = featureType == FeatureType::Lbp;
        fs << "featureType" << featureTypeName(featureType).toStdString();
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
           << "maxCatCount" << (lbp ? 256 : 0) << "featSize" << 1;
        if (!lbp) {
            fs << "mode" << haarModeName(mode).toStdString();
        }
        fs << "}";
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
                   << "[:" << 0 << -1 << w.feature;
                if (lbp) {
                    for (int bits : w.subset) {
                        fs << bits;
                    }
                } else {
                    fs << w.threshold;
                }
                fs << "]";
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
        for (const LbpFeature& f : lbpFeatures) {
            fs << "{"
               << "rect"
               << "[:" << f.block.x << f.block.y << f.block.width << f.block.height << "]"
               << "}";
        }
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
        if (root.empty()
            || !featureTypeFromName(
                QString::fromStdString((std::string)root["featureType"]), &c.featureType)) {
            *error = QStringLiteral("%1: not a HAAR or LBP cascade written by Tandem").arg(path);
            return std::nullopt;
        }
        const bool lbp = c.featureType == FeatureType::Lbp;
        c.window = cv::Size((int)root["width"], (int)root["height"]);
        if (!lbp) {
            haarModeFromName(
                QString::fromStdString((std::string)root["featureParams"]["mode"]), &c.mode);
        }
        c.minHitRate = (double)root["stageParams"]["minHitRate"];
        c.maxFalseAlarm = (double)root["stageParams"]["maxFalseAlarm"];
        c.maxWeakCount = (int)root["stageParams"]["maxWeakCount"];
        for (const cv::FileNode& s : root["stages"]) {
            TrainedStage stage;
            stage.threshold = (float)s["stageThreshold"];
            for (const cv::FileNode& w : s["weakClassifiers"]) {
                const cv::FileNode nodes = w["internalNodes"];
                if (nodes.size() != (lbp ? 11u : 4u)) {
                    *error = QStringLiteral("%1: stage %2: a weak classifier is not a stump")
                                 .arg(path)
                                 .arg(c.stages.size());
                    return std::nullopt;
                }
                cv::FileNodeIterator it = nodes.begin();
                ++it;
                ++it;
                WeakStump stump;
                stump.feature = (int)*it;
                ++it;
                if (lbp) {
                    for (int& bits : stump.subset) {
                        bits = (int)*it;
                        ++it;
                    }
                } else {
                    stump.threshold = (float)*it;
                }
                cv::FileNodeIterator leaf = w["leafValues"].begin();
                stump.left = (float)*leaf;
                ++leaf;
                stump.right = (float)*leaf;
                stage.weaks.push_back(stump);
            }
            c.stages.push_back(stage);
        }
        for (const cv::FileNode& f : root["features"]) {
            if (lbp) {
                std::vector<int> v;
                f["rect"] >> v;
                if (v.size() != 4 || v[2] <= 0 || v[3] <= 0 || v[0] < 0 || v[1] < 0
                    || v[0] + 3 * v[2] > c.window.width || v[1] + 3 * v[3] > c.window.height) {
                    *error = QStringLiteral("%1: LBP feature %2: missing or outside the window")
                                 .arg(path)
                                 .arg(c.lbpFeatures.size());
                    return std::nullopt;
                }
                c.lbpFeatures.push_back({cv::Rect(v[0], v[1], v[2], v[3])});
                continue;
            }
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
        const int featureCount = int(lbp ? c.lbpFeatures.size() : c.features.size());
        for (const TrainedStage& stage : c.stages) {
            for (const WeakStump& w : stage.weaks) {
                if (w.feature < 0 || w.feature >= featureCount) {
                    *error = QStringLiteral("%1: a weak classifier names feature %2 of %3")
                                 .arg(path)
                                 .arg(w.feature)
                                 .arg(featureCount);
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
