#include "training/cascadetrainer.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <mutex>
#include <numeric>
#include <tuple>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>

#include "detection/stumpcascade.h"

namespace tandem {

namespace {

bool sameParameters(const TrainedCascade& c, const TrainerOptions& o)
{
    return c.window == o.window && c.featureType == o.featureType
        && (c.featureType == FeatureType::Lbp || c.mode == o.mode) && c.minHitRate == o.minHitRate
        && c.maxFalseAlarm == o.maxFalseAlarmRate && c.maxWeakCount == o.maxWeakCount;
}

/** Windows detectRaw scans in an image of @p size at scale factor @p factor. */
double windowsScanned(cv::Size size, cv::Size window, double factor)
{
    double n = 0;
    for (double s = 1;; s *= factor) {
        const int w = cvRound(size.width / s);
        const int h = cvRound(size.height / s);
        if (cvRound(window.width * s) > size.width || cvRound(window.height * s) > size.height) {
            break;
        }
        const int step = s >= 2 ? 1 : 2;
        // Rows and columns of windows as the detector steps them: ceil(work / step).
        n += double((std::max(0, w + 1 - window.width) + step - 1) / step)
            * double((std::max(0, h + 1 - window.height) + step - 1) / step);
    }
    return n;
}

struct Split
{
    double score = -1.0;
    int feature = -1;
    float threshold = 0.f;
    std::array<int, 8> subset{};
    float left = 0.f;
    float right = 0.f;
};

/** Keeps the better of two splits; ties to the lower feature index, so that the result does
 *  not depend on threads. */
void keepBetter(Split& best, const Split& candidate)
{
    if (candidate.score > best.score
        || (candidate.score == best.score && candidate.feature < best.feature)) {
        best = candidate;
    }
}

/** Weighted samples of one stage: P positives then N negatives, labels +1 / -1. */
struct Weighted
{
    const SampleSet& pos;
    const SampleSet& neg;
    const std::vector<double>& w;
    const std::vector<double>& y;
    int size() const { return pos.size() + neg.size(); }
};

/**
 * The best of the candidates' splits, the features spread over the cores: @p splitOf(feature,
 * scratch) gives one feature's best split (score -1 when it has none), @p Scratch being what a
 * thread reuses from one feature to the next. Ties go to the lower feature index, so that the
 * result does not depend on threads.
 */
template <typename Scratch, typename SplitOf>
Split bestOf(const std::vector<int>& candidates, const SplitOf& splitOf)
{
    Split best;
    std::mutex mutex;
    cv::parallel_for_(cv::Range(0, int(candidates.size())), [&](const cv::Range& range) {
        Split local;
        Scratch scratch{};
        for (int c = range.start; c < range.end; ++c) {
            keepBetter(local, splitOf(candidates[size_t(c)], scratch));
        }
        const std::lock_guard lock(mutex);
        keepBetter(best, local);
    });
    return best;
}

/** Gentle AdaBoost's stump over Haar values: the threshold maximising S_L^2 / W_L + S_R^2 / W_R
 *  (the least weighted squared error) over cuts between sorted values. */
Split bestHaarSplit(
    const std::vector<HaarFeature>& pool, const std::vector<int>& candidates, const Weighted& s)
{
    const int P = s.pos.size();
    const int M = s.size();
    using Sorted = std::vector<std::pair<float, int>>;
    return bestOf<Sorted>(candidates, [&](int feature, Sorted& v) {
        Split here;
        v.resize(size_t(M));
        const HaarFeature& f = pool[size_t(feature)];
        for (int i = 0; i < M; ++i) {
            v[size_t(i)] = {i < P ? s.pos.value(f, i) : s.neg.value(f, i - P), i};
        }
        std::sort(v.begin(), v.end());
        double totalW = 0;
        double totalS = 0;
        for (const auto& [value, i] : v) {
            totalW += s.w[size_t(i)];
            totalS += s.w[size_t(i)] * s.y[size_t(i)];
        }
        double wl = 0;
        double sl = 0;
        for (int k = 0; k + 1 < M; ++k) {
            const int i = v[size_t(k)].second;
            wl += s.w[size_t(i)];
            sl += s.w[size_t(i)] * s.y[size_t(i)];
            if (!(v[size_t(k)].first < v[size_t(k + 1)].first)) {
                continue;
            }
            const double wr = totalW - wl;
            const double sr = totalS - sl;
            if (wl <= 0 || wr <= 0) {
                continue;
            }
            const double score = sl * sl / wl + sr * sr / wr;
            if (score > here.score) {
                float t = 0.5f * (v[size_t(k)].first + v[size_t(k + 1)].first);
                if (!(v[size_t(k)].first < t)) {
                    t = v[size_t(k + 1)].first;
                }
                here = {score, feature, t, {}, float(sl / wl), float(sr / wr)};
            }
        }
        return here;
    });
}

/** Gentle AdaBoost's categorical stump over LBP codes: codes ordered by weighted mean label,
 *  the best single cut of that order; the lower side (and the unseen codes) is the subset. */
Split bestLbpSplit(
    const std::vector<LbpFeature>& pool, const std::vector<int>& candidates, const Weighted& s)
{
    const int P = s.pos.size();
    const int M = s.size();
    struct NoScratch
    {
    };
    return bestOf<NoScratch>(candidates, [&](int feature, NoScratch&) {
        const LbpFeature& f = pool[size_t(feature)];
        std::array<double, 256> wc{};
        std::array<double, 256> sc{};
        for (int i = 0; i < M; ++i) {
            const int code = i < P ? s.pos.lbpCode(f, i) : s.neg.lbpCode(f, i - P);
            wc[size_t(code)] += s.w[size_t(i)];
            sc[size_t(code)] += s.w[size_t(i)] * s.y[size_t(i)];
        }
        std::array<int, 256> seen{};
        int n = 0;
        double totalW = 0;
        double totalS = 0;
        for (int code = 0; code < 256; ++code) {
            if (wc[size_t(code)] > 0) {
                seen[size_t(n++)] = code;
                totalW += wc[size_t(code)];
                totalS += sc[size_t(code)];
            }
        }
        std::sort(seen.begin(), seen.begin() + n, [&](int a, int b) {
            const double ma = sc[size_t(a)] / wc[size_t(a)];
            const double mb = sc[size_t(b)] / wc[size_t(b)];
            return ma < mb || (ma == mb && a < b);
        });
        double wl = 0;
        double sl = 0;
        int cut = -1;
        Split here;
        for (int k = 0; k + 1 < n; ++k) {
            wl += wc[size_t(seen[size_t(k)])];
            sl += sc[size_t(seen[size_t(k)])];
            const double wr = totalW - wl;
            const double sr = totalS - sl;
            if (wl <= 0 || wr <= 0) {
                continue;
            }
            const double score = sl * sl / wl + sr * sr / wr;
            if (score > here.score) {
                here = {score, feature, 0.f, {}, float(sl / wl), float(sr / wr)};
                cut = k;
            }
        }
        if (cut < 0) {
            return Split{}; // one code only: nothing to split
        }
        // Left (bit set): the codes up to the cut and every code no sample shows.
        here.subset.fill(-1);
        for (int k = cut + 1; k < n; ++k) {
            const int code = seen[size_t(k)];
            here.subset[size_t(code >> 5)] &= ~int(1u << (code & 31));
        }
        return here;
    });
}

} // namespace

CascadeTrainer::CascadeTrainer(TrainerOptions options)
    : m_options(options)
    , m_rng(options.seed * 0x2545F4914F6CDD1Dull + 1)
{
    if (m_options.featureType == FeatureType::Lbp) {
        m_lbpPool = generateLbpFeatures(m_options.window);
    } else {
        m_pool = generateHaarFeatures(m_options.window, m_options.mode);
    }
}

bool CascadeTrainer::usable(const SampleSet& one) const
{
    return m_options.featureType == FeatureType::Lbp || !one.isFlat(0);
}

void CascadeTrainer::setPositives(std::vector<cv::Mat> windows)
{
    m_positives = std::move(windows);
}

void CascadeTrainer::setBackgrounds(std::vector<cv::Mat> images)
{
    m_backgrounds = std::move(images);
}

QString CascadeTrainer::check() const
{
    const cv::Size w = m_options.window;
    if (w.width < 4 || w.height < 4) {
        return QStringLiteral("the window %1x%2 is too small (at least 4x4)")
            .arg(w.width)
            .arg(w.height);
    }
    if (m_positives.empty()) {
        return QStringLiteral("no positive samples");
    }
    for (size_t i = 0; i < m_positives.size(); ++i) {
        const cv::Mat& p = m_positives[i];
        if (p.type() != CV_8UC1 || p.size() != w) {
            return QStringLiteral("positive sample %1 is %2x%3, not the %4x%5 window")
                .arg(i)
                .arg(p.cols)
                .arg(p.rows)
                .arg(w.width)
                .arg(w.height);
        }
    }
    if (m_backgrounds.empty()) {
        return QStringLiteral("no background images to take negatives from");
    }
    double windows = 0;
    for (const cv::Mat& b : m_backgrounds) {
        if (b.type() != CV_8UC1) {
            return QStringLiteral("background images must be 8-bit grey");
        }
        windows += windowsScanned(b.size(), w, 1.1);
    }
    if (windows < m_options.numNeg) {
        return QStringLiteral("the backgrounds hold only %1 windows of %2x%3, fewer than the %4 "
                              "negatives a stage needs (--num-neg)")
            .arg(windows)
            .arg(w.width)
            .arg(w.height)
            .arg(m_options.numNeg);
    }
    if (m_pool.empty() && m_lbpPool.empty()) {
        return QStringLiteral("no %1 feature fits the window")
            .arg(featureTypeName(m_options.featureType));
    }
    return {};
}

bool CascadeTrainer::mineNegatives(
    const TrainedCascade& cascade, SampleSet& out, double* acceptance, QString* error)
{
    const cv::Size win = m_options.window;
    const int want = m_options.numNeg;
    if (cascade.stages.empty()) {
        // Stage 0: random windows at random scales, skipping those OpenCV would call flat
        // (HAAR; its LBP evaluator looks at every window).
        int tries = 0;
        while (out.size() < want && tries++ < 100 * want && !cancelRequested()) {
            const cv::Mat& bg = m_backgrounds[size_t(m_rng.next() % m_backgrounds.size())];
            const double maxScale
                = std::min(double(bg.cols) / win.width, double(bg.rows) / win.height);
            if (maxScale < 1.0) {
                continue;
            }
            const double scale = std::exp(m_rng.uniform() * std::log(maxScale));
            cv::Mat layer;
            const cv::Size size(std::max(win.width, cvRound(bg.cols / scale)),
                std::max(win.height, cvRound(bg.rows / scale)));
            cv::resize(bg, layer, size, 0, 0, cv::INTER_LINEAR_EXACT);
            const int x = int(m_rng.next() % unsigned(layer.cols - win.width + 1));
            const int y = int(m_rng.next() % unsigned(layer.rows - win.height + 1));
            SampleSet one(win);
            one.add(layer(cv::Rect(x, y, win.width, win.height)).clone());
            if (usable(one)) {
                out.add(layer(cv::Rect(x, y, win.width, win.height)).clone());
            }
        }
        *acceptance = 1.0;
        if (out.size() < want) {
            *error = QStringLiteral("the backgrounds gave only %1 usable negatives of %2 (too "
                                    "flat or too small)")
                         .arg(out.size())
                         .arg(want);
            return false;
        }
        return true;
    }

    // Later stages: run the cascade so far over the backgrounds; what it accepts is a hard
    // negative. The same windows are cut from the same pyramid layer the detector builds.
    QTemporaryDir dir;
    const QString xml = dir.filePath(QStringLiteral("partial.xml"));
    if (!dir.isValid() || !cascade.save(xml, error)) {
        return false;
    }
    StumpCascade detector;
    QString why;
    if (!detector.load(xml, &why)) {
        *error = QStringLiteral("the cascade so far cannot be read back: %1").arg(why);
        return false;
    }
    std::vector<size_t> order(m_backgrounds.size());
    std::iota(order.begin(), order.end(), 0);
    double scanned = 0;
    double accepted = 0;
    // Scan until the negatives are there, but at least a few images, for a steady rate.
    const size_t minImages = std::min<size_t>(20, order.size());
    size_t imagesScanned = 0;
    for (int pass = 0; pass < 12 && (out.size() < want || imagesScanned < minImages); ++pass) {
        for (size_t i = order.size(); i > 1; --i) {
            std::swap(order[i - 1], order[size_t(m_rng.next() % i)]);
        }
        for (size_t k = 0; k < order.size() && (out.size() < want || imagesScanned < minImages)
             && !cancelRequested();
             ++k) {
            ++imagesScanned;
            const cv::Mat& bg = m_backgrounds[order[k]];
            // Each pass sees the image at a slightly different scale: other windows.
            const double pre = pass == 0 ? 1.0 : 1.0 + 0.1 * m_rng.uniform();
            cv::Mat image = bg;
            if (pre != 1.0) {
                cv::resize(bg, image, cv::Size(cvRound(bg.cols / pre), cvRound(bg.rows / pre)), 0,
                    0, cv::INTER_LINEAR_EXACT);
            }
            if (image.cols < win.width || image.rows < win.height) {
                continue;
            }
            scanned += windowsScanned(image.size(), win, 1.1);
            std::vector<StumpCascade::RawWindow> hits
                = detector.detectRawWindows(image, 1.1, {}, {});
            // Hits arrive from parallel stripes in any order: sort before the seeded shuffle,
            // so that the same seed trains the same cascade.
            std::sort(hits.begin(), hits.end(), [](const auto& a, const auto& b) {
                return std::tie(a.layer, a.inLayer.y, a.inLayer.x)
                    < std::tie(b.layer, b.inLayer.y, b.inLayer.x);
            });
            for (size_t i = hits.size(); i > 1; --i) {
                std::swap(hits[i - 1], hits[size_t(m_rng.next() % i)]);
            }
            // Every window of this image the cascade accepts counts for the rate, also those
            // not needed any more.
            accepted += int(hits.size());
            for (const StumpCascade::RawWindow& hit : hits) {
                if (out.size() >= want) {
                    break;
                }
                // The very window the detector judged, cut from its pyramid layer.
                const cv::Mat layer = detector.layerImage(hit.layer);
                const cv::Rect at(hit.inLayer, win);
                if ((at & cv::Rect(0, 0, layer.cols, layer.rows)) != at) {
                    continue;
                }
                SampleSet one(win);
                one.add(layer(at).clone());
                if (cascade.accepts(one, 0)) {
                    out.add(layer(at).clone());
                }
            }
        }
    }
    *acceptance = scanned > 0 ? accepted / scanned : 0.0;
    if (out.size() < want) {
        *error = QStringLiteral("the backgrounds ran out of windows the cascade accepts (%1 of "
                                "%2 negatives after %3 windows): its false-alarm rate is below "
                                "what they can show; add backgrounds to train further")
                     .arg(out.size())
                     .arg(want)
                     .arg(scanned, 0, 'g', 3);
        return false;
    }
    return true;
}

TrainedStage CascadeTrainer::trainStage(
    TrainedCascade& cascade, const SampleSet& pos, const SampleSet& neg)
{
    const int P = pos.size();
    const int N = neg.size();
    const int M = P + N;
    std::vector<double> y(static_cast<size_t>(M));
    std::vector<double> w(static_cast<size_t>(M));
    for (int i = 0; i < M; ++i) {
        y[size_t(i)] = i < P ? 1.0 : -1.0;
        w[size_t(i)] = i < P ? 0.5 / P : 0.5 / N;
    }
    const Weighted weighted{pos, neg, w, y};
    const bool lbp = m_options.featureType == FeatureType::Lbp;
    const size_t poolSize = lbp ? m_lbpPool.size() : m_pool.size();
    std::vector<double> sums(static_cast<size_t>(M), 0.0);
    TrainedStage stage;
    const int perRound = std::min<int>(m_options.featuresPerRound, int(poolSize));

    for (int round = 0; round < m_options.maxWeakCount && !cancelRequested(); ++round) {
        std::vector<int> candidates(static_cast<size_t>(perRound));
        for (int& c : candidates) {
            c = int(m_rng.next() % poolSize);
        }
        const Split best = lbp ? bestLbpSplit(m_lbpPool, candidates, weighted)
                               : bestHaarSplit(m_pool, candidates, weighted);
        if (best.feature < 0) {
            break; // every candidate was constant over the samples
        }
        WeakStump stump;
        stump.feature = lbp ? cascade.addFeature(m_lbpPool[size_t(best.feature)])
                            : cascade.addFeature(m_pool[size_t(best.feature)]);
        stump.threshold = best.threshold;
        stump.subset = best.subset;
        stump.left = best.left;
        stump.right = best.right;
        stage.weaks.push_back(stump);

        double total = 0;
        for (int i = 0; i < M; ++i) {
            const float out
                = i < P ? cascade.weakOutput(stump, pos, i) : cascade.weakOutput(stump, neg, i - P);
            sums[size_t(i)] += double(out);
            w[size_t(i)] *= std::exp(-y[size_t(i)] * double(out));
            total += w[size_t(i)];
        }
        for (double& wi : w) {
            wi /= total;
        }

        // The stage threshold keeps minHitRate of the positives; how many negatives pass?
        std::vector<double> posSums(sums.begin(), sums.begin() + P);
        std::sort(posSums.begin(), posSums.end());
        const auto drop = size_t(std::floor((1.0 - m_options.minHitRate) * P));
        stage.threshold = float(posSums[std::min(drop, posSums.size() - 1)]);
        const double pass = double(stage.threshold - 1e-5f);
        int hits = 0;
        for (int i = 0; i < P; ++i) {
            hits += sums[size_t(i)] >= pass ? 1 : 0;
        }
        int falseAlarms = 0;
        for (int i = P; i < M; ++i) {
            falseAlarms += sums[size_t(i)] >= pass ? 1 : 0;
        }
        stage.hitRate = double(hits) / P;
        stage.falseAlarm = double(falseAlarms) / N;
        if (stage.falseAlarm <= m_options.maxFalseAlarmRate) {
            break;
        }
    }
    return stage;
}

std::optional<TrainedCascade> CascadeTrainer::train(
    const std::function<void(const StageReport&)>& progress, QString* error)
{
    m_stopReason.clear();
    m_cancelled = false;
    if (const QString problem = check(); !problem.isEmpty()) {
        *error = problem;
        return std::nullopt;
    }
    TrainedCascade cascade;
    cascade.window = m_options.window;
    cascade.featureType = m_options.featureType;
    cascade.mode = m_options.mode;
    cascade.minHitRate = m_options.minHitRate;
    cascade.maxFalseAlarm = m_options.maxFalseAlarmRate;
    cascade.maxWeakCount = m_options.maxWeakCount;

    const QString& checkpoint = m_options.checkpointPath;
    if (!checkpoint.isEmpty() && QFileInfo::exists(checkpoint)) {
        QString why;
        auto saved = TrainedCascade::load(checkpoint, &why);
        if (saved && sameParameters(*saved, m_options)
            && int(saved->stages.size()) <= m_options.numStages) {
            cascade = *saved;
            for (int s = 0; s < int(cascade.stages.size()); ++s) {
                const TrainedStage& st = cascade.stages[size_t(s)];
                if (progress) {
                    progress({s, int(st.weaks.size()), st.hitRate, st.falseAlarm, 1.0, 0.0, true});
                }
            }
            // Skip as much randomness as the stages before used, roughly, so that a resumed
            // run does not retrain the same negatives.
            m_rng.skip(std::uint64_t(cascade.stages.size()) * 0x9E3779B97F4A7C15ull);
        }
    }

    const auto start = std::chrono::steady_clock::now();
    for (int s = int(cascade.stages.size()); s < m_options.numStages; ++s) {
        // Positives the cascade so far still accepts, up to numPos.
        SampleSet pos(m_options.window);
        for (const cv::Mat& p : m_positives) {
            if (pos.size() >= m_options.numPos) {
                break;
            }
            SampleSet one(m_options.window);
            one.add(p);
            if (cascade.stages.empty() ? usable(one) : cascade.accepts(one, 0)) {
                pos.add(p);
            }
        }
        if (pos.size() < 10) {
            const QString why = QStringLiteral("only %1 positives are left that the cascade "
                                               "accepts (10 at least)")
                                    .arg(pos.size());
            if (cascade.stages.empty()) {
                *error = QStringLiteral("stage 0: %1").arg(why);
                return std::nullopt;
            }
            m_stopReason = QStringLiteral("stopped before stage %1: %2").arg(s).arg(why);
            break;
        }
        SampleSet neg(m_options.window);
        double acceptance = 1.0;
        QString why;
        const bool mined = mineNegatives(cascade, neg, &acceptance, &why);
        if (cancelRequested()) {
            break;
        }
        if (!mined) {
            if (cascade.stages.empty()) {
                *error = why;
                return std::nullopt;
            }
            m_stopReason = QStringLiteral("stopped before stage %1: %2").arg(s).arg(why);
            break;
        }
        TrainedStage stage = trainStage(cascade, pos, neg);
        if (cancelRequested()) {
            break; // half a stage: the checkpoint keeps the ones before
        }
        cascade.stages.push_back(stage);
        if (!checkpoint.isEmpty() && !cascade.save(checkpoint, error)) {
            return std::nullopt;
        }
        if (progress) {
            const double elapsed
                = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            progress({s, int(stage.weaks.size()), stage.hitRate, stage.falseAlarm, acceptance,
                elapsed, false});
        }
    }
    if (cancelRequested()) {
        m_cancelled = true;
        *error = QStringLiteral("cancelled after %1 stages (kept in %2)")
                     .arg(cascade.stages.size())
                     .arg(checkpoint.isEmpty() ? QStringLiteral("no checkpoint") : checkpoint);
        return std::nullopt;
    }
    return cascade;
}

} // namespace tandem
