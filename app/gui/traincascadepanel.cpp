#include "traincascadepanel.h"

#include <cmath>

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMetaObject>
#include <QPlainTextEdit>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QThreadPool>
#include <QVBoxLayout>

#include "decisiontext.h"
#include "detection/detectorfactory.h"
#include "detection/viewclass.h"
#include "sim/datasetrenderer.h"
#include "workerguard.h"

namespace tandem {

namespace {

// The box choices: every box, the user's labels, or a Wifibot role's view classes.
constexpr int kEveryBox = 0;
constexpr int kLabels = 1;

QString minutes(double seconds)
{
    const long s = std::lround(std::max(0.0, seconds));
    return s < 60 ? QObject::tr("%1 s").arg(s)
                  : QObject::tr("%1 min %2 s").arg(s / 60).arg(s % 60, 2, 10, QLatin1Char('0'));
}

} // namespace

/** What the worker hands back. */
struct TrainCascadePanel::Outcome
{
    bool trained = false;
    QString error;
    QString out; ///< the job's cascade file (the form may have changed since)
    TrainingOutcome training;
    std::optional<DatasetScore> heldOut;
    QString evaluationError;
};

TrainCascadePanel::TrainCascadePanel(QWidget* parent)
    : QWidget(parent)
{
    auto* form = new QFormLayout;

    m_dataset = new QLineEdit(this);
    m_dataset->setObjectName(QStringLiteral("trainDataset"));
    m_dataset->setPlaceholderText(tr("an imglab dataset (.xml)"));
    auto* browse = new QPushButton(tr("Browse..."), this);
    connect(browse, &QPushButton::clicked, this, &TrainCascadePanel::chooseDataset);
    auto* datasetRow = new QHBoxLayout;
    datasetRow->addWidget(m_dataset, 1);
    datasetRow->addWidget(browse);
    form->addRow(tr("Dataset"), datasetRow);

    m_boxes = new QComboBox(this);
    m_boxes->setObjectName(QStringLiteral("trainBoxes"));
    m_boxes->addItem(tr("Every box, any label"));
    m_boxes->addItem(tr("Boxes with these labels:"));
    for (const QString& role : {QStringLiteral("front_back"), QStringLiteral("side"),
             QStringLiteral("fb_extreme"), QStringLiteral("side_extreme")}) {
        m_boxes->addItem(tr("Wifibot %1 (its view classes)").arg(role), role);
    }
    m_labels = new QLineEdit(this);
    m_labels->setObjectName(QStringLiteral("trainLabels"));
    m_labels->setPlaceholderText(tr("person, robot_a"));
    m_labels->setEnabled(false);
    connect(m_boxes, &QComboBox::currentIndexChanged, this,
        [this](int index) { m_labels->setEnabled(index == kLabels); });
    auto* boxesRow = new QHBoxLayout;
    boxesRow->addWidget(m_boxes);
    boxesRow->addWidget(m_labels, 1);
    form->addRow(tr("Positives"), boxesRow);

    const TrainerOptions defaults;
    m_width = new QSpinBox(this);
    m_width->setRange(4, 64);
    m_width->setValue(defaults.window.width);
    m_height = new QSpinBox(this);
    m_height->setRange(4, 64);
    m_height->setValue(defaults.window.height);
    auto* windowRow = new QHBoxLayout;
    windowRow->addWidget(m_width);
    windowRow->addWidget(new QLabel(QStringLiteral("×"), this));
    windowRow->addWidget(m_height);
    windowRow->addStretch();
    form->addRow(tr("Window (px)"), windowRow);

    m_stages = new QSpinBox(this);
    m_stages->setRange(1, 100);
    m_stages->setValue(defaults.numStages);
    m_positives = new QSpinBox(this);
    m_positives->setRange(10, 1000000);
    m_positives->setValue(defaults.numPos);
    m_negatives = new QSpinBox(this);
    m_negatives->setRange(1, 1000000);
    m_negatives->setValue(defaults.numNeg);
    m_feature = new QComboBox(this);
    m_feature->addItem(tr("Haar"), QStringLiteral("HAAR"));
    m_feature->addItem(tr("LBP"), QStringLiteral("LBP"));
    auto* sizesRow = new QHBoxLayout;
    sizesRow->addWidget(new QLabel(tr("stages"), this));
    sizesRow->addWidget(m_stages);
    sizesRow->addWidget(new QLabel(tr("positives"), this));
    sizesRow->addWidget(m_positives);
    sizesRow->addWidget(new QLabel(tr("negatives per stage"), this));
    sizesRow->addWidget(m_negatives);
    sizesRow->addWidget(m_feature);
    sizesRow->addStretch();
    form->addRow(tr("Training"), sizesRow);

    m_datasetNegatives = new QCheckBox(tr("the dataset's frames without boxes"), this);
    m_datasetNegatives->setChecked(true);
    m_backgrounds = new QListWidget(this);
    m_backgrounds->setObjectName(QStringLiteral("trainBackgrounds"));
    m_backgrounds->setMaximumHeight(60);
    auto* addFolder = new QPushButton(tr("Add Folder..."), this);
    connect(addFolder, &QPushButton::clicked, this, &TrainCascadePanel::addBackgroundFolder);
    auto* removeFolder = new QPushButton(tr("Remove"), this);
    connect(
        removeFolder, &QPushButton::clicked, this, [this] { delete m_backgrounds->currentItem(); });
    auto* negativesColumn = new QVBoxLayout;
    negativesColumn->addWidget(m_datasetNegatives);
    auto* listRow = new QHBoxLayout;
    listRow->addWidget(m_backgrounds, 1);
    auto* listButtons = new QVBoxLayout;
    listButtons->addWidget(addFolder);
    listButtons->addWidget(removeFolder);
    listRow->addLayout(listButtons);
    negativesColumn->addLayout(listRow);
    form->addRow(tr("Negatives"), negativesColumn);

    m_heldOutShare = new QDoubleSpinBox(this);
    m_heldOutShare->setRange(0, 90);
    m_heldOutShare->setSuffix(QStringLiteral(" %"));
    m_heldOutShare->setValue(20);
    m_heldOutShare->setToolTip(tr("Images of the dataset kept out of training, chosen before it "
                                  "starts, to measure the cascade on"));
    form->addRow(tr("Held out"), m_heldOutShare);

    m_output = new QLineEdit(this);
    m_output->setObjectName(QStringLiteral("trainOutput"));
    m_output->setPlaceholderText(tr("the cascade to write (.xml)"));
    connect(m_output, &QLineEdit::textChanged, this, &TrainCascadePanel::updateButtons);
    auto* saveAs = new QPushButton(tr("Browse..."), this);
    connect(saveAs, &QPushButton::clicked, this, &TrainCascadePanel::chooseOutput);
    auto* outputRow = new QHBoxLayout;
    outputRow->addWidget(m_output, 1);
    outputRow->addWidget(saveAs);
    form->addRow(tr("Cascade"), outputRow);

    m_trainButton = new QPushButton(tr("Train"), this);
    m_trainButton->setObjectName(QStringLiteral("trainStart"));
    connect(m_trainButton, &QPushButton::clicked, this, [this] { train(false); });
    m_cancelButton = new QPushButton(tr("Cancel"), this);
    m_cancelButton->setObjectName(QStringLiteral("trainCancel"));
    connect(m_cancelButton, &QPushButton::clicked, this, &TrainCascadePanel::cancel);
    m_resumeButton = new QPushButton(tr("Resume"), this);
    m_resumeButton->setObjectName(QStringLiteral("trainResume"));
    m_resumeButton->setToolTip(tr("Continue from the checkpoint of the stages trained so far"));
    connect(m_resumeButton, &QPushButton::clicked, this, [this] { train(true); });
    m_loadButton = new QPushButton(tr("Load into Bank"), this);
    m_loadButton->setObjectName(QStringLiteral("trainLoad"));
    connect(m_loadButton, &QPushButton::clicked, this, [this] {
        if (!m_trained.isEmpty()) {
            Q_EMIT loadCascade(m_trained);
        }
    });
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(m_trainButton);
    buttons->addWidget(m_cancelButton);
    buttons->addWidget(m_resumeButton);
    buttons->addStretch();
    buttons->addWidget(m_loadButton);

    m_progress = new QProgressBar(this);
    m_progress->setObjectName(QStringLiteral("trainProgress"));
    m_progress->setRange(0, 1);
    m_progress->setValue(0);
    m_progress->setFormat(tr("not started"));

    m_table = new QTableWidget(0, 6, this);
    m_table->setObjectName(QStringLiteral("trainStages"));
    m_table->setHorizontalHeaderLabels({tr("Stage"), tr("Weak"), tr("Hit rate"), tr("False alarm"),
        tr("Negatives accepted"), tr("Time (s)")});
    m_table->verticalHeader()->setVisible(false);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);

