#include "detection/stumpcascade.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <mutex>

#include <immintrin.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <QFile>

namespace tandem {

namespace {

/** The stage threshold OpenCV subtracts on load, so that a sum equal to it passes. */
constexpr float kThresholdEps = 1e-5f;

struct Feature
{
    bool tilted = false;
    int rectCount = 0;
    cv::Rect rect[3];
    float weight[3] = {0.f, 0.f, 0.f};
};

struct Stump
{
    int feature = 0;
    float threshold = 0.f;
    float left = 0.f;
    float right = 0.f;
};

struct Stage
{
    int first = 0;
    int count = 0;
    float threshold = 0.f;
};

/** An LBP feature (Ahonen et al.'s multi-block LBP): a 3x3 grid of blocks of rect's size. */
using LbpFeature = cv::Rect;

/** A categorical stump's 256-bit subset: code c goes left when bit c is set (OpenCV's). */
using Subset = std::array<int, 8>;

/** The sixteen grid corners of an LBP feature in an integral image of row step `step`. */
struct LbpOffsets
{
    int ofs[16] = {};
};

/** LBPEvaluator::Feature::calc: each outer block's sum against the centre's, clockwise from the
 *  top left, 128 down to 1. */
inline int lbpCode(const LbpOffsets& f, const int* p)
{
    auto block = [&](int a, int b, int c, int d) {
        return p[f.ofs[a]] - p[f.ofs[b]] - p[f.ofs[c]] + p[f.ofs[d]];
    };
    const int centre = block(5, 6, 9, 10);
    return (block(0, 1, 4, 5) >= centre ? 128 : 0) | (block(1, 2, 5, 6) >= centre ? 64 : 0)
        | (block(2, 3, 6, 7) >= centre ? 32 : 0) | (block(6, 7, 10, 11) >= centre ? 16 : 0)
        | (block(10, 11, 14, 15) >= centre ? 8 : 0) | (block(9, 10, 13, 14) >= centre ? 4 : 0)
        | (block(8, 9, 12, 13) >= centre ? 2 : 0) | (block(4, 5, 8, 9) >= centre ? 1 : 0);
}

/** A feature's corner offsets in an integral image of row step `step`. */
struct OffsetFeature
{
    int ofs[3][4] = {};
    float weight[3] = {0.f, 0.f, 0.f};
    bool tilted = false;
    bool third = false;
};

/** One scale of the pyramid: integral images of the resized frame. */
struct Layer
{
    float scale = 1.f;
    int ystep = 2;
    cv::Size integralSize;               // resized image + 1
    cv::Mat sum;                         // CV_32S, a view into a padded buffer (see kPad)
    cv::Mat sqsum;                       // CV_32S, wraps as OpenCV's does
    cv::Mat tilted;                      // CV_32S, only for cascades with tilted features
    cv::Mat resized;                     // a view into resizedBuf
    cv::Mat sumBuf, sqsumBuf, tiltedBuf; // one size, kept and grown only (paddedPlane())
    cv::Mat resizedBuf;
    /** Edge padding (EdgePad) left of and above the resized image, in layer pixels. */
    cv::Point padOrigin;
    cv::Mat padded; // a view into paddedBuf
    cv::Mat paddedBuf;
};

/** Spare columns and a spare row after every integral image: eight lanes of windows read up to
 *  sixteen values past the last window of a row. */
constexpr int kPad = 32;

/**
 * An integral plane of @p size at the top left of @p buffer, which is (re)made @p capacity when
 * it is not (every plane of a layer the same capacity: they share one row step). Capacity at
 * least @p size plus kPad columns and a row.
 */
cv::Mat paddedPlane(cv::Mat& buffer, cv::Size capacity, cv::Size size)
{
    CV_Assert(capacity.width >= size.width + kPad && capacity.height >= size.height + 1);
    if (buffer.size() != capacity || buffer.type() != CV_32S) {
        buffer.create(capacity, CV_32S);
        buffer.setTo(0);
    }
    return buffer(cv::Rect(0, 0, size.width, size.height));
}

/** The capacity of a layer's integral planes for @p size: the planes' own, grown to hold it. */
cv::Size planeCapacity(const cv::Mat& sumBuffer, cv::Size size)
{
    return {std::max(sumBuffer.cols, size.width + kPad), std::max(sumBuffer.rows, size.height + 1)};
}

/** A @p type view of @p size at the top left of @p buffer, grown (never shrunk) to hold it. */
cv::Mat grownView(cv::Mat& buffer, cv::Size size, int type)
{
    if (buffer.type() != type || buffer.cols < size.width || buffer.rows < size.height) {
        buffer.create(
            cv::Size(std::max(buffer.cols, size.width), std::max(buffer.rows, size.height)), type);
    }
    return buffer(cv::Rect(cv::Point(), size));
}

/** p0 - p1 - p2 + p3, wrapping: the squared-sum integrals wrap around 32 bits by design. */
inline int rectSum(const int* p, const int* o)
{
    return int(std::uint32_t(p[o[0]]) - std::uint32_t(p[o[1]]) - std::uint32_t(p[o[2]])
        + std::uint32_t(p[o[3]]));
}

/** Whether a feature rectangle's corners lie in the (w+1) x (h+1) integral image. */
bool rectInWindow(const cv::Rect& r, bool tilted, cv::Size window)
{
    if (r.width <= 0 || r.height <= 0 || r.x < 0 || r.y < 0) {
        return false;
    }
    if (tilted) {
        return r.x - r.height >= 0 && r.x + r.width <= window.width
            && r.y + r.width + r.height <= window.height;
    }
    return r.x + r.width <= window.width && r.y + r.height <= window.height;
}

/** A feature's value at one window (HaarEvaluator::OptFeature::calc), before normalisation. */
inline float featureValue(const OffsetFeature& f, const int* p)
{
    float value
        = f.weight[0] * float(rectSum(p, f.ofs[0])) + f.weight[1] * float(rectSum(p, f.ofs[1]));
    if (f.third) {
        value += f.weight[2] * float(rectSum(p, f.ofs[2]));
    }
    return value;
}

} // namespace

struct StumpPyramid::Data
{
    std::vector<Layer> layers;
    std::vector<Layer> spare; ///< layers of an earlier, larger build, their buffers kept
    cv::Size window;          ///< the cascades' window it was built for
    cv::Size image;           ///< the image's size
    bool tilted = false;      ///< tilted integrals built
    bool squares = false;     ///< squared sums built (HAAR; LBP reads the sums only)
    EdgePad pad;
};

StumpPyramid::StumpPyramid()
    : m_data(std::make_unique<Data>())
{ }
StumpPyramid::~StumpPyramid() = default;
StumpPyramid::StumpPyramid(StumpPyramid&&) noexcept = default;
StumpPyramid& StumpPyramid::operator=(StumpPyramid&&) noexcept = default;

int StumpPyramid::layers() const
{
    return int(m_data->layers.size());
}

struct StumpCascade::Model
{
    cv::Size window;
    bool lbp = false;
    std::vector<Feature> features;    // HAAR
    std::vector<LbpFeature> lbpRects; // LBP
    std::vector<Stump> stumps;
    std::vector<Subset> subsets; // LBP: one per stump
    std::vector<Stage> stages;
    bool hasTilted = false;
    cv::Rect normRect;

