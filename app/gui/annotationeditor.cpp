#include "annotationeditor.h"

#include <algorithm>

#include <opencv2/imgcodecs.hpp>

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QMenu>
#include <QMessageBox>
#include <QPointer>
#include <QSpinBox>
#include <QSplitter>
#include <QThreadPool>
#include <QUndoStack>
#include <QVBoxLayout>

#include "annotation/boxpropagator.h"
#include "annotation/datasetdocument.h"
#include "annotation/datasetimport.h"
#include "boxescommand.h"
#include "datasetimagemodel.h"
#include "detection/detector.h"
#include "detection/detectorfactory.h"
#include "detection/viewclass.h"
#include "framecache.h"
#include "workerguard.h"
#include "sim/datasetrenderer.h"

namespace tandem {

namespace {

/** The labels offered for boxes: none, then the five view classes as rendered datasets label
 *  them (datasetLabel()). */
QStringList standardLabels()
{
    QStringList labels{QString()};
    for (ViewClass c : {ViewClass::FrontBackExtreme, ViewClass::FrontBack, ViewClass::Unknown,
             ViewClass::Side, ViewClass::SideExtreme}) {
        labels << datasetLabel(int(c));
    }
    return labels;
}

/**
 * On a worker thread: @p detector (built from @p setup's cascades when there is none yet) with
 * @p search and @p setup's decision settings; throws with the bank's errors when no cascade
 * loads.
 */
std::shared_ptr<Detector> prepareDetector(std::shared_ptr<Detector> detector,
    const AnnotationEditor::DetectorSetup& setup, const SearchOptions& search)
{
    if (!detector) {
        QStringList errors;
        std::unique_ptr<DetectorKind> kind = loadDetectorKind(setup.detector, &errors);
        if (!kind) {
            throw std::runtime_error(errors.join(QLatin1Char('\n')).toStdString());
        }
        detector = std::make_shared<Detector>(std::move(kind), search, setup.decision);
    }
    detector->setSearchOptions(search);
    detector->setDecisionOptions(setup.decision);
    return detector;
}

} // namespace

AnnotationEditor::AnnotationEditor(QWidget* parent)
    : QWidget(parent)
    , m_cancel(std::make_shared<std::atomic_bool>(false))
{
    m_model = new DatasetImageModel(this);
    m_cache = new FrameCache(this);
    m_undo = new QUndoStack(this);
    buildUi();
    buildActions();
    connect(m_cache, &FrameCache::loaded, this, [this](int index, const QImage& image) {
        if (index == m_current) {
            m_view->setImage(image);
        }
    });
    connect(m_cache, &FrameCache::failed, this, [this](int index, const QString& error) {
        if (index == m_current) {
            m_view->setImage(QImage(), error);
            say(error);
        }
    });
    connect(m_undo, &QUndoStack::cleanChanged, this, &AnnotationEditor::refreshTitle);
    setActive(false);
}

AnnotationEditor::~AnnotationEditor()
{
    m_cancel->store(true); // work under way stops at its next frame and reports to no one
    // The stack and the document announce their own end: nobody is listening any more.
    m_undo->disconnect(this);
    blockSignals(true);
}

void AnnotationEditor::buildUi()
{
    m_view = new AnnotationView(this);
    m_list = new QListView(this);
    m_list->setModel(m_model);
    m_list->setUniformItemSizes(true);   // ten thousand rows without asking each its size
    m_list->setFocusPolicy(Qt::NoFocus); // the keys stay with the frame
    m_list->setSelectionMode(QAbstractItemView::SingleSelection);
    m_list->setToolTip(tr("The dataset's images with their number of boxes"));
    connect(m_list, &QListView::clicked, this,
        [this](const QModelIndex& index) { showImage(index.row()); });

    m_label = new QComboBox(this);
    m_label->setEditable(true);
    m_label->addItems(standardLabels());
    m_label->setToolTip(tr("The label of new boxes and of the selected box: a view class or any "
                           "text"));
    connect(m_label, &QComboBox::textActivated, this, [this](const QString& label) {
        setLabel(label);
        m_view->setFocus(); // the keys go back to the frame
    });
    m_aspect = new QCheckBox(tr("Lock to the cascades' 50:22"), this);
    m_aspect->setToolTip(tr("Drawn and resized boxes keep the aspect of the cascades' training "
                            "window (A)"));
    connect(m_aspect, &QCheckBox::toggled, m_view, &AnnotationView::setAspectLocked);
    m_frames = new QSpinBox(this);
    m_frames->setRange(1, 1000);
    m_frames->setValue(20);
    m_frames->setToolTip(tr("How many of the following frames the tracker and the detector "
                            "propagate a box through"));
    m_info = new QLabel(this);
    m_info->setWordWrap(true);

    auto* side = new QWidget(this);
    auto* layout = new QVBoxLayout(side);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_list, 1);
    auto* form = new QFormLayout;
    form->addRow(tr("Label"), m_label);
    form->addRow(m_aspect);
    form->addRow(tr("Propagate through"), m_frames);
    layout->addLayout(form);
    layout->addWidget(m_info);
    side->setMinimumWidth(220);