    m_result = new QLabel(this);
    m_result->setObjectName(QStringLiteral("trainResult"));
    m_result->setWordWrap(true);
    m_result->setTextInteractionFlags(Qt::TextSelectableByMouse);

    m_log = new QPlainTextEdit(this);
    m_log->setObjectName(QStringLiteral("trainLog"));
    m_log->setReadOnly(true);
    m_log->setMaximumBlockCount(2000);

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addLayout(buttons);
    layout->addWidget(m_progress);
    layout->addWidget(m_table, 2);
    layout->addWidget(m_result);
    layout->addWidget(m_log, 1);
    updateButtons();
}

TrainCascadePanel::~TrainCascadePanel()
{
    if (m_cancel) {
        *m_cancel = true; // the worker stops at its next check and drops its result
    }
}

void TrainCascadePanel::setDataset(const QString& path)
{
    const QString before = datasetPath();
    m_dataset->setText(QDir::toNativeSeparators(path));
    // A cascade beside the dataset, unless the user named one for another dataset.
    const QString suggested = QFileInfo(path).absoluteDir().filePath(QStringLiteral("cascade.xml"));
    if (m_output->text().isEmpty()
        || m_output->text()
            == QDir::toNativeSeparators(
                QFileInfo(before).absoluteDir().filePath(QStringLiteral("cascade.xml")))) {
        m_output->setText(QDir::toNativeSeparators(suggested));
    }
}