    /** The pyramid of the last detectRawWindows(), its buffers kept from one call to the next
     *  (a cascade runs on one thread at a time). */
    mutable StumpPyramid own;

    std::vector<OffsetFeature> offsetsFor(int step) const;
    std::vector<LbpOffsets> lbpOffsetsFor(int step) const;
    /** Stage sums of predictCategoricalStump at the window at @p p: 1 when all pass, else -si
     *  for the first stage si that rejects. */
    int runLbp(const std::vector<LbpOffsets>& feats, const int* p) const;
    void scanRowLbp(const Layer& layer, int layerIndex, const std::vector<LbpOffsets>& feats, int y,
        std::vector<StumpCascade::RawWindow>& hits) const;
    /** Whether the window at @p x passes stages @p from to the last (predictOrderedStump). */
    bool passesFrom(int from, const std::vector<OffsetFeature>& feats, const int* sumRow,
        const int* tiltRow, int x, float vnf) const;
    void scanRowAvx2(const Layer& layer, int layerIndex, const std::vector<OffsetFeature>& feats,
        const int* nofs, int y, std::vector<StumpCascade::RawWindow>& hits) const;
    void scanRow(const Layer& layer, int layerIndex, const std::vector<OffsetFeature>& feats,
        const int* nofs, int y, std::vector<StumpCascade::RawWindow>& hits, std::vector<float>& vnf,
        std::vector<uint8_t>& flat, std::vector<double>& stage0) const;
};

StumpCascade::StumpCascade() = default;
StumpCascade::~StumpCascade() = default;
StumpCascade::StumpCascade(StumpCascade&&) noexcept = default;
StumpCascade& StumpCascade::operator=(StumpCascade&&) noexcept = default;

bool StumpCascade::isLoaded() const
{
    return m_model != nullptr;
}

cv::Size StumpCascade::windowSize() const
{
    return m_model ? m_model->window : cv::Size();
}

bool StumpCascade::load(const QString& path, QString* why)
{
    m_model.reset();
    auto refuse = [why](const char* reason) {
        if (why) {
            *why = QString::fromLatin1(reason);
        }
        return false;
    };
    auto model = std::make_unique<Model>();
    try {
        cv::FileStorage fs(QFile::encodeName(path).toStdString(), cv::FileStorage::READ);
        if (!fs.isOpened()) {
            return refuse("cannot be opened");
        }
        const cv::FileNode root = fs.getFirstTopLevelNode();
        if (root.empty() || !root.isMap() || (std::string)root["stageType"] != "BOOST") {
            return refuse("not a traincascade BOOST cascade");
        }
        const std::string featureType = (std::string)root["featureType"];
        if (featureType != "HAAR" && featureType != "LBP") {
            return refuse("neither a HAAR nor an LBP cascade");
        }
        model->lbp = featureType == "LBP";
        if (model->lbp && (int)root["featureParams"]["maxCatCount"] != 256) {
            return refuse("an LBP cascade without 256 categories");
        }
        model->window = cv::Size((int)root["width"], (int)root["height"]);
        if (model->window.width <= 2 || model->window.height <= 2) {
            return refuse("no window size");
        }
        const cv::FileNode stages = root["stages"];
        if (stages.empty() || !stages.isSeq()) {
            return refuse("no stages");
        }
        // internalNodes: left, right, feature, then a threshold (HAAR) or a subset of eight
        // ints (LBP); a stump has left = 0 and right = -1.
        const size_t nodeSize = model->lbp ? 11 : 4;
        for (const cv::FileNode& s : stages) {
            Stage stage;
            stage.first = int(model->stumps.size());
            stage.threshold = (float)s["stageThreshold"] - kThresholdEps;
            const cv::FileNode weaks = s["weakClassifiers"];
            for (const cv::FileNode& w : weaks) {
                std::vector<float> nodes;
                std::vector<float> leaves;
                w["internalNodes"] >> nodes;
                w["leafValues"] >> leaves;
                if (nodes.size() != nodeSize || leaves.size() != 2 || nodes[0] != 0.f
                    || nodes[1] != -1.f) {
                    return refuse("not stump-based");
                }
                // Read the numbers as OpenCV does: straight from the node, as int or float.
                cv::FileNodeIterator it = w["internalNodes"].begin();
                ++it;
                ++it;
                Stump stump;
                stump.feature = (int)*it;
                ++it;
                if (model->lbp) {
                    Subset subset;
                    for (int& bits : subset) {
                        bits = (int)*it;
                        ++it;
                    }
                    model->subsets.push_back(subset);
                } else {
                    stump.threshold = (float)*it;
                }
                stump.left = leaves[0];
                stump.right = leaves[1];
                model->stumps.push_back(stump);
            }
            stage.count = int(model->stumps.size()) - stage.first;
            if (stage.count == 0) {
                return refuse("a stage without weak classifiers");
            }
            model->stages.push_back(stage);
        }
        const cv::FileNode features = root["features"];
        for (const cv::FileNode& f : features) {
            if (model->lbp) {
                std::vector<int> v;
                f["rect"] >> v;
                const cv::Rect r = v.size() == 4 ? cv::Rect(v[0], v[1], v[2], v[3]) : cv::Rect();
                if (r.width <= 0 || r.height <= 0 || r.x < 0 || r.y < 0
                    || r.x + 3 * r.width > model->window.width
                    || r.y + 3 * r.height > model->window.height) {
                    return refuse("an LBP feature missing or outside the window");
                }
                model->lbpRects.push_back(r);
                continue;
            }
            Feature feature;
            const cv::FileNode rects = f["rects"];
            for (const cv::FileNode& r : rects) {
                if (feature.rectCount == 3) {
                    return refuse("a feature with more than three rectangles");
                }
                std::vector<float> v;
                r >> v;
                if (v.size() != 5) {
                    return refuse("a malformed feature rectangle");
                }
                feature.rect[feature.rectCount]
                    = cv::Rect(int(v[0]), int(v[1]), int(v[2]), int(v[3]));
                // The weight as OpenCV reads it: the fifth number straight to float.
                cv::FileNodeIterator it = r.begin();
                for (int k = 0; k < 4; ++k) {
                    ++it;
                }
                feature.weight[feature.rectCount] = (float)*it;
                ++feature.rectCount;
            }
            feature.tilted = (int)f["tilted"] != 0;
            if (feature.rectCount < 2) {
                return refuse("a feature with fewer than two rectangles");
            }
            for (int k = 0; k < feature.rectCount; ++k) {
                if (!rectInWindow(feature.rect[k], feature.tilted, model->window)) {
                    return refuse("a feature rectangle outside the window");
                }
            }
            model->hasTilted = model->hasTilted || feature.tilted;
            model->features.push_back(feature);
        }
    } catch (const cv::Exception&) {
        return refuse("cannot be parsed");
    }
    const int featureCount = int(model->lbp ? model->lbpRects.size() : model->features.size());
    for (const Stump& s : model->stumps) {
        if (s.feature < 0 || s.feature >= featureCount) {
            return refuse("a weak classifier names a missing feature");
        }
    }
    model->normRect = cv::Rect(1, 1, model->window.width - 2, model->window.height - 2);
    m_model = std::move(model);
    return true;
}

std::vector<OffsetFeature> StumpCascade::Model::offsetsFor(int step) const
{
    std::vector<OffsetFeature> out(features.size());
    for (size_t i = 0; i < features.size(); ++i) {
        const Feature& f = features[i];
        OffsetFeature& o = out[i];
        o.tilted = f.tilted;
        for (int k = 0; k < 3; ++k) {
            o.weight[k] = f.weight[k];
            const cv::Rect& r = f.rect[k];
            if (f.tilted) {
                o.ofs[k][0] = r.x + step * r.y;
                o.ofs[k][1] = r.x - r.height + step * (r.y + r.height);
                o.ofs[k][2] = r.x + r.width + step * (r.y + r.width);
                o.ofs[k][3] = r.x + r.width - r.height + step * (r.y + r.width + r.height);
            } else {
                o.ofs[k][0] = r.x + step * r.y;
                o.ofs[k][1] = r.x + r.width + step * r.y;
                o.ofs[k][2] = r.x + step * (r.y + r.height);
                o.ofs[k][3] = r.x + r.width + step * (r.y + r.height);
            }
        }
        o.third = o.weight[2] != 0.0f;
    }
    return out;
}

std::vector<LbpOffsets> StumpCascade::Model::lbpOffsetsFor(int step) const
{
    std::vector<LbpOffsets> out(lbpRects.size());
    for (size_t i = 0; i < lbpRects.size(); ++i) {
        const cv::Rect& r = lbpRects[i];
        for (int row = 0; row < 4; ++row) {
            for (int col = 0; col < 4; ++col) {
                out[i].ofs[4 * row + col] = r.x + col * r.width + step * (r.y + row * r.height);
            }
        }
    }
    return out;
}

int StumpCascade::Model::runLbp(const std::vector<LbpOffsets>& feats, const int* p) const
{
    for (int si = 0; si < int(stages.size()); ++si) {
        const Stage& stage = stages[size_t(si)];
        double tmp = 0;
        for (int w = stage.first; w < stage.first + stage.count; ++w) {
            const Stump& s = stumps[size_t(w)];
            const int c = lbpCode(feats[size_t(s.feature)], p);
            tmp += double(subsets[size_t(w)][size_t(c >> 5)] & (1 << (c & 31)) ? s.left : s.right);
        }
        if (tmp < double(stage.threshold)) {
            return -si;
        }
    }
    return 1;
}

void StumpCascade::Model::scanRowLbp(const Layer& layer, int layerIndex,
    const std::vector<LbpOffsets>& feats, int y, std::vector<StumpCascade::RawWindow>& hits) const
{
    const int step = int(layer.sum.step1());
    const int ystep = layer.ystep;
    const int workW = std::max(layer.integralSize.width - window.width, 0);
    const int* sumRow = layer.sum.ptr<int>() + y * step;
    const cv::Size winSize(
        cvRound(float(window.width) * layer.scale), cvRound(float(window.height) * layer.scale));
    // LBPEvaluator::setWindow accepts every window of the working area; a first-stage
    // rejection (result 0) skips the next one, as for HAAR.
    for (int x = 0; x < workW; x += ystep) {
        const int result = runLbp(feats, sumRow + x);
        if (result > 0) {
            hits.push_back({cv::Rect(cvRound(float(x - layer.padOrigin.x) * layer.scale),
                                cvRound(float(y - layer.padOrigin.y) * layer.scale), winSize.width,
                                winSize.height),
                layerIndex, cv::Point(x, y)});
        } else if (result == 0) {
            x += ystep;
        }
    }
}

bool StumpCascade::Model::passesFrom(int from, const std::vector<OffsetFeature>& feats,
    const int* sumRow, const int* tiltRow, int x, float vnf) const
{
    for (int si = from; si < int(stages.size()); ++si) {
        const Stage& stage = stages[size_t(si)];
        double tmp = 0;
        for (int w = stage.first; w < stage.first + stage.count; ++w) {
            const Stump& s = stumps[size_t(w)];
            const OffsetFeature& f = feats[size_t(s.feature)];
            const float value = featureValue(f, (f.tilted ? tiltRow : sumRow) + x) * vnf;
            tmp += double(value < s.threshold ? s.left : s.right);
        }
        if (tmp < double(stage.threshold)) {
            return false;
        }
    }
    return true;
}

void StumpCascade::Model::scanRow(const Layer& layer, int layerIndex,
    const std::vector<OffsetFeature>& feats, const int* nofs, int y,
    std::vector<StumpCascade::RawWindow>& hits, std::vector<float>& vnf, std::vector<uint8_t>& flat,
    std::vector<double>& stage0) const
{
    const int step = int(layer.sum.step1());
    const int ystep = layer.ystep;
    const int workW = std::max(layer.integralSize.width - window.width, 0);
    const int n = (workW + ystep - 1) / ystep; // windows in this row
    const int* sumRow = layer.sum.ptr<int>() + y * step;
    const int* sqRow = layer.sqsum.ptr<int>() + y * step;
    const int* tiltRow = hasTilted ? layer.tilted.ptr<int>() + y * step : nullptr;
    const double area = normRect.area();

    vnf.resize(size_t(n));
    flat.resize(size_t(n));
    stage0.assign(size_t(n), 0.0);

    // Variance normalisation of every window of the row (HaarEvaluator::setWindow).
    for (int i = 0; i < n; ++i) {
        const int x = i * ystep;
        const int valsum = rectSum(sumRow + x, nofs);
        const auto valsqsum = uint32_t(rectSum(sqRow + x, nofs));
        double nf = area * double(valsqsum) - double(valsum) * double(valsum);
        if (nf > 0.) {
            nf = std::sqrt(nf);
            const float v = float(1. / nf);
            vnf[size_t(i)] = v;
            flat[size_t(i)] = (area * double(v) < 1e-1) ? 0 : 1;
        } else {
            vnf[size_t(i)] = 1.f;
            flat[size_t(i)] = 1;
        }
    }

    // The first stage for the whole row, one weak classifier at a time.
    const Stage& first = stages[0];
    for (int w = first.first; w < first.first + first.count; ++w) {
        const Stump& s = stumps[size_t(w)];
        const OffsetFeature& f = feats[size_t(s.feature)];
        const int* base = f.tilted ? tiltRow : sumRow;
        for (int i = 0; i < n; ++i) {
            const float value = featureValue(f, base + i * ystep) * vnf[size_t(i)];
            stage0[size_t(i)] += double(value < s.threshold ? s.left : s.right);
        }
    }

    // Walk the row as OpenCV does: a window rejected by the first stage skips the next one.
    const cv::Size winSize(
        cvRound(float(window.width) * layer.scale), cvRound(float(window.height) * layer.scale));
    for (int i = 0; i < n; ++i) {
        if (flat[size_t(i)]) {
            continue; // setWindow refused: result -1, no skip
        }
        if (stage0[size_t(i)] < double(first.threshold)) {
            ++i; // result 0: OpenCV skips the next window
            continue;
        }
        const int x = i * ystep;
        const bool passed = passesFrom(1, feats, sumRow, tiltRow, x, vnf[size_t(i)]);
        if (passed) {
            hits.push_back({cv::Rect(cvRound(float(x - layer.padOrigin.x) * layer.scale),
                                cvRound(float(y - layer.padOrigin.y) * layer.scale), winSize.width,
                                winSize.height),
                layerIndex, cv::Point(x, y)});
        }
    }
}

namespace {

std::atomic<bool> g_vectorised{true};

bool useAvx2()
{
    static const bool available = __builtin_cpu_supports("avx2");
    return available && g_vectorised.load(std::memory_order_relaxed);
}

/** Corner values of eight windows `ystep` apart, starting at @p p. */
__attribute__((target("avx2"))) inline __m256i load8(const int* p, int ystep)
{
    const __m256i a = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
    if (ystep == 1) {
        return a;
    }
    // Every second value of p[0..15]: [a0 a2 b0 b2 | a4 a6 b4 b6], then the 64-bit pairs in order.
    const __m256i b = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p + 8));
    const __m256 even = _mm256_shuffle_ps(
        _mm256_castsi256_ps(a), _mm256_castsi256_ps(b), _MM_SHUFFLE(2, 0, 2, 0));
    return _mm256_permute4x64_epi64(_mm256_castps_si256(even), _MM_SHUFFLE(3, 1, 2, 0));
}

