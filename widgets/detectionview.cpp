#include "detectionview.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <opencv2/imgproc.hpp>

#include <QAction>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include "detection/orientation.h"
#include "detection/viewclass.h"
#include "paintclock.h"

namespace tandem {

namespace {

constexpr double kZoomStep = ZoomPan::kZoomStep;
/** From this scale on, image pixels are drawn as blocks (readable under the readout). */
constexpr double kBlockScale = ZoomPan::kBlockScale;

const QColor kSearchColour(255, 200, 0);
const QColor kRepresentativeColour(40, 90, 255);
const QColor kTruthColour(40, 230, 70);
const QColor kRedBatteryColour(255, 40, 40);
const QColor kGreenBatteryColour(40, 255, 40);

/** The bounding box of the pixels of @p mask equal to @p value, offset by @p at. */
cv::Rect boxOf(const cv::Mat& mask, BatteryPixel value, const cv::Point& at)
{
    if (mask.empty()) {
        return {};
    }
    cv::Mat hits = mask == int(value);
    std::vector<cv::Point> points;
    cv::findNonZero(hits, points);
    if (points.empty()) {
        return {};
    }
    return cv::boundingRect(points) + at;
}

} // namespace

DetectionView::DetectionView(QWidget* parent)
    : QWidget(parent)
{
    qRegisterMetaType<tandem::PixelReadout>();
    setMinimumSize(320, 240);
    setAutoFillBackground(false);
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);

    addToggle(tr("&Search Region"), QKeySequence(Qt::Key_S), m_showSearch,
        &DetectionView::setShowSearchRegion, &m_overlayActions)
        ->setToolTip(tr("The part of the frame searched around the last hit (tracking)"));
    addToggle(tr("Decided &Class and Yaw"), QKeySequence(Qt::Key_L), m_showLabel,
        &DetectionView::setShowDecisionLabel, &m_overlayActions)
        ->setToolTip(tr("The decided view class and the estimated yaw at the decided window"));
    addToggle(tr("Battery &Colours"), QKeySequence(Qt::Key_C), m_showBatteries,
        &DetectionView::setShowBatteryColours, &m_overlayActions)
        ->setToolTip(tr("The red and green battery pixels found in the decided window"));
    addToggle(tr("&Ground Truth"), QKeySequence(Qt::Key_T), m_showTruth,
        &DetectionView::setShowTruth, &m_overlayActions)
        ->setToolTip(tr("The leader's true box in the simulated world"));

    auto* in = new QAction(tr("Zoom &In"), this);
    in->setShortcuts({QKeySequence::ZoomIn, QKeySequence(Qt::CTRL | Qt::Key_Equal)});
    connect(in, &QAction::triggered, this, &DetectionView::zoomIn);
    auto* out = new QAction(tr("Zoom &Out"), this);
    out->setShortcuts(QKeySequence::ZoomOut);
    connect(out, &QAction::triggered, this, &DetectionView::zoomOut);
    auto* fit = new QAction(tr("&Fit to Window"), this);
    fit->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));
    connect(fit, &QAction::triggered, this, &DetectionView::fitToWindow);
    m_zoomActions = {in, out, fit};
}

QAction* DetectionView::addToggle(const QString& text, const QKeySequence& key, bool on,
    void (DetectionView::*set)(bool), QList<QAction*>* list)
{
    auto* action = new QAction(text, this);
    action->setCheckable(true);
    action->setChecked(on);
    action->setShortcut(key);
    connect(action, &QAction::toggled, this, set);
    list->append(action);
    return action;
}

QList<QAction*> DetectionView::overlayActions() const
{
    return m_overlayActions;
}

QList<QAction*> DetectionView::zoomActions() const
{
    return m_zoomActions;
}

void DetectionView::setImage(const QImage& image)
{
    m_zoom.setImageSize(image.size()); // a zoom is only kept for frames of the same size
    m_image = image;
    m_composedDirty = true;
    m_batteriesFound = false;
    m_yawFound = false;
    m_detection.reset();
    m_trueBox.reset();
    m_givenYaw.reset();
    m_yawGiven = false;
    m_agents.clear();
    update();
}

