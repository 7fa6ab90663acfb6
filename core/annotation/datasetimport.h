#pragma once

#include <functional>
#include <optional>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include <QString>

#include "annotation/imglabdataset.h"

namespace tandem {

/**
 * @brief The pixel size of an image file read from its header alone (PNG, JPEG, BMP, PNM),
 *        else by decoding it with OpenCV; none when it is not an image OpenCV reads.
 */
std::optional<cv::Size> readImageSize(const QString& path);

/**
 * @brief A dataset of the images of @p folder (by imageFileSuffixes(), sorted by name), for a
 *        dataset file at @p datasetPath: each image's `file` relative to that file's folder
 *        (absolute when it is on no common root), `width`/`height` from the image's header.
 * @return none with @p error naming the folder when it cannot be read or holds no image
 */
std::optional<ImglabDataset> datasetFromImageFolder(
    const QString& folder, const QString& datasetPath, QString* error);

struct VideoImportOptions
{
    int every = 1;     ///< keep every Nth frame: frames 0, N, 2N...
    int maxFrames = 0; ///< stop after this many kept frames; 0: the whole video
};

/**
 * @brief Writes the kept frames of @p video as PNGs `frames/000000.png`, ... (named by their
 *        frame number in the video) under @p outDir, and returns the dataset of them for a file
 *        in @p outDir (`file='frames/000030.png'`, width and height set). Each PNG is written
 *        through a temporary file renamed into place.
 * @param progress called after each written frame with the frames kept so far; returning
 *        false stops (the dataset then holds the frames written until then)
 * @return none with @p error naming the video or the frame on failure
 */
std::optional<ImglabDataset> datasetFromVideo(const QString& video, const QString& outDir,
    const VideoImportOptions& options, QString* error,
    const std::function<bool(int kept)>& progress = {});

/** @brief `dataset.xml` in @p outDir: where `tandem-cli dataset from-video` writes the file. */
QString videoDatasetPath(const QString& outDir);

/**
 * @brief Writes @p image to @p path (the format from its extension, PNG for the frames) through
 *        a temporary name renamed into place, so no half-written frame is ever there.
 * @param error names the file on failure
 */
bool writeImageFile(const QString& path, const cv::Mat& image, QString* error);

/** @brief @p file as an imglab `file` attribute for a dataset at @p datasetPath: relative to
 *         its folder when under it or near it, else absolute. */
QString datasetRelativePath(const QString& datasetPath, const QString& file);

} // namespace tandem
