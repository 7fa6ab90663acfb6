#include "mainwindow.h"

#include <opencv2/imgcodecs.hpp>

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QFileDialog>
#include <QDir>
#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QScrollArea>
#include <QSettings>
#include <QStackedWidget>
#include <QStatusBar>
#include <QToolBar>
#include <QVBoxLayout>

#include "annotation/datasetdocument.h"
#include "annotationeditor.h"
#include "appsettings.h"
#include "capturestatelabel.h"
#include "cascadespanel.h"
#include "bow/bowkind.h"
#include "detection/detector.h"
#include "detection/detectorfactory.h"
#include "detectionview.h"
#include "estimateplot.h"
#include "evaluationpanel.h"
#include "followpanel.h"
#include "imageconvert.h"
#include "imagetablepanel.h"
#include "livesimulation.h"
#include "livesource.h"
#include "neighbourplot.h"
#include "paintclock.h"
#include "plotscheduler.h"
#include "recordingcontrol.h"
#include "robotconnection.h"
#include "robotfollowing.h"
#include "stilldetection.h"
#include "thresholdspanel.h"
#include "traincascadepanel.h"
#include "video/imagefoldersource.h"
#include "video/replaysource.h"
#include "video/sessionformat.h"

namespace tandem {

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent)
{
    buildUi();
    restoreSettings();
}

MainWindow::~MainWindow()
{
    stopLive();
    m_session->abandonEnding(); // closing the window never waits on a source
}

bool MainWindow::hasRunsEnding() const
{
    return m_session->hasRunsEnding();
}

bool MainWindow::isLive() const
{
    return m_session->isLive();
}

LiveRun* MainWindow::liveRun() const
{
    return m_session->run();
}

void MainWindow::setSimulationOptions(const FollowSimulationOptions& options)
{
    m_session->setSimulationOptions(options);
}

void MainWindow::startLive(LiveRun* run, const QStringList& cascadeNames)
{
    stopLive();
    setCascadeNames(cascadeNames);
    m_still->forget();
    m_plot->setMinNeighbours(decisionOptions().minNeighbours);
    m_plots->restart();
    m_paintedAtFrameNs = -1;
    m_session->start(run);
    m_recording->setAvailable();
}

void MainWindow::liveRunEnded()
{
    m_recording->end();
    stopRobotFollowing();
    m_still->forget(); // a live detection: the still detector must never redecide it
}

bool MainWindow::startSimulation()
{
    if (m_session->simulationOptions().cascadeDir.isEmpty()) {
        return false;
    }
    FollowSimulationOptions options = m_session->simulationOptions();
    options.search = searchOptions();
    options.decision = decisionOptions();
    options.follow = m_followPanel->options();
    QStringList names = wifiCascadeNames();
    if (!m_detector.bowModel.isEmpty() && m_still->detector()) {
        // The follower detects with the window's BoW model; cascades are the world's five.
        options.detector = m_detector;
        names = m_still->detector()->names();
    }
    auto* sim = new LiveSimulation(m_session);
    startLive(sim, names);
    sim->start(options);
    setWindowTitle(tr("Simulated world - Tandem"));
    statusBar()->showMessage(tr("Starting the simulated world..."));
    return true;
}

bool MainWindow::openSource(const QString& input)
{
    if (m_detector.isEmpty() || !m_still->detector()) {
        QMessageBox::warning(this, tr("Open Source"), tr("Load cascades first."));
        return false;
    }
    QStringList names = m_still->detector()->names();
    if (ReplaySource::isSessionFolder(input)) {
        // A recording replays through its own cascades and settings (LiveSource loads them):
        // the Thresholds dock and the table show those.
        QString why;
        const auto recorded = loadSessionSettings(
            QDir(input).filePath(QLatin1String(session::kSettingsFile)), &why);
        if (recorded) {
            m_thresholds->setDecisionOptions(recorded->decision);
            m_thresholds->setSearchOptions(recorded->search);
            names.clear();
            for (const QString& file : recorded->cascadeFiles) {
                names << QFileInfo(file).completeBaseName();
            }
            if (!recorded->bowModel.isEmpty()) {
                names << QFileInfo(recorded->bowModel).completeBaseName();
            }
        } // else the run ends at once with the reason
    }
    LiveSourceOptions options;
    options.input = input;
    options.detector = m_detector;
    options.search = searchOptions();
    options.decision = decisionOptions();
    options.follow = m_session->sourceFollowOptions();
    auto* source = new LiveSource(m_session);
    startLive(source, names);
    source->start(options);
    QSettings().setValue(QString::fromLatin1(appsettings::kLastSource), input);
    setWindowTitle(tr("%1 - Tandem").arg(input));
    statusBar()->showMessage(tr("Opening %1...").arg(input));
    return true;
}

void MainWindow::stopLive()
{
    if (!m_session->run()) {
        return;
    }
    m_recording->end();
    m_followPanel->clearStep();
    m_still->forget();    // a live detection: the still detector must never redecide it
    stopRobotFollowing(); // no camera, no following: the robot stops
    m_session->stop();    // never waits for the run's thread
    m_captureState->hide();
    if (m_still->detector()) {
        setCascadeNames(m_still->detector()->names()); // the still view's cascades again
    }
}

