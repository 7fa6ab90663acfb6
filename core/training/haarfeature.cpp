#include "training/haarfeature.h"

#include <cmath>
#include <cstdint>

#include <opencv2/imgproc.hpp>

namespace tandem {

QString haarModeName(HaarMode mode)
{
    switch (mode) {
    case HaarMode::Basic:
        return QStringLiteral("BASIC");
    case HaarMode::Core:
        return QStringLiteral("CORE");
    case HaarMode::All:
        break;
    }
    return QStringLiteral("ALL");
}

bool haarModeFromName(const QString& name, HaarMode* mode)
{
    for (HaarMode m : {HaarMode::Basic, HaarMode::Core, HaarMode::All}) {
        if (name.compare(haarModeName(m), Qt::CaseInsensitive) == 0) {
            *mode = m;
            return true;
        }
    }
    return false;
}

namespace {

HaarFeature feature(
    bool tilted, cv::Rect r0, float w0, cv::Rect r1, float w1, cv::Rect r2 = {}, float w2 = 0.f)
{
    HaarFeature f;
    f.tilted = tilted;
    f.rect[0] = r0;
    f.weight[0] = w0;
    f.rect[1] = r1;
    f.weight[1] = w1;
    f.rect[2] = r2;
    f.weight[2] = w2;
    f.count = w2 != 0.f ? 3 : 2;
    return f;
}

} // namespace

std::vector<HaarFeature> generateHaarFeatures(cv::Size window, HaarMode mode)
{
    const int W = window.width;
    const int H = window.height;
    std::vector<HaarFeature> out;
    for (int x = 0; x < W; ++x) {
        for (int y = 0; y < H; ++y) {
            for (int dx = 1; dx <= W; ++dx) {
                for (int dy = 1; dy <= H; ++dy) {
                    // Upright: edges, lines, CORE's wide lines, the diagonal, centre-surround.
                    if (x + 2 * dx <= W && y + dy <= H) {
                        out.push_back(
                            feature(false, {x, y, 2 * dx, dy}, -1, {x + dx, y, dx, dy}, 2));
                    }
                    if (x + dx <= W && y + 2 * dy <= H) {
                        out.push_back(
                            feature(false, {x, y, dx, 2 * dy}, -1, {x, y + dy, dx, dy}, 2));
                    }
                    if (x + 3 * dx <= W && y + dy <= H) {
                        out.push_back(
                            feature(false, {x, y, 3 * dx, dy}, -1, {x + dx, y, dx, dy}, 3));
                    }
                    if (x + dx <= W && y + 3 * dy <= H) {
                        out.push_back(
                            feature(false, {x, y, dx, 3 * dy}, -1, {x, y + dy, dx, dy}, 3));
                    }
                    if (mode != HaarMode::Basic) {
                        if (x + 4 * dx <= W && y + dy <= H) {
                            out.push_back(
                                feature(false, {x, y, 4 * dx, dy}, -1, {x + dx, y, 2 * dx, dy}, 2));
                        }
                        if (x + dx <= W && y + 4 * dy <= H) {
                            out.push_back(
                                feature(false, {x, y, dx, 4 * dy}, -1, {x, y + dy, dx, 2 * dy}, 2));
                        }
                    }
                    if (x + 2 * dx <= W && y + 2 * dy <= H) {
                        out.push_back(feature(false, {x, y, 2 * dx, 2 * dy}, -1, {x, y, dx, dy}, 2,
                            {x + dx, y + dy, dx, dy}, 2));
                    }
                    if (mode != HaarMode::Basic && x + 3 * dx <= W && y + 3 * dy <= H) {
                        out.push_back(feature(
                            false, {x, y, 3 * dx, 3 * dy}, -1, {x + dx, y + dy, dx, dy}, 9));
                    }
                    if (mode != HaarMode::All) {
                        continue;
                    }
                    // Tilted by 45 degrees: a rectangle (x, y, w, h) runs w down-right and h
                    // down-left from its top corner (x, y).
                    if (x + 2 * dx <= W && x - dy >= 0 && y + 2 * dx + dy <= H) {
                        out.push_back(feature(true, {x, y, 2 * dx, dy}, -1, {x, y, dx, dy}, 2));
                    }
                    if (x + dx <= W && x - 2 * dy >= 0 && y + dx + 2 * dy <= H) {
                        out.push_back(feature(true, {x, y, dx, 2 * dy}, -1, {x, y, dx, dy}, 2));
                    }
                    if (x + 3 * dx <= W && x - dy >= 0 && y + 3 * dx + dy <= H) {
                        out.push_back(
                            feature(true, {x, y, 3 * dx, dy}, -1, {x + dx, y + dx, dx, dy}, 3));
                    }
                    if (x + dx <= W && x - 3 * dy >= 0 && y + dx + 3 * dy <= H) {
                        out.push_back(
                            feature(true, {x, y, dx, 3 * dy}, -1, {x - dy, y + dy, dx, dy}, 3));
                    }
                    if (x + 4 * dx <= W && x - dy >= 0 && y + 4 * dx + dy <= H) {
                        out.push_back(
                            feature(true, {x, y, 4 * dx, dy}, -1, {x + dx, y + dx, 2 * dx, dy}, 2));
                    }
                    if (x + dx <= W && x - 4 * dy >= 0 && y + dx + 4 * dy <= H) {
                        out.push_back(
                            feature(true, {x, y, dx, 4 * dy}, -1, {x - dy, y + dy, dx, 2 * dy}, 2));
                    }
                }
            }
        }
    }
    return out;
}

SampleSet::SampleSet(cv::Size window)
    : m_window(window)
    , m_stride((window.width + 1) * (window.height + 1))
{ }

void SampleSet::clear()
{
    m_sums.clear();
    m_tilted.clear();
    m_invNorm.clear();
    m_flat.clear();
}

void SampleSet::add(const cv::Mat& window)
{
    CV_Assert(window.type() == CV_8UC1 && window.size() == m_window);
    cv::Mat sum;
    cv::Mat sqsum;
    cv::Mat tilted;
    cv::integral(window, sum, sqsum, tilted, CV_32S, CV_32S);
    CV_Assert(sum.isContinuous() && tilted.isContinuous());
    m_sums.insert(m_sums.end(), sum.ptr<int>(), sum.ptr<int>() + m_stride);
    m_tilted.insert(m_tilted.end(), tilted.ptr<int>(), tilted.ptr<int>() + m_stride);

    // HaarEvaluator::setWindow's normalisation over the window less a one-pixel border.
    const int step = m_window.width + 1;
    const cv::Rect n(1, 1, m_window.width - 2, m_window.height - 2);
    // Wrapping 32-bit arithmetic: the squared sums wrap, as OpenCV's do.
    auto rectSum = [&](const int* p) {
        return int(std::uint32_t(p[n.x + step * n.y]) - std::uint32_t(p[n.x + n.width + step * n.y])
            - std::uint32_t(p[n.x + step * (n.y + n.height)])
            + std::uint32_t(p[n.x + n.width + step * (n.y + n.height)]));
    };
    const int valsum = rectSum(sum.ptr<int>());
    const auto valsqsum = unsigned(rectSum(sqsum.ptr<int>()));
    const double area = n.area();
    double nf = area * double(valsqsum) - double(valsum) * double(valsum);
    if (nf > 0.) {
        nf = std::sqrt(nf);
        const float v = float(1. / nf);
        m_invNorm.push_back(v);
        m_flat.push_back(area * double(v) < 1e-1 ? 0 : 1);
    } else {
        m_invNorm.push_back(1.f);
        m_flat.push_back(1);
    }
}

float SampleSet::value(const HaarFeature& f, int i) const
{
    const int step = m_window.width + 1;
    const int* p = (f.tilted ? m_tilted.data() : m_sums.data()) + size_t(i) * size_t(m_stride);
    auto rectSum = [&](const cv::Rect& r) {
        if (f.tilted) {
            return p[r.x + step * r.y] - p[r.x - r.height + step * (r.y + r.height)]
                - p[r.x + r.width + step * (r.y + r.width)]
                + p[r.x + r.width - r.height + step * (r.y + r.width + r.height)];
        }
        return p[r.x + step * r.y] - p[r.x + r.width + step * r.y]
            - p[r.x + step * (r.y + r.height)] + p[r.x + r.width + step * (r.y + r.height)];
    };
    float value = f.weight[0] * float(rectSum(f.rect[0])) + f.weight[1] * float(rectSum(f.rect[1]));
    if (f.weight[2] != 0.0f) {
        value += f.weight[2] * float(rectSum(f.rect[2]));
    }
    return value * m_invNorm[size_t(i)];
}

int SampleSet::lbpCode(const LbpFeature& feature, int i) const
{
    const int step = m_window.width + 1;
    const int* p = m_sums.data() + size_t(i) * size_t(m_stride);
    const cv::Rect& r = feature.block;
    auto corner
        = [&](int row, int col) { return p[r.x + col * r.width + step * (r.y + row * r.height)]; };
    auto block = [&](int row, int col) {
        return corner(row, col) - corner(row, col + 1) - corner(row + 1, col)
            + corner(row + 1, col + 1);
    };
    const int centre = block(1, 1);
    return (block(0, 0) >= centre ? 128 : 0) | (block(0, 1) >= centre ? 64 : 0)
        | (block(0, 2) >= centre ? 32 : 0) | (block(1, 2) >= centre ? 16 : 0)
        | (block(2, 2) >= centre ? 8 : 0) | (block(2, 1) >= centre ? 4 : 0)
        | (block(2, 0) >= centre ? 2 : 0) | (block(1, 0) >= centre ? 1 : 0);
}

} // namespace tandem