QString TrainCascadePanel::datasetPath() const
{
    return QDir::fromNativeSeparators(m_dataset->text().trimmed());
}

TrainingJob TrainCascadePanel::job() const
{
    TrainingJob job;
    job.dataset = datasetPath();
    const int boxes = m_boxes->currentIndex();
    if (boxes == kLabels) {
        for (const QString& label : m_labels->text().split(QLatin1Char(','), Qt::SkipEmptyParts)) {
            job.labels << label.trimmed();
        }
    } else if (boxes != kEveryBox) {
        job.labels = datasetLabelsForRole(
            cascadeRoleFromName(QStringLiteral("wifi_") + m_boxes->currentData().toString()));
    }
    job.datasetNegatives = m_datasetNegatives->isChecked();
    for (int i = 0; i < m_backgrounds->count(); ++i) {
        job.backgrounds << m_backgrounds->item(i)->text();
    }
    job.heldOutFraction = m_heldOutShare->value() / 100.0;
    job.trainer.window = cv::Size(m_width->value(), m_height->value());
    job.trainer.numStages = m_stages->value();
    job.trainer.numPos = m_positives->value();
    job.trainer.numNeg = m_negatives->value();
    featureTypeFromName(m_feature->currentData().toString(), &job.trainer.featureType);
    job.out = QDir::fromNativeSeparators(m_output->text().trimmed());
    return job;
}

