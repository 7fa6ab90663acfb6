#include "bow/bowmodel.h"

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>

#include <QFile>
#include <QSaveFile>

namespace tandem {

namespace {

const char* const formatName = "tandem-bow-model";
const int formatVersion = 1;

} // namespace

cv::Rect2d BowModel::windowForBox(const cv::Rect2d& box) const
{
    const double aspect = double(geometry.window.height) / geometry.window.width;
    const double width
        = std::max(box.width / boxInWindow.width, box.height / (boxInWindow.height * aspect));
    const double height = width * aspect;
    const double cx = box.x + box.width / 2;
    const double cy = box.y + box.height / 2;
    return {cx - (boxInWindow.x + boxInWindow.width / 2) * width,
        cy - (boxInWindow.y + boxInWindow.height / 2) * height, width, height};
}

cv::Rect2d BowModel::boxForWindow(const cv::Rect2d& window) const
{
    return {window.x + boxInWindow.x * window.width, window.y + boxInWindow.y * window.height,
        boxInWindow.width * window.width, boxInWindow.height * window.height};
}

bool BowModel::save(const QString& path, QString* error) const
{
    if (vocabulary.empty() || !svm || !svm->isTrained()) {
        *error = QStringLiteral("%1: cannot be written: the model is not trained").arg(path);
        return false;
    }
    std::string text;
    try {
        cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
        fs << "format" << formatName;
        fs << "version" << formatVersion;
        fs << "window_width" << geometry.window.width;
        fs << "window_height" << geometry.window.height;
        fs << "cell" << geometry.cell;
        fs << "patch" << geometry.patch;
        fs << "step" << geometry.step;
        fs << "pyramid_levels" << geometry.pyramidLevels;
        fs << "box_in_window"
           << std::vector<double>{
                  boxInWindow.x, boxInWindow.y, boxInWindow.width, boxInWindow.height};
        fs << "min_window" << minWindowPx;
        fs << "max_window" << maxWindowPx;
        fs << "scale_factor" << scaleFactor;
        fs << "score_threshold" << scoreThreshold;
        fs << "nms_iou" << nmsIou;
        fs << "refine_windows" << refineWindows;
        fs << "training"
           << "{"
           << "dataset" << dataset.toStdString() << "c" << c << "positives" << positives
           << "negatives" << negatives << "seed" << int(seed) << "}";
        fs << "dictionary_size" << vocabulary.rows;
        fs << "vocabulary" << vocabulary;
        fs << "svm"
           << "{";
        svm->write(fs);
        fs << "}";
        text = fs.releaseAndGetString();
    } catch (const cv::Exception& e) {
        *error = QStringLiteral("%1: cannot be written: OpenCV: %2")
                     .arg(path, QString::fromStdString(e.err));
        return false;
    }
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        *error = QStringLiteral("%1: cannot be written: %2").arg(path, file.errorString());
        return false;
    }
    if (file.write(text.data(), qint64(text.size())) != qint64(text.size()) || !file.commit()) {
        *error = QStringLiteral("%1: write failed: %2").arg(path, file.errorString());
        return false;
    }
    return true;
}

