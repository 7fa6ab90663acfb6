#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include <opencv2/core/types.hpp>

#include <QStringList>
#include <QWidget>

#include "annotation/boxpropagator.h"
#include "annotation/imglabdataset.h"
#include "annotationview.h"
#include "detection/decision.h"
#include "detection/detectorfactory.h"
#include "detection/searchoptions.h"

class QAction;
class QCheckBox;
class QComboBox;
class QLabel;
class QListView;
class QMenu;
class QSpinBox;
class QUndoStack;

namespace tandem {

class DatasetDocument;
class DatasetImageModel;
class Detector;
class FrameCache;

/**
 * @brief The annotation editor, a mode of the main window: the images of an imglab dataset
 *        with their box counts, the frame with its boxes (AnnotationView), a label list, an
 *        undo stack over every edit, and help for many frames (copy to the next frame,
 *        propagation by a tracker or by the detector, detections as proposals).
 *
 * Every edit is a BoxesCommand on undoStack() that calls DatasetDocument::setBoxes(), which
 * journals it before it shows; undoing an edit of another image goes back to that image.
 * Frames are read by a FrameCache off the GUI thread; tracking and detection run on the
 * thread pool, their boxes come back as proposals (Enter accepts, Backspace rejects).
 */
class AnnotationEditor : public QWidget
{
    Q_OBJECT

public:
    /** How a question the editor would ask (recover a journal; save before closing) is
     *  answered: by asking, or as given (tests, `tandem --annotate X --recover`). */
    enum class Answer
    {
        Ask,
        Yes,
        No
    };
    /** What a detector for proposals is built from: the window's detector and thresholds. */
    struct DetectorSetup
    {
        DetectorSpec detector; ///< the window's cascades or BoW model
        SearchOptions search;
        DecisionOptions decision;
    };

    explicit AnnotationEditor(QWidget* parent = nullptr);
    ~AnnotationEditor() override;

    /**
     * @brief Opens the dataset at @p path (after maybeClose() of the open one). When its
     *        journal is newer than the file, asks whether to recover it (recoverAnswer()).
     * @param error "<file>:<line>:<column>: <problem>" when it cannot be read
     */
    bool openDataset(const QString& path, QString* error = nullptr);
    /** @brief A new dataset at @p path holding @p dataset, written at once. */
    bool createDataset(const QString& path, ImglabDataset dataset, QString* error = nullptr);
    /**
     * @brief `tandem --annotate PATH [--images DIR]`: opens @p path, or when it does not exist
     *        creates it from the images of @p imagesDir (none: an empty dataset).
     */
    bool openOrCreate(const QString& path, const QString& imagesDir, QString* error = nullptr);
    /**
     * @brief New Dataset from Video: writes every @p every-th frame of @p video as a PNG under
     *        @p outDir (off the GUI thread) and opens `outDir/dataset.xml` of them, created.
     * @return false when work is under way or the open dataset stays (unsaved edits)
     */
    bool newDatasetFromVideo(const QString& video, const QString& outDir, int every = 1);
    /** @brief Saves the dataset (atomically; the journal goes). */
    bool save();
    /** @brief True when there is nothing unsaved, or the user saved or discarded it (asked
     *         according to unsavedAnswer(): Yes saves, No discards the edits and closes the
     *         dataset). */
    bool maybeClose();
    /** @brief Closes the dataset (after maybeClose()). */
    bool closeDataset();

    DatasetDocument* document() const { return m_document.get(); }
    DatasetImageModel* model() const { return m_model; }
    AnnotationView* view() const { return m_view; }
    QListView* imageList() const { return m_list; }
    QUndoStack* undoStack() const { return m_undo; }
    FrameCache* frameCache() const { return m_cache; }
    int currentIndex() const { return m_current; }
    /** @brief The proposals waiting on image @p index. */
    std::vector<AnnotationProposal> proposals(int index) const;
    /** @brief Tracking or detection running. */
    bool isBusy() const { return m_busy; }
    /** @brief The last status message. */
    const QString& statusText() const { return m_status; }

    void setRecoverAnswer(Answer answer) { m_recoverAnswer = answer; }
    void setUnsavedAnswer(Answer answer) { m_unsavedAnswer = answer; }
    /** @brief Where the detector for propagation and detections comes from. */
    void setDetectorSetup(std::function<DetectorSetup()> setup)
    {
        m_detectorSetup = std::move(setup);
    }
    /**
     * @brief The hook of "next frame where annotation and detection disagree" (key N): given
     *        the current image, the next one in error, -1 when there is none; none (or unset)
     *        when nothing has evaluated this dataset, which N then says.
     */
    void setNextErrorProvider(std::function<std::optional<int>(int)> provider)
    {
        m_nextError = std::move(provider);
    }
    /** @brief Frames the tracker and the detector propagate through. */
    void setPropagationFrames(int frames);

