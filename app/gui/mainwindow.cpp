#include "mainwindow.h"

#include <opencv2/imgcodecs.hpp>

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPointer>
#include <QStatusBar>
#include <QTableWidget>
#include <QThreadPool>
#include <QToolBar>
#include <QVBoxLayout>

#include "detection/detector.h"
#include "detectionview.h"
#include "imageconvert.h"

namespace tandem {

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent)
{
    buildUi();
}

MainWindow::~MainWindow() = default;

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

    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* openImage = file->addAction(tr("&Open Image..."), this, &MainWindow::chooseImage);
    openImage->setShortcut(QKeySequence::Open);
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

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About Tandem"), this, &MainWindow::showAbout);

    QToolBar* tools = addToolBar(tr("Main"));
    tools->setObjectName(QStringLiteral("mainToolBar"));
    tools->addAction(openImage);
    tools->addAction(raw);
    tools->addAction(reps);

    statusBar()->showMessage(tr("Ready"));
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
    m_cascadeFilter->blockSignals(true);
    m_cascadeFilter->clear();
    m_cascadeFilter->addItem(tr("All cascades"));
    m_cascadeFilter->addItems(bank.names());
    m_cascadeFilter->blockSignals(false);

    SearchOptions search;
    search.tracking = false; // still images: every run is an acquisition
    m_detector = std::make_shared<Detector>(std::move(bank), search);
    runDetection();
    return !m_cascadeFiles.isEmpty();
}

bool MainWindow::openImage(const QString& path)
{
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
            [self, detector, result] {
                if (!self) {
                    return;
                }
                self->m_busy = false;
                if (self->m_rerun) {
                    self->m_rerun = false;
                    self->runDetection();
                    return;
                }
                if (detector == self->m_detector) {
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
    const CascadeBank& bank = m_detector->bank();
    m_table->setRowCount(int(detection.cascades.size()));
    for (int i = 0; i < int(detection.cascades.size()); ++i) {
        const CascadeDetection& c = detection.cascades[size_t(i)];
        QString rep = QStringLiteral("-");
        if (c.representative) {
            const cv::Rect& r = *c.representative;
            rep = tr("%1x%2 at (%3, %4)").arg(r.width).arg(r.height).arg(r.x).arg(r.y);
        }
        const QStringList cells{bank.info(i).name, QString::number(c.rawHits.size()),
            QString::number(c.neighbours), rep};
        for (int col = 0; col < cells.size(); ++col) {
            auto* item = new QTableWidgetItem(cells[col]);
            if (col == 1 || col == 2) {
                item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            }
            if (detection.decision.selected == i) {
                QFont font = item->font();
                font.setBold(true);
                item->setFont(font);
            }
            m_table->setItem(i, col, item);
        }
    }
    const Decision& d = detection.decision;
    if (d.hit) {
        m_decisionLabel->setText(tr("Hit: %1 with %2 neighbours (class: %3)")
                                     .arg(bank.info(d.selected).name)
                                     .arg(detection.cascades[size_t(d.selected)].neighbours)
                                     .arg(viewClassName(d.viewClass)));
    } else if (d.selected >= 0) {
        m_decisionLabel->setText(tr("No hit: best is %1 with %2 neighbours, not more than %3")
                                     .arg(bank.info(d.selected).name)
                                     .arg(detection.cascades[size_t(d.selected)].neighbours)
                                     .arg(m_detector->decisionOptions().minNeighbours));
    } else {
        m_decisionLabel->setText(tr("No cascade found anything."));
    }
    statusBar()->showMessage(tr("%1 cascades, detection %2 ms")
                                 .arg(detection.cascades.size())
                                 .arg(detection.detectMs, 0, 'f', 1));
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
