#include "bow/bowkind.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>

#include <QFileInfo>

#include "evaluation/cascadeevaluation.h"

namespace tandem {

BowKind::BowKind(BowModel model, QString path)
    : m_scanner(std::move(model))
    , m_path(std::move(path))
    , m_scoreThreshold(m_scanner.model().scoreThreshold)
{ }

DetectorModelInfo BowKind::info(int) const
{
    const BowModel& m = m_scanner.model();
    // The smallest box the scan reports: the smallest window's box.
    const cv::Rect2d box = m.boxForWindow({0, 0, m.minWindowPx, m.minWindowPx});
    return {QFileInfo(m_path).completeBaseName(), m_path,
        cv::Size(int(std::lround(box.width)), int(std::lround(box.height))), CascadeRole::All};
}

std::vector<CascadeDetection> BowKind::scan(const cv::Mat& grey, const cv::Rect& region,
    cv::Size minSize, cv::Size maxSize, const SearchOptions& search)
{
    m_scanner.setScoreThreshold(search.scoreThreshold.value_or(m_scoreThreshold));
    BowScanner::Search found = m_scanner.search(grey, region, minSize, maxSize);
    std::vector<ScoredWindow>& above = found.above;
    // In a fixed order (the scan's is fixed too, but the hits must read as a cascade's do).
    std::sort(above.begin(), above.end(), [](const ScoredWindow& a, const ScoredWindow& b) {
        return std::tie(a.box.y, a.box.x, a.box.width, a.box.height, b.score)
            < std::tie(b.box.y, b.box.x, b.box.width, b.box.height, a.score);
    });
    CascadeDetection d;
    for (const ScoredWindow& w : above) {
        d.rawHits.push_back(w.box);
        d.scores.push_back(w.score);
    }
    if (!found.kept.empty()) {
        const ScoredWindow& best = found.kept.front();
        // The windows that agree: those the best one suppressed, itself included.
        const cv::Rect window = found.unvoted.front().box;
        d.neighbours = int(std::count_if(above.begin(), above.end(), [&](const ScoredWindow& w) {
            return intersectionOverUnion(w.box, window) > m_scanner.model().nmsIou;
        }));
        d.representative = best.box;
        d.score = best.score;
    }
    return {d};
}

} // namespace tandem
