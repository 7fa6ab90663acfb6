#include "zoompan.h"

#include <algorithm>
#include <cmath>

#include <QPainter>
#include <QWheelEvent>
#include <QWidget>

namespace tandem {

ZoomPan::ZoomPan(const QWidget* widget)
    : m_widget(widget)
{ }

void ZoomPan::setImageSize(const QSize& size)
{
    if (size != m_image) {
        m_fit = true; // a zoom is only kept for frames of the same size
    }
    m_image = size;
}

double ZoomPan::fitScale() const
{
    if (m_image.isEmpty()) {
        return 1.0;
    }
    return std::min(
        double(m_widget->width()) / m_image.width(), double(m_widget->height()) / m_image.height());
}

QPointF ZoomPan::fitOrigin() const
{
    const double s = fitScale();
    return {(m_widget->width() - m_image.width() * s) / 2.0,
        (m_widget->height() - m_image.height() * s) / 2.0};
}

double ZoomPan::scale() const
{
    return m_fit ? fitScale() : m_scale;
}

QPointF ZoomPan::origin() const
{
    return m_fit ? fitOrigin() : m_origin;
}

QPointF ZoomPan::imageToWidget(const QPointF& image) const
{
    return origin() + image * scale();
}

QPointF ZoomPan::widgetToImage(const QPointF& widget) const
{
    return (widget - origin()) / scale();
}

QRect ZoomPan::onScreen(const cv::Rect& r) const
{
    // Whole screen pixels: thin pens on integer rectangles take the raster engine's fast path.
    const double s = scale();
    const QPointF tl = origin() + QPointF(r.x, r.y) * s;
    return QRect(QPoint(int(std::lround(tl.x())), int(std::lround(tl.y()))),
        QSize(std::max(1, int(std::lround(r.width * s))),
            std::max(1, int(std::lround(r.height * s)))));
}

void ZoomPan::unfit()
{
    if (m_fit) {
        m_scale = fitScale();
        m_origin = fitOrigin();
        m_fit = false;
    }
}

void ZoomPan::clampOrigin()
{
    // At least this much of the frame stays in the widget, however far it is dragged.
    const double w = m_image.width() * m_scale;
    const double h = m_image.height() * m_scale;
    const double mx = std::min(48.0, w);
    const double my = std::min(48.0, h);
    m_origin.setX(std::clamp(m_origin.x(), mx - w, m_widget->width() - mx));
    m_origin.setY(std::clamp(m_origin.y(), my - h, m_widget->height() - my));
}

bool ZoomPan::zoomAt(const QPointF& widget, double factor)
{
    if (m_image.isEmpty() || !(factor > 0)) {
        return false;
    }
    const QPointF at = widgetToImage(widget);
    unfit();
    m_scale = std::clamp(m_scale * factor, kMinScale, kMaxScale);
    m_origin = widget - at * m_scale;
    clampOrigin();
    return true;
}

bool ZoomPan::panBy(const QPointF& delta)
{
    if (m_image.isEmpty()) {
        return false;
    }
    unfit();
    m_origin += delta;
    clampOrigin();
    return true;
}

double ZoomPan::wheelFactor(const QWheelEvent* event)
{
    const double steps = event->angleDelta().y() / 120.0;
    return steps == 0 ? 0.0 : std::pow(kZoomStep, steps);
}

void ZoomPan::drawImage(QPainter& painter, const QImage& image) const
{
    const QPointF topLeft = widgetToImage(QPointF(0, 0));
    const QPointF bottomRight = widgetToImage(QPointF(m_widget->width(), m_widget->height()));
    const int x0 = std::max(0, int(std::floor(topLeft.x())));
    const int y0 = std::max(0, int(std::floor(topLeft.y())));
    const int x1 = std::min(image.width(), int(std::ceil(bottomRight.x())));
    const int y1 = std::min(image.height(), int(std::ceil(bottomRight.y())));
    if (x1 <= x0 || y1 <= y0) {
        return;
    }
    const QRectF source(x0, y0, x1 - x0, y1 - y0);
    const QRectF target(imageToWidget(source.topLeft()), imageToWidget(source.bottomRight()));
    painter.save();
    painter.setRenderHint(QPainter::SmoothPixmapTransform, scale() < kBlockScale);
    painter.drawImage(target, image, source);
    painter.restore();
}

} // namespace tandem
