#include "evaluationpanel.h"

#include "decisiontext.h"

#include <algorithm>
#include <exception>

#include <QApplication>
#include <QCheckBox>
#include <QDir>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QThreadPool>
#include <QVBoxLayout>

#include "detection/detectorfactory.h"
#include "prcurveplot.h"
#include "workerguard.h"

namespace tandem {

namespace {

/** The sweep's top: the most neighbours seen, within the Min neighbours slider's range. */
constexpr int kMaxSweepNeighbours = 200;

QTableWidgetItem* numberItem(const QString& text)
{
    auto* item = new QTableWidgetItem(text);
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    return item;
}

} // namespace

EvaluationPanel::EvaluationPanel(QWidget* parent)
    : QWidget(parent)
{
    m_status = new QLabel(tr("Evaluate a dataset (File > Evaluate Dataset...) to measure the "
                             "cascades against its boxes."),
        this);
    m_status->setObjectName(QStringLiteral("evaluationStatus"));
    m_status->setWordWrap(true);
    m_progress = new QProgressBar(this);
    m_progress->setVisible(false);
    m_rerun = new QPushButton(tr("Run Again"), this);
    m_rerun->setToolTip(tr("Detect again with the window's current cascades and search settings"));
    m_rerun->setEnabled(false);
    connect(m_rerun, &QPushButton::clicked, this, &EvaluationPanel::rerun);
    m_cancelButton = new QPushButton(tr("Cancel"), this);
    m_cancelButton->setEnabled(false);
    connect(m_cancelButton, &QPushButton::clicked, this, &EvaluationPanel::cancel);
    m_tracking = new QCheckBox(tr("Track across images"), this);
    m_tracking->setToolTip(
        tr("Search around the last hit as in a video (the next run); off, every image is searched "
           "whole and a threshold change is re-decided exactly"));
    m_next = new QPushButton(tr("Next Error"), this);
    m_next->setEnabled(false);
    connect(m_next, &QPushButton::clicked, this, &EvaluationPanel::showNextError);

    m_counts = new QLabel(this);
    m_counts->setObjectName(QStringLiteral("evaluationCounts"));
    m_counts->setWordWrap(true);
    m_counts->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_note = new QLabel(this);
    m_note->setObjectName(QStringLiteral("evaluationNote"));
    m_note->setWordWrap(true);
    m_note->setVisible(false);

    m_cascades = new QTableWidget(0, 8, this);
    m_cascades->setObjectName(QStringLiteral("evaluationCascades"));
    m_cascades->setHorizontalHeaderLabels({tr("Cascade"), tr("TP"), tr("FP"), tr("FN"), tr("TN"),
        tr("Precision"), tr("Recall"), tr("F")});
    m_cascades->setToolTip(tr("Each cascade on its own: its representative window when its "
                              "neighbours exceed min_neighbours"));
    m_errors = new QTableWidget(0, 4, this);
    m_errors->setObjectName(QStringLiteral("evaluationErrors"));
    m_errors->setHorizontalHeaderLabels({tr("#"), tr("Image"), tr("Error"), tr("Boxes")});
    m_errors->setToolTip(tr("The frames in error at the current thresholds; click one to open it"));
    for (QTableWidget* t : {m_cascades, m_errors}) {
        t->setEditTriggers(QAbstractItemView::NoEditTriggers);
        t->setSelectionBehavior(QAbstractItemView::SelectRows);
        t->setSelectionMode(QAbstractItemView::SingleSelection);
        t->verticalHeader()->hide();
    }
    m_errors->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);
    connect(m_errors, &QTableWidget::cellClicked, this, [this](int row, int) { activateRow(row); });
    m_curve = new PrCurvePlot(this);

    auto* buttons = new QHBoxLayout;
    buttons->addWidget(m_rerun);
    buttons->addWidget(m_cancelButton);
    buttons->addWidget(m_tracking);
    buttons->addStretch(1);
    buttons->addWidget(m_next);
    auto* left = new QWidget(this);
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(0, 0, 0, 0);
    leftLayout->addWidget(m_counts);
    leftLayout->addWidget(m_note);
    leftLayout->addWidget(m_cascades, 1);
    leftLayout->addWidget(new QLabel(tr("Frames in error:"), left));
    leftLayout->addWidget(m_errors, 2);
    auto* split = new QSplitter(Qt::Horizontal, this);
    split->addWidget(left);
    split->addWidget(m_curve);
    split->setStretchFactor(0, 1);
    split->setStretchFactor(1, 1);
    split->setSizes({550, 450});
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(m_status);
    layout->addWidget(m_progress);
    layout->addLayout(buttons);
    layout->addWidget(split, 1);
}

EvaluationPanel::~EvaluationPanel()
{
    if (m_cancel) {
        m_cancel->store(true);
    }
}

