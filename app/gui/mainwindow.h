#pragma once

#include <optional>

#include <QMainWindow>
#include <QStringList>

#include "detection/detectionresult.h"
#include "detection/detectorfactory.h"
#include "livesession.h"
#include "sim/followsimulation.h"

class QAction;
class QDockWidget;
class QDoubleSpinBox;
class QMenu;
class QSlider;
class QSpinBox;
class QStackedWidget;

namespace tandem {

class AnnotationEditor;
class CaptureStateLabel;
class CascadesPanel;
class DetectionView;
class EstimatePlot;
class EvaluationPanel;
class TrainCascadePanel;
class FollowPanel;
class ImageTablePanel;
class LiveRun;
class NeighbourPlot;
class PlotScheduler;
class RecordingControl;
class RobotConnection;
class RobotFollower;
class RobotFollowing;
class StillDetection;
class ThresholdsPanel;
struct LiveFrame;

/**
 * @brief Tandem's window: the simulated world live (the follower's camera with the cascades'
 *        windows, distance and offset raw / EKF / true), or a still image run through the
 *        cascades, with raw hits (red) and representative windows (blue) and each cascade's
 *        counts (the paper's Fig. 8).
 */
class MainWindow : public QMainWindow
{
    Q_OBJECT

public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    /** @brief Replaces the detector with cascades; errors are shown, the files that load are
     *         kept. */
    bool setCascades(const QStringList& files);
    /**
     * @brief File > Open Detector Model...: a BoW model (`tandem-cli train-bow`'s .yml) becomes
     *        the window's detector, replacing the cascades (opening cascades switches back).
     * @return false, with a message naming the file and why, when it does not load; the
     *         detector in use stays
     */
    bool openDetectorModel(const QString& path);
    /** @brief What every detector of the window is built from (cascades or a BoW model). */
    const DetectorSpec& detectorSpec() const { return m_detector; }
    CascadesPanel* cascadesPanel() const { return m_cascades; }
    ThresholdsPanel* thresholdsPanel() const { return m_thresholds; }
    /** @brief Opens an image and runs the cascades on it (ending a live simulation). */
    bool openImage(const QString& path);
    /**
     * @brief Runs the cascades on each of @p paths off the GUI thread, into the Image Table
     *        dock (the paper's Fig. 15a); false without cascades or images.
     */
    bool openImages(const QStringList& paths);
    /** @brief What File > Simulated World runs (cascades, profile, trajectory...). */
    void setSimulationOptions(const FollowSimulationOptions& options);
    /**
     * @brief Runs the simulated world live: the leader circling, the follower following with
     *        the shipped cascades.
     * @return false without simulation options
     */
    bool startSimulation();
    /**
     * @brief Ends the live run, whatever it is (the simulation or a source), if one runs; a
     *        recording is closed. Returns at once: the run's thread ends on its own.
     */
    void stopLive();
    /**
     * @brief Runs a source live through the cascades: an image folder, a video, a recorded
     *        session (replayed), `camera:N`, `/dev/videoN` or an MJPEG URL.
     * @return false without cascades; a source that cannot be opened ends the run with a
     *         message naming it
     */
    bool openSource(const QString& input);
    bool isLive() const;
    /** @brief A stopped run's thread has not ended yet (a stalled stream holds it). */
    bool hasRunsEnding() const;
    /** @brief The live run, if any (a LiveSimulation or a LiveSource). */
    LiveRun* liveRun() const;
    /**
     * @brief Records the live run into a new session folder under @p parentDir (the saved
     *        recordings folder when empty).
     * @return the folder, empty (with a message) when nothing runs or it cannot be written
     */
    QString startRecording(const QString& parentDir = {});
    /**
     * @brief Records the live run into the session folder @p dir itself (`tandem --record`).
     * @return false with @p error naming the folder when nothing runs or it cannot be written
     */
    bool recordInto(const QString& dir, QString* error);
    /** @brief Ends the recording; false (with a message) when a write failed. */
    bool stopRecording();
    FollowPanel* followPanel() const { return m_followPanel; }
    /**
     * @brief Follows with the connected Wifibot through the live source (its camera): the
     *        Follow dock's settings, a command every 50 ms to the robot.
     * @return false (with a message in the status bar) without a live source or a robot
     */
    bool startRobotFollowing();
    /** @brief The camera profile of live sources and robot following (else the world's). */
    void setSourceCalibration(const DistanceCalibration& calibration);
    void stopRobotFollowing();
    RobotFollower* robotFollower() const;
    LiveStats liveStats() const;

