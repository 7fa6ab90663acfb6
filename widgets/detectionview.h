#pragma once

#include <optional>

#include <QImage>
#include <QWidget>

#include "detection/detectionresult.h"

namespace tandem {

/**
 * @brief Shows a frame with its detection: raw hits in red, representative windows in blue
 *        (the paper's Fig. 8), the decided location thicker, the search region dashed.
 *
 * The frame is scaled to fit and centred; the overlays follow the scale.
 */
class DetectionView : public QWidget
{
    Q_OBJECT

public:
    explicit DetectionView(QWidget* parent = nullptr);

    /** @brief Shows @p image with no detection. */
    void setImage(const QImage& image);
    /** @brief Draws @p detection over the current image; -1 shows every cascade. */
    void setDetection(const FrameDetection& detection, int onlyCascade = -1);
    void clearDetection();

    void setShowRawHits(bool show);
    void setShowRepresentatives(bool show);
    bool showRawHits() const { return m_showRaw; }
    bool showRepresentatives() const { return m_showRepresentatives; }

    const QImage& image() const { return m_image; }

    QSize sizeHint() const override { return {800, 600}; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    /** The frame, as RGB32, with the raw hits drawn in; kept until the frame, the hits or
     *  the toggles change. */
    QImage withRawHits() const;

    QImage m_image;
    mutable QImage m_composed;
    mutable bool m_composedDirty = true;
    std::optional<FrameDetection> m_detection;
    int m_onlyCascade = -1;
    bool m_showRaw = true;
    bool m_showRepresentatives = true;
};

} // namespace tandem