void DetectionView::setDetection(const FrameDetection& detection, int onlyCascade)
{
    m_detection = detection;
    m_onlyCascade = onlyCascade;
    m_composedDirty = true;
    m_batteriesFound = false;
    m_yawFound = false;
    update();
    emitReadout();
}

void DetectionView::clearDetection()
{
    m_detection.reset();
    m_composedDirty = true;
    m_batteriesFound = false;
    m_yawFound = false;
    update();
}

void DetectionView::setTrueBox(const std::optional<cv::Rect>& box)
{
    m_trueBox = box;
    update();
}

void DetectionView::setEstimatedYaw(const std::optional<double>& yawDeg)
{
    m_givenYaw = yawDeg;
    m_yawGiven = true;
    update();
}

namespace {

/** Sets @p member to @p show and keeps @p action's check mark with it. */
void setToggle(bool* member, bool show, const QList<QAction*>& actions, int index)
{
    *member = show;
    if (index >= 0 && index < actions.size() && actions[index]->isChecked() != show) {
        actions[index]->setChecked(show);
    }
}

} // namespace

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

void DetectionView::setShowSearchRegion(bool show)
{
    setToggle(&m_showSearch, show, m_overlayActions, 0);
    update();
}

void DetectionView::setShowDecisionLabel(bool show)
{
    setToggle(&m_showLabel, show, m_overlayActions, 1);
    update();
}

void DetectionView::setShowBatteryColours(bool show)
{
    setToggle(&m_showBatteries, show, m_overlayActions, 2);
    m_composedDirty = true;
    update();
}

void DetectionView::setShowTruth(bool show)
{
    setToggle(&m_showTruth, show, m_overlayActions, 3);
    update();
}

// --- zoom and pan ---------------------------------------------------------------------------

double DetectionView::scale() const
{
    return m_zoom.scale();
}

QPointF DetectionView::imageToWidget(const QPointF& image) const
{
    return m_zoom.imageToWidget(image);
}

QPointF DetectionView::widgetToImage(const QPointF& widget) const
{
    return m_zoom.widgetToImage(widget);
}

void DetectionView::zoomAt(const QPointF& widget, double factor)
{
    if (m_zoom.zoomAt(widget, factor)) {
        update();
        emitReadout();
    }
}

void DetectionView::zoomIn()
{
    zoomAt(m_hover.value_or(QPointF(width() / 2.0, height() / 2.0)), kZoomStep);
}

void DetectionView::zoomOut()
{
    zoomAt(m_hover.value_or(QPointF(width() / 2.0, height() / 2.0)), 1.0 / kZoomStep);
}

void DetectionView::fitToWindow()
{
    m_zoom.fit();
    update();
    emitReadout();
}

void DetectionView::panBy(const QPointF& delta)
{
    if (m_zoom.panBy(delta)) {
        update();
        emitReadout();
    }
}

void DetectionView::wheelEvent(QWheelEvent* event)
{
    const double factor = ZoomPan::wheelFactor(event);
    if (factor == 0 || m_image.isNull()) {
        event->ignore();
        return;
    }
    zoomAt(event->position(), factor);
    event->accept();
}

void DetectionView::setAgents(const std::vector<TrackedAgent>& agents, int leaderId)
{
    m_agents = agents;
    m_leaderId = leaderId;
    update();
}

QString DetectionView::agentLabel(const TrackedAgent& a)
{
    const QString distance = a.ranged ? QString::number(a.distanceCm, 'f', 0) : QStringLiteral("?");
    return a.yawDeg ? tr("#%1 %2 cm, yaw %3°").arg(a.id).arg(distance).arg(*a.yawDeg, 0, 'f', 0)
                    : tr("#%1 %2 cm, yaw unknown").arg(a.id).arg(distance);
}

void DetectionView::mousePressEvent(QMouseEvent* event)
{
    if (event->button() == Qt::LeftButton && !m_image.isNull()) {
        m_dragging = true;
        m_dragFrom = event->position();
        m_pressAt = event->position();
        setCursor(Qt::ClosedHandCursor);
        event->accept();
        return;
    }
    QWidget::mousePressEvent(event);
}

