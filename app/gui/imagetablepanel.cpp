#include "imagetablepanel.h"

#include <QApplication>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPointer>
#include <QPushButton>
#include <QSaveFile>
#include <QTableWidget>
#include <QThreadPool>
#include <QVBoxLayout>

#include "detection/viewclass.h"
#include "workerguard.h"

namespace tandem {

ImageTablePanel::ImageTablePanel(QWidget* parent)
    : QWidget(parent)
{
    m_view = new QTableWidget(0, 0, this);
    m_view->setObjectName(QStringLiteral("imageTable"));
    m_view->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_view->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_view->setSelectionMode(QAbstractItemView::SingleSelection);

    m_view->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_view->setToolTip(tr("Neighbours of each cascade on each image; click an image to show it"));
    connect(m_view, &QTableWidget::cellClicked, this, [this](int row, int) {
        if (!m_busy && row >= 0 && row < int(m_table.rows.size())) {
            Q_EMIT imageActivated(m_table.rows[size_t(row)].path);
        }
    });
    m_status
        = new QLabel(tr("Open several images (File > Open Images into Table...) to compare the "
                        "cascades on them."),
            this);
    m_status->setWordWrap(true);
    m_export = new QPushButton(tr("Export Table as CSV..."), this);
    m_export->setEnabled(false);
    connect(m_export, &QPushButton::clicked, this, &ImageTablePanel::chooseExportFile);
    auto* bottom = new QHBoxLayout;
    bottom->addWidget(m_status, 1);
    bottom->addWidget(m_export);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(m_view, 1);
    layout->addLayout(bottom);
}

ImageTablePanel::~ImageTablePanel()
{
    if (m_cancel) {
        m_cancel->store(true);
    }
}

void ImageTablePanel::run(const DetectorSpec& spec, const QStringList& images,
    const SearchOptions& search, const DecisionOptions& decision)
{
    if (m_cancel) {
        m_cancel->store(true); // the older run stops after its current image
    }
    m_cancel = std::make_shared<std::atomic<bool>>(false);
    const int run = ++m_run;
    m_busy = true;
    m_export->setEnabled(false);
    Q_EMIT exportAvailable(false);
    m_status->setText(tr("Detecting on %n image(s)...", nullptr, int(images.size())));
    QPointer<ImageTablePanel> self(this);
    auto cancel = m_cancel;
    QThreadPool::globalInstance()->start([=] {
        ImageTable table;
        QString error;
        const auto progress = [self, run](int done, int total) {
            QMetaObject::invokeMethod(
                qApp,
                [self, run, done, total] {
                    if (self && self->m_run == run) {
                        self->m_status->setText(
                            tr("Detecting: %1 of %2 images done...").arg(done).arg(total));
                    }
                },
                Qt::QueuedConnection);
        };
        bool ok = false;
        const QString thrown = runGuarded(tr("The image table"), [&] {
            ok = runImageTable(
                spec, images, search, decision, &table, &error, progress, cancel.get());
        });
        if (!thrown.isEmpty()) {
            ok = false;
            error = thrown;
        }
        if (cancel->load()) {
            return;
        }
        QMetaObject::invokeMethod(
            qApp,
            [self, run, ok, table = std::move(table), error]() mutable {
                if (!self || self->m_run != run) {
                    return;
                }
                self->m_busy = false;
                if (!ok) {
                    self->m_status->setText(tr("No table: %1").arg(error));
                    Q_EMIT self->finished(false);
                    return;
                }
                self->m_table = std::move(table);
                self->showTable();
                Q_EMIT self->finished(true);
            },
            Qt::QueuedConnection);
    });
}

void ImageTablePanel::showTable()
{
    const ImageTable& t = m_table;
    const int cascades = int(t.cascades.size());
    QStringList headers{tr("Image")};
    // Long cascade names would push the other columns out of sight: elided in the header, in
    // full in its tooltip.
    for (const QString& name : t.cascades) {
        headers << m_view->fontMetrics().elidedText(name, Qt::ElideMiddle, 150);
    }
    headers << tr("Selected") << tr("Hit") << tr("Class");
    m_view->clear();
    m_view->setColumnCount(int(headers.size()));
    m_view->setHorizontalHeaderLabels(headers);
    for (int k = 0; k < cascades; ++k) {
        m_view->horizontalHeaderItem(1 + k)->setToolTip(t.cascades.value(k));
    }
    m_view->setRowCount(int(t.rows.size()));
    int hits = 0;
    for (int row = 0; row < int(t.rows.size()); ++row) {
        const ImageTableRow& r = t.rows[size_t(row)];
        auto* name = new QTableWidgetItem(QFileInfo(r.path).fileName());
        name->setToolTip(QDir::toNativeSeparators(r.path));
        m_view->setItem(row, 0, name);
        if (!r.error.isEmpty()) {
            auto* error = new QTableWidgetItem(tr("cannot be read"));
            error->setToolTip(r.error);
            error->setForeground(QColor(180, 0, 0));
            m_view->setItem(row, 1, error);
            continue;
        }
        const Decision& d = r.decision;
        hits += d.hit ? 1 : 0;
        for (int k = 0; k < cascades && size_t(k) < r.neighbours.size(); ++k) {
            auto* cell = new QTableWidgetItem(QString::number(r.neighbours[size_t(k)]));
            cell->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            cell->setToolTip(tr("%1: %2 neighbours, %3 raw hits")
                                 .arg(t.cascades.value(k))
                                 .arg(r.neighbours[size_t(k)])
                                 .arg(r.rawHits[size_t(k)]));
            if (d.selected == k) {
                QFont font = cell->font();
                font.setBold(true);
                cell->setFont(font);
                if (d.hit) {
                    cell->setBackground(QColor(190, 235, 190));
                }
            }
            m_view->setItem(row, 1 + k, cell);
        }
        m_view->setItem(row, 1 + cascades,
            new QTableWidgetItem(d.selected >= 0 ? t.cascades.value(d.selected) : tr("-")));
        m_view->setItem(row, 2 + cascades, new QTableWidgetItem(d.hit ? tr("yes") : tr("no")));
        m_view->setItem(row, 3 + cascades, new QTableWidgetItem(viewClassName(d.viewClass)));
    }
    m_view->resizeColumnsToContents();
    m_status->setText(tr("%1 images, %2 with a hit; the selected cascade in bold, green when "
                         "it was a hit.")
                          .arg(t.rows.size())
                          .arg(hits));
    m_export->setEnabled(!t.rows.empty());
    Q_EMIT exportAvailable(!t.rows.empty());
}

bool ImageTablePanel::exportCsv(const QString& path, QString* error) const
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Text) || file.write(m_table.csv().toUtf8()) < 0
        || !file.commit()) {
        *error = tr("'%1' cannot be written: %2").arg(path, file.errorString());
        return false;
    }
    return true;
}

void ImageTablePanel::chooseExportFile()
{
    if (m_table.rows.empty()) {
        return;
    }
    const QString path = QFileDialog::getSaveFileName(this, tr("Export Table as CSV"),
        QDir(m_lastExportDir).filePath(QStringLiteral("cascades-per-image.csv")),
        tr("CSV files (*.csv)"));
    if (path.isEmpty()) {
        return;
    }
    m_lastExportDir = QFileInfo(path).absolutePath();
    QString error;
    if (!exportCsv(path, &error)) {
        QMessageBox::warning(this, tr("Export Table as CSV"), error);
        return;
    }
    m_status->setText(tr("Exported to %1").arg(QDir::toNativeSeparators(path)));
}

} // namespace tandem