void EvaluationPanel::setSetupProvider(std::function<EvaluationSetup()> provider)
{
    m_provider = std::move(provider);
}

void EvaluationPanel::setDataset(const QString& path)
{
    m_datasetPath = path;
    start();
}

void EvaluationPanel::rerun()
{
    if (!m_datasetPath.isEmpty()) {
        start();
    }
}

void EvaluationPanel::cancel()
{
    if (m_cancel) {
        m_cancel->store(true);
    }
}

void EvaluationPanel::start()
{
    cancel(); // an older run stops after its current image
    const EvaluationSetup setup = m_provider ? m_provider() : EvaluationSetup{};
    m_decision = setup.decision;
    if (setup.detector.isEmpty()) {
        m_status->setText(tr("Load cascades first (File > Open Cascade Folder...), then "
                             "evaluate %1.")
                              .arg(QDir::toNativeSeparators(m_datasetPath)));
        Q_EMIT finished(false);
        return;
    }
    m_cancel = std::make_shared<std::atomic<bool>>(false);
    const int run = ++m_run;
    m_busy = true;
    m_rerun->setEnabled(false);
    m_cancelButton->setEnabled(true);
    m_progress->setRange(0, 0);
    m_progress->setVisible(true);
    m_status->setText(tr("Evaluating %1...").arg(QDir::toNativeSeparators(m_datasetPath)));

    DatasetEvaluationOptions options;
    options.search = setup.search;
    options.search.tracking = m_tracking->isChecked();
    options.decision = setup.decision;
    const QString path = m_datasetPath;
    const DetectorSpec spec = setup.detector;
    QPointer<EvaluationPanel> self(this);
    auto cancelFlag = m_cancel;
    QThreadPool::globalInstance()->start([=] {
        std::shared_ptr<DatasetEvaluation> result;
        QString error;
        try {
            QStringList errors;
            std::unique_ptr<DetectorKind> kind = loadDetectorKind(spec, &errors);
            if (!kind || !errors.isEmpty()) {
                error = errors.join(QLatin1Char('\n'));
            } else {
                const auto progress = [self, run](int done, int total) {
                    QMetaObject::invokeMethod(
                        qApp,
                        [self, run, done, total] {
                            if (self && self->m_run == run) {
                                self->m_progress->setRange(0, total);
                                self->m_progress->setValue(done);
                            }
                        },
                        Qt::QueuedConnection);
                };
                auto evaluation = DatasetEvaluation::run(
                    path, std::move(kind), options, &error, progress, cancelFlag.get());
                if (evaluation) {
                    result = std::make_shared<DatasetEvaluation>(std::move(*evaluation));
                }
            }
        } catch (const std::exception& e) {
            result.reset();
            error = QString::fromLocal8Bit(e.what());
        } catch (...) {
            result.reset();
            error = QStringLiteral("unknown exception");
        }
        QMetaObject::invokeMethod(
            qApp,
            [self, run, result, error] {
                if (self && self->m_run == run) {
                    self->finish(result, error);
                }
            },
            Qt::QueuedConnection);
    });
}

void EvaluationPanel::finish(std::shared_ptr<DatasetEvaluation> evaluation, const QString& error)
{
    m_busy = false;
    m_progress->setVisible(false);
    m_cancelButton->setEnabled(false);
    m_rerun->setEnabled(true);
    const QString name = QDir::toNativeSeparators(m_datasetPath);
    if (!evaluation) {
        m_status->setText(error.isEmpty() ? tr("Evaluation of %1 cancelled.").arg(name)
                                          : tr("Evaluation of %1 failed: %2").arg(name, error));
        // Nothing of an earlier dataset stays on show as if it were this one's.
        m_evaluation.reset();
        m_score = {};
        ++m_sweepRun;
        m_counts->clear();
        m_note->setVisible(false);
        m_cascades->setRowCount(0);
        m_errors->setRowCount(0);
        m_curve->clear();
        m_next->setEnabled(false);
        Q_EMIT finished(false);
        return;
    }
    m_evaluation = std::move(evaluation);
    ++m_runs;
    m_sweepKey.reset();
    m_status->setText(tr("%1: %n image(s), %2 ms per frame", nullptr, m_evaluation->frameCount())
                          .arg(name)
                          .arg(m_evaluation->msPerFrame(), 0, 'f', 1));
    m_note->setText(
        tr("Tracking was on: a threshold change is re-decided from this run's votes, which the "
           "search gathered around the first thresholds' hits. Run again for exact figures."));
    m_note->setVisible(!m_evaluation->isReplayExact());
    const QStringList& names = m_evaluation->cascadeNames();
    m_cascades->setRowCount(int(names.size()));
    for (int k = 0; k < int(names.size()); ++k) {
        m_cascades->setItem(k, 0, new QTableWidgetItem(names[k]));
    }
    showScore();
    Q_EMIT finished(true);
}

