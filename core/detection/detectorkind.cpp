#include "detection/detectorkind.h"

#include <algorithm>
#include <future>
#include <tuple>

#include <opencv2/objdetect.hpp>

#include "detection/neighbours.h"
#include "detection/stumpcascade.h"

namespace tandem {

namespace {

bool rectLess(const cv::Rect& a, const cv::Rect& b)
{
    return std::tie(a.y, a.x, a.width, a.height) < std::tie(b.y, b.x, b.width, b.height);
}

} // namespace

QStringList DetectorKind::names() const
{
    QStringList out;
    for (int i = 0; i < size(); ++i) {
        out << info(i).name;
    }
    return out;
}

CascadeKind::CascadeKind(CascadeBank bank)
    : m_bank(std::move(bank))
{ }

DetectorModelInfo CascadeKind::info(int index) const
{
    const CascadeInfo& c = m_bank.info(index);
    return {c.name, c.path, c.windowSize, c.role};
}

std::vector<CascadeDetection> CascadeKind::scan(const cv::Mat& grey, const cv::Rect& region,
    cv::Size minSize, cv::Size maxSize, const SearchOptions& search)
{
    const cv::Rect roi = region & cv::Rect(0, 0, grey.cols, grey.rows);
    std::vector<CascadeDetection> out(size_t(m_bank.size()));
    if (roi.empty()) {
        return out;
    }
    const cv::Mat view = grey(roi);
    auto runOne = [&](int i) {
        CascadeDetection& result = out[size_t(i)];
        const StumpCascade* own = search.ownEvaluator ? m_bank.ownEvaluator(i) : nullptr;
        if (own) {
            result.rawHits = own->detectRaw(view, search.scaleFactor, minSize, maxSize);
        } else {
            m_bank.classifier(i).detectMultiScale(
                view, result.rawHits, search.scaleFactor, 0, 0, minSize, maxSize);
        }
        for (cv::Rect& r : result.rawHits) {
            r.x += roi.x;
            r.y += roi.y;
        }
        // OpenCV collects hits from parallel strips; sort them so every run reads the same.
        std::sort(result.rawHits.begin(), result.rawHits.end(), rectLess);
        const NeighbourGroup group = groupNeighbours(result.rawHits, search.groupEps);
        result.neighbours = group.neighbours;
        result.representative = group.representative;
    };

    if (search.concurrent && m_bank.size() > 1) {
        std::vector<std::future<void>> pending;
        pending.reserve(size_t(m_bank.size() - 1));
        for (int i = 1; i < m_bank.size(); ++i) {
            pending.push_back(std::async(std::launch::async, runOne, i));
        }
        runOne(0);
        for (auto& f : pending) {
            f.get();
        }
    } else {
        for (int i = 0; i < m_bank.size(); ++i) {
            runOne(i);
        }
    }
    return out;
}

} // namespace tandem
