#include "mainwindow.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgcodecs.hpp>

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QPointer>
#include <QSettings>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTableWidget>
#include <QThreadPool>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>

#include "annotation/datasetdocument.h"
#include "annotationeditor.h"
#include "appsettings.h"
#include "decisiontext.h"
#include "evaluationpanel.h"
#include "detection/detector.h"
#include "estimation/orderstatistics.h"
#include "followpanel.h"
#include "video/imagefoldersource.h"
#include "livesimulation.h"
#include "livesource.h"
#include "video/replaysource.h"
#include "workerguard.h"
#include "detectionview.h"
#include "estimateplot.h"
#include "imagetablepanel.h"
#include "imageconvert.h"
#include "neighbourplot.h"
#include "robotconnection.h"
#include "robotfollower.h"
#include "teleoppanel.h"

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
    // A run whose thread is still held by its source (a stalled stream) is let go rather than
    // waited for: closing the window never waits on a source.
    for (LiveRun* run : findChildren<LiveRun*>()) {
        if (!run->hasEnded()) {
            run->abandon();
        }
    }
}

void MainWindow::showCaptureState()
{
    const auto* source = qobject_cast<LiveSource*>(m_live);
    const std::optional<CaptureStatus> status
        = source ? source->captureStatus() : std::optional<CaptureStatus>();
    if (!status || status->state != CaptureState::Stalled) {
        m_captureLabel->hide();
        return;
    }
    m_captureLabel->setText(
        tr("camera stalled %1 s").arg(status->msSinceLastFrame / 1000.0, 0, 'f', 1));
    m_captureLabel->show();
}

bool MainWindow::hasRunsEnding() const
{
    const QList<LiveRun*> runs = findChildren<LiveRun*>();
    return std::any_of(runs.begin(), runs.end(), [](const LiveRun* r) { return !r->hasEnded(); });
}

bool MainWindow::isLive() const
{
    return m_live && m_live->isRunning();
}

void MainWindow::setSimulationOptions(const FollowSimulationOptions& options)
{
    m_liveOptions = options;
    // The calibration and tuning come with the world; set point, gains and filter are the
    // user's (saved).
    m_followPanel->setOptions(m_followPanel->applyTo(options.follow));
}

void MainWindow::startLive(LiveRun* run, const QStringList& cascadeNames)
{
    stopLive();
    setCascadeNames(cascadeNames);
    m_guiMs.clear();
    m_framesShown = 0;
    m_last.reset();
    m_plot->setMinNeighbours(decisionOptions().minNeighbours);
    m_distancePlot->clear();
    m_offsetPlot->clear();
    m_plotRedrawn.start();
    m_live = run;
    connect(run, &LiveRun::frameReady, this, &MainWindow::showLiveFrame);
    connect(run, &LiveRun::finished, this, [this, run] {
        if (run != m_live) {
            return;
        }
        if (m_recordAction->isChecked()) {
            m_recordAction->setChecked(false); // closes the recording and says where it is
        }
        m_recordAction->setEnabled(false); // nothing left to record
        stopRobotFollowing();
        m_last.reset(); // a live detection: the still detector must never redecide it
        const QString why = run->errorString();
        if (why.isEmpty()) {
            statusBar()->showMessage(tr("%1 ended").arg(run->description()));
        } else {
            statusBar()->showMessage(tr("%1 stopped: %2").arg(run->description(), why));
            // Not modal: the window goes on (and a test or a long run is not held up).
            auto* box = new QMessageBox(QMessageBox::Warning, tr("Live"),
                tr("%1 stopped:\n%2").arg(run->description(), why), QMessageBox::Ok, this);
            box->setAttribute(Qt::WA_DeleteOnClose);
            box->open();
        }
    });
    m_liveStartedMs = QDateTime::currentMSecsSinceEpoch();
    m_recordAction->setEnabled(true);
}

bool MainWindow::startSimulation()
{
    if (m_liveOptions.cascadeDir.isEmpty()) {
        return false;
    }
    FollowSimulationOptions options = m_liveOptions;
    options.search = searchOptions();
    options.decision = decisionOptions();
    options.follow = m_followPanel->options();
    auto* sim = new LiveSimulation(this);
    startLive(sim, wifiCascadeNames());
    sim->start(options);
    setWindowTitle(tr("Simulated world - Tandem"));
    statusBar()->showMessage(tr("Starting the simulated world..."));
    return true;
}