void DetectionView::mouseMoveEvent(QMouseEvent* event)
{
    m_hover = event->position();
    if (m_dragging) {
        const QPointF delta = event->position() - m_dragFrom;
        m_dragFrom = event->position();
        panBy(delta); // emits the readout
        return;
    }
    emitReadout();
}

void DetectionView::mouseReleaseEvent(QMouseEvent* event)
{
    if (m_dragging && event->button() == Qt::LeftButton) {
        m_dragging = false;
        unsetCursor();
        event->accept();
        // A click, not a drag: the smallest agent's window under it picks that agent.
        if ((event->position() - m_pressAt).manhattanLength() < 4) {
            const QPointF at = widgetToImage(event->position());
            const TrackedAgent* picked = nullptr;
            for (const TrackedAgent& a : m_agents) {
                const cv::Rect& r = a.seen ? a.box : a.predictedBox;
                if (a.id >= 0 && r.contains(cv::Point(int(at.x()), int(at.y())))
                    && (!picked
                        || r.area() < (picked->seen ? picked->box : picked->predictedBox).area())) {
                    picked = &a;
                }
            }
            if (picked) {
                Q_EMIT agentClicked(picked->id);
            }
        }
        return;
    }
    QWidget::mouseReleaseEvent(event);
}

void DetectionView::leaveEvent(QEvent* event)
{
    m_hover.reset();
    Q_EMIT pixelHovered(PixelReadout{});
    QWidget::leaveEvent(event);
}

void DetectionView::keyPressEvent(QKeyEvent* event)
{
    switch (event->key()) {
    case Qt::Key_Plus:
    case Qt::Key_Equal:
        zoomIn();
        return;
    case Qt::Key_Minus:
        zoomOut();
        return;
    case Qt::Key_0:
        fitToWindow();
        return;
    default:
        QWidget::keyPressEvent(event);
    }
}

// --- readout --------------------------------------------------------------------------------

PixelReadout DetectionView::readoutAt(const QPointF& widget) const
{
    PixelReadout r;
    if (m_image.isNull()) {
        return r;
    }
    const QPointF p = widgetToImage(widget);
    const int x = int(std::floor(p.x()));
    const int y = int(std::floor(p.y()));
    if (x < 0 || y < 0 || x >= m_image.width() || y >= m_image.height()) {
        return r;
    }
    r.inside = true;
    r.pixel = {x, y};
    r.colour = m_image.pixelColor(x, y);
    if (!m_detection) {
        return r;
    }
    // A shown representative first (the decided one before the others), else the smallest
    // shown raw hit.
    const cv::Point at(x, y);
    const auto& cascades = m_detection->cascades;
    const auto shown = [&](int i) { return m_onlyCascade < 0 || i == m_onlyCascade; };
    if (m_showRepresentatives) {
        const int decided = m_detection->decision.hit ? m_detection->decision.selected : -1;
        std::optional<cv::Rect> best;
        for (int i = 0; i < int(cascades.size()); ++i) {
            const auto& rep = cascades[size_t(i)].representative;
            if (!shown(i) || !rep || !rep->contains(at)) {
                continue;
            }
            if (i == decided) {
                best = *rep;
                break;
            }
            if (!best || rep->area() < best->area()) {
                best = *rep;
            }
        }
        if (best) {
            r.box = best;
            r.representative = true;
            return r;
        }
    }
    if (m_showRaw) {
        for (int i = 0; i < int(cascades.size()); ++i) {
            if (!shown(i)) {
                continue;
            }
            for (const cv::Rect& hit : cascades[size_t(i)].rawHits) {
                if (hit.contains(at) && (!r.box || hit.area() < r.box->area())) {
                    r.box = hit;
                }
            }
        }
    }
    return r;
}

QString DetectionView::describe(const PixelReadout& r)
{
    if (!r.inside) {
        return {};
    }
    QString text = tr("x %1, y %2: RGB %3, %4, %5")
                       .arg(r.pixel.x())
                       .arg(r.pixel.y())
                       .arg(r.colour.red())
                       .arg(r.colour.green())
                       .arg(r.colour.blue());
    if (r.box) {
        text += r.representative
            ? tr(" | representative %1x%2").arg(r.box->width).arg(r.box->height)
            : tr(" | raw hit %1x%2").arg(r.box->width).arg(r.box->height);
    }
    return text;
}