    /** @brief The thresholds the sliders set, applied from the next frame (live) or at once to
     *         the still image's cached raw hits. */
    DecisionOptions decisionOptions() const;
    /** @brief The search settings of the Thresholds dock (scale factor, min width, tracking
     *         margin; the rest the defaults), applied from the next frame or, on a still
     *         image, with a new detection at once. */
    SearchOptions searchOptions() const;
    QSpinBox* minWidthSpin() const;
    /** @brief The scale step: the image's shrink per step, 1 / SearchOptions::scaleFactor. */
    QDoubleSpinBox* scaleStepSpin() const;
    QSlider* minNeighboursSlider() const;
    NeighbourPlot* neighbourPlot() const { return m_plot; }
    /** @brief The Estimates dock's plots (the paper's Figs. 16-17), cm. */
    EstimatePlot* distancePlot() const { return m_distancePlot; }
    EstimatePlot* offsetPlot() const { return m_offsetPlot; }
    ImageTablePanel* imageTable() const { return m_imageTable; }
    /** @brief The Evaluation dock's panel (a dataset against the window's detector). */
    EvaluationPanel* evaluationPanel() const { return m_evaluation; }
    /** @brief The Train Cascade dock's panel (Tools > Train Cascade...). */
    TrainCascadePanel* trainPanel() const { return m_train; }
    /**
     * @brief Tools > Train Cascade...: shows the dock on the editor's open dataset (saved
     *        first) or, without one, on the dataset last evaluated.
     */
    void showTraining();
    QSlider* minPercentageSlider() const;

    /** @brief The last detection shown, if any. */
    const std::optional<FrameDetection>& lastDetection() const;
    DetectionView* view() const { return m_view; }
    bool isBusy() const;
    /** @brief The Robot menu, the Teleoperation dock and the link's status label. */
    RobotConnection* robot() const { return m_robot; }

    /** @brief The annotation editor, the window's other mode (its document, showImage()). */
    AnnotationEditor* annotationEditor() const { return m_editor; }
    /** @brief Shows the annotation editor (ending a live run) or the detection view again. */
    void setAnnotating(bool on);
    bool isAnnotating() const;
    /**
     * @brief `tandem --annotate PATH [--images DIR]`: the editor on @p path, created from the
     *        images of @p imagesDir when it does not exist.
     */
    bool openDataset(const QString& path, const QString& imagesDir = {});
    /** @brief The cascade files loaded (empty with a BoW model): detectorSpec()'s. */
    const QStringList& cascadeFiles() const { return m_detector.cascadeFiles; }

Q_SIGNALS:
    /** Emitted when a detection has been shown. */
    void detectionShown();

protected:
    /** Saves the layout and settings (QSettings). */
    void closeEvent(QCloseEvent* event) override;

private:
    void buildUi();
    /** Connects the annotation editor to the window (title, status, mode, detector). */
    void wireEditor();
    /** The Evaluation dock's last evaluation is of the dataset the editor has open. */
    bool editorShowsEvaluatedDataset() const;
    void chooseImage();
    void chooseImages();
    void chooseImageFolder();
    QWidget* buildEstimates();
    void chooseCascadeFolder();
    void chooseCascadeFiles();
    void chooseDetectorModel();
    /** Makes @p kind, loaded from @p spec, the window's detector (the still image's at once). */
    void useDetector(std::unique_ptr<DetectorKind> kind, const DetectorSpec& spec);
    void showDetection(const FrameDetection& detection);
    void showAbout();
    void showLiveFrame(const LiveFrame& frame);
    /** Starts @p run's frames flowing into the window (after stopping the last run). */
    void startLive(LiveRun* run, const QStringList& cascadeNames);
    /** The live run ended on its own: its recording closed, the robot stopped. */
    void liveRunEnded();
    void showStatus(const QString& message);
    void buildSourcesMenu(QMenu* menu);
    void chooseSource(const QString& kind);
    void applyFollow();
    void restoreSettings();
    void saveSettings() const;
    void chooseLanguage(const QString& code);
    void applyThresholds();
    void applySearch();
    /** Fills the Cascades dock's filter and row names and the plot's series. */
    void setCascadeNames(const QStringList& names);

    DetectionView* m_view = nullptr;
    QStackedWidget* m_modes = nullptr; ///< the detection view or the annotation editor
    AnnotationEditor* m_editor = nullptr;
    QList<QAction*> m_detectionKeys; ///< the detection view's plain-key actions, off in the editor
    QList<QDockWidget*> m_liveDocksHidden; ///< the live run's docks the editor hid
    CascadesPanel* m_cascades = nullptr;

    DetectorSpec m_detector; ///< the window's detector: every run and dock builds from it
    /** The cascades' thresholds, kept while a BoW model decides with its own defaults. */
    std::optional<DecisionOptions> m_cascadeDecision;
    QString m_imagePath;
    ThresholdsPanel* m_thresholds = nullptr;
    StillDetection* m_still = nullptr;
    LiveSession* m_session = nullptr;
    PlotScheduler* m_plots = nullptr;
    qint64 m_paintedAtFrameNs = -1; ///< PaintClock::totalNs() when the last frame was counted
    RecordingControl* m_recording = nullptr;
    RobotFollowing* m_following = nullptr;
    CaptureStateLabel* m_captureState = nullptr;

    NeighbourPlot* m_plot = nullptr;
    EstimatePlot* m_distancePlot = nullptr;
    EstimatePlot* m_offsetPlot = nullptr;
    ImageTablePanel* m_imageTable = nullptr;
    EvaluationPanel* m_evaluation = nullptr;
    TrainCascadePanel* m_train = nullptr;
    QDockWidget* m_trainDock = nullptr;

    FollowPanel* m_followPanel = nullptr;
    RobotConnection* m_robot = nullptr;
};

} // namespace tandem