__attribute__((target("avx2"))) inline __m256i rectSum8(const int* p, const int* o, int ystep)
{
    // (p0 - p1 - p2 + p3) in wrapping 32-bit arithmetic, as the scalar code.
    const __m256i v = _mm256_sub_epi32(load8(p + o[0], ystep), load8(p + o[1], ystep));
    return _mm256_add_epi32(_mm256_sub_epi32(v, load8(p + o[2], ystep)), load8(p + o[3], ystep));
}

/** Eight windows' value of one weak classifier's feature, times their variance factor. */
__attribute__((target("avx2"))) inline __m256 featureValue8(
    const OffsetFeature& f, const int* p, int ystep, __m256 vnf)
{
    __m256 value = _mm256_add_ps(_mm256_mul_ps(_mm256_set1_ps(f.weight[0]),
                                     _mm256_cvtepi32_ps(rectSum8(p, f.ofs[0], ystep))),
        _mm256_mul_ps(
            _mm256_set1_ps(f.weight[1]), _mm256_cvtepi32_ps(rectSum8(p, f.ofs[1], ystep))));
    if (f.third) {
        value = _mm256_add_ps(value,
            _mm256_mul_ps(
                _mm256_set1_ps(f.weight[2]), _mm256_cvtepi32_ps(rectSum8(p, f.ofs[2], ystep))));
    }
    return _mm256_mul_ps(value, vnf);
}

