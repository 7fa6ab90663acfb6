#include "detectionview.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include <QPainter>

namespace tandem {

DetectionView::DetectionView(QWidget* parent)
    : QWidget(parent)
{
    setMinimumSize(320, 240);
    setAutoFillBackground(false);
}

void DetectionView::setImage(const QImage& image)
{
    m_image = image;
    m_composedDirty = true;
    m_detection.reset();
    update();
}

void DetectionView::setDetection(const FrameDetection& detection, int onlyCascade)
{
    m_detection = detection;
    m_onlyCascade = onlyCascade;
    m_composedDirty = true;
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
    m_composedDirty = true;
    update();
}

void DetectionView::setShowRepresentatives(bool show)
{
    m_showRepresentatives = show;
    update();
}

QImage DetectionView::withRawHits() const
{
    if (!m_detection || !m_showRaw) {
        return m_image;
    }
    if (!m_composedDirty) {
        return m_composed;
    }
    // The raw hits' outlines blended into a copy of the frame, in image pixels: a few hundred
    // windows a frame cost a fraction of a millisecond here, tens through QPainter's
    // translucent line stroker.
    m_composed = m_image.convertToFormat(QImage::Format_RGB32); // a copy either way
    cv::Mat frame(m_composed.height(), m_composed.width(), CV_8UC4, m_composed.bits(),
        size_t(m_composed.bytesPerLine()));
    cv::Mat outline = cv::Mat::zeros(frame.size(), CV_8U);
    const auto& cascades = m_detection->cascades;
    for (int i = 0; i < int(cascades.size()); ++i) {
        if (m_onlyCascade >= 0 && i != m_onlyCascade) {
            continue;
        }
        for (const cv::Rect& r : cascades[size_t(i)].rawHits) {
            cv::rectangle(outline, r, cv::Scalar(255), 1);
        }
    }
    // 2/3 red (BGRA 30, 30, 230) over the frame where an outline runs.
    for (int y = 0; y < frame.rows; ++y) {
        const uchar* o = outline.ptr<uchar>(y);
        cv::Vec4b* p = frame.ptr<cv::Vec4b>(y);
        for (int x = 0; x < frame.cols; ++x) {
            if (o[x]) {
                p[x][0] = uchar((p[x][0] + 2 * 30) / 3);
                p[x][1] = uchar((p[x][1] + 2 * 30) / 3);
                p[x][2] = uchar((p[x][2] + 2 * 230) / 3);
            }
        }
    }
    m_composedDirty = false;
    return m_composed;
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
    painter.drawImage(QRectF(origin, shown), withRawHits());
    if (!m_detection) {
        return;
    }
    // The overlays in whole screen pixels: thin pens on integer rectangles take the raster
    // engine's fast path (a few hundred raw hits per frame in the live view).
    const auto onScreen = [&](const cv::Rect& r) {
        const QPointF topLeft = origin + QPointF(r.x, r.y) * scale;
        return QRect(QPoint(int(std::lround(topLeft.x())), int(std::lround(topLeft.y()))),
            QSize(std::max(1, int(std::lround(r.width * scale))),
                std::max(1, int(std::lround(r.height * scale)))));
    };
    const auto& cascades = m_detection->cascades;
    if (m_detection->mode == SearchMode::Tracking) {
        painter.setPen(QPen(QColor(255, 200, 0), 2, Qt::DashLine));
        painter.drawRect(onScreen(m_detection->searchRegion));
    }
    if (m_showRepresentatives) {
        for (int i = 0; i < int(cascades.size()); ++i) {
            if ((m_onlyCascade >= 0 && i != m_onlyCascade) || !cascades[size_t(i)].representative) {
                continue;
            }
            const bool decided = m_detection->decision.hit && m_detection->decision.selected == i;
            painter.setPen(QPen(QColor(40, 90, 255), decided ? 4 : 2));
            painter.drawRect(onScreen(*cascades[size_t(i)].representative));
        }
    }
}

} // namespace tandem
