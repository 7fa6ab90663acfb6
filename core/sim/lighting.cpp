#include "sim/lighting.h"

#include <array>

namespace tandem {

namespace {

struct Named
{
    LightCondition condition;
    const char* name;
    double level;
};

constexpr std::array<Named, 5> kConditions{{{LightCondition::Normal, "normal", 1.0},
    {LightCondition::Dim, "dim", 0.35}, {LightCondition::Bright, "bright", 1.8},
    {LightCondition::Backlit, "backlit", 1.0}, {LightCondition::Mixed, "mixed", 1.0}}};

} // namespace

QString lightConditionName(LightCondition condition)
{
    for (const Named& n : kConditions) {
        if (n.condition == condition) {
            return QString::fromLatin1(n.name);
        }
    }
    return {};
}

std::optional<LightCondition> lightConditionFromName(const QString& name)
{
    for (const Named& n : kConditions) {
        if (name == QLatin1String(n.name)) {
            return n.condition;
        }
    }
    return std::nullopt;
}

QStringList lightConditionNames()
{
    QStringList names;
    for (const Named& n : kConditions) {
        names << QString::fromLatin1(n.name);
    }
    return names;
}

double defaultLightLevel(LightCondition condition)
{
    for (const Named& n : kConditions) {
        if (n.condition == condition) {
            return n.level;
        }
    }
    return 1.0;
}

void applyLight(SceneStyle& style, const FrameLight& light, const Pose2D& follower, double draw)
{
    if (light.condition == LightCondition::Backlit) {
        // The sun low in front of the camera, behind whatever it looks at; the walls glow as a
        // window would, so the scene is bright and the faces turned to the camera are not.
        style.lightAzimuth = follower.theta;
        style.lightElevation = 0.12 + 0.2 * draw;
        style.lightIntensity = 1.3;
        style.ambient *= 0.5;
        style.wallFill = 0.9;
    }
    if (light.level != 1.0) {
        style.lightIntensity *= light.level;
        style.ambient *= light.level;
        style.wallFill *= light.level;
    }
}

} // namespace tandem