/** One stage's sums for eight windows, as two halves of four doubles. */
__attribute__((target("avx2"))) inline void stageSums8(const Stage& stage,
    const std::vector<Stump>& stumps, const std::vector<OffsetFeature>& feats, const int* sums,
    const int* tilts, int ystep, __m256 vnf, __m256d& lo, __m256d& hi)
{
    lo = _mm256_setzero_pd();
    hi = _mm256_setzero_pd();
    for (int w = stage.first; w < stage.first + stage.count; ++w) {
        const Stump& st = stumps[size_t(w)];
        const OffsetFeature& f = feats[size_t(st.feature)];
        const __m256 value = featureValue8(f, f.tilted ? tilts : sums, ystep, vnf);
        const __m256 less = _mm256_cmp_ps(value, _mm256_set1_ps(st.threshold), _CMP_LT_OQ);
        const __m256 leaf
            = _mm256_blendv_ps(_mm256_set1_ps(st.right), _mm256_set1_ps(st.left), less);
        lo = _mm256_add_pd(lo, _mm256_cvtps_pd(_mm256_castps256_ps128(leaf)));
        hi = _mm256_add_pd(hi, _mm256_cvtps_pd(_mm256_extractf128_ps(leaf, 1)));
    }
}

/** Lanes whose stage sum passes: OpenCV rejects when sum < threshold, all else passes. */
__attribute__((target("avx2"))) inline int passMask8(__m256d lo, __m256d hi, float threshold)
{
    const __m256d t = _mm256_set1_pd(double(threshold));
    return _mm256_movemask_pd(_mm256_cmp_pd(lo, t, _CMP_NLT_UQ))
        | (_mm256_movemask_pd(_mm256_cmp_pd(hi, t, _CMP_NLT_UQ)) << 4);
}

} // namespace