void MainWindow::setCascadeNames(const QStringList& names)
{
    m_cascades->setCascadeNames(names);
    m_plot->setCascadeNames(names);
}

const std::optional<FrameDetection>& MainWindow::lastDetection() const
{
    return m_still->lastDetection();
}

bool MainWindow::isBusy() const
{
    return m_still->isBusy();
}

LiveStats MainWindow::liveStats() const
{
    return m_session->stats();
}

void MainWindow::showLiveFrame(const LiveFrame& frame)
{
    QElapsedTimer timer;
    timer.start();
    const qint64 paintedBeforeNs = PaintClock::totalNs();
    m_still->setImage(frame.image);
    m_view->setImage(toQImage(frame.image));
    m_view->setTrueBox(frame.trueBox);
    m_view->setEstimatedYaw(frame.estimatedYawDeg);
    showDetection(frame.detection);
    m_view->setAgents(frame.agents, frame.leaderId);
    statusBar()->showMessage(m_session->statusLine(frame));
    if (!m_following->isFollowing()) {
        m_followPanel->showStep(frame.step); // else each period of the robot's goes there
    }
    m_plots->addFrame(frame);
    m_plots->redrawDue();
    // The paints are part of the GUI's cost of a frame: done now, inside the measurement. One
    // repaint paints every widget changed (the view, the plots redrawn, the table, the status
    // bar) and sends the window to the screen once.
    m_view->repaint();
    // Paints of the view and the plots that the event loop did since the last frame (an
    // expose, an update() left for later) count too, with this frame.
    const qint64 paintedNs = PaintClock::totalNs();
    const qint64 laterNs = m_paintedAtFrameNs >= 0 ? paintedBeforeNs - m_paintedAtFrameNs : 0;
    m_paintedAtFrameNs = paintedNs;
    m_session->countFrame(double(timer.nsecsElapsed() + laterNs) / 1e6);
}

