#pragma once

#include <memory>
#include <vector>

#include <opencv2/core/types.hpp>

#include <QString>
#include <QStringList>

#include "detection/viewclass.h"

namespace cv {
class CascadeClassifier;
}

namespace tandem {

class StumpCascade;

/**
 * @brief What the bank knows of one loaded cascade.
 */
struct CascadeInfo
{
    QString name;        ///< the file's base name, e.g. `wifi_side`
    QString path;        ///< absolute path of the XML file
    cv::Size windowSize; ///< training window, e.g. 50x22
    QString featureType; ///< `HAAR`, `LBP` or `HOG`
    CascadeRole role = CascadeRole::Other;
    /** Tandem's own evaluator covers it (stump-based HAAR, traincascade format). */
    bool ownEvaluator = false;
};

/**
 * @brief A file the bank could not load, with the reason.
 */
struct CascadeLoadError
{
    QString path;
    QString message; ///< names the file and the problem, ready to show
};

/**
 * @brief Any number of OpenCV cascade classifiers, each named by its file's base name.
 *
 * Reads both XML formats OpenCV 4 understands: the new traincascade format (Haar with or
 * without tilted features, LBP) and the old haartraining format, which OpenCV converts on load.
 * A file that fails is reported in errors() and the others keep working.
 *
 * A cascade is not re-entrant: classifier(i) may be used by one thread at a time. Different
 * cascades may run on different threads at once.
 */
class CascadeBank
{
public:
    CascadeBank();
    ~CascadeBank();
    CascadeBank(CascadeBank&&) noexcept;
    CascadeBank& operator=(CascadeBank&&) noexcept;

    /**
     * @brief Loads one cascade file and appends it to the bank.
     * @return true when loaded; otherwise the reason is appended to errors()
     */
    bool load(const QString& path);

    /** @brief Loads every file of @p paths; returns how many loaded. */
    int load(const QStringList& paths);

    /**
     * @brief Loads every `*.xml` of @p dir, sorted by name.
     * @return how many loaded; a folder that cannot be read or holds no XML is an error
     */
    int loadDirectory(const QString& dir);

    /** @brief Removes every cascade and error. */
    void clear();

    int size() const { return int(m_cascades.size()); }
    bool isEmpty() const { return m_cascades.empty(); }
    const CascadeInfo& info(int index) const;
    cv::CascadeClassifier& classifier(int index);
    /** @brief Tandem's evaluator of the cascade, or null when it does not cover it. */
    const StumpCascade* ownEvaluator(int index) const;
    /** @brief Index of the cascade named @p name, or -1. */
    int indexOf(const QString& name) const;
    QStringList names() const;

    const std::vector<CascadeLoadError>& errors() const { return m_errors; }
    /** @brief All errors, one per line. */
    QString errorString() const;

private:
    struct Entry;
    std::vector<std::unique_ptr<Entry>> m_cascades;
    std::vector<CascadeLoadError> m_errors;
};

} // namespace tandem