void StumpCascade::setVectorised(bool enabled)
{
    g_vectorised.store(enabled, std::memory_order_relaxed);
}

bool StumpCascade::isVectorised()
{
    return useAvx2();
}

__attribute__((target("avx2"))) void StumpCascade::Model::scanRowAvx2(const Layer& layer,
    int layerIndex, const std::vector<OffsetFeature>& feats, const int* nofs, int y,
    std::vector<StumpCascade::RawWindow>& hits) const
{
    const int step = int(layer.sum.step1());
    const int ystep = layer.ystep;
    const int workW = std::max(layer.integralSize.width - window.width, 0);
    const int n = (workW + ystep - 1) / ystep;
    const int* sumRow = layer.sum.ptr<int>() + y * step;
    const int* sqRow = layer.sqsum.ptr<int>() + y * step;
    const int* tiltRow = hasTilted ? layer.tilted.ptr<int>() + y * step : nullptr;
    const double areaScalar = normRect.area();
    const __m256d area = _mm256_set1_pd(areaScalar);
    const __m256i signBit = _mm256_set1_epi32(int(0x80000000u));
    const __m256d two31 = _mm256_set1_pd(2147483648.0);
    const auto nstages = int(stages.size());
    const cv::Size winSize(
        cvRound(float(window.width) * layer.scale), cvRound(float(window.height) * layer.scale));

    bool skipNext = false;
    for (int i0 = 0; i0 < n; i0 += 8) {
        const int x0 = i0 * ystep;
        const int lanes = std::min(8, n - i0);
        const int* sums = sumRow + x0;
        const int* tilts = tiltRow ? tiltRow + x0 : nullptr;

        // Variance normalisation (HaarEvaluator::setWindow) for eight windows.
        const __m256i valsum = rectSum8(sums, nofs, ystep);
        const __m256i valsq = rectSum8(sqRow + x0, nofs, ystep);
        const __m256d sumLo = _mm256_cvtepi32_pd(_mm256_castsi256_si128(valsum));
        const __m256d sumHi = _mm256_cvtepi32_pd(_mm256_extracti128_si256(valsum, 1));
        // Unsigned 32-bit to double: flip the sign bit, convert, add 2^31 back (exact).
        const __m256i flipped = _mm256_xor_si256(valsq, signBit);
        const __m256d sqLo
            = _mm256_add_pd(_mm256_cvtepi32_pd(_mm256_castsi256_si128(flipped)), two31);
        const __m256d sqHi
            = _mm256_add_pd(_mm256_cvtepi32_pd(_mm256_extracti128_si256(flipped, 1)), two31);
        const __m256d nfLo = _mm256_sub_pd(_mm256_mul_pd(area, sqLo), _mm256_mul_pd(sumLo, sumLo));
        const __m256d nfHi = _mm256_sub_pd(_mm256_mul_pd(area, sqHi), _mm256_mul_pd(sumHi, sumHi));
        const __m256d zero = _mm256_setzero_pd();
        const __m256d one = _mm256_set1_pd(1.0);
        const __m256d positiveLo = _mm256_cmp_pd(nfLo, zero, _CMP_GT_OQ);
        const __m256d positiveHi = _mm256_cmp_pd(nfHi, zero, _CMP_GT_OQ);
        const __m256d invLo
            = _mm256_div_pd(one, _mm256_sqrt_pd(_mm256_blendv_pd(one, nfLo, positiveLo)));
        const __m256d invHi
            = _mm256_div_pd(one, _mm256_sqrt_pd(_mm256_blendv_pd(one, nfHi, positiveHi)));
        const __m128 vLo = _mm256_cvtpd_ps(invLo);
        const __m128 vHi = _mm256_cvtpd_ps(invHi);
        const __m256d tenth = _mm256_set1_pd(1e-1);
        const int notFlat
            = (_mm256_movemask_pd(_mm256_and_pd(positiveLo,
                  _mm256_cmp_pd(_mm256_mul_pd(area, _mm256_cvtps_pd(vLo)), tenth, _CMP_LT_OQ))))
            | (_mm256_movemask_pd(_mm256_and_pd(positiveHi,
                   _mm256_cmp_pd(_mm256_mul_pd(area, _mm256_cvtps_pd(vHi)), tenth, _CMP_LT_OQ)))
                << 4);
        const __m256 vnf = _mm256_set_m128(vHi, vLo);

        // First stage for all eight, then OpenCV's walk: a first-stage rejection skips the next
        // window, which then is not evaluated at all.
        __m256d lo;
        __m256d hi;
        stageSums8(stages[0], stumps, feats, sums, tilts, ystep, vnf, lo, hi);
        const int pass0 = passMask8(lo, hi, stages[0].threshold);
        int alive = 0;
        for (int k = 0; k < lanes; ++k) {
            if (skipNext) {
                skipNext = false;
                continue;
            }
            if (!(notFlat >> k & 1)) {
                continue; // result -1
            }
            if (!(pass0 >> k & 1)) {
                skipNext = true; // result 0
                continue;
            }
            alive |= 1 << k;
        }

        // Further stages eight at a time while enough lanes live, then one by one.
        int si = 1;
        for (; si < nstages && alive != 0 && __builtin_popcount(unsigned(alive)) > 2; ++si) {
            stageSums8(stages[size_t(si)], stumps, feats, sums, tilts, ystep, vnf, lo, hi);
            alive &= passMask8(lo, hi, stages[size_t(si)].threshold);
        }
        alignas(32) float vnfLanes[8];
        _mm256_store_ps(vnfLanes, vnf);
        for (int k = 0; k < lanes; ++k) {
            if (!(alive >> k & 1)) {
                continue;
            }
            const int x = x0 + k * ystep;
            const bool passed = passesFrom(si, feats, sumRow, tiltRow, x, vnfLanes[k]);
            if (passed) {
                hits.push_back({cv::Rect(cvRound(float(x - layer.padOrigin.x) * layer.scale),
                                    cvRound(float(y - layer.padOrigin.y) * layer.scale),
                                    winSize.width, winSize.height),
                    layerIndex, cv::Point(x, y)});
            }
        }
    }
}