void MainWindow::buildUi()
{
    setWindowTitle(tr("Tandem"));
    setWindowIcon(QIcon(QStringLiteral(":/icons/tandem.png")));

    m_view = new DetectionView(this);
    m_modes = new QStackedWidget(this);
    m_modes->addWidget(m_view);
    m_editor = new AnnotationEditor(m_modes);
    m_modes->addWidget(m_editor);
    setCentralWidget(m_modes);

    m_cascades = new CascadesPanel(this);
    connect(m_cascades, &CascadesPanel::shownCascadeChanged, this, [this] {
        if (m_still->lastDetection()) {
            m_view->setDetection(*m_still->lastDetection(), m_cascades->shownCascade());
        }
    });
    auto* dock = new QDockWidget(tr("Cascades"), this);
    dock->setObjectName(QStringLiteral("cascadesDock"));
    dock->setWidget(m_cascades);
    addDockWidget(Qt::RightDockWidgetArea, dock);
    m_plot = new NeighbourPlot(this);
    m_plot->setAutoRedraw(false); // the live view redraws it, inside a frame's measured time
    auto* neighbours = new QDockWidget(tr("Neighbours"), this);
    neighbours->setObjectName(QStringLiteral("neighboursDock"));
    neighbours->setWidget(m_plot);
    addDockWidget(Qt::BottomDockWidgetArea, neighbours);
    auto* thresholds = new QDockWidget(tr("Thresholds"), this);
    thresholds->setObjectName(QStringLiteral("thresholdsDock"));
    m_thresholds = new ThresholdsPanel(this);
    connect(m_thresholds, &ThresholdsPanel::decisionChanged, this, &MainWindow::applyThresholds);
    connect(m_thresholds, &ThresholdsPanel::searchChanged, this, &MainWindow::applySearch);
    thresholds->setWidget(m_thresholds);
    addDockWidget(Qt::RightDockWidgetArea, thresholds);
    auto* estimates = new QDockWidget(tr("Estimates"), this);
    estimates->setObjectName(QStringLiteral("estimatesDock"));
    estimates->setWidget(buildEstimates());
    addDockWidget(Qt::BottomDockWidgetArea, estimates);
    splitDockWidget(neighbours, estimates, Qt::Horizontal);
    m_imageTable = new ImageTablePanel(this);
    connect(m_imageTable, &ImageTablePanel::imageActivated, this, &MainWindow::openImage);
    auto* imageTable = new QDockWidget(tr("Image Table"), this);
    imageTable->setObjectName(QStringLiteral("imageTableDock"));
    imageTable->setWidget(m_imageTable);
    addDockWidget(Qt::BottomDockWidgetArea, imageTable);
    tabifyDockWidget(neighbours, imageTable);
    m_evaluation = new EvaluationPanel(this);
    m_evaluation->setSetupProvider([this] {
        SearchOptions search = searchOptions();
        search.tracking = false; // the dock's own check box chooses
        return EvaluationSetup{m_detector, search, decisionOptions()};
    });
    // A frame in error opens in the editor when it shows that dataset, else as the still image.
    connect(m_evaluation, &EvaluationPanel::frameActivated, this,
        [this](int index, const QString& path) {
            if (isAnnotating() && editorShowsEvaluatedDataset()) {
                m_editor->showImage(index);
            } else {
                openImage(path);
            }
        });
    auto* evaluation = new QDockWidget(tr("Evaluation"), this);
    evaluation->setObjectName(QStringLiteral("evaluationDock"));
    evaluation->setWidget(m_evaluation);
    addDockWidget(Qt::BottomDockWidgetArea, evaluation);
    tabifyDockWidget(neighbours, evaluation);
    m_train = new TrainCascadePanel(this);
    connect(m_train, &TrainCascadePanel::loadCascade, this, [this](const QString& cascade) {
        // Into the bank beside the others; a cascade of the same name gives way to it.
        QStringList files;
        const QString name = QFileInfo(cascade).completeBaseName();
        for (const QString& f : std::as_const(m_detector.cascadeFiles)) {
            if (QFileInfo(f).completeBaseName() != name) {
                files << f;
            }
        }
        files << QFileInfo(cascade).absoluteFilePath();
        if (setCascades(files)) {
            statusBar()->showMessage(tr("%1 loaded into the bank").arg(cascade));
        }
    });
    m_trainDock = new QDockWidget(tr("Train Cascade"), this);
    m_trainDock->setObjectName(QStringLiteral("trainDock"));
    // Scrolled: its form must not make the window taller or wider than a laptop's screen.
    auto* trainScroll = new QScrollArea(m_trainDock);
    trainScroll->setWidgetResizable(true);
    trainScroll->setFrameShape(QFrame::NoFrame);
    trainScroll->setWidget(m_train);
    m_trainDock->setWidget(trainScroll);
    addDockWidget(Qt::BottomDockWidgetArea, m_trainDock);
    tabifyDockWidget(neighbours, m_trainDock);
    neighbours->raise();

    m_followPanel = new FollowPanel(this);
    connect(m_followPanel, &FollowPanel::optionsChanged, this, &MainWindow::applyFollow);
    auto* follow = new QDockWidget(tr("Follow"), this);
    follow->setObjectName(QStringLiteral("followDock"));
    follow->setWidget(m_followPanel);
    addDockWidget(Qt::RightDockWidgetArea, follow);
    tabifyDockWidget(thresholds, follow); // the cascade table keeps its room
    thresholds->raise();

    // The window's jobs, each a class of its own: the live run, the still image's detection,
    // the live charts' redraws, recording (robot following comes with the Robot menu below).
    m_session = new LiveSession(m_followPanel, this);
    connect(m_session, &LiveSession::frameReady, this, &MainWindow::showLiveFrame);
    // Several robots: a click on an agent makes it the leader.
    connect(m_view, &DetectionView::agentClicked, m_session, &LiveSession::requestLeader);
    connect(m_session, &LiveSession::ended, this, &MainWindow::liveRunEnded);
    connect(m_session, &LiveSession::statusMessage, this, &MainWindow::showStatus);
    m_still = new StillDetection(m_thresholds, m_session, this);
    connect(m_still, &StillDetection::detected, this, &MainWindow::showDetection);
    connect(m_still, &StillDetection::statusMessage, this, &MainWindow::showStatus);
    m_plots = new PlotScheduler(m_plot, m_distancePlot, m_offsetPlot, this);
    m_recording = new RecordingControl(m_session, this);
    connect(m_recording, &RecordingControl::statusMessage, this, &MainWindow::showStatus);

    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* openImage = file->addAction(tr("&Open Image..."), this, &MainWindow::chooseImage);
    openImage->setShortcut(QKeySequence::Open);
    file->addAction(tr("Open &Images into Table..."), this, &MainWindow::chooseImages)
        ->setToolTip(tr("Several images into the Image Table: every cascade on each"));
    file->addAction(tr("Open Image F&older into Table..."), this, &MainWindow::chooseImageFolder);
    QAction* exportTable = file->addAction(
        tr("&Export Table as CSV..."), m_imageTable, &ImageTablePanel::chooseExportFile);
    exportTable->setEnabled(false);
    connect(m_imageTable, &ImageTablePanel::exportAvailable, exportTable, &QAction::setEnabled);
    file->addAction(tr("Evaluate &Dataset..."), this, [this, evaluation] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Evaluate Dataset"),
            QFileInfo(m_evaluation->datasetPath()).absolutePath(),
            tr("imglab datasets (*.xml);;All files (*)"));
        if (!path.isEmpty()) {
            evaluation->show();
            evaluation->raise();
            m_evaluation->setDataset(path);
        }
    });
    file->addAction(tr("Open Cascade &Folder..."), this, &MainWindow::chooseCascadeFolder);
    file->addAction(tr("Open Cascade &Files..."), this, &MainWindow::chooseCascadeFiles);
    file->addAction(tr("Open Detector &Model..."), this, &MainWindow::chooseDetectorModel)
        ->setToolTip(tr("A SIFT + Bag-of-Words + SVM model (tandem-cli train-bow) instead of "
                        "the cascades"));
    file->addSeparator();
    file->addActions(m_editor->fileActions());
    file->addSeparator();
    file->addAction(m_recording->action());
    file->addAction(tr("Recordings &Folder..."), this, [this] {
        QSettings settings;
        const QString dir = QFileDialog::getExistingDirectory(
            this, tr("Recordings Folder"), appsettings::recordingsDir(settings));
        if (!dir.isEmpty()) {
            settings.setValue(QString::fromLatin1(appsettings::kRecordingsDir), dir);
        }
    });
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    QMenu* sources = menuBar()->addMenu(tr("&Sources"));
    QAction* world
        = sources->addAction(tr("&Simulated World"), this, [this] { startSimulation(); });
    world->setShortcut(QKeySequence(Qt::Key_F5));
    world->setToolTip(tr("The leader circling, the follower following it, live"));
    sources->addAction(openImage);
    buildSourcesMenu(sources);

    QMenu* viewMenu = menuBar()->addMenu(tr("&View"));
    QAction* raw = viewMenu->addAction(tr("&Raw Hits"));
    raw->setCheckable(true);
    raw->setChecked(true);
    raw->setShortcut(QKeySequence(Qt::Key_R));
    connect(raw, &QAction::toggled, m_view, &DetectionView::setShowRawHits);
    QAction* reps = viewMenu->addAction(tr("Re&presentative Windows"));
    reps->setCheckable(true);
    reps->setChecked(true);
    reps->setShortcut(QKeySequence(Qt::Key_B));
    connect(reps, &QAction::toggled, m_view, &DetectionView::setShowRepresentatives);
    viewMenu->addActions(m_view->overlayActions());
    viewMenu->addSeparator();
    viewMenu->addActions(m_view->zoomActions());
    viewMenu->addSeparator();
    viewMenu->addAction(m_editor->modeAction());
    viewMenu->addSeparator();
    viewMenu->addAction(dock->toggleViewAction());
    viewMenu->addAction(thresholds->toggleViewAction());
    viewMenu->addAction(neighbours->toggleViewAction());
    viewMenu->addAction(follow->toggleViewAction());
    viewMenu->addAction(estimates->toggleViewAction());
    viewMenu->addAction(imageTable->toggleViewAction());
    viewMenu->addAction(evaluation->toggleViewAction());
    QAction* pause = viewMenu->addAction(tr("&Pause Plots"));
    pause->setCheckable(true);
    pause->setShortcut(QKeySequence(Qt::Key_P));
    connect(pause, &QAction::toggled, m_plot, &NeighbourPlot::setPaused);
    connect(pause, &QAction::toggled, m_distancePlot, &EstimatePlot::setPaused);
    connect(pause, &QAction::toggled, m_offsetPlot, &EstimatePlot::setPaused);

    m_robot = new RobotConnection(this); // the Robot menu, the Teleoperation dock
    viewMenu->addAction(m_robot->dock()->toggleViewAction());
    m_following = new RobotFollowing(m_robot, m_session, m_followPanel, this);
    connect(m_following, &RobotFollowing::statusMessage, this, &MainWindow::showStatus);
    m_robot->menu()->addSeparator();
    m_robot->menu()->addAction(m_following->action());

    QMenu* toolsMenu = menuBar()->addMenu(tr("T&ools"));
    toolsMenu->addAction(tr("&Train Cascade..."), this, &MainWindow::showTraining);
    viewMenu->addAction(m_trainDock->toggleViewAction());

    QMenu* settingsMenu = menuBar()->addMenu(tr("Se&ttings"));
    QMenu* language = settingsMenu->addMenu(tr("&Language"));
    auto* languages = new QActionGroup(this);
    const QString current
        = QSettings().value(QString::fromLatin1(appsettings::kLanguage)).toString();
    for (const QString& code : appsettings::languages()) {
        QAction* a = language->addAction(appsettings::languageName(code));
        a->setCheckable(true);
        a->setChecked(code == current);
        a->setData(code);
        languages->addAction(a);
        connect(a, &QAction::triggered, this, [this, code] { chooseLanguage(code); });
    }

    menuBar()->addMenu(m_editor->menu());
    // The open dataset into the Evaluation dock: saved first, since the dock reads the file.
    m_editor->menu()->addSeparator();
    m_editor->menu()->addAction(tr("&Evaluate This Dataset"), this, [this, evaluation] {
        DatasetDocument* doc = m_editor->document();
        if (!doc) {
            statusBar()->showMessage(tr("Evaluate: no dataset is open"));
            return;
        }
        QString error;
        if (doc->isModified() && !doc->save(&error)) {
            statusBar()->showMessage(error);
            return;
        }
        evaluation->show();
        evaluation->raise();
        m_evaluation->setDataset(doc->path());
    });
    m_detectionKeys = m_view->overlayActions();
    m_detectionKeys << raw << reps << pause;
    wireEditor();

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About Tandem"), this, &MainWindow::showAbout);

    QToolBar* tools = addToolBar(tr("Main"));
    tools->setObjectName(QStringLiteral("mainToolBar"));
    tools->addAction(world);
    tools->addAction(openImage);
    tools->addAction(raw);
    tools->addAction(reps);
    tools->addAction(m_recording->action());

    auto* readout = new QLabel(this);
    readout->setObjectName(QStringLiteral("pixelReadout"));
    readout->setToolTip(tr("The image pixel under the mouse, its colour and the window there"));
    statusBar()->addPermanentWidget(readout);
    connect(m_view, &DetectionView::pixelHovered, readout,
        [readout](const PixelReadout& r) { readout->setText(DetectionView::describe(r)); });
    // A live source's stall, as its capture sees it: no frame comes, so no frame can say so.
    m_captureState = new CaptureStateLabel(m_session, this);
    statusBar()->addPermanentWidget(m_captureState);
    statusBar()->showMessage(tr("Ready"));
}

