#include "plotcanvas.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <span>

#include <QEvent>
#include <QFontMetrics>
#include <QPainter>
#include <QPaintEvent>

#include "paintclock.h"
#include "plotmath.h"

namespace tandem {

namespace {

constexpr int kMargin = 4;
constexpr int kTickPx = 4;
constexpr int kLegendMarkerPx = 10;
constexpr int kXTicks = 5;
constexpr int kYTicks = 5;
/** Rows of the series layer above and below the plot area: dots at its edges show whole. */
constexpr int kLayerPad = 3;
/** Columns before the first new point drawn again: a wide pen's or a dot's reach. */
constexpr int kRedrawMargin = 4;
// Qt Charts' light theme, which the plots had before.
const QColor kBackground(255, 255, 255);
const QColor kGrid(224, 224, 224);
const QColor kAxis(140, 140, 140);
const QColor kText(40, 40, 44);

/** The multiples of @p step in [lo, hi]. */
std::vector<double> ticks(double lo, double hi, double step)
{
    std::vector<double> out;
    if (!(step > 0) || !(hi >= lo)) {
        return out;
    }
    const double first = std::ceil(lo / step - 1e-9);
    const double last = std::floor(hi / step + 1e-9);
    for (double i = first; i <= last && out.size() < 100; ++i) {
        out.push_back(i * step);
    }
    return out;
}

} // namespace

PlotCanvas::PlotCanvas(QWidget* parent)
    : QWidget(parent)
{
    setAttribute(Qt::WA_OpaquePaintEvent); // the background pixmap covers every pixel
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

int PlotCanvas::addSeries(const QString& name, Style style, const QPen& pen)
{
    Series s;
    s.name = name;
    s.style = style;
    s.pen = pen;
    if (style == Style::Dots) {
        const int d = std::max(1, int(std::lround(pen.widthF())));
        const qreal dpr = devicePixelRatioF();
        s.dot = QPixmap(QSize(d, d) * dpr);
        s.dot.setDevicePixelRatio(dpr);
        s.dot.fill(Qt::transparent);
        QPainter painter(&s.dot);
        painter.setRenderHint(QPainter::Antialiasing);
        painter.setPen(Qt::NoPen);
        painter.setBrush(pen.color());
        painter.drawEllipse(QRectF(0, 0, d, d));
    }
    m_series.push_back(std::move(s));
    m_backgroundDirty = true; // the legend
    invalidateLayer();
    return int(m_series.size()) - 1;
}

void PlotCanvas::removeSeriesFrom(int first)
{
    if (first >= 0 && first < int(m_series.size())) {
        m_series.erase(m_series.begin() + first, m_series.end());
        m_backgroundDirty = true;
        invalidateLayer();
    }
}

void PlotCanvas::setSeriesVisible(int series, bool visible)
{
    Series& s = m_series.at(size_t(series));
    if (s.visible != visible) {
        s.visible = visible;
        m_backgroundDirty = true;
        invalidateLayer();
    }
}

bool PlotCanvas::isSeriesVisible(int series) const
{
    return m_series.at(size_t(series)).visible;
}

void PlotCanvas::setPoints(int series, std::span<const QPointF> points)
{
    Series& s = m_series.at(size_t(series));
    s.points.assign(points.begin(), points.end());
    s.first = 0;
    invalidateLayer();
}

void PlotCanvas::appendPoints(int series, std::span<const QPointF> points)
{
    Series& s = m_series.at(size_t(series));
    s.points.insert(s.points.end(), points.begin(), points.end());
    update(); // the layer takes them at the next paint, drawing only the columns they reach
}

void PlotCanvas::clearPoints()
{
    for (Series& s : m_series) {
        s.points.clear();
        s.first = 0;
    }
    invalidateLayer();
}

void PlotCanvas::trimBefore(double x)
{
    for (Series& s : m_series) {
        while (s.first < s.points.size() && s.points[s.first].x() < x) {
            ++s.first;
        }
        // The buffer's front is dropped once it is the larger part: appends stay amortised O(1).
        if (s.first > 64 && s.first * 2 > s.points.size()) {
            s.points.erase(s.points.begin(), s.points.begin() + std::ptrdiff_t(s.first));
            s.first = 0;
        }
    }
    update();
}

std::span<const QPointF> PlotCanvas::points(int series) const
{
    return m_series.at(size_t(series)).live();
}

void PlotCanvas::setLevel(int series, double y)
{
    Series& s = m_series.at(size_t(series));
    if (s.level != y) {
        s.level = y;
        update(); // levels are painted over the grid, not into the layer
    }
}

double PlotCanvas::level(int series) const
{
    return m_series.at(size_t(series)).level;
}

void PlotCanvas::setXRange(double lo, double hi)
{
    if (lo != m_x0 || hi != m_x1) {
        m_x0 = lo;
        m_x1 = hi > lo ? hi : lo + 1;
        update(); // the layer scrolls when the window only moved on
    }
}

void PlotCanvas::setYRange(double lo, double hi, double tickStep)
{
    hi = hi > lo ? hi : lo + 1;
    const double step = tickStep > 0 ? tickStep : niceTickStep(hi - lo, kYTicks);
    if (lo != m_y0 || hi != m_y1 || step != m_yStep) {
        m_y0 = lo;
        m_y1 = hi;
        m_yStep = step;
        m_backgroundDirty = true;
        invalidateLayer();
    }
}

void PlotCanvas::setXTitle(const QString& title)
{
    m_xTitle = title;
    m_backgroundDirty = true;
    update();
}

void PlotCanvas::setYTitle(const QString& title)
{
    m_yTitle = title;
    m_backgroundDirty = true;
    update();
}

void PlotCanvas::setLabelDecimals(int x, int y)
{
    m_xDecimals = std::max(0, x);
    m_yDecimals = std::max(0, y);
    m_backgroundDirty = true;
    update();
}

void PlotCanvas::invalidateLayer()
{
    m_layerValid = false;
    update();
}

void PlotCanvas::resizeEvent(QResizeEvent*)
{
    m_backgroundDirty = true;
    m_layerValid = false;
}

void PlotCanvas::changeEvent(QEvent* event)
{
    if (event->type() == QEvent::FontChange || event->type() == QEvent::PaletteChange
        || event->type() == QEvent::StyleChange) {
        m_backgroundDirty = true;
        m_layerValid = false;
    }
    QWidget::changeEvent(event);
}

double PlotCanvas::columnS() const
{
    return (m_x1 - m_x0) / std::max(1, m_area.width());
}

double PlotCanvas::snappedX0() const
{
    const double colS = columnS();
    return std::ceil(m_x1 / colS - 1e-6) * colS - (m_x1 - m_x0);
}

QString PlotCanvas::label(double value, int decimals) const
{
    const double unit = std::pow(10.0, -decimals);
    return QString::number(std::abs(value) < 0.5 * unit ? 0.0 : value, 'f', decimals);
}

QPointF PlotCanvas::toPixels(const QPointF& p) const
{
    return {m_area.left() + (p.x() - snappedX0()) / columnS(),
        m_area.bottom() + 1 - (p.y() - m_y0) / (m_y1 - m_y0) * m_area.height()};
}

void PlotCanvas::layoutAndCache()
{
    const QFont labelFont = font();
    QFont titleFont = font();
    titleFont.setBold(true);
    const QFontMetrics fm(labelFont);
    const QFontMetrics tm(titleFont);

    // The legend at the right: the visible, named series.
    std::vector<const Series*> legend;
    int legendTextW = 0;
    for (const Series& s : m_series) {
        if (s.visible && !s.name.isEmpty()) {
            legend.push_back(&s);
            legendTextW = std::max(legendTextW, fm.horizontalAdvance(s.name) + 2); // rounding
        }
    }
    legendTextW = std::min(legendTextW, width() / 2);
    const int rowH = fm.height() + 4;
    const int legendW = legend.empty() ? 0 : 8 + kLegendMarkerPx + 6 + legendTextW + kMargin;

    const std::vector<double> yTicks = ticks(m_y0, m_y1, m_yStep);
    int yLabelW = 0;
    for (double v : yTicks) {
        yLabelW = std::max(yLabelW, fm.horizontalAdvance(label(v, m_yDecimals)));
    }
    const int yTitleW = m_yTitle.isEmpty() ? 0 : tm.height() + 4;
    const int left = kMargin + yTitleW + yLabelW + kTickPx + 2;
    const int right = width() - kMargin - legendW - (legend.empty() ? 0 : 6);
    const int top = kMargin + fm.height() / 2;
    const int xTitleH = m_xTitle.isEmpty() ? 0 : tm.height() + 2;
    const int bottom = height() - kMargin - xTitleH - fm.height() - kTickPx - 2;
    m_area
        = QRect(QPoint(left, top), QPoint(std::max(left + 10, right), std::max(top + 10, bottom)));
    m_xLabelTop = m_area.bottom() + kTickPx + 2;
    m_layerValid = false;

    const qreal dpr = devicePixelRatioF();
    m_background = QPixmap(size() * dpr);
    m_background.setDevicePixelRatio(dpr);
    m_background.fill(kBackground);
    QPainter painter(&m_background);

    // The y axis: grid lines, ticks and labels.
    painter.setFont(labelFont);
    for (double v : yTicks) {
        const int y = int(std::lround(toPixels({0, v}).y()));
        painter.setPen(kGrid);
        painter.drawLine(m_area.left(), y, m_area.right(), y);
        painter.setPen(kAxis);
        painter.drawLine(m_area.left() - kTickPx, y, m_area.left() - 1, y);
        painter.setPen(kText);
        painter.drawText(
            QRect(m_area.left() - kTickPx - 2 - yLabelW, y - fm.height() / 2, yLabelW, fm.height()),
            Qt::AlignRight | Qt::AlignVCenter, label(v, m_yDecimals));
    }
    painter.setPen(kAxis);
    painter.drawLine(m_area.bottomLeft(), m_area.topLeft());
    painter.drawLine(m_area.bottomLeft(), m_area.bottomRight());

    // The titles.
    painter.setFont(titleFont);
    painter.setPen(kText);
    if (!m_xTitle.isEmpty()) {
        painter.drawText(
            QRect(m_area.left(), height() - kMargin - tm.height(), m_area.width(), tm.height()),
            Qt::AlignCenter, m_xTitle);
    }
    if (!m_yTitle.isEmpty()) {
        painter.save();
        painter.translate(kMargin, m_area.center().y());
        painter.rotate(-90);
        const QString title = tm.elidedText(m_yTitle, Qt::ElideRight, height() - 2 * kMargin);
        painter.drawText(QRect(-height() / 2, 0, height(), tm.height()), Qt::AlignCenter, title);
        painter.restore();
    }

    // The legend, centred on the plot area.
    painter.setFont(labelFont);
    int y = m_area.center().y() - int(legend.size()) * rowH / 2;
    const int x = width() - kMargin - legendW + 8;
    for (const Series* s : legend) {
        const QRect marker(x, y + (rowH - kLegendMarkerPx) / 2, kLegendMarkerPx, kLegendMarkerPx);
        painter.fillRect(marker, s->pen.color());
        painter.setPen(s->pen.color().darker(140));
        painter.drawRect(marker.adjusted(0, 0, -1, -1));
        painter.setPen(kText);
        painter.drawText(QRect(marker.right() + 7, y, legendTextW, rowH),
            Qt::AlignLeft | Qt::AlignVCenter, fm.elidedText(s->name, Qt::ElideRight, legendTextW));
        y += rowH;
    }
    m_backgroundDirty = false;
}

void PlotCanvas::updateLayer()
{
    const qreal dpr = devicePixelRatioF();
    const QSize size(m_area.width(), m_area.height() + 2 * kLayerPad);
    if (m_layer.size() != size * dpr || m_layer.devicePixelRatio() != dpr) {
        m_layer = QImage(size * dpr, QImage::Format_ARGB32_Premultiplied);
        m_layer.setDevicePixelRatio(dpr);
        m_layerValid = false;
    }
    const double x0 = snappedX0();
    const double colS = columnS();
    const int width = m_area.width();
    if (m_layerValid && colS == m_layerColumnS) {
        const double shift = (x0 - m_layerX0) / colS;
        const long k = std::lround(shift);
        const double physical = k * dpr;
        if (std::abs(shift - k) < 1e-3 && k >= 0 && k < width && physical == std::floor(physical)) {
            // Moved on by k whole columns: the layer scrolls left, the columns the new points
            // reach (and the ones scrolled in) are drawn again.
            const int byBytes = int(physical) * 4;
            const int rowBytes = m_layer.width() * 4;
            for (int y = 0; y < m_layer.height(); ++y) {
                uchar* row = m_layer.scanLine(y);
                std::memmove(row, row + byBytes, size_t(rowBytes - byBytes));
            }
            m_layerX0 = x0;
            int from = width - int(k);
            for (const Series& s : m_series) {
                if (!s.visible || s.style == Style::Level) {
                    continue;
                }
                const std::span<const QPointF> live = s.live();
                const auto undrawn = s.drawnAny
                    ? std::upper_bound(live.begin(), live.end(), s.drawnUntilX,
                        [](double x, const QPointF& p) { return x < p.x(); })
                    : live.begin();
                if (undrawn != live.end()) {
                    const double column = (undrawn->x() - x0) / colS;
                    // The last drawn point's column too: it may have shared it with new ones.
                    const double last = s.drawnAny ? (s.drawnUntilX - x0) / colS : column;
                    from = std::min(from, int(std::floor(std::min(column, last))) - kRedrawMargin);
                }
            }
            drawLayerFrom(std::max(0, from));
            return;
        }
    }
    drawLayerFrom(0);
    ++m_layerRedraws;
    m_layerValid = true;
    m_layerX0 = x0;
    m_layerColumnS = colS;
}

void PlotCanvas::drawLayerFrom(int fromColumn)
{
    const int width = m_area.width();
    if (fromColumn >= width) {
        return;
    }
    const QRect region(fromColumn, 0, width - fromColumn, m_area.height() + 2 * kLayerPad);
    QPainter painter(&m_layer);
    painter.setCompositionMode(QPainter::CompositionMode_Source);
    painter.fillRect(region, Qt::transparent);
    painter.setCompositionMode(QPainter::CompositionMode_SourceOver);
    painter.setClipRect(region);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.translate(-m_area.left(), kLayerPad - m_area.top());
    const double x0 = snappedX0();
    const double colS = columnS();
    const int startColumn = std::max(0, fromColumn - kRedrawMargin);
    const double fromX = x0 + startColumn * colS;
    for (Series& s : m_series) {
        if (!s.visible || s.style == Style::Level) {
            continue;
        }
        const std::span<const QPointF> live = s.live();
        s.drawnAny = !live.empty();
        if (live.empty()) {
            continue;
        }
        s.drawnUntilX = live.back().x();
        const auto begin = std::lower_bound(
            live.begin(), live.end(), fromX, [](const QPointF& p, double x) { return p.x() < x; });
        const size_t i0 = size_t(begin - live.begin());
        decimateMinMax(live.subspan(i0), fromX, x0 + width * colS, width - startColumn, m_scratch);
        if (i0 > 0 && s.style == Style::Line) {
            m_scratch.insert(m_scratch.begin(), live[i0 - 1]); // the line comes in from the left
        }
        for (QPointF& p : m_scratch) {
            p = toPixels(p);
        }
        if (m_scratch.empty()) {
            continue;
        }
        if (s.style == Style::Line) {
            painter.setPen(s.pen);
            painter.drawPolyline(m_scratch.data(), int(m_scratch.size()));
            continue;
        }
        const double r = s.dot.width() / s.dot.devicePixelRatio() / 2.0;
        for (const QPointF& p : m_scratch) {
            painter.drawPixmap(QPointF(p.x() - r, p.y() - r), s.dot);
        }
    }
}

void PlotCanvas::paintEvent(QPaintEvent*)
{
    const PaintClock::Scope counted;
    if (m_backgroundDirty) {
        layoutAndCache();
    }
    updateLayer();
    QPainter painter(this);
    painter.drawPixmap(0, 0, m_background);

    // The x axis scrolls with every redraw: its grid lines, ticks and labels are painted here.
    const QFontMetrics fm(font());
    painter.setFont(font());
    const double x0 = snappedX0();
    for (double v : ticks(x0, x0 + (m_x1 - m_x0), niceTickStep(m_x1 - m_x0, kXTicks))) {
        const int x = int(std::lround(toPixels({v, m_y0}).x()));
        painter.setPen(kGrid);
        painter.drawLine(x, m_area.top(), x, m_area.bottom() - 1);
        painter.setPen(kAxis);
        painter.drawLine(x, m_area.bottom() + 1, x, m_area.bottom() + kTickPx);
        const QString text = label(v, m_xDecimals);
        const int w = fm.horizontalAdvance(text);
        painter.setPen(kText);
        painter.drawText(x - w / 2, m_xLabelTop + fm.ascent(), text);
    }

    painter.save();
    painter.setClipRect(m_area);
    painter.setRenderHint(QPainter::Antialiasing);
    for (const Series& s : m_series) {
        if (s.visible && s.style == Style::Level) {
            const double y = toPixels({0, s.level}).y();
            painter.setPen(s.pen);
            painter.drawLine(QPointF(m_area.left(), y), QPointF(m_area.right() + 1, y));
        }
    }
    painter.restore();
    painter.drawImage(QPoint(m_area.left(), m_area.top() - kLayerPad), m_layer);
}

} // namespace tandem