    auto* splitter = new QSplitter(this);
    splitter->addWidget(side);
    splitter->addWidget(m_view);
    splitter->setStretchFactor(1, 1);
    splitter->setSizes({260, 900});
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    outer->addWidget(splitter);

    connect(m_view, &AnnotationView::boxesEdited, this,
        [this](const std::vector<ImglabBox>& before, const std::vector<ImglabBox>& after,
            const QString& what) { pushEdit(m_current, before, after, what); });
    connect(m_view, &AnnotationView::selectionChanged, this, [this](int index) {
        if (index >= 0 && index < int(m_view->boxes().size())) {
            // What the Label box shows is what a new box gets.
            const QString& label = m_view->boxes()[size_t(index)].label;
            m_label->setCurrentText(label);
            m_view->setNewBoxLabel(label);
        }
        refreshView();
    });
    connect(m_view, &AnnotationView::proposalAccepted, this, &AnnotationEditor::acceptProposal);
    connect(m_view, &AnnotationView::proposalRejected, this, &AnnotationEditor::rejectProposal);
}

void AnnotationEditor::buildActions()
{
    const auto add = [this](QList<QAction*>* list, const QString& text,
                         const QList<QKeySequence>& keys, auto slot) {
        auto* a = new QAction(text, this);
        a->setShortcuts(keys);
        connect(a, &QAction::triggered, this, slot);
        list->append(a);
        return a;
    };
    add(&m_fileActions, tr("Open &Dataset..."), {}, &AnnotationEditor::chooseOpen)
        ->setToolTip(tr("An imglab XML dataset, to annotate its frames"));
    add(&m_fileActions, tr("New Dataset from &Images..."), {},
        &AnnotationEditor::chooseNewFromImages);
    add(&m_fileActions, tr("New Dataset from &Video..."), {},
        &AnnotationEditor::chooseNewFromVideo);
    QAction* saveAction
        = add(&m_fileActions, tr("&Save Dataset"), {QKeySequence::Save}, [this] { save(); });
    add(&m_fileActions, tr("&Close Dataset"), {}, [this] { closeDataset(); });

    m_modeAction = new QAction(tr("&Annotation Editor"), this);
    m_modeAction->setCheckable(true);
    m_modeAction->setShortcut(QKeySequence(Qt::Key_F4));
    m_modeAction->setToolTip(tr("Annotate the frames of a dataset instead of detecting"));
    connect(m_modeAction, &QAction::toggled, this, &AnnotationEditor::modeRequested);

    m_menu = new QMenu(tr("&Annotate"), this);
    QAction* undo = m_undo->createUndoAction(this, tr("&Undo"));
    undo->setShortcuts({QKeySequence::Undo});
    QAction* redo = m_undo->createRedoAction(this, tr("&Redo"));
    redo->setShortcuts(
        {QKeySequence(Qt::CTRL | Qt::Key_Y), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)});
    m_menu->addAction(undo);
    m_menu->addAction(redo);
    m_menu->addAction(saveAction);
    m_menu->addSeparator();
    QList<QAction*> keys;
    add(&keys, tr("&Previous Image"), {QKeySequence(Qt::Key_Up), QKeySequence(Qt::Key_W)},
        &AnnotationEditor::previousImage);
    add(&keys, tr("&Next Image"), {QKeySequence(Qt::Key_Down), QKeySequence(Qt::Key_S)},
        &AnnotationEditor::nextImage);
    add(&keys, tr("&Copy Boxes to Next Frame"), {QKeySequence(Qt::Key_C)},
        &AnnotationEditor::copyToNextFrame);
    add(&keys, tr("&Track Box Through Following Frames"), {QKeySequence(Qt::Key_T)},
        &AnnotationEditor::propagateWithTracker)
        ->setToolTip(tr("The %1 tracker carries the selected box on; each frame's box is a "
                        "proposal")
                         .arg(BoxTracker::name()));
    add(&keys, tr("Detector Through &Following Frames"), {QKeySequence(Qt::SHIFT | Qt::Key_D)},
        &AnnotationEditor::propagateWithDetector)
        ->setToolTip(tr("The detector's decided window in each following frame, as proposals"));
    add(&keys, tr("&Detect on This Frame"), {QKeySequence(Qt::Key_D)},
        &AnnotationEditor::detectHere);
    add(&keys, tr("Next &Disagreement"), {QKeySequence(Qt::Key_N)}, &AnnotationEditor::nextError)
        ->setToolTip(tr("The next frame where annotation and detection disagree"));
    add(&keys, tr("&Lock Aspect to 50:22"), {QKeySequence(Qt::Key_A)},
        [this] { m_aspect->toggle(); });
    m_menu->addActions(keys);
    m_keyActions = keys;
    m_menu->addSeparator();
    m_menu->addAction(tr("Accept Proposal (Enter)"), this, &AnnotationEditor::acceptProposal);
    m_menu->addAction(tr("Reject Proposal (Backspace)"), this, &AnnotationEditor::rejectProposal);
    m_menu->addAction(tr("Delete Box (Delete)"), m_view, &AnnotationView::deleteSelected);
    m_menu->addAction(tr("Toggle Ignore (I)"), m_view, &AnnotationView::toggleIgnoreSelected);
    m_keyActions << undo << redo << saveAction;
    addActions(m_keyActions); // their shortcuts work wherever the window has the focus
}