SearchOptions MainWindow::searchOptions() const
{
    return m_thresholds->searchOptions();
}

void MainWindow::applySearch()
{
    const SearchOptions o = searchOptions();
    m_session->setSearchOptions(o); // from the next frame
    m_still->applySearch(o);
}

DecisionOptions MainWindow::decisionOptions() const
{
    return m_thresholds->decisionOptions();
}

QSpinBox* MainWindow::minWidthSpin() const
{
    return m_thresholds->minWidthSpin();
}

QDoubleSpinBox* MainWindow::scaleStepSpin() const
{
    return m_thresholds->scaleStepSpin();
}

QSlider* MainWindow::minNeighboursSlider() const
{
    return m_thresholds->minNeighboursSlider();
}

QSlider* MainWindow::minPercentageSlider() const
{
    return m_thresholds->minPercentageSlider();
}

void MainWindow::applyThresholds()
{
    const DecisionOptions o = decisionOptions();
    m_plot->setMinNeighbours(o.minNeighbours);
    if (m_evaluation) {
        m_evaluation->setDecisionOptions(o); // re-decided from its kept votes
    }
    m_session->setDecisionOptions(o); // from the next frame
    m_still->applyDecision(o);
}

bool MainWindow::setCascades(const QStringList& files)
{
    QStringList errors;
    std::unique_ptr<DetectorKind> kind = loadDetectorKind(DetectorSpec::ofCascades(files), &errors);
    if (!errors.isEmpty()) {
        QMessageBox::warning(this, tr("Cascades"),
            tr("Some cascades could not be loaded:\n%1").arg(errors.join(QLatin1Char('\n'))));
    }
    if (!kind) {
        m_detector = {};
        m_cascades->setModelDescription({});
        setCascadeNames({});
        m_still->setDetector(nullptr);
        return false;
    }
    QStringList loaded;
    for (int i = 0; i < kind->size(); ++i) {
        loaded << kind->info(i).path;
    }
    useDetector(std::move(kind), DetectorSpec::ofCascades(loaded));
    return true;
}

