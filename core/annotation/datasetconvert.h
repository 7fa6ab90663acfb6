#pragma once

#include <optional>

#include <QString>
#include <QStringList>

#include "annotation/imglabdataset.h"

namespace tandem {

/** @brief The dataset forms Tandem reads and writes. */
enum class DatasetFormat
{
    Imglab, ///< one dlib imglab XML file
    Voc,    ///< a folder of Pascal VOC XML files, one per image
    Yolo    ///< a folder of YOLO txt files, one per image, and classes.txt
};

QString datasetFormatName(DatasetFormat format);
std::optional<DatasetFormat> datasetFormatFromName(const QString& name);

/**
 * @brief The form of an existing @p path: a file is imglab; a folder with `classes.txt` is
 *        YOLO; a folder with VOC `<annotation>` XML files (or an `Annotations/` folder of them)
 *        is VOC; none otherwise.
 */
std::optional<DatasetFormat> detectDatasetFormat(const QString& path);

/** @brief What a conversion did, for its summary line. */
struct ConvertReport
{
    int images = 0;
    int boxes = 0;
    /** Boxes the target form cannot hold (YOLO has no ignore flag: ignored boxes are left
     *  out rather than turned into positives). */
    int boxesLeftOut = 0;
    QStringList classes; ///< YOLO: the class list, in class-number order
};

/**
 * @brief Pascal VOC: `<outDir>/<image stem>.xml` per image.
 *
 * `<annotation><folder/><filename/><path/><size><width/><height/><depth/></size>
 * <object><name/><pose/><truncated/><difficult/><occluded/><ignore/><bndbox><xmin/><ymin/>
 * <xmax/><ymax/></bndbox></object></annotation>`.
 *
 * VOC counts pixels from 1 and its box includes both corners; imglab (dlib) counts from 0 and
 * gives a width: `xmin = left + 1`, `xmax = left + width` (the last pixel, `left + width - 1`,
 * plus one), the same for y; a 50-pixel box at left 10 is `xmin 11 xmax 60`. `name` is the
 * label ("object" when the box has none), `<ignore>1</ignore>` (not in VOC, which has only
 * `difficult`) keeps the ignore flag. `path` is the image's absolute path. The size is the
 * image's width/height attributes, else read from the image's header.
 * @param datasetPath where @p dataset's relative `file`s are resolved
 */
bool exportVoc(const ImglabDataset& dataset, const QString& datasetPath, const QString& outDir,
    ConvertReport* report, QString* error);

/**
 * @brief Reads the VOC XML files of @p dir (or of `dir/Annotations`) in name order, for an
 *        imglab file at @p datasetPath. Each image is found at `path` when it exists, else at
 *        `../JPEGImages/<filename>` beside the annotations, else at `<filename>` beside them.
 * @param error "<file>:<line>:<column>: <problem>"
 */
std::optional<ImglabDataset> importVoc(
    const QString& dir, const QString& datasetPath, ConvertReport* report, QString* error);

/**
 * @brief YOLO (darknet): `<outDir>/<image stem>.txt` per image, a line `class cx cy w h` per
 *        box, all four normalised by the image's width and height (the box's centre and size
 *        over the image, 6 decimals); `classes.txt`, one label a line, the line number from 0
 *        being the class number (labels in the order they first appear; "object" for a box
 *        without one); `images.txt`, each image's absolute path, in dataset order. Ignored
 *        boxes are left out (ConvertReport::boxesLeftOut). The size is needed: the image's
 *        width/height attributes, else its header.
 */
bool exportYolo(const ImglabDataset& dataset, const QString& datasetPath, const QString& outDir,
    ConvertReport* report, QString* error);

/**
 * @brief Reads a YOLO folder: `classes.txt`, and one txt per image. The images are those of
 *        `images.txt` when it exists (each matched to the txt of its stem), else every image
 *        beside the txt files or in `../images` with a txt of its stem. Coordinates go back to
 *        whole pixels: `left = round((cx - w/2) W)`, `width = round(w W)`.
 * @param error "<file>:<line>: <problem>"
 */
std::optional<ImglabDataset> importYolo(
    const QString& dir, const QString& datasetPath, ConvertReport* report, QString* error);

/** @brief Reads any form (detected) as an imglab dataset for a file at @p datasetPath. */
std::optional<ImglabDataset> readDataset(const QString& path, DatasetFormat format,
    const QString& datasetPath, ConvertReport* report, QString* error);

} // namespace tandem
