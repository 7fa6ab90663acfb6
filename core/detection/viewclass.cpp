#include "detection/viewclass.h"

#include <array>
#include <cmath>
#include <utility>

namespace tandem {

CascadeRole cascadeRoleFromName(const QString& baseName)
{
    QString name = baseName.toLower();
    name.replace(QLatin1Char('-'), QLatin1Char('_'));
    // Longest suffixes first: "side_extreme" must not be read as "side".
    static const std::array<std::pair<const char*, CascadeRole>, 5> suffixes{{
        {"fb_extreme", CascadeRole::FrontBackExtreme},
        {"side_extreme", CascadeRole::SideExtreme},
        {"front_back", CascadeRole::FrontBack},
        {"side", CascadeRole::Side},
        {"all", CascadeRole::All},
    }};
    for (const auto& [suffix, role] : suffixes) {
        const QString s = QLatin1String(suffix);
        if (name == s || name.endsWith(QLatin1Char('_') + s)) {
            return role;
        }
    }
    return CascadeRole::Other;
}

bool isOriented(CascadeRole role)
{
    return viewClassOf(role) != ViewClass::Unknown;
}

ViewClass viewClassOf(CascadeRole role)
{
    switch (role) {
    case CascadeRole::FrontBack:
        return ViewClass::FrontBack;
    case CascadeRole::Side:
        return ViewClass::Side;
    case CascadeRole::FrontBackExtreme:
        return ViewClass::FrontBackExtreme;
    case CascadeRole::SideExtreme:
        return ViewClass::SideExtreme;
    case CascadeRole::All:
    case CascadeRole::Other:
        break;
    }
    return ViewClass::Unknown;
}

QString viewClassName(ViewClass viewClass)
{
    switch (viewClass) {
    case ViewClass::FrontBack:
        return QStringLiteral("front_back");
    case ViewClass::Side:
        return QStringLiteral("side");
    case ViewClass::FrontBackExtreme:
        return QStringLiteral("fb_extreme");
    case ViewClass::SideExtreme:
        return QStringLiteral("side_extreme");
    case ViewClass::Unknown:
        break;
    }
    return QStringLiteral("unknown");
}

ViewClass viewClassForYaw(double yawDeg)
{
    const double a = std::min(std::fabs(yawDeg), 180.0 - std::fabs(yawDeg));
    if (a <= 10.0) {
        return ViewClass::FrontBackExtreme;
    }
    if (a < 40.0) {
        return ViewClass::FrontBack;
    }
    if (a >= 80.0) {
        return ViewClass::SideExtreme;
    }
    if (a > 50.0) {
        return ViewClass::Side;
    }
    return ViewClass::Unknown;
}

bool roleCovers(CascadeRole role, ViewClass sample)
{
    switch (role) {
    case CascadeRole::All:
        return true;
    case CascadeRole::FrontBack:
        return sample == ViewClass::FrontBack || sample == ViewClass::FrontBackExtreme;
    case CascadeRole::Side:
        return sample == ViewClass::Side || sample == ViewClass::SideExtreme;
    case CascadeRole::FrontBackExtreme:
        return sample == ViewClass::FrontBackExtreme;
    case CascadeRole::SideExtreme:
        return sample == ViewClass::SideExtreme;
    case CascadeRole::Other:
        break;
    }
    return false;
}

QStringList wifiCascadeNames()
{
    return {QStringLiteral("wifi_all"), QStringLiteral("wifi_front_back"),
        QStringLiteral("wifi_side"), QStringLiteral("wifi_fb_extreme"),
        QStringLiteral("wifi_side_extreme")};
}

ViewClass viewClassFromName(const QString& name)
{
    for (ViewClass c : {ViewClass::FrontBack, ViewClass::Side, ViewClass::FrontBackExtreme,
             ViewClass::SideExtreme}) {
        if (viewClassName(c) == name) {
            return c;
        }
    }
    return ViewClass::Unknown;
}

} // namespace tandem