    /** @brief File actions for the main window's File menu: Open Dataset, New Dataset from
     *         Images, New Dataset from Video, Save Dataset, Close Dataset. */
    QList<QAction*> fileActions() const { return m_fileActions; }
    /** @brief View > Annotation Editor (checkable, F4), for the main window's View menu. */
    QAction* modeAction() const { return m_modeAction; }
    /** @brief The Annotate menu: undo, redo, navigation, copy, propagation, detections. */
    QMenu* menu() const { return m_menu; }
    /** @brief Enables the editor's shortcuts (the mode is shown) or disables them. */
    void setActive(bool active);

public Q_SLOTS:
    /** @brief Shows image @p index (the list follows; its frame is read if need be). */
    void showImage(int index);
    void nextImage();
    void previousImage();
    /** @brief The label of new boxes and, when one is selected, of the selected box. */
    void setLabel(const QString& label);
    /** @brief Copies this frame's boxes onto the next frame (an edit), and shows it. */
    void copyToNextFrame();
    /** @brief Tracks the selected box (or the only one) through the following frames. */
    void propagateWithTracker();
    /** @brief The detector's decided window in each of the following frames. */
    void propagateWithDetector();
    /** @brief The detector's decided window on this frame, as a proposal. */
    void detectHere();
    void acceptProposal();
    void rejectProposal();
    /** @brief Goes to the next frame the provider says is in error. */
    void nextError();

Q_SIGNALS:
    void statusMessage(const QString& message);
    /** The file's name and whether it has unsaved edits (for the window title). */
    void titleChanged(const QString& fileName, bool modified);
    void imageShown(int index);
    /** A dataset was opened or created: the window shows the editor. */
    void datasetOpened();
    void datasetClosed();
    /** A propagation or detection ended and its proposals are in. */
    void proposalsReady();
    /** View > Annotation Editor toggled from the editor's own action. */
    void modeRequested(bool annotate);

protected:
    void keyPressEvent(QKeyEvent* event) override;

private:
    void buildUi();
    void buildActions();
    void install(std::unique_ptr<DatasetDocument> document);
    void pushEdit(int index, std::vector<ImglabBox> before, std::vector<ImglabBox> after,
        const QString& what);
    void refreshView();
    void refreshTitle();
    void say(const QString& message);
    /** The window's cascades and settings for a detection here, if one can run now (else
     *  the status says why). */
    std::optional<DetectorSetup> detectionSetup();
    /** A propagation's boxes as proposals, what was found said, its first frame shown. */
    void showPropagation(
        int from, const Propagation& result, const QString& label, const QString& who);
    void addProposals(int from, const std::vector<std::optional<cv::Rect>>& boxes,
        const QString& label, const QString& source);
    /** After an accepted or rejected proposal: the next frame with one, when this has none. */
    void advanceProposals();
    int selectedOrOnlyBox() const;
    void chooseOpen();
    void chooseNewFromImages();
    void chooseNewFromVideo();
    QStringList framePaths(int from, int count) const;
    void startWork(const QString& what, std::function<void()> work);
    /** True (and says so) while a propagation or detection runs: one at a time. */
    bool refuseWhileBusy();

    std::unique_ptr<DatasetDocument> m_document;
    DatasetImageModel* m_model = nullptr;
    FrameCache* m_cache = nullptr;
    QUndoStack* m_undo = nullptr;
    AnnotationView* m_view = nullptr;
    QListView* m_list = nullptr;
    QComboBox* m_label = nullptr;
    QCheckBox* m_aspect = nullptr;
    QSpinBox* m_frames = nullptr;
    QLabel* m_info = nullptr;
    QMenu* m_menu = nullptr;
    QList<QAction*> m_fileActions;
    QList<QAction*> m_keyActions; ///< the editor's own keys, also taken from the view
    QAction* m_modeAction = nullptr;
    int m_current = -1;
    std::map<int, std::vector<AnnotationProposal>> m_proposals;
    QString m_status;
    Answer m_recoverAnswer = Answer::Ask;
    Answer m_unsavedAnswer = Answer::Ask;
    std::function<DetectorSetup()> m_detectorSetup;
    std::function<std::optional<int>(int)> m_nextError;

    bool m_busy = false;
    unsigned m_generation = 0; ///< a new dataset drops the work of the last one
    std::shared_ptr<std::atomic_bool> m_cancel;
    std::shared_ptr<Detector> m_detector; ///< built from m_detectorSpec, used by one job at a time
    DetectorSpec m_detectorSpec;
};

} // namespace tandem