bool TrainCascadePanel::train(bool resume)
{
    if (m_busy) {
        return false;
    }
    TrainingJob j = job();
    j.resume = resume;
    QString problem;
    if (j.dataset.isEmpty()) {
        problem = tr("Name the dataset to train from.");
    } else if (j.out.isEmpty()) {
        problem = tr("Name the cascade file to write.");
    } else if (m_boxes->currentIndex() == kLabels && j.labels.isEmpty()) {
        problem = tr("Name the labels of the boxes to train on.");
    } else if (j.trainer.window.area() > 2500) {
        problem = tr("The window may cover at most 2500 pixels (50x50).");
    }
    if (!problem.isEmpty()) {
        log(problem);
        m_result->setText(problem);
        return false;
    }
    m_cancel = std::make_shared<std::atomic<bool>>(false);
    const int run = ++m_run;
    m_busy = true;
    m_trained.clear();
    m_heldOut.reset();
    m_stageTimeS = 0;
    m_stagesTrained = 0;
    m_table->setRowCount(0);
    m_result->clear();
    m_progress->setRange(0, j.trainer.numStages);
    m_progress->setValue(0);
    m_progress->setFormat(tr("reading the dataset..."));
    log(resume ? tr("Resuming %1 from its checkpoint").arg(j.out)
               : tr("Training %1 from %2").arg(j.out, j.dataset));
    updateButtons();

    QPointer<TrainCascadePanel> self(this);
    const auto cancel = m_cancel;
    // Hands @p work to the panel on the GUI thread, if it is still there and this run's.
    const auto post = [self, run](auto work) {
        QMetaObject::invokeMethod(
            qApp,
            [self, run, work] {
                if (self && self->m_run == run) {
                    work(self.data());
                }
            },
            Qt::QueuedConnection);
    };
    QThreadPool::globalInstance()->start([j, cancel, post] {
        auto outcome = std::make_shared<Outcome>();
        outcome->out = j.out;
        const QString thrown = runGuarded(tr("Training"), [&] {
            TrainingOutcome& trained = outcome->training;
            outcome->trained = runTrainingJob(
                j,
                [&post](const TrainingPlan& plan) {
                    post([plan](TrainCascadePanel* panel) {
                        panel->log(tr("%1 positive boxes, %2 samples, %3 background images")
                                       .arg(plan.positiveBoxes)
                                       .arg(plan.samples)
                                       .arg(plan.backgrounds));
                        if (!plan.heldOutDataset.isEmpty()) {
                            panel->log(tr("%n image(s) held out: %1", nullptr, plan.heldOutImages)
                                           .arg(plan.heldOutDataset));
                        }
                        panel->m_progress->setFormat(tr("stage 1..."));
                    });
                },
                [&post](const StageReport& report) {
                    post([report](TrainCascadePanel* panel) { panel->stageDone(report); });
                },
                &trained, &outcome->error, cancel.get());
            if (!outcome->trained || trained.plan.heldOutDataset.isEmpty()) {
                return;
            }
            // The cascade on the images training never saw, as the Evaluation dock measures.
            QStringList errors;
            auto kind = loadDetectorKind(DetectorSpec::ofCascades({j.out}), &errors);
            if (!kind) {
                outcome->evaluationError = errors.join(QLatin1Char('\n'));
                return;
            }
            const auto evaluation
                = DatasetEvaluation::run(trained.plan.heldOutDataset, std::move(kind),
                    DatasetEvaluationOptions{}, &outcome->evaluationError, {}, cancel.get());
            if (evaluation) {
                outcome->heldOut = evaluation->score();
            }
        });
        if (!thrown.isEmpty()) {
            outcome->trained = false;
            outcome->error = thrown;
        }
        post([outcome](TrainCascadePanel* panel) { panel->done(outcome); });
    });
    return true;
}

void TrainCascadePanel::cancel()
{
    if (m_busy && m_cancel) {
        *m_cancel = true;
        m_progress->setFormat(tr("cancelling..."));
        log(tr("Cancelled: the stages finished so far stay in the checkpoint."));
    }
}