bool MainWindow::openDetectorModel(const QString& path)
{
    DetectorSpec spec;
    spec.bowModel = QFileInfo(path).absoluteFilePath();
    QStringList errors;
    std::unique_ptr<DetectorKind> kind = loadDetectorKind(spec, &errors);
    if (!kind) {
        // Told without holding the window up; the detector in use stays.
        auto* box = new QMessageBox(QMessageBox::Warning, tr("Open Detector Model"),
            tr("%1 is not a detector model Tandem can use:\n%2")
                .arg(QDir::toNativeSeparators(path), errors.join(QLatin1Char('\n'))),
            QMessageBox::Ok, this);
        box->setAttribute(Qt::WA_DeleteOnClose);
        box->open();
        statusBar()->showMessage(tr("%1: not loaded").arg(path));
        return false;
    }
    useDetector(std::move(kind), spec);
    statusBar()->showMessage(tr("Detecting with the BoW model %1").arg(path));
    return true;
}

void MainWindow::useDetector(std::unique_ptr<DetectorKind> kind, const DetectorSpec& spec)
{
    const bool wasBow = !m_detector.bowModel.isEmpty();
    const bool bow = !spec.bowModel.isEmpty();
    if (bow != wasBow && !m_detector.isEmpty()) {
        stopLive(); // another kind, other thresholds: the live run's detector would not fit
    }
    m_detector = spec;
    // The still detection of the last detector must not be re-decided by this one; while the
    // thresholds change below, no detector runs.
    m_still->forget();
    m_still->setDetector(nullptr);
    if (const auto* bowKind = dynamic_cast<const BowKind*>(kind.get())) {
        const BowModel& model = bowKind->scanner().model();
        if (!wasBow) {
            m_cascadeDecision = decisionOptions(); // given back with the cascades
            m_thresholds->setDecisionOptions(spec.defaultDecision());
        }
        m_thresholds->setScoreThresholdMode(bowKind->scoreThreshold());
        m_cascades->setModelDescription(
            tr("BoW model %1\nSHA-256 %2\n%3 visual words, window %4x%5, SVM threshold %6")
                .arg(QDir::toNativeSeparators(spec.bowModel), fileSha256(spec.bowModel))
                .arg(model.vocabularySize())
                .arg(model.geometry.window.width)
                .arg(model.geometry.window.height)
                .arg(bowKind->scoreThreshold(), 0, 'f', 2));
    } else {
        m_thresholds->setScoreThresholdMode(std::nullopt);
        m_cascades->setModelDescription({});
        if (!bow && wasBow && m_cascadeDecision) {
            m_thresholds->setDecisionOptions(*m_cascadeDecision);
            m_cascadeDecision.reset();
        }
    }
    setCascadeNames(kind->names());
    SearchOptions search = searchOptions();
    search.tracking = false; // still images: every run is an acquisition
    m_still->setDetector(std::make_shared<Detector>(std::move(kind), search, decisionOptions()));
    m_still->run();
}

