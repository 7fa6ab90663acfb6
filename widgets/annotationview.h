#pragma once

#include <vector>

#include <opencv2/core/types.hpp>

#include <QImage>
#include <QPointF>
#include <QString>
#include <QWidget>

#include "annotation/imglabdataset.h"
#include "zoompan.h"

namespace tandem {

/** @brief A box offered for a frame (by the tracker, the detector, a copy), not yet accepted. */
struct AnnotationProposal
{
    cv::Rect rect;
    QString label;
    QString source; ///< what proposed it, shown beside it ("tracker", "detector")
};

/**
 * @brief One frame of an imglab dataset with its boxes, edited the way dlib's imglab edits
 *        them.
 *
 * Shift+drag draws a box, a click selects one, a drag moves it, its handles resize it, Delete
 * removes it and `i` toggles its ignore flag; the wheel zooms about the cursor, a drag where no
 * box is (or with the middle button) pans, + / - / 0 zoom and fit. With the aspect lock, drawn
 * and resized boxes keep the cascades' training window's 50:22. Boxes carry their label on
 * them; ignore boxes are grey and dashed; proposals are cyan and dashed, the current one
 * accepted with Enter and rejected with Backspace.
 *
 * The view owns no data: each edit is emitted as boxesEdited() with the boxes before and after,
 * and shows once the owner gives the new boxes back with setBoxes() (after its undo stack and
 * document took it).
 */
class AnnotationView : public QWidget
{
    Q_OBJECT

public:
    /** The cascades' training window, width : height (BRIEF §1: 50x22 px). */
    static constexpr double kCascadeAspect = 50.0 / 22.0;

    explicit AnnotationView(QWidget* parent = nullptr);

    /** @brief The frame; a null image shows @p placeholder instead (e.g. while it loads). The
     *         zoom is kept for frames of the same size. */
    void setImage(const QImage& image, const QString& placeholder = {});
    const QImage& image() const { return m_image; }
    /** @brief The frame's boxes; the selection is kept when it still exists. */
    void setBoxes(const std::vector<ImglabBox>& boxes);
    const std::vector<ImglabBox>& boxes() const { return m_boxes; }
    /** @brief The selected box's index, -1 for none. */
    int selected() const { return m_selected; }
    void setSelected(int index);

    void setProposals(const std::vector<AnnotationProposal>& proposals);
    const std::vector<AnnotationProposal>& proposals() const { return m_proposals; }

    /** @brief Drawn and resized boxes keep kCascadeAspect. */
    void setAspectLocked(bool locked);
    bool isAspectLocked() const { return m_aspectLocked; }
    /** @brief The label a newly drawn box gets. */
    void setNewBoxLabel(const QString& label) { m_newLabel = label; }
    const QString& newBoxLabel() const { return m_newLabel; }

    /** @brief Removes the selected box (an edit). */
    void deleteSelected();
    /** @brief Toggles the selected box's ignore flag (an edit). */
    void toggleIgnoreSelected();
    /** @brief Gives the selected box @p label (an edit, none when it has it already). */
    void setSelectedLabel(const QString& label);

    double scale() const { return m_zoom.scale(); }
    bool isFit() const { return m_zoom.isFit(); }
    QPointF imageToWidget(const QPointF& image) const { return m_zoom.imageToWidget(image); }
    QPointF widgetToImage(const QPointF& widget) const { return m_zoom.widgetToImage(widget); }
    void zoomAt(const QPointF& widget, double factor);
    void fitToWindow();

    QSize sizeHint() const override { return {800, 600}; }

Q_SIGNALS:
    /** An edit of the shown frame's boxes; @p what names it for the undo stack. */
    void boxesEdited(const std::vector<tandem::ImglabBox>& before,
        const std::vector<tandem::ImglabBox>& after, const QString& what);
    void selectionChanged(int index);
    /** Enter: the proposal at @p index is to become a box. */
    void proposalAccepted(int index);
    /** Backspace: the proposal at @p index is to go. */
    void proposalRejected(int index);

protected:
    bool event(QEvent* event) override;
    void paintEvent(QPaintEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

private:
    enum class Drag
    {
        None,
        Draw,
        Move,
        Resize,
        Pan
    };
    /** Handles 0-7 clockwise from the top-left corner; -1 for none. */
    int handleAt(const QPointF& widget) const;
    int boxAt(const QPointF& widget) const;
    /** The rectangle from @p anchor to @p point (image points), locked and inside the image. */
    cv::Rect spanned(QPointF anchor, QPointF point, int handle) const;
    cv::Rect clampToImage(cv::Rect r) const;
    void emitEdit(std::vector<ImglabBox> after, const QString& what);

    QImage m_image;
    QString m_placeholder;
    ZoomPan m_zoom{this};
    std::vector<ImglabBox> m_boxes;
    int m_selected = -1;
    std::vector<AnnotationProposal> m_proposals;
    bool m_aspectLocked = false;
    QString m_newLabel;

    Drag m_drag = Drag::None;
    QPointF m_pressWidget;
    QPointF m_lastWidget;
    QPointF m_anchor; ///< image point the drawn or resized box grows from
    int m_handle = -1;
    cv::Rect m_dragRect; ///< the box as the drag has it so far
    cv::Rect m_dragStart;
};

} // namespace tandem
