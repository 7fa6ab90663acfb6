#include "decisiontext.h"

#include <QCoreApplication>

#include "detection/viewclass.h"

namespace tandem {

QString decisionText(
    const FrameDetection& detection, const QStringList& names, const DecisionOptions& options)
{
    const Decision& d = detection.decision;
    if (d.selected < 0 || d.selected >= int(detection.cascades.size())) {
        return QCoreApplication::translate("DecisionText", "No cascade found anything.");
    }
    const QString name
        = d.selected < names.size() ? names[d.selected] : QString::number(d.selected);
    const int neighbours = detection.cascades[size_t(d.selected)].neighbours;
    if (d.hit) {
        return QCoreApplication::translate("DecisionText", "Hit: %1 with %2 neighbours (class: %3)")
            .arg(name)
            .arg(neighbours)
            .arg(viewClassName(d.viewClass));
    }
    const QString passed = QCoreApplication::translate("DecisionText", "passed");
    const QString failed = QCoreApplication::translate("DecisionText", "failed");
    const bool enoughNeighbours = neighbours > options.minNeighbours;
    const bool enoughShare = d.sharePercent > options.minPercentage;
    return QCoreApplication::translate("DecisionText",
        "No hit: best is %1. Neighbours %2 > %3: %4. Share of the recent frames %5 % > "
        "%6 %: %7.")
        .arg(name)
        .arg(neighbours)
        .arg(options.minNeighbours)
        .arg(enoughNeighbours ? passed : failed)
        .arg(d.sharePercent, 0, 'f', 0)
        .arg(options.minPercentage, 0, 'f', 0)
        .arg(enoughShare ? passed : failed);
}

QString countsText(const DetectionCounts& c, const DecisionOptions& options)
{
    return QCoreApplication::translate("tandem::EvaluationPanel",
        "TP %1, FP %2, FN %3, TN %4: precision %5, recall %6, F %7 "
        "(min_neighbours %8, min_percentage %9 %)")
        .arg(c.truePositives)
        .arg(c.falsePositives)
        .arg(c.falseNegatives)
        .arg(c.trueNegatives)
        .arg(c.precision(), 0, 'f', 3)
        .arg(c.recall(), 0, 'f', 3)
        .arg(c.fMeasure(), 0, 'f', 3)
        .arg(options.minNeighbours)
        .arg(options.minPercentage, 0, 'f', 0);
}

} // namespace tandem