void DetectionView::emitReadout()
{
    if (m_hover) {
        Q_EMIT pixelHovered(readoutAt(*m_hover));
    }
}

// --- analysis of the decided window ---------------------------------------------------------

std::optional<cv::Rect> DetectionView::decidedWindow() const
{
    if (!m_detection || !m_detection->decision.hit || !m_detection->decision.location) {
        return std::nullopt;
    }
    return m_detection->decision.location;
}

cv::Mat DetectionView::bgrWindow(const cv::Rect& window, cv::Rect* cut) const
{
    *cut = window & cv::Rect(0, 0, m_image.width(), m_image.height());
    if (cut->area() <= 0) {
        return {};
    }
    const QImage part = m_image.copy(cut->x, cut->y, cut->width, cut->height)
                            .convertToFormat(QImage::Format_RGB888);
    const cv::Mat rgb(part.height(), part.width(), CV_8UC3, const_cast<uchar*>(part.constBits()),
        size_t(part.bytesPerLine()));
    cv::Mat bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    return bgr;
}

void DetectionView::analyseBatteries() const
{
    if (m_batteriesFound) {
        return;
    }
    m_batteriesFound = true;
    m_batteryPixels.release();
    m_batteryCut = {};
    m_redBox = {};
    m_greenBox = {};
    const std::optional<cv::Rect> window = decidedWindow();
    cv::Rect cut;
    const cv::Mat bgr = window ? bgrWindow(*window, &cut) : cv::Mat();
    if (bgr.empty()) {
        return;
    }
    m_batteryCut = cut;
    m_batteryPixels = findBatteryPixels(bgr, cv::Rect(0, 0, bgr.cols, bgr.rows));
    m_redBox = boxOf(m_batteryPixels, BatteryPixel::Red, cut.tl());
    m_greenBox = boxOf(m_batteryPixels, BatteryPixel::Green, cut.tl());
}

std::optional<double> DetectionView::shownYaw() const
{
    if (m_yawGiven) {
        return m_givenYaw;
    }
    if (!m_yawFound) {
        m_yawFound = true;
        m_estimatedYaw.reset();
        const std::optional<cv::Rect> window = decidedWindow();
        cv::Rect cut;
        const cv::Mat bgr = window ? bgrWindow(*window, &cut) : cv::Mat();
        if (!bgr.empty()) {
            const YawEstimate yaw = estimateYaw(
                bgr, cv::Rect(0, 0, bgr.cols, bgr.rows), m_detection->decision.viewClass);
            if (yaw.valid) {
                m_estimatedYaw = yaw.yawDeg;
            }
        }
    }
    return m_estimatedYaw;
}

// --- painting -------------------------------------------------------------------------------

QImage DetectionView::composed() const
{
    const bool batteries = m_showBatteries && decidedWindow();
    // Zoomed in, the raw hits are drawn as lines over the frame instead (paintEvent()).
    const bool raw = m_showRaw && scale() < kBlockScale;
    if (!m_detection || (!raw && !batteries)) {
        return m_image;
    }
    if (!m_composedDirty && m_composedWithRaw == raw) {
        return m_composed;
    }
    m_composedWithRaw = raw;
    // The raw hits' outlines blended into a copy of the frame, in image pixels: a few hundred
    // windows a frame cost a fraction of a millisecond here, tens through QPainter's
    // translucent line stroker.
    m_composed = m_image.convertToFormat(QImage::Format_RGB32); // a copy either way
    cv::Mat frame(m_composed.height(), m_composed.width(), CV_8UC4, m_composed.bits(),
        size_t(m_composed.bytesPerLine()));
    if (raw) {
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
    }
    if (batteries) {
        // The battery pixels found, in full marker colours.
        analyseBatteries();
        const cv::Vec4b red(
            kRedBatteryColour.blue(), kRedBatteryColour.green(), kRedBatteryColour.red(), 255);
        const cv::Vec4b green(kGreenBatteryColour.blue(), kGreenBatteryColour.green(),
            kGreenBatteryColour.red(), 255);
        for (int y = 0; y < m_batteryPixels.rows; ++y) {
            const uchar* b = m_batteryPixels.ptr<uchar>(y);
            cv::Vec4b* p = frame.ptr<cv::Vec4b>(m_batteryCut.y + y) + m_batteryCut.x;
            for (int x = 0; x < m_batteryPixels.cols; ++x) {
                if (b[x] == uchar(BatteryPixel::Red)) {
                    p[x] = red;
                } else if (b[x] == uchar(BatteryPixel::Green)) {
                    p[x] = green;
                }
            }
        }
    }
    m_composedDirty = false;
    return m_composed;
}