void TrainCascadePanel::stageDone(const StageReport& r)
{
    const int row = m_table->rowCount();
    m_table->insertRow(row);
    const auto cell = [this, row](int column, const QString& text) {
        m_table->setItem(row, column, new QTableWidgetItem(text));
    };
    cell(0, QString::number(r.stage));
    cell(1, QString::number(r.weakCount));
    if (r.resumed) {
        cell(2, tr("resumed"));
    } else {
        cell(2, QString::number(r.hitRate, 'f', 4));
        cell(3, QString::number(r.falseAlarm, 'f', 4));
        cell(4, QString::number(r.negativeAcceptance, 'g', 3));
        cell(5, QString::number(r.elapsedS - m_stageTimeS, 'f', 1));
        m_stageTimeS = r.elapsedS;
        ++m_stagesTrained;
    }
    m_table->scrollToBottom();
    const int done = r.stage + 1;
    const int total = m_progress->maximum();
    m_progress->setValue(done);
    QString left;
    if (m_stagesTrained > 0 && done < total) {
        // Later stages mine harder negatives and take longer: the pace so far is a floor.
        left = tr(", about %1 left").arg(minutes(m_stageTimeS / m_stagesTrained * (total - done)));
    }
    m_progress->setFormat(tr("%1 / %2 stages%3").arg(done).arg(total).arg(left));
}

void TrainCascadePanel::done(const std::shared_ptr<Outcome>& o)
{
    m_busy = false;
    const QString& out = o->out;
    const TrainingOutcome& t = o->training;
    const int stages = t.cascade ? int(t.cascade->stages.size()) : 0;
    if (!o->trained) {
        const QString text = t.cancelled
            ? tr("Training cancelled: %1. Resume continues from the checkpoint.").arg(o->error)
            : tr("Training failed: %1").arg(o->error);
        m_progress->setFormat(t.cancelled ? tr("cancelled") : tr("failed"));
        m_result->setText(text);
        log(text);
        updateButtons();
        Q_EMIT finished(false);
        return;
    }
    m_trained = out;
    m_heldOut = o->heldOut;
    m_progress->setValue(m_progress->maximum());
    m_progress->setFormat(tr("done: %n stage(s) in %1", nullptr, stages).arg(minutes(t.seconds)));
    if (!t.stopReason.isEmpty()) {
        log(t.stopReason);
    }
    QString text = tr("Wrote %1: %n stage(s).", nullptr, stages).arg(out);
    if (o->heldOut) {
        const DetectionCounts& c = o->heldOut->counts;
        text += QLatin1Char(' ')
            + tr("On the %n held-out image(s): %1.", nullptr, c.frames)
                  .arg(countsText(c, o->heldOut->decision));
    } else if (!o->evaluationError.isEmpty()) {
        text += QLatin1Char(' ') + tr("The held-out evaluation failed: %1").arg(o->evaluationError);
    }
    m_result->setText(text);
    log(text);
    updateButtons();
    Q_EMIT finished(true);
}

void TrainCascadePanel::log(const QString& line)
{
    m_log->appendPlainText(line);
}

void TrainCascadePanel::updateButtons()
{
    const QString out = QDir::fromNativeSeparators(m_output->text().trimmed());
    m_trainButton->setEnabled(!m_busy);
    m_cancelButton->setEnabled(m_busy);
    m_resumeButton->setEnabled(
        !m_busy && !out.isEmpty() && QFileInfo::exists(trainingCheckpointPath(out)));
    m_loadButton->setEnabled(!m_busy && !m_trained.isEmpty());
}

void TrainCascadePanel::chooseDataset()
{
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Train from Dataset"), datasetPath(), tr("imglab datasets (*.xml)"));
    if (!path.isEmpty()) {
        setDataset(path);
    }
}

void TrainCascadePanel::chooseOutput()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Cascade to Write"),
        QDir::fromNativeSeparators(m_output->text()), tr("OpenCV cascades (*.xml)"));
    if (!path.isEmpty()) {
        m_output->setText(QDir::toNativeSeparators(path));
    }
}

void TrainCascadePanel::addBackgroundFolder()
{
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Negatives: Image Folder"));
    if (!dir.isEmpty()) {
        m_backgrounds->addItem(dir);
    }
}

} // namespace tandem