void AnnotationEditor::setActive(bool active)
{
    // Hidden behind the detection view, the editor must not widen the window's minimum.
    setSizePolicy(active ? QSizePolicy::Preferred : QSizePolicy::Ignored,
        active ? QSizePolicy::Preferred : QSizePolicy::Ignored);
    for (QAction* a : m_keyActions) {
        a->setEnabled(active);
    }
    if (active) {
        m_view->setFocus();
    }
    if (m_modeAction->isChecked() != active) {
        const QSignalBlocker block(m_modeAction);
        m_modeAction->setChecked(active);
    }
    m_menu->menuAction()->setVisible(active);
}

void AnnotationEditor::keyPressEvent(QKeyEvent* event)
{
    // The keys the frame view passed on: the Annotate menu's plain keys.
    const QKeySequence key(event->keyCombination());
    for (QAction* a : m_keyActions) {
        if (a->isEnabled() && a->shortcuts().contains(key)) {
            a->trigger();
            return;
        }
    }
    QWidget::keyPressEvent(event);
}

void AnnotationEditor::setPropagationFrames(int frames)
{
    m_frames->setValue(frames);
}

// --- datasets -------------------------------------------------------------------------------

bool AnnotationEditor::openDataset(const QString& path, QString* error)
{
    if (!maybeClose()) {
        return false;
    }
    auto document = std::make_unique<DatasetDocument>();
    QString why;
    if (!document->open(path, &why)) {
        say(why);
        if (error) {
            *error = why;
        } else {
            QMessageBox::warning(this, tr("Open Dataset"), why);
        }
        return false;
    }
    if (DatasetDocument::hasRecoverableJournal(path)) {
        bool recover = m_recoverAnswer == Answer::Yes;
        if (m_recoverAnswer == Answer::Ask) {
            recover = QMessageBox::question(this, tr("Recover Edits"),
                          tr("%1 has edits that were not saved (Tandem stopped before saving "
                             "them). Recover them?")
                              .arg(QFileInfo(path).fileName()),
                          QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes)
                == QMessageBox::Yes;
        }
        if (recover) {
            QString damaged;
            const int edits = document->recover(&damaged);
            if (!damaged.isEmpty()) {
                QMessageBox::warning(this, tr("Recover Edits"),
                    tr("Part of the journal could not be read:\n%1").arg(damaged));
            }
            install(std::move(document));
            say(tr("Recovered %1 unsaved edits of %2").arg(std::max(0, edits)).arg(path));
            return true;
        }
        document->discardJournal();
    }
    install(std::move(document));
    say(tr("Opened %1: %2 images").arg(path).arg(m_document->imageCount()));
    return true;
}

bool AnnotationEditor::createDataset(const QString& path, ImglabDataset dataset, QString* error)
{
    if (!maybeClose()) {
        return false;
    }
    auto document = std::make_unique<DatasetDocument>();
    QString why;
    if (!document->create(path, std::move(dataset), &why) || !document->save(&why)) {
        say(why);
        if (error) {
            *error = why;
        } else {
            QMessageBox::warning(this, tr("New Dataset"), why);
        }
        return false;
    }
    install(std::move(document));
    say(tr("Created %1: %2 images").arg(path).arg(m_document->imageCount()));
    return true;
}

