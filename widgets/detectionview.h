#pragma once

#include <optional>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include <QColor>
#include <QImage>
#include <QPoint>
#include <QPointF>
#include <QString>
#include <QWidget>

#include "control/agenttracker.h"
#include "detection/detectionresult.h"
#include "zoompan.h"

class QAction;

namespace tandem {

/** @brief What DetectionView shows under a point: the image pixel, its colour, the box. */
struct PixelReadout
{
    bool inside = false;         ///< the point is on the image
    QPoint pixel;                ///< image pixel (column, row)
    QColor colour;               ///< of the frame itself, without the overlays
    std::optional<cv::Rect> box; ///< the shown window under the point, if any
    bool representative = false; ///< that window is a representative (else a raw hit)
};

/**
 * @brief Shows a frame with its detection: raw hits in red, representative windows in blue
 *        (the paper's Fig. 8), the decided location thicker, the search region dashed, and on
 *        request the decided class and yaw, the battery colours found and the true box.
 *
 * The frame is scaled to fit and centred until it is zoomed (wheel about the cursor, +/-, 0
 * to fit) or dragged; the zoom is kept for new frames of the same size. The overlays follow.
 * Moving the mouse over the frame emits pixelHovered().
 */
/** @brief A window's score as the view labels it (a kind that scores windows: BoW's SVM). */
struct ScoreLabel
{
    cv::Rect window;             ///< image pixels
    QString text;                ///< the score, two decimals: `0.83`
    bool representative = false; ///< a representative's (bold), not a raw hit's
};

class DetectionView : public QWidget
{
    Q_OBJECT

public:
    explicit DetectionView(QWidget* parent = nullptr);

    /** @brief Shows @p image with no detection, truth or yaw; keeps the zoom when the size is
     *         the same. */
    void setImage(const QImage& image);
    /** @brief Draws @p detection over the current image; -1 shows every cascade. */
    void setDetection(const FrameDetection& detection, int onlyCascade = -1);
    void clearDetection();
    /** @brief The leader's true box in this image (the simulation's), drawn green dashed. */
    void setTrueBox(const std::optional<cv::Rect>& box);
    /**
     * @brief Several robots: every tracked agent, drawn with its identity, distance and yaw
     *        (the followed one, @p leaderId, thicker); a click on one emits agentClicked().
     *        Empty: none drawn.
     */
    void setAgents(const std::vector<TrackedAgent>& agents, int leaderId);
    const std::vector<TrackedAgent>& agents() const { return m_agents; }
    /** @brief The label drawn at @p agent: `#ID D cm, yaw Y°`. */
    static QString agentLabel(const TrackedAgent& agent);
    /** @brief The yaw estimated for this image's decision; without one the view estimates it
     *         from the image (estimateYaw()). */
    void setEstimatedYaw(const std::optional<double>& yawDeg);

    void setShowRawHits(bool show);
    void setShowRepresentatives(bool show);
    /** @brief The search region of a tracking frame, dashed. */
    void setShowSearchRegion(bool show);
    /** @brief The decided class and yaw as a label at the decided window. */
    void setShowDecisionLabel(bool show);
    /** @brief The red and green battery pixels findBatteryPixels() finds in the decided
     *         window, marked with their bounding boxes. */
    void setShowBatteryColours(bool show);
    /** @brief The true box, when there is one. */
    void setShowTruth(bool show);
    bool showRawHits() const { return m_showRaw; }
    bool showRepresentatives() const { return m_showRepresentatives; }
    bool showSearchRegion() const { return m_showSearch; }
    bool showDecisionLabel() const { return m_showLabel; }
    bool showBatteryColours() const { return m_showBatteries; }
    bool showTruth() const { return m_showTruth; }

    /** @brief The checkable actions of the overlays this class adds (search region, label,
     *         batteries, truth), with shortcuts, for a View menu. */
    QList<QAction*> overlayActions() const;
    /** @brief Zoom In, Zoom Out, Fit to Window, with shortcuts, for a View menu. */
    QList<QAction*> zoomActions() const;

