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
    std::vector<ScoredWindow> above = m_scanner.scanAbove(grey, region, minSize, maxSize);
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
    const BowModel& model = m_scanner.model();
    std::vector<ScoredWindow> kept = nonMaximumSuppression(above, model.nmsIou);
    if (!kept.empty()) {
        kept.resize(1);
        const cv::Rect best = kept.front().box;
        d.neighbours = int(std::count_if(above.begin(), above.end(), [&](const ScoredWindow& w) {
            return intersectionOverUnion(w.box, best) > model.nmsIou;
        }));
        voteBoxes(kept, above, model.nmsIou, model.scoreThreshold, model);
        d.representative = kept.front().box;
        d.score = kept.front().score;
    }
    return {d};
}

} // namespace tandem
