#include "mainwindow.h"

#include <algorithm>

#include <opencv2/imgcodecs.hpp>

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDateTime>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPointer>
#include <QSlider>
#include <QSpinBox>
#include <QStatusBar>
#include <QTableWidget>
#include <QThreadPool>
#include <QToolBar>
#include <QVBoxLayout>

#include "detection/detector.h"
#include "video/imagefoldersource.h"
#include "livesimulation.h"
#include "detectionview.h"
#include "estimateplot.h"
#include "imagetablepanel.h"
#include "imageconvert.h"
#include "neighbourplot.h"

namespace tandem {

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent)
{
    buildUi();
}

MainWindow::~MainWindow()
{
    stopSimulation();
}

namespace {

/** The @p q quantile of @p values (0 for none). */
double quantile(std::vector<double> values, double q)
{
    if (values.empty()) {
        return 0;
    }
    const auto k = size_t(std::clamp(q, 0.0, 1.0) * double(values.size() - 1) + 0.5);
    std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(k), values.end());
    return values[k];
}

} // namespace

bool MainWindow::isLive() const
{
    return m_live && m_live->isRunning();
}

void MainWindow::setSimulationOptions(const FollowSimulationOptions& options)
{
    m_liveOptions = options;
}

bool MainWindow::startSimulation()
{
    if (m_liveOptions.cascadeDir.isEmpty()) {
        return false;
    }
    stopSimulation();
    FollowSimulationOptions options = m_liveOptions;
    options.decision = decisionOptions();
    setCascadeNames(wifiCascadeNames());
    m_guiMs.clear();
    m_framesShown = 0;
    m_last.reset();
    m_plot->setMinNeighbours(options.decision.minNeighbours);
    m_distancePlot->clear();
    m_offsetPlot->clear();
    m_plotRedrawn.start();
    m_live = new LiveSimulation(this);
    connect(m_live, &LiveSimulation::frameReady, this, &MainWindow::showLiveFrame);
    connect(m_live, &LiveSimulation::finished, this, [this, live = m_live] {
        if (live != m_live) {
            return;
        }
        const QString why = live->errorString();
        statusBar()->showMessage(
            why.isEmpty() ? tr("Simulation ended") : tr("Simulation stopped: %1").arg(why));
    });
    m_liveStartedMs = QDateTime::currentMSecsSinceEpoch();
    m_live->start(options);
    setWindowTitle(tr("Simulated world - Tandem"));
    statusBar()->showMessage(tr("Starting the simulated world..."));
    return true;
}

