#pragma once

#include <opencv2/core/types.hpp>

#include <QImage>
#include <QPointF>
#include <QRect>
#include <QSize>

class QPainter;
class QWheelEvent;
class QWidget;

namespace tandem {

/**
 * @brief The zoom and pan of an image shown in a widget: scaled to fit and centred until the
 *        user zooms (about a point) or drags, then a scale and an origin of its own.
 *
 * One mechanism for every view of a frame (DetectionView, AnnotationView): the mapping between
 * image and widget points, the zoom steps and limits, how far a frame may be dragged away, and
 * the drawing of the part of the frame in sight. It reads the widget's size when asked, so it
 * follows resizes by itself.
 */
class ZoomPan
{
public:
    /** One wheel notch or +/- key. */
    static constexpr double kZoomStep = 1.25;
    static constexpr double kMinScale = 0.02;
    static constexpr double kMaxScale = 64.0;
    /** From this scale on, image pixels are drawn as blocks (no smoothing). */
    static constexpr double kBlockScale = 2.0;

    explicit ZoomPan(const QWidget* widget);

    /** @brief The size of the image shown; a new size goes back to the fit. */
    void setImageSize(const QSize& size);
    const QSize& imageSize() const { return m_image; }

    /** @brief Screen pixels per image pixel. */
    double scale() const;
    /** @brief Widget point of image point (0, 0). */
    QPointF origin() const;
    bool isFit() const { return m_fit; }
    /** @brief Where image point @p image (pixel (x, y) covers [x, x+1) x [y, y+1)) is. */
    QPointF imageToWidget(const QPointF& image) const;
    /** @brief The image point under widget point @p widget. */
    QPointF widgetToImage(const QPointF& widget) const;
    /** @brief @p r (image pixels) in whole widget pixels, at least 1x1. */
    QRect onScreen(const cv::Rect& r) const;

    /** @brief Zooms by @p factor keeping the image point under @p widget where it is.
     *  @return false when there is no image (nothing changed) */
    bool zoomAt(const QPointF& widget, double factor);
    /** @brief Back to scaled to fit and centred. */
    void fit() { m_fit = true; }
    /** @brief Moves the frame by @p delta widget pixels; false without an image. */
    bool panBy(const QPointF& delta);
    /** @brief The zoom factor of a wheel event (0 when it does not zoom). */
    static double wheelFactor(const QWheelEvent* event);

    /** @brief Draws the part of @p image in sight, in whole image pixels, so that a deep zoom
     *         draws no more than the widget and pixel edges fall where imageToWidget() says. */
    void drawImage(QPainter& painter, const QImage& image) const;

private:
    double fitScale() const;
    QPointF fitOrigin() const;
    /** Leaves the fit for the current scale and origin, to change them. */
    void unfit();
    /** Keeps some of the frame in sight. */
    void clampOrigin();

    const QWidget* m_widget;
    QSize m_image;
    bool m_fit = true;
    double m_scale = 1.0;
    QPointF m_origin; ///< widget point of image point (0, 0) when not fit
};

} // namespace tandem