std::vector<cv::Rect> StumpCascade::detectRaw(const cv::Mat& grey, double scaleFactor,
    cv::Size minSize, cv::Size maxSize, const EdgePad& pad) const
{
    std::vector<cv::Rect> rects;
    for (const RawWindow& w : detectRawWindows(grey, scaleFactor, minSize, maxSize, pad)) {
        rects.push_back(w.rect);
    }
    return rects;
}

cv::Mat StumpCascade::layerImage(int layer) const
{
    if (!m_model || layer < 0 || layer >= m_model->own.layers()) {
        return {};
    }
    return m_model->own.m_data->layers[size_t(layer)].resized;
}

std::vector<StumpCascade::RawWindow> StumpCascade::detectRawWindows(const cv::Mat& grey,
    double scaleFactor, cv::Size minSize, cv::Size maxSize, const EdgePad& pad) const
{
    if (!m_model || grey.empty() || grey.type() != CV_8UC1 || scaleFactor <= 1.0) {
        return {};
    }
    buildPyramid(grey, scaleFactor, minSize, maxSize, pad, m_model->hasTilted, m_model->own);
    return scanPyramid(m_model->own);
}

bool StumpCascade::needsTilted() const
{
    return m_model && m_model->hasTilted;
}

bool StumpCascade::readsSquares() const
{
    return m_model && !m_model->lbp;
}

bool StumpCascade::canScan(const StumpPyramid& pyramid) const
{
    const StumpPyramid::Data& d = *pyramid.m_data;
    return m_model && d.window == m_model->window && (d.tilted || !m_model->hasTilted)
        && (d.squares || m_model->lbp);
}