void MainWindow::stopSimulation()
{
    if (!m_live) {
        return;
    }
    m_live->stop();
    // A frame it queued before stopping must not reach the window any more.
    disconnect(m_live, nullptr, this, nullptr);
    m_live->deleteLater();
    m_live = nullptr;
    if (m_detector) {
        setCascadeNames(m_detector->bank().names()); // the still view's cascades again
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
    showDetection(frame.detection);
    const FollowStep& f = frame.step;
    const auto cm = [](const std::optional<double>& v) {
        return v ? QString::number(*v, 'f', 0) : QStringLiteral("-");
    };
    const double seconds
        = std::max(1e-3, (QDateTime::currentMSecsSinceEpoch() - m_liveStartedMs) / 1000.0);
    statusBar()->showMessage(
        tr("t %1 s | distance true %2, raw %3, EKF %4 cm | offset true %5, EKF %6 cm | yaw true "
           "%7°, seen %8° | %9 fps, detection %10 ms, %11 dropped")
            .arg(frame.tS, 0, 'f', 1)
            .arg(frame.trueDistanceCm, 0, 'f', 0)
            .arg(cm(f.rawDistanceCm))
            .arg(f.ekfDistanceCm, 0, 'f', 0)
            .arg(frame.trueOffsetCm, 0, 'f', 0)
            .arg(f.ekfOffsetCm, 0, 'f', 0)
            .arg(frame.trueYawDeg, 0, 'f', 0)
            .arg(cm(frame.estimatedYawDeg))
            .arg(m_framesShown / seconds, 0, 'f', 1)
            .arg(frame.detection.detectMs, 0, 'f', 1)
            .arg(m_live ? m_live->dropped() : 0));
    std::vector<int> neighbours;
    for (const CascadeDetection& c : frame.detection.cascades) {
        neighbours.push_back(c.neighbours);
    }
    m_plot->addFrame(
        frame.tS, neighbours, frame.detection.decision.selected, frame.detection.decision.hit);
    m_distancePlot->addFrame(
        frame.tS, f.rawDistanceCm, f.medianDistanceCm, f.ekfDistanceCm, frame.trueDistanceCm);
    m_offsetPlot->addFrame(
        frame.tS, f.rawOffsetCm, f.medianOffsetCm, f.ekfOffsetCm, frame.trueOffsetCm);
    // The paints are part of the GUI's cost of a frame: do them now, inside the measurement;
    // the plot in batches of about 200 ms.
    m_view->repaint();
    if (m_plotRedrawn.elapsed() >= 200 && !m_plot->isPaused()) {
        m_plot->redraw();
        m_plot->repaint();
        if (m_distancePlot->isVisible()) { // the Estimates dock, in the same batch
            for (EstimatePlot* p : {m_distancePlot, m_offsetPlot}) {
                p->redraw();
                p->repaint();
            }
        }
        m_plotRedrawn.restart();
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
    setCentralWidget(m_view);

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
    neighbours->raise();

    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* openImage = file->addAction(tr("&Open Image..."), this, &MainWindow::chooseImage);
    openImage->setShortcut(QKeySequence::Open);
    file->addAction(tr("Open &Images..."), this, &MainWindow::chooseImages)
        ->setToolTip(tr("Several images into the Image Table: every cascade on each"));
    file->addAction(tr("Open Image F&older..."), this, &MainWindow::chooseImageFolder);
    QAction* exportTable = file->addAction(
        tr("&Export Table as CSV..."), m_imageTable, &ImageTablePanel::chooseExportFile);
    exportTable->setEnabled(false);
    connect(m_imageTable, &ImageTablePanel::exportAvailable, exportTable, &QAction::setEnabled);
    QAction* world = file->addAction(tr("&Simulated World"), this, [this] { startSimulation(); });
    world->setShortcut(QKeySequence(Qt::Key_F5));
    world->setToolTip(tr("The leader circling, the follower following it, live"));
    file->addAction(tr("Open Cascade &Folder..."), this, &MainWindow::chooseCascadeFolder);
    file->addAction(tr("Open Cascade &Files..."), this, &MainWindow::chooseCascadeFiles);
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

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
    viewMenu->addAction(dock->toggleViewAction());
    viewMenu->addAction(thresholds->toggleViewAction());
    viewMenu->addAction(neighbours->toggleViewAction());
    viewMenu->addAction(estimates->toggleViewAction());
    viewMenu->addAction(imageTable->toggleViewAction());
    QAction* pause = viewMenu->addAction(tr("&Pause Plots"));
    pause->setCheckable(true);
    pause->setShortcut(QKeySequence(Qt::Key_P));
    connect(pause, &QAction::toggled, m_plot, &NeighbourPlot::setPaused);
    connect(pause, &QAction::toggled, m_distancePlot, &EstimatePlot::setPaused);
    connect(pause, &QAction::toggled, m_offsetPlot, &EstimatePlot::setPaused);

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About Tandem"), this, &MainWindow::showAbout);

    QToolBar* tools = addToolBar(tr("Main"));
    tools->setObjectName(QStringLiteral("mainToolBar"));
    tools->addAction(world);
    tools->addAction(openImage);
    tools->addAction(raw);
    tools->addAction(reps);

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
    return panel;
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

    SearchOptions search;
    search.tracking = false; // still images: every run is an acquisition
    m_detector = std::make_shared<Detector>(std::move(bank), search, decisionOptions());
    runDetection();
    return !m_cascadeFiles.isEmpty();
}

bool MainWindow::openImage(const QString& path)
{
    stopSimulation();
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
    SearchOptions search;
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
        detector->reset();
        FrameDetection result = detector->detect(image);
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
                    detector->setDecisionOptions(self->decisionOptions());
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
    const Decision& d = detection.decision;
    if (d.hit) {
        m_decisionLabel->setText(tr("Hit: %1 with %2 neighbours (class: %3)")
                                     .arg(name(d.selected))
                                     .arg(detection.cascades[size_t(d.selected)].neighbours)
                                     .arg(viewClassName(d.viewClass)));
    } else if (d.selected >= 0) {
        m_decisionLabel->setText(tr("No hit: best is %1 with %2 neighbours, not more than %3")
                                     .arg(name(d.selected))
                                     .arg(detection.cascades[size_t(d.selected)].neighbours)
                                     .arg(m_minNeighboursSpin->value()));
    } else {
        m_decisionLabel->setText(tr("No cascade found anything."));
    }
    if (!isLive()) {
        statusBar()->showMessage(tr("%1 cascades, detection %2 ms")
                                     .arg(detection.cascades.size())
                                     .arg(detection.detectMs, 0, 'f', 1));
    }
    Q_EMIT detectionShown();
}

void MainWindow::showAbout()
{
    QMessageBox::about(this, tr("About Tandem"),
        tr("<h3>Tandem %1</h3><p>A workbench for visual leader-follower tracking of mobile "
           "robots: five Haar cascades, distance and offset, extended Kalman filters and "
           "following.</p>")
            .arg(QCoreApplication::applicationVersion()));
}

} // namespace tandem
