#include "detectionview.h"

#include <QPainter>

namespace tandem {

namespace {

QRectF toQt(const cv::Rect& r)
{
    return QRectF(r.x, r.y, r.width, r.height);
}

} // namespace

DetectionView::DetectionView(QWidget* parent)
    : QWidget(parent)
{
    setMinimumSize(320, 240);
    setAutoFillBackground(false);
}

void DetectionView::setImage(const QImage& image)
{
    m_image = image;
    m_detection.reset();
    update();
}

void DetectionView::setDetection(const FrameDetection& detection, int onlyCascade)
{
    m_detection = detection;
    m_onlyCascade = onlyCascade;
    update();
}

void DetectionView::clearDetection()
{
    m_detection.reset();
    update();
}

void DetectionView::setShowRawHits(bool show)
{
    m_showRaw = show;
    update();
}

void DetectionView::setShowRepresentatives(bool show)
{
    m_showRepresentatives = show;
    update();
}

void DetectionView::paintEvent(QPaintEvent*)
{
    QPainter painter(this);
    painter.fillRect(rect(), palette().color(QPalette::Dark));
    if (m_image.isNull()) {
        painter.setPen(palette().color(QPalette::BrightText));
        painter.drawText(rect(), Qt::AlignCenter, tr("Open an image to run the cascades on it."));
        return;
    }
    const double scale
        = std::min(double(width()) / m_image.width(), double(height()) / m_image.height());
    const QSizeF shown(m_image.width() * scale, m_image.height() * scale);
    const QPointF origin((width() - shown.width()) / 2.0, (height() - shown.height()) / 2.0);
    painter.setRenderHint(QPainter::SmoothPixmapTransform);
    painter.translate(origin);
    painter.scale(scale, scale);
    painter.drawImage(QPointF(0, 0), m_image);
    if (!m_detection) {
        return;
    }
    const double pen = 1.0 / scale; // one screen pixel whatever the zoom
    const auto& cascades = m_detection->cascades;
    if (m_detection->mode == SearchMode::Tracking) {
        painter.setPen(QPen(QColor(255, 200, 0), 2 * pen, Qt::DashLine));
        painter.drawRect(toQt(m_detection->searchRegion));
    }
    for (int i = 0; i < int(cascades.size()); ++i) {
        if (m_onlyCascade >= 0 && i != m_onlyCascade) {
            continue;
        }
        if (m_showRaw) {
            painter.setPen(QPen(QColor(230, 30, 30, 170), pen));
            for (const cv::Rect& r : cascades[size_t(i)].rawHits) {
                painter.drawRect(toQt(r));
            }
        }
    }
    if (m_showRepresentatives) {
        for (int i = 0; i < int(cascades.size()); ++i) {
            if ((m_onlyCascade >= 0 && i != m_onlyCascade) || !cascades[size_t(i)].representative) {
                continue;
            }
            const bool decided = m_detection->decision.hit && m_detection->decision.selected == i;
            painter.setPen(QPen(QColor(40, 90, 255), (decided ? 4 : 2) * pen));
            painter.drawRect(toQt(*cascades[size_t(i)].representative));
        }
    }
}

} // namespace tandem
