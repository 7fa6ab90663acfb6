#pragma once

#include <atomic>
#include <memory>

#include <QString>
#include <QStringList>
#include <QWidget>

#include "detection/decision.h"
#include "detection/searchoptions.h"
#include "evaluation/imagetable.h"

class QLabel;
class QPushButton;
class QTableWidget;

namespace tandem {

/**
 * @brief The paper's Fig. 15a on still images: a table of every cascade's neighbours on each
 *        of several images, the selected cascade and whether it was a hit, made off the GUI
 *        thread and exported as CSV.
 *
 * One row per image; the selected cascade's cell is bold, a hit's also green. Activating a row
 * emits imageActivated() with its file.
 */
class ImageTablePanel : public QWidget
{
    Q_OBJECT

public:
    explicit ImageTablePanel(QWidget* parent = nullptr);
    /** @brief Asks a running table to stop; its result is dropped. */
    ~ImageTablePanel() override;

    /**
     * @brief Runs the detector @p spec names (cascades or a BoW model) on @p images on a pool
     *        thread; finished() tells when the table is there. A table still running is
     *        cancelled and its result dropped.
     */
    void run(const DetectorSpec& spec, const QStringList& images, const SearchOptions& search,
        const DecisionOptions& decision);
    bool isBusy() const { return m_busy; }
    /** @brief The last finished table. */
    const ImageTable& table() const { return m_table; }
    QTableWidget* tableWidget() const { return m_view; }

    /**
     * @brief Writes table() as CSV to @p path, whole or not at all (QSaveFile).
     * @param error set to the file's name and the reason on failure
     */
    bool exportCsv(const QString& path, QString* error) const;
    /** @brief Asks for a file and exports there, telling the user what went wrong. */
    void chooseExportFile();

Q_SIGNALS:
    /** Emitted when a run has ended, with @p ok false when its cascades did not load. */
    void finished(bool ok);
    void imageActivated(const QString& path);
    /** Emitted when the export becomes possible or impossible. */
    void exportAvailable(bool available);

private:
    void showTable();

    QTableWidget* m_view = nullptr;
    QLabel* m_status = nullptr;
    QPushButton* m_export = nullptr;
    ImageTable m_table;
    std::shared_ptr<std::atomic<bool>> m_cancel;
    int m_run = 0; ///< the current run's number; results of older runs are dropped
    bool m_busy = false;
    QString m_lastExportDir;
};

} // namespace tandem
