#pragma once

#include <cstdint>
#include <optional>

#include <QString>
#include <QStringList>

#include "sim/kinematics.h"
#include "sim/renderer.h"

namespace tandem {

/**
 * @brief The light a render is made in (the paper's future work: robustness to light and
 *        shadows).
 *
 * - `normal`: the random room light of every render so far (sun 0.45-1.35, ambient 0.25-0.6).
 * - `dim`: the same light at a third (level 0.35): an evening room, a dark corridor.
 * - `bright`: the same light at 1.8 times: surfaces facing the light saturate.
 * - `backlit`: a low light straight ahead of the camera, behind the leader, and walls aglow
 *   like windows: the faces the camera sees are in their own shadow.
 * - `mixed`: each frame (each three seconds of a sequence) one of the four, drawn evenly.
 */
enum class LightCondition
{
    Normal,
    Dim,
    Bright,
    Backlit,
    Mixed
};

/** @brief `normal`, `dim`, `bright`, `backlit` or `mixed`. */
QString lightConditionName(LightCondition condition);
/** @brief The condition called @p name; nothing for another name. */
std::optional<LightCondition> lightConditionFromName(const QString& name);
/** @brief Every condition's name, `mixed` last. */
QStringList lightConditionNames();
/** @brief The level a condition renders at by default (normal and backlit 1, dim 0.35,
 *         bright 1.8). */
double defaultLightLevel(LightCondition condition);

/** @brief How SimWorld lights its renders: a condition and, optionally, its level. */
struct LightOptions
{
    LightCondition condition = LightCondition::Normal;
    /** Multiplies the sun and the ambient light (1: as drawn); unset: the condition's own. */
    std::optional<double> level;
};

/** @brief The light of one frame: what truth.csv records (`light`, `light_level`). */
struct FrameLight
{
    LightCondition condition = LightCondition::Normal; ///< never Mixed
    double level = 1.0;
};

/**
 * @brief Lights @p style for @p light as the camera of @p follower looks: scales the sun, the
 *        ambient light and the walls' fill by the level; for backlit, puts the sun low straight
 *        ahead and makes the walls glow. A normal frame at level 1 is left exactly as drawn.
 * @param draw a number in [0, 1) for the backlit sun's elevation
 */
void applyLight(SceneStyle& style, const FrameLight& light, const Pose2D& follower, double draw);

} // namespace tandem