namespace {

/**
 * The sum, squared-sum (32-bit, wrapping) and tilted integrals of @p src in one pass over its
 * rows. The tilted one is the difference of two diagonal sums of the rows' prefix sums:
 * tilted(X, Y) = D1(X, Y) - D2(X, Y) with D1 = sum over y < Y of P_y(min(W, X + Y - 1 - y)) and
 * D2 = sum over y < Y of P_y(max(0, X - Y + y)), P_y row y's prefix sum, each a row's prefix
 * sum plus the previous row's diagonal neighbour. Plain loops the compiler vectorises.
 */
__attribute__((always_inline)) inline void integralBody(
    const cv::Mat& src, cv::Mat& sum, cv::Mat* sqsum, cv::Mat* tilted, std::vector<int>& scratch)
{
    CV_Assert(src.type() == CV_8UC1);
    const int w = src.cols;
    const int h = src.rows;
    const cv::Size size(w + 1, h + 1);
    CV_Assert(sum.size() == size && sum.type() == CV_32S);
    CV_Assert(!sqsum || (sqsum->size() == size && sqsum->type() == CV_32S));
    CV_Assert(!tilted || (tilted->size() == size && tilted->type() == CV_32S));
    std::memset(sum.ptr<int>(0), 0, sizeof(int) * size_t(w + 1));
    if (sqsum) {
        std::memset(sqsum->ptr<int>(0), 0, sizeof(int) * size_t(w + 1));
    }
    if (tilted) {
        std::memset(tilted->ptr<int>(0), 0, sizeof(int) * size_t(w + 1));
    }
    scratch.assign(size_t(5 * w + 7), 0);
    int* prefix = scratch.data();
    int* d1 = prefix + (w + 1);
    int* d1Next = d1 + (w + 2);
    int* d2 = d1Next + (w + 2);
    int* d2Next = d2 + (w + 1);
    for (int y = 0; y < h; ++y) {
        const uchar* p = src.ptr<uchar>(y);
        const int* above = sum.ptr<int>(y);
        int* row = sum.ptr<int>(y + 1);
        int s = 0;
        prefix[0] = 0;
        row[0] = 0;
        if (sqsum) {
            const std::uint32_t* qa = sqsum->ptr<std::uint32_t>(y);
            std::uint32_t* qr = sqsum->ptr<std::uint32_t>(y + 1);
            std::uint32_t q = 0;
            qr[0] = 0;
            for (int x = 0; x < w; ++x) {
                s += p[x];
                q += std::uint32_t(p[x]) * p[x];
                prefix[x + 1] = s;
                row[x + 1] = above[x + 1] + s;
                qr[x + 1] = qa[x + 1] + q;
            }
        } else {
            for (int x = 0; x < w; ++x) {
                s += p[x];
                prefix[x + 1] = s;
                row[x + 1] = above[x + 1] + s;
            }
        }
        if (tilted) {
            // d1 holds D1(., y) for X in [0, W+1]; X = W+1 stands for every X > W: sum(W, y).
            int* t = tilted->ptr<int>(y + 1);
            for (int x = 0; x <= w; ++x) {
                d1Next[x] = prefix[x] + d1[x + 1];
            }
            d1Next[w + 1] = row[w];
            d2Next[0] = 0;
            for (int x = 1; x <= w; ++x) {
                d2Next[x] = prefix[x - 1] + d2[x - 1];
            }
            for (int x = 0; x <= w; ++x) {
                t[x] = d1Next[x] - d2Next[x];
            }
            std::swap(d1, d1Next);
            std::swap(d2, d2Next);
        }
    }
}

__attribute__((target("avx2"))) void integralAvx2(
    const cv::Mat& src, cv::Mat& sum, cv::Mat* sqsum, cv::Mat* tilted, std::vector<int>& scratch)
{
    integralBody(src, sum, sqsum, tilted, scratch);
}

void integralPortable(
    const cv::Mat& src, cv::Mat& sum, cv::Mat* sqsum, cv::Mat* tilted, std::vector<int>& scratch)
{
    integralBody(src, sum, sqsum, tilted, scratch);
}

} // namespace

void integralImages(const cv::Mat& src, cv::Mat& sum, cv::Mat* sqsum, cv::Mat* tilted)
{
    thread_local std::vector<int> scratch;
    if (useAvx2()) {
        integralAvx2(src, sum, sqsum, tilted, scratch);
    } else {
        integralPortable(src, sum, sqsum, tilted, scratch);
    }
}

void StumpCascade::buildPyramid(const cv::Mat& grey, double scaleFactor, cv::Size minSize,
    cv::Size maxSize, const EdgePad& pad, bool tilted, StumpPyramid& into) const
{
    CV_Assert(m_model && !grey.empty() && grey.type() == CV_8UC1 && scaleFactor > 1.0);
    const Model& m = *m_model;
    StumpPyramid::Data& d = *into.m_data;
    const cv::Size imgsz = grey.size();
    d.window = m.window;
    d.image = imgsz;
    d.pad = pad;
    d.squares = !m.lbp;
    d.tilted = tilted && !m.lbp;
    if (maxSize.width == 0 || maxSize.height == 0) {
        maxSize = imgsz;
    }

    // The scales of detectMultiScaleNoGrouping.
    std::vector<float> scales;
    for (double factor = 1;; factor *= scaleFactor) {
        const cv::Size w(cvRound(m.window.width * factor), cvRound(m.window.height * factor));
        if (w.width > maxSize.width || w.height > maxSize.height || w.width > imgsz.width
            || w.height > imgsz.height) {
            break;
        }
        if (w.width < minSize.width || w.height < minSize.height) {
            continue;
        }
        scales.push_back(float(factor));
    }

    // The pyramid of FeatureEvaluator::setImage: resize, then sum, squared sum (32-bit) and
    // tilted integrals.
    // The pyramid's buffers are kept from one build to the next and only grow: a tracking run
    // builds one for every region of every frame, and allocating (and faulting in) each layer's
    // planes anew cost a full search after tracking frames six times its own time.
    std::vector<Layer>& layers = d.layers;
    while (layers.size() > scales.size()) {
        d.spare.push_back(std::move(layers.back()));
        layers.pop_back();
    }
    while (layers.size() < scales.size()) {
        if (d.spare.empty()) {
            layers.emplace_back();
        } else {
            layers.push_back(std::move(d.spare.back()));
            d.spare.pop_back();
        }
    }
    // Each layer on its own, over both cores (one thread building it left the other idle).
    cv::parallel_for_(cv::Range(0, int(scales.size())), [&](const cv::Range& range) {
        for (int li = range.start; li < range.end; ++li) {
            const size_t i = size_t(li);
            Layer& layer = layers[i];
            layer.scale = scales[i];
            layer.ystep = scales[i] >= 2 ? 1 : 2;
            const cv::Size sz(
                cvRound(float(imgsz.width) / scales[i]), cvRound(float(imgsz.height) / scales[i]));
            layer.resized = grownView(layer.resizedBuf, sz, CV_8UC1);
            cv::resize(
                grey, layer.resized, sz, 1. / scales[i], 1. / scales[i], cv::INTER_LINEAR_EXACT);
            // Edge windows: the layer padded with its edge pixels, the same share of the window
            // at every scale.
            const cv::Mat* source = &layer.resized;
            layer.padOrigin = {};
            if (pad.any()) {
                const int px = int(std::ceil(pad.reach * m.window.width));
                const int py = int(std::ceil(pad.reach * m.window.height));
                layer.padOrigin = cv::Point(pad.left ? px : 0, pad.top ? py : 0);
                layer.padded = grownView(layer.paddedBuf,
                    cv::Size(sz.width + layer.padOrigin.x + (pad.right ? px : 0),
                        sz.height + layer.padOrigin.y + (pad.bottom ? py : 0)),
                    CV_8UC1);
                cv::copyMakeBorder(layer.resized, layer.padded, layer.padOrigin.y,
                    pad.bottom ? py : 0, layer.padOrigin.x, pad.right ? px : 0,
                    cv::BORDER_REPLICATE | cv::BORDER_ISOLATED); // resized is a view: its own edge
                source = &layer.padded;
            }
            layer.integralSize = cv::Size(source->cols + 1, source->rows + 1);
            // All planes of a layer share one row step: the feature offsets are computed with it.
            // cv::integral's values, computed 2.5 times as fast (test_stumpcascade compares them).
            const cv::Size capacity = planeCapacity(layer.sumBuf, layer.integralSize);
            layer.sum = paddedPlane(layer.sumBuf, capacity, layer.integralSize);
            layer.sqsum = paddedPlane(layer.sqsumBuf, capacity, layer.integralSize);
            const uchar* const sumData = layer.sum.data;
            if (d.tilted) {
                layer.tilted = paddedPlane(layer.tiltedBuf, capacity, layer.integralSize);
            }
            integralImages(*source, layer.sum, d.squares ? &layer.sqsum : nullptr,
                d.tilted ? &layer.tilted : nullptr);
            CV_Assert(layer.sum.data == sumData); // written in place, padding kept
        }
    });
}