void DetectionView::paintEvent(QPaintEvent*)
{
    const PaintClock::Scope counted; // the live run's GUI time per frame includes it
    QPainter painter(this);
    painter.fillRect(rect(), palette().color(QPalette::Dark));
    if (m_image.isNull()) {
        painter.setPen(palette().color(QPalette::BrightText));
        painter.drawText(rect(), Qt::AlignCenter, tr("Open an image to run the cascades on it."));
        return;
    }
    const double scale = this->scale();
    m_zoom.drawImage(painter, composed());
    if (!m_detection && !m_trueBox && m_agents.empty()) {
        return;
    }
    // The overlays in whole screen pixels: thin pens on integer rectangles take the raster
    // engine's fast path (a few hundred raw hits per frame in the live view).
    const auto onScreen = [&](const cv::Rect& r) { return m_zoom.onScreen(r); };
    if (m_showTruth && m_trueBox) {
        painter.setPen(QPen(kTruthColour, 2, Qt::DashLine));
        painter.drawRect(onScreen(*m_trueBox));
    }
    if (!m_detection) {
        return;
    }
    const auto& cascades = m_detection->cascades;
    if (m_showRaw && scale >= kBlockScale) {
        // Blended in, each raw hit's outline would be a band of whole image pixels.
        painter.setPen(QPen(QColor(230, 30, 30), 1));
        for (int i = 0; i < int(cascades.size()); ++i) {
            if (m_onlyCascade >= 0 && i != m_onlyCascade) {
                continue;
            }
            for (const cv::Rect& r : cascades[size_t(i)].rawHits) {
                painter.drawRect(onScreen(r));
            }
        }
    }
    if (m_showSearch && m_detection->mode == SearchMode::Tracking) {
        painter.setPen(QPen(kSearchColour, 2, Qt::DashLine));
        painter.drawRect(onScreen(m_detection->searchRegion));
    }
    if (m_showRepresentatives) {
        for (int i = 0; i < int(cascades.size()); ++i) {
            if ((m_onlyCascade >= 0 && i != m_onlyCascade) || !cascades[size_t(i)].representative) {
                continue;
            }
            const bool decided = m_detection->decision.hit && m_detection->decision.selected == i;
            painter.setPen(QPen(kRepresentativeColour, decided ? 4 : 2));
            painter.drawRect(onScreen(*cascades[size_t(i)].representative));
        }
    }
    // The windows' scores (a BoW detector's), small, in each window's top-left corner.
    const std::vector<ScoreLabel> labels = scoreLabels();
    if (!labels.empty()) {
        QFont small = painter.font();
        small.setPointSizeF(std::max(6.0, small.pointSizeF() * 0.85));
        const QFont saved = painter.font();
        for (const ScoreLabel& l : labels) {
            QFont font = small;
            font.setBold(l.representative);
            painter.setFont(font);
            const QFontMetrics metrics(font);
            const QRect window = onScreen(l.window);
            QRect box = metrics.boundingRect(l.text).adjusted(-2, -1, 2, 1);
            box.moveTopLeft(window.topLeft() + QPoint(1, 1));
            painter.fillRect(box,
                l.representative ? QColor(kRepresentativeColour.red(),
                    kRepresentativeColour.green(), kRepresentativeColour.blue(), 200)
                                 : QColor(160, 20, 20, 190));
            painter.setPen(Qt::white);
            painter.drawText(box, Qt::AlignCenter, l.text);
        }
        painter.setFont(saved);
    }
    // Several robots: each agent with its identity, the followed one thick.
    for (const TrackedAgent& a : m_agents) {
        if (a.id < 0) {
            continue;
        }
        const bool leader = a.id == m_leaderId;
        const QColor colour = leader ? QColor(255, 140, 0) : QColor(0, 200, 255);
        painter.setPen(QPen(colour, leader ? 4 : 2, a.seen ? Qt::SolidLine : Qt::DotLine));
        const QRect window = onScreen(a.seen ? a.box : a.predictedBox);
        painter.drawRect(window);
        QFont font = painter.font();
        font.setBold(leader);
        painter.setFont(font);
        const QString text = agentLabel(a);
        QRect box = QFontMetrics(font).boundingRect(text).adjusted(-4, -2, 4, 2);
        box.moveTopLeft(QPoint(window.left(), window.bottom() + 3));
        box.moveLeft(std::clamp(box.left(), 0, std::max(0, width() - box.width())));
        box.moveTop(std::clamp(box.top(), 0, std::max(0, height() - box.height())));
        painter.fillRect(box, QColor(colour.red() / 3, colour.green() / 3, colour.blue() / 3, 200));
        painter.setPen(Qt::white);
        painter.drawText(box, Qt::AlignCenter, text);
    }
    const std::optional<cv::Rect> decided = decidedWindow();
    if (!decided) {
        return;
    }
    if (m_showBatteries) {
        analyseBatteries();
        for (const auto& [box, colour] :
            {std::pair{m_redBox, kRedBatteryColour}, std::pair{m_greenBox, kGreenBatteryColour}}) {
            if (box.area() > 0) {
                painter.setPen(QPen(colour, 1, Qt::DotLine));
                painter.drawRect(onScreen(box).adjusted(-2, -2, 1, 1));
            }
        }
    }
    if (m_showLabel) {
        const std::optional<double> yaw = shownYaw();
        const QString text = yaw
            ? tr("%1, yaw %2°")
                  .arg(viewClassName(m_detection->decision.viewClass))
                  .arg(*yaw, 0, 'f', 0)
            : tr("%1, yaw unknown").arg(viewClassName(m_detection->decision.viewClass));
        QFont font = painter.font();
        font.setBold(true);
        painter.setFont(font);
        const QFontMetrics metrics(font);
        const QRect window = onScreen(*decided);
        QRect box = metrics.boundingRect(text).adjusted(-5, -3, 5, 3);
        // Above the window, or below it when there is no room; kept inside the widget.
        box.moveBottomLeft(QPoint(window.left() - 2, window.top() - 4));
        if (box.top() < 0) {
            box.moveTopLeft(QPoint(window.left() - 2, window.bottom() + 5));
        }
        box.moveLeft(std::clamp(box.left(), 0, std::max(0, width() - box.width())));
        box.moveTop(std::clamp(box.top(), 0, std::max(0, height() - box.height())));
        painter.fillRect(box, QColor(0, 0, 0, 190));
        painter.setPen(Qt::white);
        painter.drawText(box, Qt::AlignCenter, text);
    }
}

