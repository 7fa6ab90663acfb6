#pragma once

#include <optional>
#include <vector>

#include <QPointF>
#include <QWidget>

#include "evaluation/datasetevaluation.h"

class QChart;
class QChartView;
class QLineSeries;
class QScatterSeries;
class QValueAxis;

namespace tandem {

/**
 * @brief A precision-recall curve: one point per threshold of a sweep (recall on x, precision
 *        on y, both 0-1), joined in sweep order, with the current thresholds' point marked.
 */
class PrCurvePlot : public QWidget
{
    Q_OBJECT

public:
    explicit PrCurvePlot(QWidget* parent = nullptr);

    /** @brief The curve: each point's recall and precision, in sweep order. */
    void setSweep(const std::vector<SweepPoint>& sweep);
    /** @brief Marks the point of the current thresholds. */
    void setCurrent(const DetectionCounts& counts);
    void clear();

    /** @brief The curve's points shown, (recall, precision). */
    QList<QPointF> curvePoints() const;
    /** @brief The marked point, if any. */
    std::optional<QPointF> currentPoint() const;

private:
    QChart* m_chart = nullptr;
    QChartView* m_view = nullptr;
    QValueAxis* m_recall = nullptr;
    QValueAxis* m_precision = nullptr;
    QLineSeries* m_curve = nullptr;
    QScatterSeries* m_current = nullptr;
};

} // namespace tandem
