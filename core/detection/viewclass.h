#pragma once

#include <QString>
#include <QStringList>

namespace tandem {

/**
 * @brief The role a cascade plays in the five-cascade bank (paper §3.2, Fig. 6).
 *
 * The role is read from the cascade's base name (`wifi_all`, `wifi_front_back`, `wifi_side`,
 * `wifi_fb_extreme`, `wifi_side_extreme`, or any name ending in those suffixes). A cascade whose
 * name matches none of them is `Other`: it still competes for the location, never for the class.
 */
enum class CascadeRole
{
    All,
    FrontBack,
    Side,
    FrontBackExtreme,
    SideExtreme,
    Other
};

/**
 * @brief The angle-of-view class a frame's decision reports.
 *
 * Front and back (and the two sides) look alike in grey; the battery colours separate them later.
 */
enum class ViewClass
{
    Unknown,
    FrontBack,
    Side,
    FrontBackExtreme,
    SideExtreme
};

/**
 * @brief The view class of a leader seen at relative yaw @p yawDeg: the one place where the
 *        angle ranges of the five cascades are defined.
 *
 * Yaw is the leader's heading relative to the camera's line of sight, in (-180, 180]: 0 = its
 * back is seen, +-180 = its front, +-90 = a side. Folded to the angle from the nearest
 * front/back axis, \f$a = \min(|\psi|, 180 - |\psi|) \in [0, 90]\f$:
 * - `FrontBackExtreme`: a <= 10 (strictly front or back, Wifi_FB_Extreme)
 * - `FrontBack`: 10 < a < 40 (Wifi_Front_Back also covers the extreme range)
 * - `Side`: 50 < a < 80 (Wifi_Side also covers the extreme range)
 * - `SideExtreme`: a >= 80 (strictly a side, Wifi_Side_Extreme)
 * - `Unknown`: 40 <= a <= 50, the diagonal no oriented cascade is trained on (Wifi_All is
 *   trained on every angle).
 */
ViewClass viewClassForYaw(double yawDeg);

/**
 * @brief Whether a sample of class @p sample belongs to the training set of a cascade of
 *        @p role: FrontBack takes FrontBack and FrontBackExtreme, Side takes Side and
 *        SideExtreme, the extremes only themselves, All takes every sample.
 */
bool roleCovers(CascadeRole role, ViewClass sample);

/** @brief The class named by viewClassName(), or `Unknown`. */
ViewClass viewClassFromName(const QString& name);

/** @brief The role of a cascade named @p baseName (case-insensitive, '-' read as '_'). */
CascadeRole cascadeRoleFromName(const QString& baseName);

/** @brief The base names of the five shipped cascades, Wifi_All first, then Wifi_Front_Back,
 *         Wifi_Side, Wifi_FB_Extreme, Wifi_Side_Extreme (the paper's order). */
QStringList wifiCascadeNames();
/** @brief True for the four oriented roles, the ones that give the angle-of-view class. */
bool isOriented(CascadeRole role);

/** @brief The class an oriented role stands for; `Unknown` for `All` and `Other`. */
ViewClass viewClassOf(CascadeRole role);

/** @brief Stable lower-case name: `front_back`, `side`, `fb_extreme`, `side_extreme`, `unknown`. */
QString viewClassName(ViewClass viewClass);

} // namespace tandem