std::vector<ScoreLabel> DetectionView::scoreLabels() const
{
    std::vector<ScoreLabel> labels;
    if (!m_detection) {
        return labels;
    }
    const auto text = [](double score) { return QString::number(score, 'f', 2); };
    const auto& cascades = m_detection->cascades;
    for (int i = 0; i < int(cascades.size()); ++i) {
        const CascadeDetection& c = cascades[size_t(i)];
        if (m_onlyCascade >= 0 && i != m_onlyCascade) {
            continue;
        }
        if (m_showRaw && c.scores.size() == c.rawHits.size()) {
            // The best windows, so that a crowd of them stays readable.
            std::vector<size_t> order(c.rawHits.size());
            std::iota(order.begin(), order.end(), size_t(0));
            std::stable_sort(order.begin(), order.end(),
                [&c](size_t a, size_t b) { return c.scores[a] > c.scores[b]; });
            order.resize(std::min(order.size(), size_t(kMaxScoreLabels)));
            for (size_t k : order) {
                if (!(m_showRepresentatives && c.representative
                        && c.rawHits[k] == *c.representative)) {
                    labels.push_back({c.rawHits[k], text(c.scores[k]), false});
                }
            }
        }
        if (m_showRepresentatives && c.representative && c.score) {
            labels.push_back({*c.representative, text(*c.score), true});
        }
    }
    return labels;
}

} // namespace tandem