bool AnnotationEditor::openOrCreate(const QString& path, const QString& imagesDir, QString* error)
{
    // A new dataset that stopped before its first save has its journal only.
    if (QFileInfo::exists(path) || QFileInfo::exists(path + QStringLiteral(".journal"))) {
        return openDataset(path, error);
    }
    ImglabDataset dataset;
    if (!imagesDir.isEmpty()) {
        QString why;
        auto folder = datasetFromImageFolder(imagesDir, path, &why);
        if (!folder) {
            if (error) {
                *error = why;
            }
            say(why);
            return false;
        }
        dataset = std::move(*folder);
    }
    if (dataset.name.isEmpty()) {
        dataset.name = QFileInfo(path).completeBaseName();
    }
    return createDataset(path, std::move(dataset), error);
}

bool AnnotationEditor::save()
{
    if (!m_document) {
        return false;
    }
    QString error;
    if (!m_document->save(&error)) {
        say(error);
        QMessageBox::warning(this, tr("Save Dataset"), tr("Could not save:\n%1").arg(error));
        return false;
    }
    m_undo->setClean();
    refreshTitle();
    say(tr("Saved %1").arg(m_document->path()));
    return true;
}

bool AnnotationEditor::maybeClose()
{
    if (!m_document || !m_document->isModified()) {
        return true;
    }
    Answer answer = m_unsavedAnswer;
    if (answer == Answer::Ask) {
        const auto button = QMessageBox::question(this, tr("Unsaved Edits"),
            tr("Save the edits of %1?").arg(QFileInfo(m_document->path()).fileName()),
            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
        if (button == QMessageBox::Cancel) {
            return false;
        }
        answer = button == QMessageBox::Save ? Answer::Yes : Answer::No;
    }
    if (answer == Answer::Yes) {
        return save();
    }
    // Discarded: the journal goes and so does the document, so that nothing asks again.
    m_document->discardJournal();
    install(nullptr);
    return true;
}

bool AnnotationEditor::closeDataset()
{
    if (!maybeClose()) {
        return false;
    }
    install(nullptr);
    Q_EMIT datasetClosed();
    return true;
}

void AnnotationEditor::install(std::unique_ptr<DatasetDocument> document)
{
    // Work for the last dataset stops and reports to no one.
    m_cancel->store(true);
    m_cancel = std::make_shared<std::atomic_bool>(false);
    ++m_generation;
    m_busy = false;
    m_proposals.clear();
    m_undo->clear();
    m_model->setDocument(nullptr);
    m_document = std::move(document);
    m_model->setDocument(m_document.get());
    m_current = -1;
    DatasetDocument* doc = m_document.get();
    m_cache->setFrames(doc ? doc->imageCount() : 0,
        [doc](int index) { return doc ? doc->imagePath(index) : QString(); });
    if (doc) {
        connect(doc, &DatasetDocument::boxesChanged, this, [this](int index) {
            if (index == m_current) {
                refreshView();
            }
        });
        connect(doc, &DatasetDocument::modifiedChanged, this, &AnnotationEditor::refreshTitle);
        connect(doc, &DatasetDocument::imagesChanged, this, [this] {
            m_cache->setFrames(m_document->imageCount(),
                [doc = m_document.get()](int index) { return doc->imagePath(index); });
            showImage(std::clamp(m_current, 0, m_document->imageCount() - 1));
        });
        // The labels the dataset uses besides the standard ones.
        QStringList labels = standardLabels();
        for (const ImglabImage& image : doc->dataset().images) {
            for (const ImglabBox& box : image.boxes) {
                if (!labels.contains(box.label)) {
                    labels << box.label;
                }
            }
        }
        const QString keep = m_label->currentText();
        m_label->clear();
        m_label->addItems(labels);
        m_label->setCurrentText(keep);
    }
    m_view->setBoxes({});
    m_view->setProposals({});
    m_view->setImage(
        QImage(), doc && doc->imageCount() == 0 ? tr("This dataset has no images.") : QString());
    refreshTitle();
    if (doc) {
        if (doc->imageCount() > 0) {
            showImage(0);
        }
        Q_EMIT datasetOpened();
    }
}

void AnnotationEditor::refreshTitle()
{
    const QString name = m_document ? QFileInfo(m_document->path()).fileName() : QString();
    Q_EMIT titleChanged(name, m_document && m_document->isModified());
}

void AnnotationEditor::say(const QString& message)
{
    m_status = message;
    Q_EMIT statusMessage(message);
}

// --- navigation -----------------------------------------------------------------------------

void AnnotationEditor::showImage(int index)
{
    if (!m_document || index < 0 || index >= m_document->imageCount()) {
        return;
    }
    const bool other = index != m_current;
    m_current = index;
    if (other) {
        m_view->setSelected(-1);
    }
    const QModelIndex row = m_model->index(index);
    if (m_list->currentIndex() != row) {
        m_list->setCurrentIndex(row);
    }
    m_list->scrollTo(row);
    const QImage image = m_cache->image(index);
    if (!image.isNull()) {
        m_view->setImage(image);
    } else if (other) {
        m_view->setImage(
            QImage(), tr("Reading %1...").arg(QFileInfo(m_document->image(index).file).fileName()));
    }
    refreshView();
    Q_EMIT imageShown(index);
}

void AnnotationEditor::refreshView()
{
    if (!m_document || m_current < 0) {
        m_info->clear();
        return;
    }
    const ImglabImage& image = m_document->image(m_current);
    m_view->setBoxes(image.boxes);
    const auto p = m_proposals.find(m_current);
    m_view->setProposals(p == m_proposals.end() ? std::vector<AnnotationProposal>{} : p->second);
    int ignored = 0;
    for (const ImglabBox& b : image.boxes) {
        ignored += b.ignore ? 1 : 0;
    }
    QString info = tr("Image %1 of %2: %3\n%4 boxes, %5 ignored")
                       .arg(m_current + 1)
                       .arg(m_document->imageCount())
                       .arg(image.file)
                       .arg(image.boxes.size())
                       .arg(ignored);
    if (p != m_proposals.end() && !p->second.empty()) {
        info += tr("\n%1 proposals: Enter accepts, Backspace rejects").arg(p->second.size());
    }
    const int selected = m_view->selected();
    if (selected >= 0 && selected < int(image.boxes.size())) {
        const cv::Rect& r = image.boxes[size_t(selected)].rect;
        info += tr("\nSelected: %1x%2 at (%3, %4)").arg(r.width).arg(r.height).arg(r.x).arg(r.y);
    }
    m_info->setText(info);
}

void AnnotationEditor::nextImage()
{
    if (m_document && m_current + 1 < m_document->imageCount()) {
        showImage(m_current + 1);
    }
}

void AnnotationEditor::previousImage()
{
    if (m_document && m_current > 0) {
        showImage(m_current - 1);
    }
}

void AnnotationEditor::nextError()
{
    if (!m_document || m_current < 0) {
        return;
    }
    const std::optional<int> found = m_nextError ? m_nextError(m_current) : std::nullopt;
    if (!found) {
        say(tr("No evaluation to say where annotation and detection disagree (Annotate > "
               "Evaluate This Dataset)"));
        return;
    }
    const int next = *found;
    if (next < 0 || next >= m_document->imageCount()) {
        say(tr("No frame after this one where annotation and detection disagree"));
        return;
    }
    showImage(next);
}

// --- edits ----------------------------------------------------------------------------------

void AnnotationEditor::pushEdit(
    int index, std::vector<ImglabBox> before, std::vector<ImglabBox> after, const QString& what)
{
    if (!m_document || index < 0 || index >= m_document->imageCount()) {
        return;
    }
    QPointer<AnnotationEditor> self(this);
    m_undo->push(new BoxesCommand(
        m_document.get(), index, std::move(before), std::move(after), what,
        [self](int i) {
            if (self && i != self->m_current) {
                self->showImage(i);
            }
        },
        [self](const QString& error) {
            if (self) {
                self->say(error);
                self->refreshView(); // the boxes as the document still has them
            }
        }));
}

void AnnotationEditor::setLabel(const QString& label)
{
    if (m_label->currentText() != label) {
        m_label->setCurrentText(label);
    }
    m_view->setNewBoxLabel(label);
    m_view->setSelectedLabel(label);
}

void AnnotationEditor::copyToNextFrame()
{
    if (!m_document || m_current < 0 || m_current + 1 >= m_document->imageCount()) {
        say(tr("No next frame to copy the boxes to"));
        return;
    }
    const std::vector<ImglabBox>& boxes = m_document->image(m_current).boxes;
    if (boxes.empty()) {
        say(tr("This frame has no boxes to copy"));
        return;
    }
    const int next = m_current + 1;
    std::vector<ImglabBox> before = m_document->image(next).boxes;
    std::vector<ImglabBox> after = before;
    for (const ImglabBox& b : boxes) {
        const bool there = std::any_of(after.begin(), after.end(),
            [&](const ImglabBox& a) { return a.rect == b.rect && a.label == b.label; });
        if (!there) {
            after.push_back(b);
        }
    }
    showImage(next);
    pushEdit(next, std::move(before), std::move(after), tr("Copy boxes to next frame"));
}

// --- proposals ------------------------------------------------------------------------------

std::vector<AnnotationProposal> AnnotationEditor::proposals(int index) const
{
    const auto p = m_proposals.find(index);
    return p == m_proposals.end() ? std::vector<AnnotationProposal>{} : p->second;
}

int AnnotationEditor::selectedOrOnlyBox() const
{
    if (!m_document || m_current < 0) {
        return -1;
    }
    const int selected = m_view->selected();
    if (selected >= 0) {
        return selected;
    }
    return m_document->image(m_current).boxes.size() == 1 ? 0 : -1;
}

QStringList AnnotationEditor::framePaths(int from, int count) const
{
    QStringList paths;
    for (int i = from; i < std::min(from + count, m_document->imageCount()); ++i) {
        paths << m_document->imagePath(i);
    }
    return paths;
}

void AnnotationEditor::addProposals(int from, const std::vector<std::optional<cv::Rect>>& boxes,
    const QString& label, const QString& source)
{
    for (int k = 0; k < int(boxes.size()); ++k) {
        if (boxes[size_t(k)] && from + k < m_document->imageCount()) {
            m_proposals[from + k].push_back({*boxes[size_t(k)], label, source});
        }
    }
}

bool AnnotationEditor::refuseWhileBusy()
{
    if (m_busy) {
        say(tr("Still busy with the last propagation or detection"));
    }
    return m_busy;
}

void AnnotationEditor::startWork(const QString& what, std::function<void()> work)
{
    m_busy = true;
    say(what);
    QThreadPool::globalInstance()->start(std::move(work));
}

void AnnotationEditor::propagateWithTracker()
{
    if (!m_document || refuseWhileBusy()) {
        return;
    }
    const int box = selectedOrOnlyBox();
    if (box < 0) {
        say(tr("Select the box to track first"));
        return;
    }
    if (m_current + 1 >= m_document->imageCount()) {
        say(tr("No following frames to track the box through"));
        return;
    }
    const ImglabBox source = m_document->image(m_current).boxes[size_t(box)];
    const int from = m_current + 1;
    const QStringList paths = framePaths(m_current, m_frames->value() + 1);
    QPointer<AnnotationEditor> self(this);
    const auto cancel = m_cancel;
    const unsigned generation = m_generation;
    const QString tracker = BoxTracker::name();
    startWork(tr("Tracking the box through %1 frames (%2)...").arg(paths.size() - 1).arg(tracker),
        [self, cancel, generation, paths, source, from, tracker] {
            Propagation result;
            const QString thrown = runGuarded(tr("Tracking"), [&] {
                result = tandem::propagateWithTracker(paths, source.rect, {}, cancel.get());
            });
            if (!thrown.isEmpty()) {
                result.error = thrown;
            }
            QMetaObject::invokeMethod(
                qApp,
                [self, generation, result, source, from, tracker] {
                    if (!self || generation != self->m_generation) {
                        return;
                    }
                    self->m_busy = false;
                    self->showPropagation(from, result, source.label, tracker);
                },
                Qt::QueuedConnection);
        });
}

void AnnotationEditor::showPropagation(
    int from, const Propagation& result, const QString& label, const QString& who)
{
    addProposals(from, result.boxes, label, who);
    const auto found = std::count_if(
        result.boxes.begin(), result.boxes.end(), [](const auto& b) { return b.has_value(); });
    QString message
        = tr("%1 proposed %2 boxes in %3 frames").arg(who).arg(found).arg(result.boxes.size());
    if (!result.error.isEmpty()) {
        message += QStringLiteral(": ") + result.error;
    }
    if (found > 0) {
        showImage(from);
    }
    say(message);
    Q_EMIT proposalsReady();
}

std::optional<AnnotationEditor::DetectorSetup> AnnotationEditor::detectionSetup()
{
    if (!m_document || m_current < 0 || refuseWhileBusy()) {
        return std::nullopt;
    }
    DetectorSetup setup = m_detectorSetup ? m_detectorSetup() : DetectorSetup{};
    if (setup.detector.isEmpty()) {
        say(tr("No cascades loaded to detect with"));
        return std::nullopt;
    }
    return setup;
}

void AnnotationEditor::propagateWithDetector()
{
    const std::optional<DetectorSetup> found = detectionSetup();
    if (!found) {
        return;
    }
    const DetectorSetup& setup = *found;
    // The list starts at this frame: the detector runs from here, proposing from the next.
    const int from = m_current + 1;
    if (from >= m_document->imageCount()) {
        say(tr("No following frames to detect in"));
        return;
    }
    const QStringList paths = framePaths(m_current, m_frames->value() + 1);
    std::shared_ptr<Detector> detector = setup.detector == m_detectorSpec ? m_detector : nullptr;
    m_detector.reset(); // the job owns it until it is done
    m_detectorSpec = setup.detector;
    QPointer<AnnotationEditor> self(this);
    const auto cancel = m_cancel;
    const unsigned generation = m_generation;
    startWork(tr("Detecting in %1 frames...").arg(paths.size() - 1),
        [self, cancel, generation, paths, setup, detector, from]() mutable {
            Propagation result;
            const QString thrown = runGuarded(tr("Detection"), [&] {
                detector = prepareDetector(std::move(detector), setup, setup.search);
                result = tandem::propagateWithDetector(*detector, paths, {}, cancel.get());
            });
            if (!thrown.isEmpty()) {
                result.error = thrown;
            }
            QMetaObject::invokeMethod(
                qApp,
                [self, generation, result, detector, from] {
                    if (!self || generation != self->m_generation) {
                        return;
                    }
                    self->m_busy = false;
                    self->m_detector = detector;
                    self->showPropagation(from, result, QString(), tr("detector"));
                },
                Qt::QueuedConnection);
        });
}

void AnnotationEditor::detectHere()
{
    const std::optional<DetectorSetup> found = detectionSetup();
    if (!found) {
        return;
    }
    const DetectorSetup& setup = *found;
    const int index = m_current;
    const QString path = m_document->imagePath(index);
    std::shared_ptr<Detector> detector = setup.detector == m_detectorSpec ? m_detector : nullptr;
    m_detector.reset();
    m_detectorSpec = setup.detector;
    QPointer<AnnotationEditor> self(this);
    const unsigned generation = m_generation;
    startWork(tr("Detecting..."), [self, generation, path, setup, detector, index]() mutable {
        std::optional<cv::Rect> box;
        QString label;
        QString error;
        try {
            SearchOptions search = setup.search;
            search.tracking = false; // one frame: an acquisition
            detector = prepareDetector(std::move(detector), setup, search);
            detector->reset();
            const cv::Mat frame
                = cv::imread(QFile::encodeName(path).toStdString(), cv::IMREAD_COLOR);
            if (frame.empty()) {
                error = tr("%1: cannot be read as an image").arg(path);
            } else {
                const FrameDetection d = detector->detect(frame);
                if (d.decision.hit) {
                    box = d.decision.location;
                    if (d.decision.viewClass != ViewClass::Unknown) {
                        label = datasetLabel(int(d.decision.viewClass));
                    }
                }
            }
        } catch (const std::exception& e) {
            error = tr("Detection failed: %1").arg(QString::fromLocal8Bit(e.what()));
        } catch (...) {
            error = tr("Detection failed: %1").arg(QStringLiteral("an unknown exception"));
        }
        QMetaObject::invokeMethod(
            qApp,
            [self, generation, box, label, error, detector, index] {
                if (!self || generation != self->m_generation) {
                    return;
                }
                self->m_busy = false;
                self->m_detector = detector;
                if (box) {
                    self->m_proposals[index].push_back({*box, label, tr("detector")});
                    self->say(tr("The detector's window: %1x%2 at (%3, %4)")
                                  .arg(box->width)
                                  .arg(box->height)
                                  .arg(box->x)
                                  .arg(box->y));
                } else {
                    self->say(error.isEmpty() ? tr("The detector found nothing here") : error);
                }
                if (index == self->m_current) {
                    self->refreshView();
                }
                Q_EMIT self->proposalsReady();
            },
            Qt::QueuedConnection);
    });
}

void AnnotationEditor::acceptProposal()
{
    auto p = m_proposals.find(m_current);
    if (!m_document || p == m_proposals.end() || p->second.empty()) {
        return;
    }
    const AnnotationProposal proposal = p->second.front();
    p->second.erase(p->second.begin());
    std::vector<ImglabBox> before = m_document->image(m_current).boxes;
    std::vector<ImglabBox> after = before;
    ImglabBox box;
    box.rect = proposal.rect;
    box.label = proposal.label.isEmpty() ? m_view->newBoxLabel() : proposal.label;
    after.push_back(box);
    pushEdit(m_current, std::move(before), std::move(after), tr("Accept proposal"));
    advanceProposals();
}

void AnnotationEditor::rejectProposal()
{
    auto p = m_proposals.find(m_current);
    if (!m_document || p == m_proposals.end() || p->second.empty()) {
        return;
    }
    p->second.erase(p->second.begin());
    refreshView();
    advanceProposals();
}

void AnnotationEditor::advanceProposals()
{
    auto p = m_proposals.find(m_current);
    if (p != m_proposals.end() && !p->second.empty()) {
        return;
    }
    if (p != m_proposals.end()) {
        m_proposals.erase(p);
    }
    const auto next = m_proposals.upper_bound(m_current);
    if (next != m_proposals.end()) {
        showImage(next->first);
    } else {
        say(tr("No proposals left"));
    }
}

// --- dialogs --------------------------------------------------------------------------------

void AnnotationEditor::chooseOpen()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Open Dataset"),
        m_document ? QFileInfo(m_document->path()).absolutePath() : QString(),
        tr("imglab datasets (*.xml);;All files (*)"));
    if (!path.isEmpty()) {
        openDataset(path);
    }
}