bool MainWindow::openSource(const QString& input)
{
    if (m_cascadeFiles.isEmpty() || !m_detector) {
        QMessageBox::warning(this, tr("Open Source"), tr("Load cascades first."));
        return false;
    }
    LiveSourceOptions options;
    options.input = input;
    options.cascadeFiles = m_cascadeFiles;
    options.search = searchOptions();
    options.decision = decisionOptions();
    options.follow = sourceFollowOptions();
    auto* source = new LiveSource(this);
    startLive(source, m_detector->names());
    source->start(options);
    QSettings().setValue(QString::fromLatin1(appsettings::kLastSource), input);
    setWindowTitle(tr("%1 - Tandem").arg(input));
    statusBar()->showMessage(tr("Opening %1...").arg(input));
    return true;
}

void MainWindow::stopLive()
{
    if (!m_live) {
        return;
    }
    if (m_recordAction->isChecked()) {
        m_recordAction->setChecked(false);
    }
    m_recordAction->setEnabled(false);
    m_followPanel->clearStep();
    m_last.reset();       // a live detection: the still detector must never redecide it
    stopRobotFollowing(); // no camera, no following: the robot stops
    // Never waits for the run's thread: it ends on its own and the run goes when it has.
    LiveRun* run = m_live;
    m_live = nullptr;
    run->requestStop();
    // A frame it queued before stopping must not reach the window any more.
    disconnect(run, nullptr, this, nullptr);
    if (run->hasEnded()) {
        run->deleteLater();
    } else {
        connect(run, &LiveRun::finished, run, &QObject::deleteLater);
    }
    m_captureLabel->hide();
    if (m_detector) {
        setCascadeNames(m_detector->names()); // the still view's cascades again
    }
}

void MainWindow::setCascadeNames(const QStringList& names)
{
    m_cascadeNames = names;
    m_cascadeFilter->blockSignals(true);
    m_cascadeFilter->clear();
    m_cascadeFilter->addItem(tr("All cascades"));
    m_cascadeFilter->addItems(names);
    m_cascadeFilter->blockSignals(false);
    m_plot->setCascadeNames(names);
}

LiveStats MainWindow::liveStats() const
{
    LiveStats s;
    s.frames = m_framesShown;
    if (m_live) {
        s.dropped = m_live->dropped();
        s.detectMsP50 = quantile(m_live->detectMs(), 0.5);
    }
    s.guiMsP95 = quantile(m_guiMs, 0.95);
    return s;
}

