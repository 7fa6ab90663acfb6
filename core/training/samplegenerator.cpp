#include "training/samplegenerator.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <QDir>
#include <QFile>
#include <QFileInfo>

#include "annotation/imglabdataset.h"
#include "video/framesource.h"

namespace tandem {

namespace {

cv::Mat readGrey(const QString& path)
{
    return cv::imread(QFile::encodeName(path).toStdString(), cv::IMREAD_GRAYSCALE);
}

/** @brief @p grey scaled down so that its longer side is at most kMaxBackgroundSide. */
cv::Mat capped(cv::Mat grey)
{
    const int side = std::max(grey.cols, grey.rows);
    if (side <= kMaxBackgroundSide) {
        return grey;
    }
    const double f = double(kMaxBackgroundSide) / side;
    cv::Mat small;
    cv::resize(grey, small,
        cv::Size(std::max(1, cvRound(grey.cols * f)), std::max(1, cvRound(grey.rows * f))), 0, 0,
        cv::INTER_AREA);
    return small;
}

} // namespace

SampleGenerator::SampleGenerator(cv::Size window, std::uint32_t seed, AugmentOptions augment)
    : m_window(window)
    , m_rng(seed * 0x9E3779B97F4A7C15ull + 7)
    , m_augment(augment)
{ }

int SampleGenerator::addDataset(
    const QString& datasetXml, const QStringList& labels, QString* error)
{
    const auto dataset = ImglabDataset::load(datasetXml, error);
    if (!dataset) {
        return -1;
    }
    int added = 0;
    for (const ImglabImage& image : dataset->images) {
        std::vector<const ImglabBox*> boxes;
        for (const ImglabBox& b : image.boxes) {
            if (!b.ignore && b.rect.area() > 0 && (labels.isEmpty() || labels.contains(b.label))) {
                boxes.push_back(&b);
            }
        }
        if (boxes.empty()) {
            continue;
        }
        const QString path = ImglabDataset::resolve(datasetXml, image.file);
        const cv::Mat grey = readGrey(path);
        if (grey.empty()) {
            *error = QStringLiteral("%1: image '%2' cannot be read").arg(datasetXml, path);
            return -1;
        }
        for (const ImglabBox* b : boxes) {
            const cv::Rect image(0, 0, grey.cols, grey.rows);
            if ((b->rect & image).area() < b->rect.area() / 2) {
                *error = QStringLiteral("%1: a box of '%2' (%3x%4 at %5,%6) lies mostly outside "
                                        "the %7x%8 image")
                             .arg(datasetXml, path)
                             .arg(b->rect.width)
                             .arg(b->rect.height)
                             .arg(b->rect.x)
                             .arg(b->rect.y)
                             .arg(grey.cols)
                             .arg(grey.rows);
                return -1;
            }
            // The window's aspect at the box's width, on the box's bottom edge.
            const int h = std::max(
                1, int(std::lround(b->rect.width * double(m_window.height) / m_window.width)));
            const cv::Rect crop(b->rect.x, b->rect.y + b->rect.height - h, b->rect.width, h);
            if (crop.width < m_window.width || crop.height < m_window.height) {
                continue; // smaller than the window: it would only be blown up
            }
            m_sources.push_back({grey, crop});
            ++added;
        }
    }
    return added;
}

int SampleGenerator::addCrops(const QString& dir, QString* error)
{
    QString why;
    auto source = openFrameSource(dir, &why);
    if (!source) {
        *error = why;
        return -1;
    }
    int added = 0;
    Frame frame;
    while (source->read(frame)) {
        cv::Mat grey;
        cv::cvtColor(frame.image, grey, cv::COLOR_BGR2GRAY);
        if (grey.cols < m_window.width || grey.rows < m_window.height) {
            *error = QStringLiteral("crop '%1' is %2x%3, smaller than the %4x%5 window")
                         .arg(frame.name)
                         .arg(grey.cols)
                         .arg(grey.rows)
                         .arg(m_window.width)
                         .arg(m_window.height);
            return -1;
        }
        m_sources.push_back({grey, cv::Rect(0, 0, grey.cols, grey.rows)});
        ++added;
    }
    if (!source->errorString().isEmpty()) {
        *error = source->errorString();
        return -1;
    }
    return added;
}

cv::Mat SampleGenerator::cut(const Source& s, bool augment)
{
    cv::Rect crop = s.crop;
    double angle = 0;
    double gain = 1;
    double offset = 0;
    bool flip = false;
    if (augment) {
        const double j = m_augment.maxShiftFraction;
        crop.x += int(std::lround(m_rng.uniform(-j, j) * crop.width));
        crop.y += int(std::lround(m_rng.uniform(-j, j) * crop.height));
        angle = m_rng.uniform(-m_augment.maxRotationDeg, m_augment.maxRotationDeg);
        gain = m_rng.uniform(1 - m_augment.contrast, 1 + m_augment.contrast);
        offset = m_rng.uniform(-m_augment.brightness, m_augment.brightness);
        flip = m_augment.mirror && (m_rng.next() & 1);
    }
    // Rotate about the crop's centre, then cut, replicating the border where the crop
    // reaches outside the image.
    const cv::Point2f centre(crop.x + crop.width / 2.f, crop.y + crop.height / 2.f);
    cv::Mat rotation = cv::getRotationMatrix2D(centre, angle, 1.0);
    rotation.at<double>(0, 2) -= crop.x;
    rotation.at<double>(1, 2) -= crop.y;
    cv::Mat window;
    cv::warpAffine(s.grey, window, rotation, crop.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    cv::resize(window, window, m_window, 0, 0, cv::INTER_AREA);
    if (flip) {
        cv::flip(window, window, 1);
    }
    window.convertTo(window, CV_8U, gain, offset + 128.0 * (1.0 - gain));
    return window;
}

std::vector<cv::Mat> SampleGenerator::generate(int count)
{
    std::vector<cv::Mat> out;
    if (m_sources.empty()) {
        return out;
    }
    for (int i = 0; i < count; ++i) {
        const size_t k = size_t(i) % m_sources.size();
        out.push_back(cut(m_sources[k], i >= int(m_sources.size())));
    }
    return out;
}

std::vector<cv::Mat> loadBackgrounds(const QString& path, QString* error)
{
    std::vector<cv::Mat> out;
    const QFileInfo info(path);
    if (info.isFile() && info.suffix().compare(QLatin1String("xml"), Qt::CaseInsensitive) == 0) {
        const auto dataset = ImglabDataset::load(path, error);
        if (!dataset) {
            return {};
        }
        for (const ImglabImage& image : dataset->images) {
            if (!image.boxes.empty()) {
                continue;
            }
            const QString file = ImglabDataset::resolve(path, image.file);
            cv::Mat grey = readGrey(file);
            if (grey.empty()) {
                *error = QStringLiteral("%1: background '%2' cannot be read").arg(path, file);
                return {};
            }
            out.push_back(capped(grey));
        }
        if (out.empty()) {
            *error = QStringLiteral("%1: no image without boxes to use as background").arg(path);
        }
        return out;
    }
    QString why;
    auto source = openFrameSource(path, &why);
    if (!source) {
        *error = QStringLiteral("backgrounds: %1").arg(why);
        return {};
    }
    Frame frame;
    while (source->read(frame)) {
        cv::Mat grey;
        cv::cvtColor(frame.image, grey, cv::COLOR_BGR2GRAY);
        out.push_back(capped(grey));
    }
    if (!source->errorString().isEmpty()) {
        *error = QStringLiteral("backgrounds: %1").arg(source->errorString());
        return {};
    }
    return out;
}

} // namespace tandem
