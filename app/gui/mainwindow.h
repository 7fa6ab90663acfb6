#pragma once

#include <memory>
#include <optional>

#include <opencv2/core/mat.hpp>

#include <QMainWindow>
#include <QStringList>

#include "detection/detectionresult.h"

class QComboBox;
class QLabel;
class QTableWidget;

namespace tandem {

class Detector;
class DetectionView;

/**
 * @brief Tandem's window for now: open an image, run the cascades, see raw hits (red) and
 *        representative windows (blue) with each cascade's counts (the paper's Fig. 8).
 */
class MainWindow : public QMainWindow
{
    Q_OBJECT

public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    /** @brief Replaces the cascades; errors are shown, the files that load are kept. */
    bool setCascades(const QStringList& files);
    /** @brief Opens an image and runs the cascades on it. */
    bool openImage(const QString& path);

    /** @brief The last detection shown, if any. */
    const std::optional<FrameDetection>& lastDetection() const { return m_last; }
    DetectionView* view() const { return m_view; }
    bool isBusy() const { return m_busy; }

Q_SIGNALS:
    /** Emitted when a detection has been shown. */
    void detectionShown();

private:
    void buildUi();
    void chooseImage();
    void chooseCascadeFolder();
    void chooseCascadeFiles();
    void runDetection();
    void showDetection(const FrameDetection& detection);
    void showAbout();

    DetectionView* m_view = nullptr;
    QTableWidget* m_table = nullptr;
    QComboBox* m_cascadeFilter = nullptr;
    QLabel* m_decisionLabel = nullptr;

    std::shared_ptr<Detector> m_detector;
    QStringList m_cascadeFiles;
    cv::Mat m_image;
    QString m_imagePath;
    std::optional<FrameDetection> m_last;
    bool m_busy = false;
    bool m_rerun = false;
};

} // namespace tandem