void MainWindow::showLiveFrame(const LiveFrame& frame)
{
    QElapsedTimer timer;
    timer.start();
    m_image = frame.image;
    m_view->setImage(toQImage(frame.image));
    m_view->setTrueBox(frame.trueBox);
    m_view->setEstimatedYaw(frame.estimatedYawDeg);
    showDetection(frame.detection);
    const FollowStep& f = frame.step;
    const auto cm = [](const std::optional<double>& v) {
        return v ? QString::number(*v, 'f', 0) : QStringLiteral("-");
    };
    const auto truth = [&frame](double v) {
        return frame.hasTruth ? QString::number(v, 'f', 0) : QStringLiteral("-");
    };
    const double seconds
        = std::max(1e-3, (QDateTime::currentMSecsSinceEpoch() - m_liveStartedMs) / 1000.0);
    statusBar()->showMessage(
        tr("t %1 s | distance true %2, raw %3, EKF %4 cm | offset true %5, EKF %6 cm | yaw true "
           "%7°, seen %8° | %9 fps, detection %10 ms, %11 dropped%12")
            .arg(frame.tS, 0, 'f', 1)
            .arg(truth(frame.trueDistanceCm))
            .arg(cm(f.rawDistanceCm))
            .arg(f.ekfDistanceCm, 0, 'f', 0)
            .arg(truth(frame.trueOffsetCm))
            .arg(f.ekfOffsetCm, 0, 'f', 0)
            .arg(truth(frame.trueYawDeg))
            .arg(cm(frame.estimatedYawDeg))
            .arg(m_framesShown / seconds, 0, 'f', 1)
            .arg(frame.detection.detectMs, 0, 'f', 1)
            .arg(m_live ? m_live->dropped() : 0)
            .arg(m_live && m_live->isRecording() ? tr(" | recording") : QString()));
    if (!m_follower->isFollowing()) {
        m_followPanel->showStep(f); // else each period of the robot's goes there
    }
    std::vector<int> neighbours;
    for (const CascadeDetection& c : frame.detection.cascades) {
        neighbours.push_back(c.neighbours);
    }
    m_plot->addFrame(
        frame.tS, neighbours, frame.detection.decision.selected, frame.detection.decision.hit);
    const auto known
        = [&frame](double v) { return frame.hasTruth ? std::optional<double>(v) : std::nullopt; };
    m_distancePlot->addFrame(frame.tS, f.rawDistanceCm, f.medianDistanceCm, f.ekfDistanceCm,
        known(frame.trueDistanceCm));
    m_offsetPlot->addFrame(
        frame.tS, f.rawOffsetCm, f.medianOffsetCm, f.ekfOffsetCm, known(frame.trueOffsetCm));
    // The paints are part of the GUI's cost of a frame: do them now, inside the measurement.
    // The plots are redrawn in batches of about 200 ms, one chart a frame: at 15 fps the
    // three charts of a batch take three frames, and no frame pays for two.
    m_view->repaint();
    // Frames 200 ms or more apart (stills, a slow source): the whole batch at once.
    const bool slow = m_sinceLastFrame.isValid() && m_sinceLastFrame.elapsed() >= 200;
    m_sinceLastFrame.restart();
    if (m_plot->isPaused()) {
        m_plotsDue.clear(); // paused: not even the rest of a batch begun before
    } else if (m_plotsDue.empty() && m_plotRedrawn.elapsed() >= 200) {
        m_plotsDue = {0, 1, 2};
        m_plotRedrawn.restart();
    }
    bool drawn = false;
    while (!m_plotsDue.empty() && (!drawn || slow)) {
        const int which = m_plotsDue.front();
        m_plotsDue.erase(m_plotsDue.begin());
        if (which == 0) {
            if (m_plot->isVisible()) { // a hidden dock: nothing to draw
                m_plot->redraw();
                m_plot->paintNow();
                drawn = true;
            }
            continue;
        }
        EstimatePlot* p = which == 1 ? m_distancePlot : m_offsetPlot;
        if (p->isVisible()) {
            p->redraw();
            p->paintNow();
            drawn = true;
        }
    }
    ++m_framesShown;
    if (m_guiMs.size() >= 20000) {
        m_guiMs.erase(m_guiMs.begin(), m_guiMs.begin() + 10000); // the last 10-20 minutes
    }
    m_guiMs.push_back(double(timer.nsecsElapsed()) / 1e6);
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

    auto* panel = new QWidget(this);
    auto* layout = new QVBoxLayout(panel);
    m_cascadeFilter = new QComboBox(panel);
    m_cascadeFilter->setToolTip(tr("Draw the windows of one cascade or of all"));
    connect(m_cascadeFilter, &QComboBox::currentIndexChanged, this, [this] {
        if (m_last) {
            m_view->setDetection(*m_last, m_cascadeFilter->currentIndex() - 1);
        }
    });
    m_table = new QTableWidget(0, 4, panel);
    m_table->setHorizontalHeaderLabels(
        {tr("Cascade"), tr("Raw hits"), tr("Neighbours"), tr("Representative")});
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->verticalHeader()->hide();
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_decisionLabel = new QLabel(panel);
    m_decisionLabel->setWordWrap(true);
    layout->addWidget(new QLabel(tr("Show:"), panel));
    layout->addWidget(m_cascadeFilter);
    layout->addWidget(m_table, 1);
    layout->addWidget(m_decisionLabel);
    panel->setMinimumWidth(480);
    auto* dock = new QDockWidget(tr("Cascades"), this);
    dock->setObjectName(QStringLiteral("cascadesDock"));
    dock->setWidget(panel);
    addDockWidget(Qt::RightDockWidgetArea, dock);
    m_plot = new NeighbourPlot(this);
    m_plot->setAutoRedraw(false); // the live view redraws it, inside a frame's measured time
    auto* neighbours = new QDockWidget(tr("Neighbours"), this);
    neighbours->setObjectName(QStringLiteral("neighboursDock"));
    neighbours->setWidget(m_plot);
    addDockWidget(Qt::BottomDockWidgetArea, neighbours);
    auto* thresholds = new QDockWidget(tr("Thresholds"), this);
    thresholds->setObjectName(QStringLiteral("thresholdsDock"));
    thresholds->setWidget(buildThresholds());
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
        return EvaluationSetup{m_cascadeFiles, search, decisionOptions()};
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
    neighbours->raise();

    m_followPanel = new FollowPanel(this);
    connect(m_followPanel, &FollowPanel::optionsChanged, this, &MainWindow::applyFollow);
    auto* follow = new QDockWidget(tr("Follow"), this);
    follow->setObjectName(QStringLiteral("followDock"));
    follow->setWidget(m_followPanel);
    addDockWidget(Qt::RightDockWidgetArea, follow);
    tabifyDockWidget(thresholds, follow); // the cascade table keeps its room
    thresholds->raise();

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
    file->addSeparator();
    file->addActions(m_editor->fileActions());
    file->addSeparator();
    m_recordAction = file->addAction(tr("&Record"));
    m_recordAction->setCheckable(true);
    m_recordAction->setEnabled(false);
    m_recordAction->setShortcut(QKeySequence(Qt::Key_F9));
    m_recordAction->setIcon(QIcon(QStringLiteral(":/icons/record.png")));
    m_recordAction->setToolTip(
        tr("Record the live run as a session folder (frames, telemetry, settings) to replay"));
    connect(m_recordAction, &QAction::toggled, this, &MainWindow::toggleRecording);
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
    m_follower = new RobotFollower(this);
    m_follower->setYield([this] { return m_robot->panel() && m_robot->panel()->isDriving(); });
    connect(m_follower, &RobotFollower::stepped, m_followPanel, &FollowPanel::showStep);
    m_robot->menu()->addSeparator();
    m_followRobotAction = m_robot->menu()->addAction(tr("&Follow with the Robot"));
    m_followRobotAction->setCheckable(true);
    m_followRobotAction->setShortcut(QKeySequence(Qt::Key_F6));
    m_followRobotAction->setToolTip(tr("The connected Wifibot follows the leader its camera "
                                       "(the live source) sees, with the Follow dock's settings"));
    connect(m_followRobotAction, &QAction::toggled, this, [this](bool on) {
        if (on && !startRobotFollowing()) {
            const QSignalBlocker block(m_followRobotAction);
            m_followRobotAction->setChecked(false);
        } else if (!on) {
            stopRobotFollowing();
        }
    });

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
    tools->addAction(m_recordAction);

    auto* readout = new QLabel(this);
    readout->setObjectName(QStringLiteral("pixelReadout"));
    readout->setToolTip(tr("The image pixel under the mouse, its colour and the window there"));
    statusBar()->addPermanentWidget(readout);
    connect(m_view, &DetectionView::pixelHovered, readout,
        [readout](const PixelReadout& r) { readout->setText(DetectionView::describe(r)); });
    // A live source's stall, as its capture sees it: no frame comes, so no frame can say so.
    m_captureLabel = new QLabel(this);
    m_captureLabel->setObjectName(QStringLiteral("captureState"));
    m_captureLabel->setStyleSheet(QStringLiteral("color: #c00000; font-weight: bold"));
    m_captureLabel->hide();
    statusBar()->addPermanentWidget(m_captureLabel);
    auto* captureWatch = new QTimer(this);
    captureWatch->setInterval(200);
    connect(captureWatch, &QTimer::timeout, this, &MainWindow::showCaptureState);
    captureWatch->start();
    statusBar()->showMessage(tr("Ready"));
}

