#include "annotationview.h"

#include <algorithm>
#include <cmath>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

namespace tandem {

namespace {

/** Half the side of a resize handle, and how near the mouse must be to take it, screen px. */
constexpr int kHandleHalf = 4;
constexpr double kHandleReach = 7.0;
/** A drag shorter than this (screen px) is a click. */
constexpr double kClickSlop = 3.0;
/** Smallest box a drag draws, image px. */
constexpr int kMinBoxSide = 3;

const QColor kProposalColour(0, 230, 255);
const QColor kIgnoreColour(170, 170, 170);
const QColor kSelectedColour(255, 255, 0);
const QColor kDrawColour(255, 255, 255);

/** A box's colour: one per label, so that boxes of one view class look alike. */
QColor labelColour(const QString& label)
{
    static const QColor palette[] = {QColor(255, 150, 30), QColor(60, 220, 60),
        QColor(235, 70, 235), QColor(70, 120, 255), QColor(240, 60, 60), QColor(200, 230, 40)};
    if (label.isEmpty()) {
        return palette[0];
    }
    return palette[1 + qHash(label) % (std::size(palette) - 1)];
}

cv::Rect fromEdges(double left, double top, double right, double bottom)
{
    const int l = int(std::lround(std::min(left, right)));
    const int t = int(std::lround(std::min(top, bottom)));
    const int r = int(std::lround(std::max(left, right)));
    const int b = int(std::lround(std::max(top, bottom)));
    return {l, t, r - l, b - t};
}

} // namespace

AnnotationView::AnnotationView(QWidget* parent)
    : QWidget(parent)
{
    qRegisterMetaType<std::vector<tandem::ImglabBox>>();
    setMinimumSize(320, 240);
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
}

void AnnotationView::setImage(const QImage& image, const QString& placeholder)
{
    if (!image.isNull()) {
        m_zoom.setImageSize(image.size());
    }
    m_image = image;
    m_placeholder = placeholder;
    m_drag = Drag::None;
    update();
}

void AnnotationView::setBoxes(const std::vector<ImglabBox>& boxes)
{
    m_boxes = boxes;
    if (m_selected >= int(m_boxes.size())) {
        setSelected(-1);
    }
    m_drag = m_drag == Drag::Pan ? Drag::Pan : Drag::None;
    update();
}

void AnnotationView::setSelected(int index)
{
    if (index < -1 || index >= int(m_boxes.size())) {
        index = -1;
    }
    if (index == m_selected) {
        return;
    }
    m_selected = index;
    update();
    Q_EMIT selectionChanged(index);
}

void AnnotationView::setProposals(const std::vector<AnnotationProposal>& proposals)
{
    m_proposals = proposals;
    update();
}

void AnnotationView::setAspectLocked(bool locked)
{
    m_aspectLocked = locked;
}

void AnnotationView::emitEdit(std::vector<ImglabBox> after, const QString& what)
{
    const std::vector<ImglabBox> before = m_boxes;
    Q_EMIT boxesEdited(before, after, what);
}

void AnnotationView::deleteSelected()
{
    if (m_selected < 0) {
        return;
    }
    std::vector<ImglabBox> after = m_boxes;
    after.erase(after.begin() + m_selected);
    m_selected = -1;
    emitEdit(std::move(after), tr("Delete box"));
    Q_EMIT selectionChanged(-1);
}

void AnnotationView::toggleIgnoreSelected()
{
    if (m_selected < 0) {
        return;
    }
    std::vector<ImglabBox> after = m_boxes;
    ImglabBox& box = after[size_t(m_selected)];
    box.ignore = !box.ignore;
    emitEdit(std::move(after), box.ignore ? tr("Ignore box") : tr("Stop ignoring box"));
}

void AnnotationView::setSelectedLabel(const QString& label)
{
    if (m_selected < 0 || m_boxes[size_t(m_selected)].label == label) {
        return;
    }
    std::vector<ImglabBox> after = m_boxes;
    after[size_t(m_selected)].label = label;
    emitEdit(std::move(after), tr("Label box"));
}

void AnnotationView::zoomAt(const QPointF& widget, double factor)
{
    if (m_zoom.zoomAt(widget, factor)) {
        update();
    }
}

void AnnotationView::fitToWindow()
{
    m_zoom.fit();
    update();
}

// --- geometry -------------------------------------------------------------------------------

int AnnotationView::handleAt(const QPointF& widget) const
{
    if (m_selected < 0) {
        return -1;
    }
    const QRect r = m_zoom.onScreen(m_boxes[size_t(m_selected)].rect);
    const QPointF points[8] = {QPointF(r.left(), r.top()), QPointF(r.center().x(), r.top()),
        QPointF(r.right() + 1, r.top()), QPointF(r.right() + 1, r.center().y()),
        QPointF(r.right() + 1, r.bottom() + 1), QPointF(r.center().x(), r.bottom() + 1),
        QPointF(r.left(), r.bottom() + 1), QPointF(r.left(), r.center().y())};
    int best = -1;
    double bestDistance = kHandleReach;
    for (int i = 0; i < 8; ++i) {
        const QPointF d = points[i] - widget;
        const double distance = std::max(std::abs(d.x()), std::abs(d.y()));
        if (distance <= bestDistance) {
            best = i;
            bestDistance = distance;
        }
    }
    return best;
}

int AnnotationView::boxAt(const QPointF& widget) const
{
    // The selected box first, then the smallest one under the point.
    const QPointF p = m_zoom.widgetToImage(widget);
    const auto contains = [&](const cv::Rect& r) {
        return p.x() >= r.x && p.y() >= r.y && p.x() < r.x + r.width && p.y() < r.y + r.height;
    };
    if (m_selected >= 0 && contains(m_boxes[size_t(m_selected)].rect)) {
        return m_selected;
    }
    int best = -1;
    for (int i = 0; i < int(m_boxes.size()); ++i) {
        const cv::Rect& r = m_boxes[size_t(i)].rect;
        if (contains(r) && (best < 0 || r.area() < m_boxes[size_t(best)].rect.area())) {
            best = i;
        }
    }
    return best;
}

cv::Rect AnnotationView::clampToImage(cv::Rect r) const
{
    return r & cv::Rect(0, 0, m_image.width(), m_image.height());
}

cv::Rect AnnotationView::spanned(QPointF anchor, QPointF point, int handle) const
{
    const double width = m_image.width();
    const double height = m_image.height();
    point.setX(std::clamp(point.x(), 0.0, width));
    point.setY(std::clamp(point.y(), 0.0, height));
    const bool corner = handle < 0 || handle % 2 == 0;
    if (!m_aspectLocked) {
        if (corner) {
            return clampToImage(fromEdges(anchor.x(), anchor.y(), point.x(), point.y()));
        }
        // An edge moves one side of the box the drag started with.
        double l = m_dragStart.x;
        double t = m_dragStart.y;
        double r = m_dragStart.x + m_dragStart.width;
        double b = m_dragStart.y + m_dragStart.height;
        (handle == 1          ? t
                : handle == 3 ? r
                : handle == 5 ? b
                              : l)
            = handle == 1 || handle == 5 ? point.y() : point.x();
        return clampToImage(fromEdges(l, t, r, b));
    }
    const double ratio = kCascadeAspect;
    if (corner) {
        // From the anchor towards the point, as large as the larger of the two spans asks,
        // shrunk (keeping the aspect) where the image ends.
        const double sx = point.x() >= anchor.x() ? 1 : -1;
        const double sy = point.y() >= anchor.y() ? 1 : -1;
        double w = std::abs(point.x() - anchor.x());
        double h = std::abs(point.y() - anchor.y());
        w = std::max(w, h * ratio);
        const double roomX = sx > 0 ? width - anchor.x() : anchor.x();
        const double roomY = sy > 0 ? height - anchor.y() : anchor.y();
        w = std::min({w, roomX, roomY * ratio});
        h = w / ratio;
        return fromEdges(anchor.x(), anchor.y(), anchor.x() + sx * w, anchor.y() + sy * h);
    }
    // An edge: that side follows the point, the other dimension follows the aspect about the
    // box's centre.
    const double cx = m_dragStart.x + m_dragStart.width / 2.0;
    const double cy = m_dragStart.y + m_dragStart.height / 2.0;
    if (handle == 3 || handle == 7) {
        const double fixed = handle == 3 ? m_dragStart.x : m_dragStart.x + m_dragStart.width;
        double w = std::abs(point.x() - fixed);
        w = std::min(w, 2 * std::min(cy, height - cy) * ratio);
        const double h = w / ratio;
        return fromEdges(fixed, cy - h / 2, fixed + (handle == 3 ? w : -w), cy + h / 2);
    }
    const double fixed = handle == 5 ? m_dragStart.y : m_dragStart.y + m_dragStart.height;
    double h = std::abs(point.y() - fixed);
    h = std::min(h, 2 * std::min(cx, width - cx) / ratio);
    const double w = h * ratio;
    return fromEdges(cx - w / 2, fixed, cx + w / 2, fixed + (handle == 5 ? h : -h));
}

// --- input ----------------------------------------------------------------------------------

bool AnnotationView::event(QEvent* event)
{
    // Plain keys are the editor's while the frame has the focus (a window's single-letter
    // shortcuts, e.g. the detection view's overlays, must not take them).
    if (event->type() == QEvent::ShortcutOverride) {
        const auto* key = static_cast<QKeyEvent*>(event);
        const Qt::KeyboardModifiers mods
            = key->modifiers() & ~(Qt::KeypadModifier | Qt::ShiftModifier);
        if (mods == Qt::NoModifier && !(key->key() >= Qt::Key_F1 && key->key() <= Qt::Key_F35)
            && key->key() != Qt::Key_Escape) {
            event->accept();
            return true;
        }
    }
    return QWidget::event(event);
}

void AnnotationView::wheelEvent(QWheelEvent* event)
{
    const double factor = ZoomPan::wheelFactor(event);
    if (factor == 0 || m_image.isNull()) {
        event->ignore();
        return;
    }
    zoomAt(event->position(), factor);
    event->accept();
}

void AnnotationView::mousePressEvent(QMouseEvent* event)
{
    setFocus(Qt::MouseFocusReason);
    if (m_image.isNull()) {
        return;
    }
    m_pressWidget = event->position();
    m_lastWidget = event->position();
    const QPointF at = m_zoom.widgetToImage(event->position());
    if (event->button() == Qt::MiddleButton) {
        m_drag = Drag::Pan;
        setCursor(Qt::ClosedHandCursor);
        return;
    }
    if (event->button() != Qt::LeftButton) {
        QWidget::mousePressEvent(event);
        return;
    }
    if (event->modifiers() & Qt::ShiftModifier) {
        m_drag = Drag::Draw;
        m_handle = -1;
        m_anchor = QPointF(std::clamp(at.x(), 0.0, double(m_image.width())),
            std::clamp(at.y(), 0.0, double(m_image.height())));
        m_dragRect = cv::Rect(int(std::lround(m_anchor.x())), int(std::lround(m_anchor.y())), 0, 0);
        update();
        return;
    }
    const int handle = handleAt(event->position());
    if (handle >= 0) {
        m_drag = Drag::Resize;
        m_handle = handle;
        m_dragStart = m_boxes[size_t(m_selected)].rect;
        m_dragRect = m_dragStart;
        const cv::Rect& r = m_dragStart;
        // The corner opposite the handle stays where it is.
        const double ax = (handle == 0 || handle == 6 || handle == 7) ? r.x + r.width : r.x;
        const double ay = (handle == 0 || handle == 1 || handle == 2) ? r.y + r.height : r.y;
        m_anchor = QPointF(ax, ay);
        return;
    }
    const int box = boxAt(event->position());
    if (box >= 0) {
        setSelected(box);
        m_drag = Drag::Move;
        m_dragStart = m_boxes[size_t(box)].rect;
        m_dragRect = m_dragStart;
        setCursor(Qt::SizeAllCursor);
        return;
    }
    setSelected(-1);
    m_drag = Drag::Pan;
    setCursor(Qt::ClosedHandCursor);
}

void AnnotationView::mouseMoveEvent(QMouseEvent* event)
{
    const QPointF at = m_zoom.widgetToImage(event->position());
    switch (m_drag) {
    case Drag::None:
        if (handleAt(event->position()) >= 0) {
            const int h = handleAt(event->position());
            setCursor(h == 1 || h == 5 ? Qt::SizeVerCursor
                    : h == 3 || h == 7 ? Qt::SizeHorCursor
                    : h == 0 || h == 4 ? Qt::SizeFDiagCursor
                                       : Qt::SizeBDiagCursor);
        } else {
            unsetCursor();
        }
        return;
    case Drag::Pan:
        if (m_zoom.panBy(event->position() - m_lastWidget)) {
            update();
        }
        break;
    case Drag::Draw:
        m_dragRect = spanned(m_anchor, at, -1);
        update();
        break;
    case Drag::Resize:
        m_dragRect = spanned(m_anchor, at, m_handle);
        update();
        break;
    case Drag::Move: {
        const QPointF delta = (event->position() - m_pressWidget) / m_zoom.scale();
        cv::Rect r
            = m_dragStart + cv::Point(int(std::lround(delta.x())), int(std::lround(delta.y())));
        // Kept inside the frame when it fits in it.
        if (r.width <= m_image.width()) {
            r.x = std::clamp(r.x, 0, m_image.width() - r.width);
        }
        if (r.height <= m_image.height()) {
            r.y = std::clamp(r.y, 0, m_image.height() - r.height);
        }
        m_dragRect = r;
        update();
        break;
    }
    }
    m_lastWidget = event->position();
}

void AnnotationView::mouseReleaseEvent(QMouseEvent* event)
{
    const Drag drag = m_drag;
    m_drag = Drag::None;
    unsetCursor();
    const bool moved = (event->position() - m_pressWidget).manhattanLength() > kClickSlop;
    switch (drag) {
    case Drag::None:
    case Drag::Pan:
        update();
        return;
    case Drag::Draw: {
        update();
        if (!moved || m_dragRect.width < kMinBoxSide || m_dragRect.height < kMinBoxSide) {
            return;
        }
        std::vector<ImglabBox> after = m_boxes;
        ImglabBox box;
        box.rect = m_dragRect;
        box.label = m_newLabel;
        after.push_back(box);
        m_selected = int(after.size()) - 1;
        emitEdit(std::move(after), tr("Draw box"));
        Q_EMIT selectionChanged(m_selected);
        return;
    }
    case Drag::Move:
    case Drag::Resize: {
        update();
        if (!moved || m_selected < 0 || m_dragRect == m_boxes[size_t(m_selected)].rect
            || m_dragRect.width < 1 || m_dragRect.height < 1) {
            return;
        }
        std::vector<ImglabBox> after = m_boxes;
        after[size_t(m_selected)].rect = m_dragRect;
        emitEdit(std::move(after), drag == Drag::Move ? tr("Move box") : tr("Resize box"));
        return;
    }
    }
}

void AnnotationView::keyPressEvent(QKeyEvent* event)
{
    switch (event->key()) {
    case Qt::Key_Delete:
        deleteSelected();
        return;
    case Qt::Key_I:
        toggleIgnoreSelected();
        return;
    case Qt::Key_Return:
    case Qt::Key_Enter:
        if (!m_proposals.empty()) {
            Q_EMIT proposalAccepted(0);
            return;
        }
        break;
    case Qt::Key_Backspace:
        if (!m_proposals.empty()) {
            Q_EMIT proposalRejected(0);
            return;
        }
        break;
    case Qt::Key_Escape:
        setSelected(-1);
        return;
    case Qt::Key_Plus:
    case Qt::Key_Equal:
        zoomAt(QPointF(width() / 2.0, height() / 2.0), ZoomPan::kZoomStep);
        return;
    case Qt::Key_Minus:
        zoomAt(QPointF(width() / 2.0, height() / 2.0), 1.0 / ZoomPan::kZoomStep);
        return;
    case Qt::Key_0:
        fitToWindow();
        return;
    default:
        break;
    }
    event->ignore(); // to the editor (navigation, copy, propagation)
}

// --- painting -------------------------------------------------------------------------------

void AnnotationView::paintEvent(QPaintEvent*)
{
    QPainter painter(this);
    painter.fillRect(rect(), palette().color(QPalette::Dark));
    if (m_image.isNull()) {
        painter.setPen(palette().color(QPalette::BrightText));
        painter.drawText(rect(), Qt::AlignCenter,
            m_placeholder.isEmpty() ? tr("Open a dataset to annotate its frames.") : m_placeholder);
        return;
    }
    m_zoom.drawImage(painter, m_image);

    QFont font = painter.font();
    font.setBold(true);
    painter.setFont(font);
    const QFontMetrics metrics(font);
    // A tag with @p text at the box's top-left corner, above it (or, @p below, under it) when
    // there is room, kept inside the widget.
    const auto tag
        = [&](const QRect& box, const QString& text, const QColor& colour, bool below = false) {
              if (text.isEmpty()) {
                  return;
              }
              QRect r = metrics.boundingRect(text).adjusted(-4, -2, 4, 2);
              if (below) {
                  r.moveTopLeft(QPoint(box.left(), box.bottom() + 2));
                  if (r.bottom() >= height()) {
                      r.moveBottomLeft(QPoint(box.left(), box.bottom() - 1));
                  }
              } else {
                  r.moveBottomLeft(QPoint(box.left(), box.top() - 1));
                  if (r.top() < 0) {
                      r.moveTopLeft(QPoint(box.left(), box.top() + 1));
                  }
              }
              r.moveLeft(std::clamp(r.left(), 0, std::max(0, width() - r.width())));
              r.moveTop(std::clamp(r.top(), 0, std::max(0, height() - r.height())));
              painter.fillRect(r, QColor(0, 0, 0, 170));
              painter.setPen(colour);
              painter.drawText(r, Qt::AlignCenter, text);
          };

    for (int i = 0; i < int(m_boxes.size()); ++i) {
        const ImglabBox& box = m_boxes[size_t(i)];
        const bool dragged = i == m_selected && (m_drag == Drag::Move || m_drag == Drag::Resize);
        const QRect r = m_zoom.onScreen(dragged ? m_dragRect : box.rect);
        const QColor colour = box.ignore ? kIgnoreColour : labelColour(box.label);
        painter.setPen(
            QPen(colour, i == m_selected ? 3 : 2, box.ignore ? Qt::DashLine : Qt::SolidLine));
        painter.setBrush(Qt::NoBrush);
        painter.drawRect(r);
        QString text = box.label;
        if (box.ignore) {
            text = text.isEmpty() ? tr("ignore") : tr("%1 (ignore)").arg(text);
        }
        tag(r, text, colour);
        if (i == m_selected) {
            painter.setPen(QPen(Qt::black, 1));
            painter.setBrush(kSelectedColour);
            for (const QPoint& p : {r.topLeft(), QPoint(r.center().x(), r.top()),
                     QPoint(r.right() + 1, r.top()), QPoint(r.right() + 1, r.center().y()),
                     QPoint(r.right() + 1, r.bottom() + 1), QPoint(r.center().x(), r.bottom() + 1),
                     QPoint(r.left(), r.bottom() + 1), QPoint(r.left(), r.center().y())}) {
                painter.drawRect(QRect(
                    p - QPoint(kHandleHalf, kHandleHalf), QSize(2 * kHandleHalf, 2 * kHandleHalf)));
            }
            painter.setBrush(Qt::NoBrush);
        }
    }
    for (int i = 0; i < int(m_proposals.size()); ++i) {
        const AnnotationProposal& p = m_proposals[size_t(i)];
        const QRect r = m_zoom.onScreen(p.rect);
        painter.setPen(QPen(kProposalColour, i == 0 ? 3 : 1, Qt::DashLine));
        painter.drawRect(r);
        const QString what = p.label.isEmpty() ? p.source : tr("%1: %2").arg(p.source, p.label);
        // Under the box: a proposal is often on a box already, whose label is above it.
        tag(r, i == 0 ? tr("%1 - Enter accepts, Backspace rejects").arg(what) : what,
            kProposalColour, true);
    }
    if (m_drag == Drag::Draw) {
        painter.setPen(QPen(kDrawColour, 1, Qt::DashLine));
        painter.drawRect(m_zoom.onScreen(m_dragRect));
    }
}

} // namespace tandem
