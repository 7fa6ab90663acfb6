#pragma once

#include <QString>

#include "bow/bowscanner.h"
#include "detection/detectorkind.h"

namespace tandem {

/**
 * @brief The SIFT + Bag-of-Words + SVM detector as a detector kind: one model, whose windows
 *        above the SVM threshold are its candidates.
 *
 * scan() scores the windows of the region and size range (BowScanner::scan()); those above the
 * model's threshold are the raw hits, each with its score; the best of them after non-maximum
 * suppression is the representative, and its neighbours are the windows above the threshold it
 * suppressed, itself included, so the decision's min_neighbours reads "how many windows agree"
 * as it does for a cascade (0: any window above the threshold is a hit, as the thesis decided).
 */
class BowKind final : public DetectorKind
{
public:
    BowKind(BowModel model, QString path);

    QString kindName() const override { return QStringLiteral("bow"); }
    int size() const override { return 1; }
    DetectorModelInfo info(int index) const override;
    std::vector<CascadeDetection> scan(const cv::Mat& grey, const cv::Rect& region,
        cv::Size minSize, cv::Size maxSize, const SearchOptions& search) override;

    /**
     * @brief The SVM score a window must exceed when the search options name none
     *        (SearchOptions::scoreThreshold, the window's slider); the model's at first.
     */
    void setScoreThreshold(double threshold)
    {
        m_scoreThreshold = threshold;
        m_scanner.setScoreThreshold(threshold);
    }
    double scoreThreshold() const { return m_scoreThreshold; }
    const BowScanner& scanner() const { return m_scanner; }

private:
    BowScanner m_scanner;
    QString m_path;
    double m_scoreThreshold; ///< without SearchOptions::scoreThreshold
};

} // namespace tandem