QWidget* MainWindow::buildThresholds()
{
    auto* panel = new QWidget(this);
    auto* form = new QFormLayout(panel);
    const DecisionOptions defaults;
    // A slider and a spin box that move together.
    const auto pair
        = [&](int lo, int hi, int value, const QString& tip, QSlider** slider, QSpinBox** spin) {
              auto* row = new QWidget(panel);
              auto* layout = new QHBoxLayout(row);
              layout->setContentsMargins(0, 0, 0, 0);
              *slider = new QSlider(Qt::Horizontal, row);
              *spin = new QSpinBox(row);
              for (auto* w : {static_cast<QWidget*>(*slider), static_cast<QWidget*>(*spin)}) {
                  w->setToolTip(tip);
              }
              (*slider)->setRange(lo, hi);
              (*spin)->setRange(lo, hi);
              (*slider)->setValue(value);
              (*spin)->setValue(value);
              connect(*slider, &QSlider::valueChanged, *spin, &QSpinBox::setValue);
              connect(*spin, &QSpinBox::valueChanged, *slider, &QSlider::setValue);
              connect(*spin, &QSpinBox::valueChanged, this, &MainWindow::applyThresholds);
              layout->addWidget(*slider, 1);
              layout->addWidget(*spin);
              return row;
          };
    form->addRow(tr("Min neighbours"),
        pair(0, 200, defaults.minNeighbours,
            tr("A cascade detects when its neighbours are more than this"), &m_minNeighboursSlider,
            &m_minNeighboursSpin));
    form->addRow(tr("Min percentage"),
        pair(0, 100, int(defaults.minPercentage),
            tr("Share of the recent frames in which the cascade must have been the candidate"),
            &m_minPercentageSlider, &m_minPercentageSpin));
    m_historySpin = new QSpinBox(panel);
    m_historySpin->setRange(1, 100);
    m_historySpin->setValue(defaults.historyLength);
    m_historySpin->setToolTip(tr("How many recent frames the percentage looks at"));
    connect(m_historySpin, &QSpinBox::valueChanged, this, &MainWindow::applyThresholds);
    form->addRow(tr("History (frames)"), m_historySpin);

    // How the cascades search: a new detection (live from the next frame, a still image at once).
    const SearchOptions search;
    const auto doublePair = [&](double lo, double hi, int decimals, double value,
                                const QString& tip, QDoubleSpinBox** spin) {
        auto* row = new QWidget(panel);
        auto* layout = new QHBoxLayout(row);
        layout->setContentsMargins(0, 0, 0, 0);
        auto* slider = new QSlider(Qt::Horizontal, row);
        *spin = new QDoubleSpinBox(row);
        const double unit = std::pow(10.0, decimals);
        slider->setRange(int(std::lround(lo * unit)), int(std::lround(hi * unit)));
        (*spin)->setRange(lo, hi);
        (*spin)->setDecimals(decimals);
        (*spin)->setSingleStep(1.0 / unit);
        (*spin)->setValue(value);
        slider->setValue(int(std::lround(value * unit)));
        slider->setToolTip(tip);
        (*spin)->setToolTip(tip);
        QDoubleSpinBox* s = *spin;
        connect(slider, &QSlider::valueChanged, s, [s, unit](int v) {
            if (std::lround(s->value() * unit) != v) {
                s->setValue(v / unit);
            }
        });
        connect(s, &QDoubleSpinBox::valueChanged, slider,
            [slider, unit](double v) { slider->setValue(int(std::lround(v * unit))); });
        connect(s, &QDoubleSpinBox::valueChanged, this, &MainWindow::applySearch);
        layout->addWidget(slider, 1);
        layout->addWidget(s);
        return row;
    };
    // As the paper gives it, the image shrinking by 0.95 per step: 1/0.95 is then the exact
    // default scale factor (a spin box of scale factors would round it).
    form->addRow(tr("Scale step"),
        doublePair(0.67, 0.99, 3, 1.0 / search.scaleFactor,
            tr("The image shrinks by this per scale step (the paper's 0.95; the scale factor is "
               "its inverse)"),
            &m_scaleStepSpin));
    m_minWidthSpin = new QSpinBox(panel);
    m_minWidthSpin->setRange(0, 640);
    m_minWidthSpin->setSuffix(tr(" px"));
    m_minWidthSpin->setSpecialValueText(tr("cascade's window"));
    m_minWidthSpin->setToolTip(tr("Smallest window width searched"));
    connect(m_minWidthSpin, &QSpinBox::valueChanged, this, &MainWindow::applySearch);
    form->addRow(tr("Min width"), m_minWidthSpin);
    form->addRow(tr("Tracking margin"),
        doublePair(0.0, 3.0, 2, search.trackingMargin,
            tr("Tracking searches the last window grown on each side by this many of its sizes"),
            &m_trackingMarginSpin));
    return panel;
}

