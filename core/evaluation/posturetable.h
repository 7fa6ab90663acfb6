#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <QString>
#include <QStringList>

namespace tandem {

/**
 * @brief The paper's Fig. 15a on the simulated world: a still leader in a few postures at a few
 *        distances, a run of frames of each (only the sensor noise changes), and the share of
 *        frames in which each cascade detects it.
 */
struct PostureTableOptions
{
    QString cascadeDir; ///< holds the five wifi_*.xml
    /** The postures, relative yaw in degrees: back, side, and two in between. */
    std::vector<double> yawsDeg{0, 90, 30, 60};
    std::vector<double> distancesCm{100, 200, 300};
    int frames = 90;
    std::uint32_t seed = 1;
    double scaleFactor = 1.1;
    int minNeighbours = 3;
    double minIou = 0.5; ///< a detection counts when it covers the leader's window this well
};

struct PostureCase
{
    int image = 0; ///< 1-based, postures outer, distances inner (as the paper numbers them)
    double yawDeg = 0;
    double distanceCm = 0;
    QString viewClass;
    std::vector<double> detectedPercent; ///< per cascade, in PostureTable::cascades order
};

struct PostureTable
{
    QStringList cascades; ///< base names, the table's columns
    std::vector<PostureCase> cases;

    /** @brief A Markdown table; in each row the stronger of front_back/side and of
     *         fb_extreme/side_extreme is in bold (the paper's grey cells). */
    QString markdown() const;
    /** @brief CSV: image,yaw_deg,distance_cm,view_class, then one column per cascade. */
    QString csv() const;
};

/**
 * @brief Renders and detects every case.
 * @param progress called after each case with (done, total); may be empty
 * @param error set to a message naming the cascade file on failure
 */
bool runPostureTable(const PostureTableOptions& options, PostureTable* table, QString* error,
    const std::function<void(int, int)>& progress = {});

} // namespace tandem