void MainWindow::chooseDetectorModel()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Open Detector Model"),
        QFileInfo(m_detector.bowModel).absolutePath(),
        tr("BoW models (*.yml *.yaml);;All files (*)"));
    if (!path.isEmpty()) {
        openDetectorModel(path);
    }
}

bool MainWindow::openImage(const QString& path)
{
    stopLive();
    cv::Mat image = cv::imread(QFile::encodeName(path).toStdString(), cv::IMREAD_COLOR);
    if (image.empty()) {
        QMessageBox::warning(
            this, tr("Open Image"), tr("'%1' is not an image Tandem can read.").arg(path));
        return false;
    }
    m_still->setImage(image);
    m_imagePath = path;
    m_still->forget();
    m_view->setImage(toQImage(image));
    m_view->fitToWindow(); // a new picture is shown whole
    setWindowTitle(tr("%1 - Tandem").arg(QFileInfo(path).fileName()));
    m_still->run();
    return true;
}

void MainWindow::chooseImage()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Open Image"),
        QFileInfo(m_imagePath).absolutePath(),
        tr("Images (*.png *.jpg *.jpeg *.bmp *.tif *.tiff *.pgm *.ppm *.webp)"));
    if (!path.isEmpty()) {
        openImage(path);
    }
}

QWidget* MainWindow::buildEstimates()
{
    auto* panel = new QWidget(this);
    auto* layout = new QVBoxLayout(panel);
    layout->setContentsMargins(0, 0, 0, 0);
    m_distancePlot = new EstimatePlot(panel);
    m_distancePlot->setQuantity(tr("Distance"), tr("cm"));
    m_offsetPlot = new EstimatePlot(panel);
    m_offsetPlot->setQuantity(tr("Offset"), tr("cm"));
    for (EstimatePlot* p : {m_distancePlot, m_offsetPlot}) {
        p->setAutoRedraw(false); // the live view redraws them with the neighbour plot
        layout->addWidget(p, 1);
    }
    return panel;
}

bool MainWindow::openImages(const QStringList& paths)
{
    if (m_detector.isEmpty() || paths.isEmpty()) {
        return false;
    }
    SearchOptions search = searchOptions(); // as the still view searches
    search.tracking = false;
    m_imageTable->run(m_detector, paths, search, decisionOptions());
    if (auto* dock = qobject_cast<QDockWidget*>(m_imageTable->parentWidget())) {
        dock->show();
        dock->raise();
    }
    return true;
}

void MainWindow::chooseImages()
{
    const QStringList paths = QFileDialog::getOpenFileNames(this, tr("Open Images"),
        QFileInfo(m_imagePath).absolutePath(),
        tr("Images (*.png *.jpg *.jpeg *.bmp *.tif *.tiff *.pgm *.ppm *.webp)"));
    if (!paths.isEmpty() && !openImages(paths)) {
        QMessageBox::warning(this, tr("Open Images"), tr("Open the cascades first."));
    }
}

void MainWindow::chooseImageFolder()
{
    const QString dir = QFileDialog::getExistingDirectory(
        this, tr("Open Image Folder"), QFileInfo(m_imagePath).absolutePath());
    if (dir.isEmpty()) {
        return;
    }
    QString error;
    const auto source = ImageFolderSource::fromDirectory(dir, &error);
    if (!source) {
        QMessageBox::warning(this, tr("Open Image Folder"), error);
    } else if (!openImages(source->files())) {
        QMessageBox::warning(this, tr("Open Image Folder"), tr("Open the cascades first."));
    }
}

void MainWindow::chooseCascadeFolder()
{
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Open Cascade Folder"));
    if (dir.isEmpty()) {
        return;
    }
    QStringList errors;
    const std::unique_ptr<DetectorKind> probe
        = loadDetectorKind(DetectorSpec::ofCascades({}, dir), &errors);
    if (!probe) {
        QMessageBox::warning(this, tr("Cascades"), errors.join(QLatin1Char('\n')));
        return;
    }
    QStringList files;
    for (int i = 0; i < probe->size(); ++i) {
        files << probe->info(i).path;
    }
    setCascades(files);
}

void MainWindow::chooseCascadeFiles()
{
    const QStringList files = QFileDialog::getOpenFileNames(
        this, tr("Open Cascade Files"), QString(), tr("OpenCV cascades (*.xml)"));
    if (!files.isEmpty()) {
        setCascades(files);
    }
}

void MainWindow::showDetection(const FrameDetection& detection)
{
    m_still->keep(detection);
    m_view->setDetection(detection, m_cascades->shownCascade());
    m_cascades->showDetection(detection, decisionOptions());
    if (!isLive()) {
        statusBar()->showMessage(m_detector.bowModel.isEmpty()
                ? tr("%1 cascades, detection %2 ms")
                      .arg(detection.cascades.size())
                      .arg(detection.detectMs, 0, 'f', 1)
                : tr("BoW model, detection %1 ms").arg(detection.detectMs, 0, 'f', 1));
    }
    Q_EMIT detectionShown();
}