std::vector<StumpCascade::RawWindow> StumpCascade::scanPyramid(const StumpPyramid& pyramid) const
{
    std::vector<RawWindow> hits;
    if (!m_model) {
        return hits;
    }
    CV_Assert(canScan(pyramid));
    const Model& m = *m_model;
    const std::vector<Layer>& layers = pyramid.m_data->layers;
    const cv::Size imgsz = pyramid.m_data->image;
    const EdgePad& pad = pyramid.m_data->pad;

    // Rows of every scale, in stripes over both cores.
    struct Row
    {
        int layer;
        int y;
    };
    // OpenCV cuts each scale's rows into as many stripes as the first scale has 32-pixel
    // columns, each stripe a whole number of steps long; rows past the last stripe are never
    // searched. Search exactly the rows it does.
    std::vector<Row> rows;
    if (!layers.empty()) {
        const int stripesOpenCv
            = cvCeil(std::max(layers[0].integralSize.width - m.window.width, 0) / 32.);
        for (int li = 0; li < int(layers.size()); ++li) {
            const Layer& layer = layers[size_t(li)];
            const int workH = std::max(layer.integralSize.height - m.window.height, 0);
            const int stripe
                = std::max((workH / layer.ystep + stripesOpenCv - 1) / stripesOpenCv, 1)
                * layer.ystep;
            const int lastRow = std::min(stripesOpenCv * stripe, workH);
            for (int y = 0; y < lastRow; y += layer.ystep) {
                rows.push_back({li, y});
            }
        }
    }
    std::vector<std::vector<OffsetFeature>> feats(layers.size());
    std::vector<std::vector<LbpOffsets>> lbpFeats(layers.size());
    std::vector<std::array<int, 4>> nofs(layers.size());
    for (size_t li = 0; li < layers.size(); ++li) {
        const int step = int(layers[li].sum.step1());
        if (m.lbp) {
            lbpFeats[li] = m.lbpOffsetsFor(step);
        } else {
            feats[li] = m.offsetsFor(step);
        }
        const cv::Rect& r = m.normRect;
        nofs[li] = {r.x + step * r.y, r.x + r.width + step * r.y, r.x + step * (r.y + r.height),
            r.x + r.width + step * (r.y + r.height)};
    }

    const bool vectorised = useAvx2();
    std::mutex mutex;
    const int stripes = std::max(1, std::min(int(rows.size()), 64));
    cv::parallel_for_(cv::Range(0, stripes), [&](const cv::Range& range) {
        std::vector<RawWindow> local;
        std::vector<float> vnf;
        std::vector<uint8_t> flat;
        std::vector<double> stage0;
        // Contiguous runs of rows: a window reads the integral rows below its own, which the
        // previous rows of the run have just brought into the cache.
        const size_t per = (rows.size() + size_t(stripes) - 1) / size_t(stripes);
        for (int s = range.start; s < range.end; ++s) {
            const size_t end = std::min(rows.size(), (size_t(s) + 1) * per);
            for (size_t r = size_t(s) * per; r < end; ++r) {
                const Row& row = rows[r];
                if (m.lbp) {
                    m.scanRowLbp(layers[size_t(row.layer)], row.layer, lbpFeats[size_t(row.layer)],
                        row.y, local);
                } else if (vectorised) {
                    m.scanRowAvx2(layers[size_t(row.layer)], row.layer, feats[size_t(row.layer)],
                        nofs[size_t(row.layer)].data(), row.y, local);
                } else {
                    m.scanRow(layers[size_t(row.layer)], row.layer, feats[size_t(row.layer)],
                        nofs[size_t(row.layer)].data(), row.y, local, vnf, flat, stage0);
                }
            }
        }
        const std::lock_guard lock(mutex);
        hits.insert(hits.end(), local.begin(), local.end());
    });

    // detectMultiScale clips its hits to the image and drops those left empty; edge windows
    // are kept whole on their padded sides.
    constexpr int far = 1 << 20;
    const bool padded = pad.any();
    const int x0 = padded && pad.left ? -far : 0;
    const int y0 = padded && pad.top ? -far : 0;
    const int x1 = padded && pad.right ? far : imgsz.width;
    const int y1 = padded && pad.bottom ? far : imgsz.height;
    const cv::Rect whole(x0, y0, x1 - x0, y1 - y0);
    std::vector<RawWindow> clipped;
    clipped.reserve(hits.size());
    for (RawWindow w : hits) {
        w.rect &= whole;
        if (w.rect.area() > 0) {
            clipped.push_back(w);
        }
    }
    return clipped;
}

} // namespace tandem