void AnnotationEditor::chooseNewFromImages()
{
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Image Folder"));
    if (dir.isEmpty()) {
        return;
    }
    const QString path = QFileDialog::getSaveFileName(this, tr("New Dataset"),
        QDir(dir).filePath(QStringLiteral("dataset.xml")), tr("imglab datasets (*.xml)"));
    if (path.isEmpty()) {
        return;
    }
    if (refuseWhileBusy() || !maybeClose()) {
        return;
    }
    // Every image's size is read from its file: off the GUI thread, for folders of thousands.
    // The file the dialog agreed to replace is replaced only once the new dataset is saved
    // (create() sets an old journal aside, save() writes through a temporary file).
    QPointer<AnnotationEditor> self(this);
    const unsigned generation = m_generation;
    startWork(tr("Reading the images of %1...").arg(dir), [self, generation, dir, path] {
        QString error;
        std::optional<ImglabDataset> dataset;
        const QString thrown = runGuarded(tr("Reading the images of %1").arg(dir),
            [&] { dataset = datasetFromImageFolder(dir, path, &error); });
        if (!thrown.isEmpty()) {
            dataset.reset();
            error = thrown;
        }
        QMetaObject::invokeMethod(
            qApp,
            [self, generation, dataset, error, path]() mutable {
                if (!self || generation != self->m_generation) {
                    return;
                }
                self->m_busy = false;
                if (!dataset) {
                    self->say(error);
                    QMessageBox::warning(self, tr("New Dataset"), error);
                    return;
                }
                if (dataset->name.isEmpty()) {
                    dataset->name = QFileInfo(path).completeBaseName();
                }
                self->createDataset(path, std::move(*dataset), nullptr);
            },
            Qt::QueuedConnection);
    });
}