void EvaluationPanel::setDecisionOptions(const DecisionOptions& options)
{
    m_decision = options;
    if (m_evaluation) {
        showScore();
    }
}

void EvaluationPanel::showScore()
{
    m_score = m_evaluation->score(m_decision);
    const DetectionCounts& c = m_score.counts;
    m_counts->setText(countsText(c, m_decision));

    for (int k = 0; k < m_cascades->rowCount() && k < int(m_score.perCascade.size()); ++k) {
        const DetectionCounts& p = m_score.perCascade[size_t(k)];
        const QStringList cells{QString::number(p.truePositives), QString::number(p.falsePositives),
            QString::number(p.falseNegatives), QString::number(p.trueNegatives),
            QString::number(p.precision(), 'f', 3), QString::number(p.recall(), 'f', 3),
            QString::number(p.fMeasure(), 'f', 3)};
        for (int col = 0; col < cells.size(); ++col) {
            m_cascades->setItem(k, col + 1, numberItem(cells[col]));
        }
    }
    m_cascades->resizeColumnsToContents();

    // The curve over min_neighbours: made again only when the other thresholds change, on a
    // pool thread (a large dataset takes seconds), the newest request winning.
    const std::tuple<double, int, HistoryCount> key{
        m_decision.minPercentage, m_decision.historyLength, m_decision.historyCount};
    if (m_sweepKey != key) {
        m_sweepKey = key;
        const int sweep = ++m_sweepRun;
        const int top = std::clamp(m_evaluation->maxNeighbours() + 1, 1, kMaxSweepNeighbours);
        std::shared_ptr<const DatasetEvaluation> evaluation = m_evaluation;
        const DecisionOptions base = m_decision;
        QPointer<EvaluationPanel> self(this);
        QThreadPool::globalInstance()->start([self, sweep, top, evaluation, base] {
            auto points = std::make_shared<std::vector<SweepPoint>>();
            // A failed sweep leaves the curve empty; the counts beside it are the score's.
            runGuarded(tr("The PR curve"),
                [&] { *points = evaluation->sweepMinNeighbours(0, top, base); });
            QMetaObject::invokeMethod(
                qApp,
                [self, sweep, points] {
                    if (self && self->m_sweepRun == sweep) {
                        self->m_curve->setSweep(*points);
                        Q_EMIT self->curveReady();
                    }
                },
                Qt::QueuedConnection);
        });
    }
    m_curve->setCurrent(c);

    const std::vector<int> errors = m_score.errorFrames();
    m_errors->setRowCount(int(errors.size()));
    for (int row = 0; row < int(errors.size()); ++row) {
        const int i = errors[size_t(row)];
        const FrameOutcome& o = m_score.outcomes[size_t(i)];
        const TruthFrame& t = m_evaluation->truth()[size_t(i)];
        const QString kind = o.isMiss() && o.isFalseAlarm() ? tr("miss and false alarm")
            : o.isMiss()                                    ? tr("miss")
                                                            : tr("false alarm");
        auto* index = numberItem(QString::number(i + 1));
        index->setData(Qt::UserRole, i);
        m_errors->setItem(row, 0, index);
        auto* file = new QTableWidgetItem(t.file);
        file->setToolTip(QDir::toNativeSeparators(t.path));
        m_errors->setItem(row, 1, file);
        m_errors->setItem(row, 2, new QTableWidgetItem(kind));
        m_errors->setItem(row, 3,
            numberItem(t.ignored.empty()
                    ? QString::number(t.boxes.size())
                    : tr("%1 (+%2 ignored)").arg(t.boxes.size()).arg(t.ignored.size())));
    }
    m_errors->resizeColumnsToContents();
    m_next->setEnabled(!errors.empty());
}

void EvaluationPanel::activateRow(int row)
{
    if (!m_evaluation || row < 0 || row >= m_errors->rowCount()) {
        return;
    }
    const int index = m_errors->item(row, 0)->data(Qt::UserRole).toInt();
    Q_EMIT frameActivated(index, m_evaluation->truth()[size_t(index)].path);
}

void EvaluationPanel::showNextError()
{
    if (!m_evaluation) {
        return;
    }
    const int row = m_errors->currentRow();
    const int from = row >= 0 && m_errors->item(row, 0)
        ? m_errors->item(row, 0)->data(Qt::UserRole).toInt()
        : -1;
    int next = m_score.nextError(from);
    if (next < 0) {
        next = m_score.nextError(-1); // past the last one: from the top again
    }
    if (next < 0) {
        return;
    }
    const std::vector<int> errors = m_score.errorFrames();
    const int nextRow = int(std::find(errors.begin(), errors.end(), next) - errors.begin());
    m_errors->selectRow(nextRow);
    activateRow(nextRow);
}

} // namespace tandem