SearchOptions MainWindow::searchOptions() const
{
    SearchOptions o;
    o.scaleFactor = 1.0 / m_scaleStepSpin->value();
    o.minSize = cv::Size(m_minWidthSpin->value(), 0);
    o.trackingMargin = m_trackingMarginSpin->value();
    return o;
}

void MainWindow::applySearch()
{
    const SearchOptions o = searchOptions();
    if (m_live) {
        m_live->setSearchOptions(o); // from the next frame
    }
    if (!m_detector) {
        return;
    }
    if (m_busy) {
        m_searchPending = true; // the detector is in use: applied (and run) when it is done
        return;
    }
    SearchOptions still = o;
    still.tracking = false; // still images: every run is an acquisition
    m_detector->setSearchOptions(still);
    if (!isLive()) {
        runDetection();
    }
}

DecisionOptions MainWindow::decisionOptions() const
{
    DecisionOptions o;
    o.minNeighbours = m_minNeighboursSpin->value();
    o.minPercentage = m_minPercentageSpin->value();
    o.historyLength = m_historySpin->value();
    return o;
}

void MainWindow::applyThresholds()
{
    const DecisionOptions o = decisionOptions();
    m_plot->setMinNeighbours(o.minNeighbours);
    if (m_evaluation) {
        m_evaluation->setDecisionOptions(o); // re-decided from its kept votes
    }
    if (m_live) {
        m_live->setDecisionOptions(o); // from the next frame
    }
    if (!m_detector) {
        return;
    }
    if (m_busy) {
        m_thresholdsPending = true; // the detector is in use: applied when it is done
        return;
    }
    m_detector->setDecisionOptions(o);
    // A still image: decide again at once from the cached raw hits.
    if (!isLive() && m_last) {
        FrameDetection again = *m_last;
        again.decision = m_detector->redecide(again);
        showDetection(again);
    }
}

