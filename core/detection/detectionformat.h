#pragma once

#include <QJsonObject>
#include <QString>
#include <QStringList>

#include "detection/detectionresult.h"

namespace tandem {

/**
 * @brief @p text as one CSV field (RFC 4180): quoted, with its quotes doubled, when it holds a
 *        comma, a quote or a newline; as it is otherwise.
 */
QString csvField(const QString& text);

/**
 * @brief The CSV header of `tandem-cli detect`. Its first eight columns are a stable interface:
 *        `frame,cascade,raw_hits,neighbours,x,y,width,height`.
 */
QString detectionCsvHeader();

/**
 * @brief One CSV row per cascade of a frame, in bank order.
 *
 * `x..height` is the representative window, empty when the cascade has no raw hit; `selected`
 * is 1 for the cascade with the most neighbours, `hit` 1 when that cascade is the frame's hit.
 *
 * @param frame the frame's index in its source
 * @param file the frame's file name (images) or empty (video)
 * @param names the cascades' names in bank order
 */
QStringList detectionCsvRows(
    int frame, const QString& file, const FrameDetection& detection, const QStringList& names);

/**
 * @brief A frame as one JSON object: the decision, the search and every cascade's raw hits,
 *        neighbours and representative (rectangles as `[x, y, width, height]`).
 */
QJsonObject detectionToJson(
    int frame, const QString& file, const FrameDetection& detection, const QStringList& names);

} // namespace tandem