std::optional<BowModel> BowModel::load(const QString& path, QString* error)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        *error = QStringLiteral("%1: cannot be read: %2").arg(path, file.errorString());
        return std::nullopt;
    }
    const QByteArray bytes = file.readAll();
    const auto fail = [&](const QString& why) {
        *error = QStringLiteral("%1: %2").arg(path, why);
        return std::nullopt;
    };
    if (bytes.isEmpty()) {
        return fail(QStringLiteral("empty file, not a BoW model"));
    }
    BowModel m;
    try {
        cv::FileStorage fs(bytes.toStdString(), cv::FileStorage::READ | cv::FileStorage::MEMORY);
        if (!fs.isOpened()) {
            return fail(QStringLiteral("not a YAML or XML file"));
        }
        const cv::FileNode format = fs["format"];
        if (!format.isString() || format.string() != formatName) {
            return fail(QStringLiteral("not a Tandem BoW model (no 'format: %1' field)")
                            .arg(QLatin1String(formatName)));
        }
        QString problem;
        // A number field within [lo, hi]; records the first problem.
        const auto number = [&](const char* name, double lo, double hi) {
            const cv::FileNode n = fs[name];
            if (!problem.isEmpty()) {
                return lo;
            }
            if (n.empty() || !(n.isInt() || n.isReal())) {
                problem = QStringLiteral("field '%1' is missing or not a number")
                              .arg(QLatin1String(name));
                return lo;
            }
            const double v = n.real();
            if (!(v >= lo && v <= hi)) {
                problem = QStringLiteral("field '%1' is %2, outside [%3, %4]")
                              .arg(QLatin1String(name))
                              .arg(v)
                              .arg(lo)
                              .arg(hi);
                return lo;
            }
            return v;
        };
        if (const int version = int(number("version", 1, 1000));
            problem.isEmpty() && version != formatVersion) {
            return fail(QStringLiteral("field 'version' is %1; this Tandem reads version %2")
                            .arg(version)
                            .arg(formatVersion));
        }
        m.geometry.window.width = int(number("window_width", 4, 1024));
        m.geometry.window.height = int(number("window_height", 4, 1024));
        m.geometry.cell = int(number("cell", 1, 1024));
        m.geometry.patch = int(number("patch", 1, 4096));
        m.geometry.step = int(number("step", 1, 4096));
        m.geometry.pyramidLevels = int(number("pyramid_levels", 1, 3));
        m.minWindowPx = number("min_window", 1, 1e6);
        m.maxWindowPx = number("max_window", 0, 1e6);
        m.scaleFactor = number("scale_factor", 1.01, 10);
        m.scoreThreshold = number("score_threshold", -1e6, 1e6);
        m.nmsIou = number("nms_iou", 0, 1);
        // Models written before the field existed are searched as they were.
        m.refineWindows = fs["refine_windows"].empty() ? 0 : int(number("refine_windows", 0, 100));
        const int words = int(number("dictionary_size", 1, 1000000));
        if (!problem.isEmpty()) {
            return fail(problem);
        }
        const BowGeometry& g = m.geometry;
        if (g.window.width % g.cell != 0 || g.window.height % g.cell != 0) {
            return fail(QStringLiteral("field 'cell' (%1) does not divide the window (%2x%3)")
                            .arg(g.cell)
                            .arg(g.window.width)
                            .arg(g.window.height));
        }
        if (g.step % g.cell != 0) {
            return fail(QStringLiteral("field 'step' (%1) is not a multiple of 'cell' (%2)")
                            .arg(g.step)
                            .arg(g.cell));
        }
        std::vector<double> box;
        fs["box_in_window"] >> box;
        if (box.size() != 4 || !(box[2] > 0 && box[3] > 0 && box[0] >= 0 && box[1] >= 0)
            || box[0] + box[2] > 1 + 1e-9 || box[1] + box[3] > 1 + 1e-9) {
            return fail(QStringLiteral(
                "field 'box_in_window' is not four fractions x, y, width, height of the window"));
        }
        m.boxInWindow = {box[0], box[1], box[2], box[3]};
        fs["vocabulary"] >> m.vocabulary;
        if (m.vocabulary.rows != words || m.vocabulary.cols != 128
            || m.vocabulary.type() != CV_32F) {
            return fail(QStringLiteral("field 'vocabulary' is not a %1 x 128 float matrix "
                                       "('dictionary_size' %1)")
                            .arg(words));
        }
        const cv::FileNode training = fs["training"];
        if (training.isMap()) {
            m.dataset = QString::fromStdString(std::string(training["dataset"]));
            m.c = double(training["c"]);
            m.positives = int(training["positives"]);
            m.negatives = int(training["negatives"]);
            m.seed = unsigned(int(training["seed"]));
        }
        const cv::FileNode svmNode = fs["svm"];
        if (!svmNode.isMap()) {
            return fail(QStringLiteral("field 'svm' is missing"));
        }
        m.svm = cv::ml::SVM::create();
        m.svm->read(svmNode);
        if (!m.svm->isTrained() || m.svm->getKernelType() != cv::ml::SVM::LINEAR
            || m.svm->getVarCount() != m.featureLength() || m.svm->getSupportVectors().rows != 1) {
            return fail(QStringLiteral("field 'svm' is not a trained linear SVM over %1 "
                                       "features")
                            .arg(m.featureLength()));
        }
    } catch (const cv::Exception& e) {
        return fail(QStringLiteral("not a readable BoW model (truncated or damaged?): OpenCV: %1")
                        .arg(QString::fromStdString(e.err)));
    }
    return m;
}

} // namespace tandem