bool MainWindow::setCascades(const QStringList& files)
{
    CascadeBank bank;
    bank.load(files);
    if (!bank.errors().empty()) {
        QMessageBox::warning(this, tr("Cascades"),
            tr("Some cascades could not be loaded:\n%1").arg(bank.errorString()));
    }
    m_cascadeFiles.clear();
    for (int i = 0; i < bank.size(); ++i) {
        m_cascadeFiles << bank.info(i).path;
    }
    setCascadeNames(bank.names());

    SearchOptions search = searchOptions();
    search.tracking = false; // still images: every run is an acquisition
    m_detector = std::make_shared<Detector>(std::move(bank), search, decisionOptions());
    runDetection();
    return !m_cascadeFiles.isEmpty();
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
    m_image = image;
    m_imagePath = path;
    m_last.reset();
    m_view->setImage(toQImage(m_image));
    m_view->fitToWindow(); // a new picture is shown whole
    setWindowTitle(tr("%1 - Tandem").arg(QFileInfo(path).fileName()));
    runDetection();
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
    if (m_cascadeFiles.isEmpty() || paths.isEmpty()) {
        return false;
    }
    SearchOptions search = searchOptions(); // as the still view searches
    search.tracking = false;
    m_imageTable->run(m_cascadeFiles, paths, search, decisionOptions());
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
    CascadeBank probe;
    probe.loadDirectory(dir);
    QStringList files;
    for (int i = 0; i < probe.size(); ++i) {
        files << probe.info(i).path;
    }
    if (files.isEmpty()) {
        QMessageBox::warning(this, tr("Cascades"), probe.errorString());
        return;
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

void MainWindow::runDetection()
{
    if (!m_detector || m_image.empty()) {
        return;
    }
    if (m_busy) {
        m_rerun = true; // the newest request wins; it starts when the running one ends
        return;
    }
    m_busy = true;
    statusBar()->showMessage(tr("Detecting..."));
    // Detection runs off the GUI thread; the result comes back through the event loop.
    QPointer<MainWindow> self(this);
    auto detector = m_detector;
    cv::Mat image = m_image;
    QThreadPool::globalInstance()->start([self, detector, image] {
        FrameDetection result;
        const QString error = runGuarded(tr("Detection"), [&] {
            detector->reset();
            result = detector->detect(image);
        });
        if (!error.isEmpty()) {
            // The detection ends with its message; the window goes on.
            QMetaObject::invokeMethod(
                qApp,
                [self, error] {
                    if (self) {
                        self->m_busy = false;
                        self->m_rerun = false;
                        // Settings moved meanwhile still reach the detector.
                        if (self->m_thresholdsPending && self->m_detector) {
                            self->m_detector->setDecisionOptions(self->decisionOptions());
                        }
                        if (self->m_searchPending && self->m_detector) {
                            self->m_detector->setSearchOptions(self->searchOptions());
                        }
                        self->m_thresholdsPending = false;
                        self->m_searchPending = false;
                        self->statusBar()->showMessage(error);
                    }
                },
                Qt::QueuedConnection);
            return;
        }
        QMetaObject::invokeMethod(
            qApp,
            [self, detector, result]() mutable {
                if (!self) {
                    return;
                }
                self->m_busy = false;
                const bool moved = self->m_thresholdsPending;
                if (moved) {
                    self->m_thresholdsPending = false;
                    // The detector now in use (setCascades() may have replaced this one).
                    self->m_detector->setDecisionOptions(self->decisionOptions());
                    if (detector != self->m_detector) {
                        detector->setDecisionOptions(self->decisionOptions());
                    }
                }
                if (self->isLive()) {
                    // A live run started meanwhile: the still result and reruns are moot.
                    self->m_searchPending = false;
                    self->m_rerun = false;
                    return;
                }
                if (self->m_searchPending) {
                    self->m_searchPending = false;
                    self->m_rerun = false;
                    self->applySearch(); // a new detection with the new search settings
                    return;
                }
                if (self->m_rerun) {
                    self->m_rerun = false;
                    self->runDetection();
                    return;
                }
                if (detector == self->m_detector) {
                    if (moved) {
                        result.decision = detector->redecide(result);
                    }
                    self->showDetection(result);
                }
            },
            Qt::QueuedConnection);
    });
}

void MainWindow::showDetection(const FrameDetection& detection)
{
    m_last = detection;
    m_view->setDetection(detection, m_cascadeFilter->currentIndex() - 1);
    const auto name = [this](int i) {
        return i >= 0 && i < m_cascadeNames.size() ? m_cascadeNames[i] : QString::number(i);
    };
    m_table->setRowCount(int(detection.cascades.size()));
    for (int i = 0; i < int(detection.cascades.size()); ++i) {
        const CascadeDetection& c = detection.cascades[size_t(i)];
        QString rep = QStringLiteral("-");
        if (c.representative) {
            const cv::Rect& r = *c.representative;
            rep = tr("%1x%2 at (%3, %4)").arg(r.width).arg(r.height).arg(r.x).arg(r.y);
        }
        const QStringList cells{
            name(i), QString::number(c.rawHits.size()), QString::number(c.neighbours), rep};
        for (int col = 0; col < cells.size(); ++col) {
            // Items are kept and refilled: the live view updates the table at camera rate.
            QTableWidgetItem* item = m_table->item(i, col);
            if (!item) {
                item = new QTableWidgetItem;
                if (col == 1 || col == 2) {
                    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
                }
                m_table->setItem(i, col, item);
            }
            if (item->text() != cells[col]) {
                item->setText(cells[col]);
            }
            const bool bold = detection.decision.selected == i;
            if (item->font().bold() != bold) {
                QFont font = item->font();
                font.setBold(bold);
                item->setFont(font);
            }
        }
    }
    m_decisionLabel->setText(decisionText(detection, m_cascadeNames, decisionOptions()));
    if (!isLive()) {
        statusBar()->showMessage(tr("%1 cascades, detection %2 ms")
                                     .arg(detection.cascades.size())
                                     .arg(detection.detectMs, 0, 'f', 1));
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
    m_sourceCalibration = calibration;
}

FollowOptions MainWindow::sourceFollowOptions() const
{
    FollowOptions o = m_followPanel->applyTo(m_liveOptions.follow);
    if (m_sourceCalibration) {
        o.calibration = *m_sourceCalibration;
    }
    return o;
}

bool MainWindow::startRobotFollowing()
{
    RobotLink* link = m_robot->link();
    auto* source = qobject_cast<LiveSource*>(m_live);
    // A camera or a stream: a file's clock is its time stamps, the robot's the wall's.
    if (!source || !isLive() || !source->captureStatus()) {
        statusBar()->showMessage(
            tr("Follow with the robot: open its camera first (Sources > MJPEG Stream...)"));
        return false;
    }
    if (!link || link->state() != RobotLink::State::Connected) {
        statusBar()->showMessage(tr("Follow with the robot: connect to it first (Robot menu)"));
        return false;
    }
    m_follower->start(link, source, sourceFollowOptions());
    if (m_followRobotAction && !m_followRobotAction->isChecked()) {
        const QSignalBlocker block(m_followRobotAction);
        m_followRobotAction->setChecked(true);
    }
    statusBar()->showMessage(tr("Following with %1").arg(link->description()));
    return true;
}

void MainWindow::stopRobotFollowing()
{
    if (!m_follower || !m_follower->isFollowing()) {
        return;
    }
    m_follower->stop();
    if (m_followRobotAction) {
        const QSignalBlocker block(m_followRobotAction);
        m_followRobotAction->setChecked(false);
    }
}

void MainWindow::applyFollow()
{
    m_liveOptions.follow = m_followPanel->applyTo(m_liveOptions.follow);
    // From the next control period: the simulation's with its world's profile, a source's with
    // the camera's.
    if (qobject_cast<LiveSimulation*>(m_live)) {
        m_live->setFollowOptions(m_liveOptions.follow);
    } else if (m_live) {
        m_live->setFollowOptions(sourceFollowOptions());
    }
    m_follower->setOptions(sourceFollowOptions());
}

QString MainWindow::startRecording(const QString& parentDir)
{
    if (!isLive()) {
        return {};
    }
    const QString parent
        = parentDir.isEmpty() ? appsettings::recordingsDir(QSettings()) : parentDir;
    const QString dir = QDir(parent).filePath(
        QStringLiteral("session-%1")
            .arg(QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss-zzz"))));
    QString error;
    if (!m_live->startRecording(dir, &error)) {
        QMessageBox::warning(this, tr("Record"), tr("Cannot record:\n%1").arg(error));
        return {};
    }
    m_recordingDir = dir;
    return dir;
}

bool MainWindow::recordInto(const QString& dir, QString* error)
{
    if (!isLive()) {
        *error = tr("%1: nothing runs live to record").arg(dir);
        return false;
    }
    if (!m_live->startRecording(dir, error)) {
        return false;
    }
    m_recordingDir = dir;
    const QSignalBlocker block(m_recordAction);
    m_recordAction->setChecked(true); // File > Record shows it, and unticking it ends it
    return true;
}

bool MainWindow::stopRecording()
{
    if (!m_live || !m_live->isRecording()) {
        return true;
    }
    QString error;
    if (!m_live->stopRecording(&error)) {
        QMessageBox::warning(this, tr("Record"), tr("The recording failed:\n%1").arg(error));
        return false;
    }
    statusBar()->showMessage(tr("Recorded to %1").arg(m_recordingDir));
    return true;
}

void MainWindow::toggleRecording(bool on)
{
    if (on) {
        if (startRecording().isEmpty()) {
            const QSignalBlocker block(m_recordAction);
            m_recordAction->setChecked(false);
        }
    } else {
        stopRecording();
    }
}

void MainWindow::restoreSettings()
{
    const QSettings s;
    const DecisionOptions d = appsettings::loadDecision(s);
    m_minNeighboursSpin->setValue(d.minNeighbours);
    m_minPercentageSpin->setValue(int(d.minPercentage));
    m_historySpin->setValue(d.historyLength);
    const SearchOptions search = appsettings::loadSearch(s);
    m_scaleStepSpin->setValue(1.0 / search.scaleFactor);
    m_minWidthSpin->setValue(search.minSize.width);
    m_trackingMarginSpin->setValue(search.trackingMargin);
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
        return AnnotationEditor::DetectorSetup{m_cascadeFiles, searchOptions(), decisionOptions()};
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
