#pragma once

#include <QString>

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

/** @brief The role of a cascade named @p baseName (case-insensitive, '-' read as '_'). */
CascadeRole cascadeRoleFromName(const QString& baseName);

/** @brief True for the four oriented roles, the ones that give the angle-of-view class. */
bool isOriented(CascadeRole role);

/** @brief The class an oriented role stands for; `Unknown` for `All` and `Other`. */
ViewClass viewClassOf(CascadeRole role);

/** @brief Stable lower-case name: `front_back`, `side`, `fb_extreme`, `side_extreme`, `unknown`. */
QString viewClassName(ViewClass viewClass);

} // namespace tandem