void MainWindow::buildSourcesMenu(QMenu* menu)
{
    const auto add = [this, menu](const QString& text, const QString& kind, const QString& tip) {
        QAction* a = menu->addAction(text, this, [this, kind] { chooseSource(kind); });
        a->setToolTip(tip);
        return a;
    };
    add(tr("Image &Folder..."), QStringLiteral("folder"),
        tr("The images of a folder, in name order, a few a second"));
    add(tr("&Video File..."), QStringLiteral("video"), tr("A video file, at its own pace"));
    add(tr("&Camera..."), QStringLiteral("camera"), tr("A camera device (Video4Linux)"));
    add(tr("&MJPEG Stream..."), QStringLiteral("stream"),
        tr("An MJPEG stream over HTTP, e.g. a Wifibot's camera"));
    add(tr("&Replay Recording..."), QStringLiteral("replay"),
        tr("A session folder recorded with Record or tandem-cli follow --record"));
    menu->addSeparator();
    QAction* stop = menu->addAction(tr("S&top"), this, [this] {
        stopLive();
        statusBar()->showMessage(tr("Stopped"));
    });
    stop->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_F5));
}

void MainWindow::chooseSource(const QString& kind)
{
    QSettings settings;
    const QString last = settings.value(QString::fromLatin1(appsettings::kLastSource)).toString();
    QString input;
    if (kind == QLatin1String("folder") || kind == QLatin1String("replay")) {
        const QString start = kind == QLatin1String("replay") ? appsettings::recordingsDir(settings)
                                                              : QFileInfo(last).absolutePath();
        input = QFileDialog::getExistingDirectory(this,
            kind == QLatin1String("replay") ? tr("Replay Recording") : tr("Image Folder"), start);
        if (!input.isEmpty() && kind == QLatin1String("replay")
            && !ReplaySource::isSessionFolder(input)) {
            QMessageBox::warning(this, tr("Replay Recording"),
                tr("'%1' holds no recording (no telemetry.csv).").arg(input));
            return;
        }
    } else if (kind == QLatin1String("video")) {
        input = QFileDialog::getOpenFileName(this, tr("Video File"), QFileInfo(last).absolutePath(),
            tr("Videos (*.avi *.mp4 *.mkv *.mov *.mjpeg *.webm);;All files (*)"));
    } else if (kind == QLatin1String("camera")) {
        bool ok = false;
        const int device = QInputDialog::getInt(
            this, tr("Camera"), tr("Camera device number (/dev/videoN):"), 0, 0, 63, 1, &ok);
        if (ok) {
            input = QStringLiteral("camera:%1").arg(device);
        }
    } else if (kind == QLatin1String("stream")) {
        const QString fallback = last.contains(QLatin1String("://"))
            ? last
            : QStringLiteral("http://192.168.1.106:8080/?action=stream");
        input = QInputDialog::getText(this, tr("MJPEG Stream"),
            tr("Stream URL (a Wifibot's camera: http://ROBOT:8080/?action=stream):"),
            QLineEdit::Normal, fallback)
                    .trimmed();
    }
    if (!input.isEmpty()) {
        openSource(input);
    }
}

void MainWindow::setSourceCalibration(const DistanceCalibration& calibration)
{
    m_session->setSourceCalibration(calibration);
}

bool MainWindow::startRobotFollowing()
{
    return m_following->start();
}

void MainWindow::stopRobotFollowing()
{
    m_following->stop();
}

RobotFollower* MainWindow::robotFollower() const
{
    return m_following->follower();
}

void MainWindow::applyFollow()
{
    m_session->applyFollow();
    m_following->applyFollow();
}

QString MainWindow::startRecording(const QString& parentDir)
{
    return m_recording->start(parentDir);
}

bool MainWindow::recordInto(const QString& dir, QString* error)
{
    return m_recording->recordInto(dir, error);
}

bool MainWindow::stopRecording()
{
    return m_recording->stop();
}

void MainWindow::showStatus(const QString& message)
{
    statusBar()->showMessage(message);
}

void MainWindow::restoreSettings()
{
    const QSettings s;
    const DecisionOptions d = appsettings::loadDecision(s);
    m_thresholds->setDecisionOptions(d);
    m_thresholds->setSearchOptions(appsettings::loadSearch(s));
    m_followPanel->setOptions(appsettings::loadFollow(s, m_followPanel->options()));
    restoreGeometry(s.value(QString::fromLatin1(appsettings::kGeometry)).toByteArray());
    restoreState(s.value(QString::fromLatin1(appsettings::kState)).toByteArray());
}

void MainWindow::saveSettings() const
{
    QSettings s;
    s.setValue(QString::fromLatin1(appsettings::kGeometry), saveGeometry());
    s.setValue(QString::fromLatin1(appsettings::kState), saveState());
    appsettings::saveDecision(s, decisionOptions());
    appsettings::saveSearch(s, searchOptions());
    appsettings::saveFollow(s, m_followPanel->options());
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (!m_editor->maybeClose()) {
        event->ignore(); // unsaved edits, and the user chose to stay
        return;
    }
    setAnnotating(false); // the live docks the editor hid are saved as the user had them
    stopLive();           // the recording is closed, nothing left running
    saveSettings();
    QMainWindow::closeEvent(event);
}

