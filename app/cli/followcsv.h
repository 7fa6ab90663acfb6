#pragma once

#include <memory>
#include <optional>

#include <QSaveFile>
#include <QString>
#include <QTextStream>

#include "control/followcontroller.h"

namespace tandem::cli {

/** @brief What the simulated world knows of a period beside the loop's own values. */
struct FollowCsvTruth
{
    double distanceCm = 0;
    double offsetCm = 0;
    double yawDeg = 0;
    std::optional<double> capturedDistanceCm; ///< when the period's detection was captured
    std::optional<double> capturedOffsetCm;
};

/**
 * @brief The follow runs' CSV, one row per control period: `follow --sim`'s columns, and the
 *        same without the truth columns for a real robot (`follow --host`).
 *
 * Written through a temporary file renamed into place by commit(), so a run that fails leaves
 * no half-written CSV under the name asked for.
 */
class FollowCsv
{
public:
    /** @brief The columns (no newline); @p truth: with the simulated world's. */
    static QString header(bool truth);

    /**
     * @brief Opens @p path for writing.
     * @param error names the file when it cannot be written
     */
    bool open(const QString& path, bool truth, QString* error);
    bool isOpen() const { return m_stream != nullptr; }

    /** @brief One period; @p truth must be set when the file has truth columns. */
    void write(double tS, const FollowStep& step, const QString& viewClass,
        const std::optional<double>& estimatedYawDeg, const FollowCsvTruth* truth);

    /** @brief Flushes and renames into place; false with @p error naming the file. */
    bool commit(QString* error);

private:
    std::unique_ptr<QSaveFile> m_file;
    std::unique_ptr<QTextStream> m_stream;
    bool m_truth = false;
};

} // namespace tandem::cli