void AnnotationEditor::chooseNewFromVideo()
{
    const QString video = QFileDialog::getOpenFileName(this, tr("Video File"), QString(),
        tr("Videos (*.avi *.mp4 *.mkv *.mov *.mjpeg *.webm);;All files (*)"));
    if (video.isEmpty()) {
        return;
    }
    const QString outDir = QFileDialog::getExistingDirectory(
        this, tr("Folder for the Frames and the Dataset"), QFileInfo(video).absolutePath());
    if (outDir.isEmpty()) {
        return;
    }
    // The folder dialog never asks about what is there: a dataset made before is not replaced
    // without a word.
    if (QFileInfo::exists(videoDatasetPath(outDir))
        && QMessageBox::question(this, tr("New Dataset from Video"),
               tr("%1 holds a dataset already. Replace it and its frames?")
                   .arg(QDir::toNativeSeparators(outDir)),
               QMessageBox::Yes | QMessageBox::No, QMessageBox::No)
            != QMessageBox::Yes) {
        return;
    }
    newDatasetFromVideo(video, outDir);
}

bool AnnotationEditor::newDatasetFromVideo(const QString& video, const QString& outDir, int every)
{
    if (refuseWhileBusy() || !maybeClose()) {
        return false;
    }
    QPointer<AnnotationEditor> self(this);
    const auto cancel = m_cancel;
    const unsigned generation = m_generation;
    startWork(tr("Writing the frames of %1...").arg(video),
        [self, cancel, generation, video, outDir, every] {
            QString error;
            std::optional<ImglabDataset> dataset;
            const QString thrown = runGuarded(tr("Reading the video %1").arg(video), [&] {
                VideoImportOptions options;
                options.every = every;
                dataset = datasetFromVideo(
                    video, outDir, options, &error, [cancel](int) { return !cancel->load(); });
            });
            if (!thrown.isEmpty()) {
                dataset.reset();
                error = thrown;
            }
            QMetaObject::invokeMethod(
                qApp,
                [self, generation, dataset, error, outDir] {
                    if (!self || generation != self->m_generation) {
                        return;
                    }
                    self->m_busy = false;
                    if (!dataset) {
                        self->say(error);
                        QMessageBox::warning(self, tr("New Dataset from Video"), error);
                        return;
                    }
                    QString why;
                    const QString path = videoDatasetPath(outDir);
                    if (!self->createDataset(path, *dataset, &why)) {
                        QMessageBox::warning(self, tr("New Dataset from Video"), why);
                    }
                },
                Qt::QueuedConnection);
        });
    return true;
}

} // namespace tandem