void MainWindow::chooseLanguage(const QString& code)
{
    QSettings().setValue(QString::fromLatin1(appsettings::kLanguage), code);
    QMessageBox::information(this, tr("Language"),
        tr("Tandem will speak %1 from its next start.").arg(appsettings::languageName(code)));
}

void MainWindow::showAbout()
{
    QMessageBox::about(this, tr("About Tandem"),
        tr("<h3>Tandem %1</h3><p>A workbench for visual leader-follower tracking of mobile "
           "robots: five Haar cascades, distance and offset, extended Kalman filters and "
           "following.</p>")
            .arg(QCoreApplication::applicationVersion()));
}

// --- the annotation editor ------------------------------------------------------------------

bool MainWindow::editorShowsEvaluatedDataset() const
{
    const DatasetDocument* doc = m_editor->document();
    return doc && m_evaluation->evaluation()
        && QFileInfo(doc->path()).absoluteFilePath()
        == QFileInfo(m_evaluation->datasetPath()).absoluteFilePath();
}

void MainWindow::wireEditor()
{
    // `n` in the editor: the next frame in error at the sliders' thresholds, from the dock.
    m_editor->setNextErrorProvider([this](int from) -> std::optional<int> {
        if (!editorShowsEvaluatedDataset()) {
            return std::nullopt;
        }
        return m_evaluation->score().nextError(from);
    });
    m_editor->setDetectorSetup([this] {
        return AnnotationEditor::DetectorSetup{m_detector, searchOptions(), decisionOptions()};
    });
    connect(m_editor, &AnnotationEditor::modeRequested, this, &MainWindow::setAnnotating);
    connect(m_editor, &AnnotationEditor::datasetOpened, this, [this] { setAnnotating(true); });
    connect(m_editor, &AnnotationEditor::datasetClosed, this, [this] { setAnnotating(false); });
    connect(m_editor, &AnnotationEditor::statusMessage, this,
        [this](const QString& message) { statusBar()->showMessage(message); });
    connect(m_editor, &AnnotationEditor::titleChanged, this,
        [this](const QString& name, bool modified) {
            if (isAnnotating()) {
                setWindowTitle(
                    name.isEmpty() ? tr("Annotation - Tandem") : tr("%1[*] - Tandem").arg(name));
                setWindowModified(modified);
            }
        });
}

void MainWindow::showTraining()
{
    if (DatasetDocument* doc = m_editor->document()) {
        QString error;
        if (doc->isModified() && !doc->save(&error)) {
            statusBar()->showMessage(error); // the dock reads the file: it must be on disk
        } else {
            m_train->setDataset(doc->path());
        }
    } else if (m_train->datasetPath().isEmpty() && !m_evaluation->datasetPath().isEmpty()) {
        m_train->setDataset(m_evaluation->datasetPath());
    }
    m_trainDock->show();
    m_trainDock->raise();
}

bool MainWindow::isAnnotating() const
{
    return m_modes->currentWidget() == m_editor;
}

void MainWindow::setAnnotating(bool on)
{
    if (on) {
        stopLive(); // nothing runs behind the editor
    }
    if (on != isAnnotating()) {
        // The live run's docks make room for the frames; they come back with the detection view.
        if (on) {
            m_liveDocksHidden.clear();
            for (auto* dock : findChildren<QDockWidget*>()) {
                static const QStringList live{QStringLiteral("neighboursDock"),
                    QStringLiteral("estimatesDock"), QStringLiteral("imageTableDock"),
                    QStringLiteral("teleopDock")};
                if (live.contains(dock->objectName()) && dock->isVisible()) {
                    dock->hide();
                    m_liveDocksHidden << dock;
                }
            }
        } else {
            for (QDockWidget* dock : std::as_const(m_liveDocksHidden)) {
                dock->show();
            }
            m_liveDocksHidden.clear();
        }
    }
    m_modes->setCurrentWidget(on ? static_cast<QWidget*>(m_editor) : m_view);
    for (QAction* a : m_detectionKeys) {
        a->setEnabled(!on); // their single keys are the editor's there
    }
    m_editor->setActive(on);
    if (on) {
        const DatasetDocument* doc = m_editor->document();
        setWindowTitle(doc ? tr("%1[*] - Tandem").arg(QFileInfo(doc->path()).fileName())
                           : tr("Annotation - Tandem"));
        setWindowModified(doc && doc->isModified());
    } else {
        setWindowModified(false);
        setWindowTitle(m_imagePath.isEmpty()
                ? tr("Tandem")
                : tr("%1 - Tandem").arg(QFileInfo(m_imagePath).fileName()));
    }
}

bool MainWindow::openDataset(const QString& path, const QString& imagesDir)
{
    QString error;
    if (!m_editor->openOrCreate(path, imagesDir, &error)) {
        if (!error.isEmpty()) {
            QMessageBox::warning(this, tr("Open Dataset"), error);
        }
        return false;
    }
    setAnnotating(true);
    return true;
}

} // namespace tandem
