#include "cascadespanel.h"

#include <QComboBox>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

#include "decisiontext.h"

namespace tandem {

CascadesPanel::CascadesPanel(QWidget* parent)
    : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    m_cascadeFilter = new QComboBox(this);
    m_cascadeFilter->setToolTip(tr("Draw the windows of one cascade or of all"));
    connect(m_cascadeFilter, &QComboBox::currentIndexChanged, this,
        &CascadesPanel::shownCascadeChanged);
    m_table = new QTableWidget(0, 4, this);
    m_table->setHorizontalHeaderLabels(
        {tr("Cascade"), tr("Raw hits"), tr("Neighbours"), tr("Representative")});
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->verticalHeader()->hide();
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_decisionLabel = new QLabel(this);
    m_decisionLabel->setWordWrap(true);
    m_showLabel = new QLabel(tr("Show:"), this);
    m_modelLabel = new QLabel(this);
    m_modelLabel->setObjectName(QStringLiteral("modelDescription"));
    m_modelLabel->setWordWrap(true);
    m_modelLabel->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_modelLabel->hide();
    layout->addWidget(m_modelLabel);
    layout->addWidget(m_showLabel);
    layout->addWidget(m_cascadeFilter);
    layout->addWidget(m_table, 1);
    layout->addWidget(m_decisionLabel);
    setMinimumWidth(480);
}

void CascadesPanel::setCascadeNames(const QStringList& names)
{
    m_cascadeNames = names;
    m_cascadeFilter->blockSignals(true);
    m_cascadeFilter->clear();
    m_cascadeFilter->addItem(tr("All cascades"));
    m_cascadeFilter->addItems(names);
    m_cascadeFilter->blockSignals(false);
}

void CascadesPanel::setModelDescription(const QString& description)
{
    m_modelLabel->setText(description);
    m_modelLabel->setVisible(!description.isEmpty());
    // One model: nothing to filter.
    m_showLabel->setVisible(description.isEmpty());
    m_cascadeFilter->setVisible(description.isEmpty());
    if (!description.isEmpty()) {
        m_cascadeFilter->setCurrentIndex(0);
    }
}

QString CascadesPanel::modelDescription() const
{
    return m_modelLabel->text();
}

int CascadesPanel::shownCascade() const
{
    return m_cascadeFilter->currentIndex() - 1;
}

void CascadesPanel::showDetection(const FrameDetection& detection, const DecisionOptions& options)
{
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
            if (c.score) {
                rep = tr("%1, score %2").arg(rep, QString::number(*c.score, 'f', 2));
            }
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
    m_decisionLabel->setText(decisionText(detection, m_cascadeNames, options));
}

} // namespace tandem