    /** @brief Screen pixels per image pixel. */
    double scale() const;
    /** @brief Whether the frame is scaled to fit (no zoom or pan of the user's). */
    bool isFit() const { return m_zoom.isFit(); }
    /** @brief Where image point @p image (pixel (x, y) covers [x, x+1) x [y, y+1)) is. */
    QPointF imageToWidget(const QPointF& image) const;
    /** @brief The image point under widget point @p widget. */
    QPointF widgetToImage(const QPointF& widget) const;
    /** @brief Zooms by @p factor keeping the image point under @p widget where it is. */
    void zoomAt(const QPointF& widget, double factor);
    void zoomIn();
    void zoomOut();
    /** @brief Back to scaled to fit and centred. */
    void fitToWindow();
    /** @brief Moves the frame by @p delta widget pixels. */
    void panBy(const QPointF& delta);

    /** @brief What is under widget point @p widget. */
    PixelReadout readoutAt(const QPointF& widget) const;
    /** @brief @p r as one line for a status bar (empty when off the image). */
    static QString describe(const PixelReadout& r);

    /**
     * @brief The score labels drawn over the detection: the representatives' and, with the
     *        raw hits shown, those of the best kMaxScoreLabels raw hits; none for cascades
     *        (their windows have no score).
     */
    std::vector<ScoreLabel> scoreLabels() const;
    static constexpr int kMaxScoreLabels = 40;

    const QImage& image() const { return m_image; }
    const std::optional<cv::Rect>& trueBox() const { return m_trueBox; }

    QSize sizeHint() const override { return {800, 600}; }

Q_SIGNALS:
    /** Emitted as the mouse moves over the view (and when the frame under it changes). */
    void pixelHovered(const tandem::PixelReadout& readout);
    /** The user clicked (without dragging) on the agent of identity @p id. */
    void agentClicked(int id);

protected:
    void paintEvent(QPaintEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void leaveEvent(QEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

private:
    /** The frame, as RGB32, with the raw hits and battery pixels drawn in; kept until the
     *  frame, the hits or the toggles change. */
    QImage composed() const;
    /** The decided window, if the frame has one. */
    std::optional<cv::Rect> decidedWindow() const;
    /** The frame's pixels inside @p window as 8-bit BGR. */
    cv::Mat bgrWindow(const cv::Rect& window, cv::Rect* cut) const;
    /** Finds the battery pixels of the decided window when they are out of date. */
    void analyseBatteries() const;
    /** The yaw given for the frame, or else the one estimated from its decided window. */
    std::optional<double> shownYaw() const;
    void emitReadout();
    QAction* addToggle(const QString& text, const QKeySequence& key, bool on,
        void (DetectionView::*set)(bool), QList<QAction*>* list);

    QImage m_image;
    mutable QImage m_composed;
    mutable bool m_composedDirty = true;
    mutable bool m_composedWithRaw = false; ///< m_composed has the raw hits blended in
    std::optional<FrameDetection> m_detection;
    int m_onlyCascade = -1;
    std::optional<cv::Rect> m_trueBox;
    std::optional<double> m_givenYaw;
    bool m_yawGiven = false;
    // Of the decided window, found on demand.
    mutable bool m_batteriesFound = false;
    mutable bool m_yawFound = false;
    mutable cv::Mat m_batteryPixels; ///< BatteryPixel values over m_batteryCut
    mutable cv::Rect m_batteryCut;
    mutable cv::Rect m_redBox; ///< bounding boxes of the battery pixels, image pixels
    mutable cv::Rect m_greenBox;
    mutable std::optional<double> m_estimatedYaw;

    bool m_showRaw = true;
    bool m_showRepresentatives = true;
    bool m_showSearch = true;
    bool m_showLabel = true;
    bool m_showBatteries = false;
    bool m_showTruth = true;

    ZoomPan m_zoom{this};
    bool m_dragging = false;
    QPointF m_dragFrom;
    QPointF m_pressAt;
    std::vector<TrackedAgent> m_agents;
    int m_leaderId = -1;
    std::optional<QPointF> m_hover;

    QList<QAction*> m_overlayActions;
    QList<QAction*> m_zoomActions;
};

} // namespace tandem

Q_DECLARE_METATYPE(tandem::PixelReadout)
