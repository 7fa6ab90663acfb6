#pragma once

#include <span>
#include <vector>

#include <QColor>
#include <QImage>
#include <QList>
#include <QPen>
#include <QPixmap>
#include <QPointF>
#include <QRect>
#include <QString>
#include <QWidget>

namespace tandem {

/**
 * @brief A light x-y plot painted with QPainter for plots that scroll several times a second
 *        (the live run's neighbours and estimates): series of lines or dots and horizontal
 *        levels over value axes with round ticks, a grid, axis titles and a legend at the right.
 *
 * What a paint costs does not grow with the series:
 * - each series keeps its points in a buffer that takes appends at the end and trims at the
 *   front (appendPoints(), trimBefore());
 * - the series are drawn, min/max-decimated to at most two points per pixel column
 *   (decimateMinMax()), into a layer image of the plot area that is kept between paints: when
 *   the x range moves on by whole pixel columns (the x axis is snapped to columns) and points
 *   were only appended, the layer is scrolled and only the columns the new points reach are
 *   drawn again; the whole layer is drawn again only when the size, the y range, the series'
 *   styles or their points otherwise change (layerRedraws() counts those);
 * - the frame, the y axis, the titles and the legend are kept in a pixmap redrawn only when the
 *   size, the y axis, a title or the legend changes.
 * Series are drawn in the order they were added, all levels under all lines and dots; the legend
 * lists the visible ones in that order.
 */
class PlotCanvas : public QWidget
{
    Q_OBJECT

public:
    /** @brief How a series is drawn. */
    enum class Style
    {
        Line, ///< a polyline in the series' pen
        Dots, ///< a filled disc of the pen's width at each point, in the pen's colour
        Level ///< a horizontal line across the plot at setLevel()'s y, in the series' pen
    };

    explicit PlotCanvas(QWidget* parent = nullptr);

    /** @brief Adds a series drawn over the ones before; @return its index. */
    int addSeries(const QString& name, Style style, const QPen& pen);
    /** @brief Removes the series from index @p first on. */
    void removeSeriesFrom(int first);
    int seriesCount() const { return int(m_series.size()); }
    /** @brief A hidden series is neither drawn nor in the legend. */
    void setSeriesVisible(int series, bool visible);
    bool isSeriesVisible(int series) const;
    /** @brief Replaces the points of @p series (x increasing). */
    void setPoints(int series, std::span<const QPointF> points);
    /** @brief Appends @p points (x increasing, none before the series' last). */
    void appendPoints(int series, std::span<const QPointF> points);
    /** @brief Drops every point of every series. */
    void clearPoints();
    /** @brief Drops every series' points with x < @p x. */
    void trimBefore(double x);
    /** @brief The points of @p series, x increasing. */
    std::span<const QPointF> points(int series) const;
    /** @brief The y of a Style::Level series. */
    void setLevel(int series, double y);
    double level(int series) const;

    /** @brief The x range (the axis is drawn snapped to whole pixel columns at its right end). */
    void setXRange(double lo, double hi);
    /** @brief The y range and its tick step (0: a round step for about five ticks). */
    void setYRange(double lo, double hi, double tickStep = 0);
    QPointF xRange() const { return {m_x0, m_x1}; }
    QPointF yRange() const { return {m_y0, m_y1}; }
    double yTickStep() const { return m_yStep; }
    void setXTitle(const QString& title);
    void setYTitle(const QString& title);
    /** @brief The decimals of the tick labels (0: whole numbers). */
    void setLabelDecimals(int x, int y);

    /** @brief Times the series layer was drawn whole, not scrolled (for tests). */
    int layerRedraws() const { return m_layerRedraws; }

    QSize sizeHint() const override { return {400, 220}; }
    QSize minimumSizeHint() const override { return {160, 120}; }

protected:
    void paintEvent(QPaintEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void changeEvent(QEvent* event) override;

private:
    struct Series
    {
        QString name;
        Style style;
        QPen pen;
        bool visible = true;
        std::vector<QPointF> points; ///< from index `first` on
        size_t first = 0;
        double level = 0;
        double drawnUntilX = 0; ///< the x of the last point on the layer
        bool drawnAny = false;
        QPixmap dot; ///< Style::Dots: the disc stamped at each point
        std::span<const QPointF> live() const
        {
            return std::span<const QPointF>(points).subspan(first);
        }
    };

    /** Places the plot area, the axes and the legend, and redraws the pixmap. */
    void layoutAndCache();
    /** Brings the layer up to the series and the axes: scrolled or drawn whole. */
    void updateLayer();
    /** Draws every series into the layer from pixel column @p fromColumn on. */
    void drawLayerFrom(int fromColumn);
    QString label(double value, int decimals) const;
    /** The data x at the left edge of the layer's column 0 (the x range snapped). */
    double snappedX0() const;
    double columnS() const;
    QPointF toPixels(const QPointF& p) const;
    void invalidateLayer();

    std::vector<Series> m_series;
    double m_x0 = 0;
    double m_x1 = 1;
    double m_y0 = 0;
    double m_y1 = 1;
    double m_yStep = 0.2;
    QString m_xTitle;
    QString m_yTitle;
    int m_xDecimals = 0;
    int m_yDecimals = 0;
    QRect m_area;         ///< the plot area, widget pixels
    int m_xLabelTop = 0;  ///< the top of the x tick labels
    QPixmap m_background; ///< everything but the x ticks, the vertical grid and the series
    bool m_backgroundDirty = true;
    QImage m_layer; ///< the series over the plot area (plus kLayerPad above and below)
    bool m_layerValid = false;
    double m_layerX0 = 0;      ///< snappedX0() when the layer was last brought up to date
    double m_layerColumnS = 0; ///< columnS() then
    int m_layerRedraws = 0;
    std::vector<QPointF> m_scratch; ///< decimated points, reused
};

} // namespace tandem
