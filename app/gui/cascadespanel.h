#pragma once

#include <QStringList>
#include <QWidget>

#include "detection/detectionresult.h"
#include "detection/searchoptions.h"

class QComboBox;
class QLabel;
class QTableWidget;

namespace tandem {

/**
 * @brief The Cascades dock: which cascade's windows the view draws, each cascade's counts of the
 *        detection shown (raw hits, neighbours, representative window; the paper's Fig. 8) and
 *        the decision line under them; with a BoW detector the model (file, SHA-256,
 *        vocabulary, window) instead of the cascade filter, and the representative's score.
 */
class CascadesPanel : public QWidget
{
    Q_OBJECT

public:
    explicit CascadesPanel(QWidget* parent = nullptr);

    /** @brief Fills the cascade filter and the table's row names. */
    void setCascadeNames(const QStringList& names);
    /**
     * @brief A BoW detector: @p description (its file, SHA-256, vocabulary and window) is shown
     *        instead of the cascade filter; empty: cascades again.
     */
    void setModelDescription(const QString& description);
    /** @brief What setModelDescription() shows (empty for cascades). */
    QString modelDescription() const;
    /** @brief The cascade whose windows are drawn, -1 for all. */
    int shownCascade() const;
    /**
     * @brief Shows @p detection's counts, the selected cascade in bold, and its decision at
     *        @p options. Items are kept and refilled: the live view calls it at camera rate.
     */
    void showDetection(const FrameDetection& detection, const DecisionOptions& options);

Q_SIGNALS:
    /** Emitted when the filter chose another cascade (or all). */
    void shownCascadeChanged();

private:
    QComboBox* m_cascadeFilter = nullptr;
    QTableWidget* m_table = nullptr;
    QLabel* m_decisionLabel = nullptr;
    QLabel* m_showLabel = nullptr;
    QLabel* m_modelLabel = nullptr;
    QStringList m_cascadeNames; ///< of the table's rows
};

} // namespace tandem
