#include "sim/simworld.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace tandem {

namespace {

constexpr double kPi = std::numbers::pi;

double wrapDeg(double deg)
{
    double d = std::remainder(deg, 360.0);
    if (d <= -180.0) {
        d += 360.0;
    }
    return d;
}

} // namespace

LeaderGeometry leaderGeometry(
    const PinholeCamera& camera, const Pose2D& follower, const Pose2D& leader)
{
    LeaderGeometry g;
    const cv::Vec3d c = camera.toCamera(follower, {leader.x, leader.y, camera.heightM});
    g.distanceCm = c[2] * 100.0;
    g.offsetCm = c[0] * 100.0;
    const cv::Vec3d eye = camera.centre(follower);
    const double lineOfSight = std::atan2(leader.y - eye[1], leader.x - eye[0]);
    g.yawDeg = wrapDeg((leader.theta - lineOfSight) * 180.0 / kPi);
    g.viewClass = viewClassForYaw(g.yawDeg);
    return g;
}

SimWorld::SimWorld(std::uint32_t seed, PinholeCamera camera)
    : m_seed(seed)
    , m_rng(seed)
    , m_renderer(camera)
    , m_lightRng(seed * 2654435761u + 0x5bd1e995u)
{ }

FrameLight SimWorld::nextLight(int frameIndex, int period)
{
    FrameLight light;
    light.condition = m_light.condition;
    if (m_light.condition == LightCondition::Mixed) {
        if (period > 0 && frameIndex / period == m_sequenceLightPeriod) {
            light.condition = m_sequenceCondition;
        } else {
            const std::array<LightCondition, 4> four{LightCondition::Normal, LightCondition::Dim,
                LightCondition::Bright, LightCondition::Backlit};
            light.condition = four[m_lightRng() % four.size()];
            if (period > 0) {
                m_sequenceCondition = light.condition;
                m_sequenceLightPeriod = frameIndex / period;
            }
        }
    }
    light.level = m_light.level.value_or(defaultLightLevel(light.condition));
    return light;
}

void SimWorld::setBackdrops(std::vector<cv::Mat> backdrops)
{
    m_backdrops = std::move(backdrops);
    m_fixedReady = false;
}

SceneStyle SimWorld::randomStyle()
{
    std::uniform_real_distribution<double> u(0.0, 1.0);
    SceneStyle s;
    s.textureSeed = m_rng();
    s.roomHalfSizeM = 4.0 + 10.0 * u(m_rng);
    s.floorTileM = 0.3 + 0.5 * u(m_rng);
    const float fb = float(60 + 140 * u(m_rng));
    s.floorBgr = cv::Vec3f(fb * float(0.7 + 0.4 * u(m_rng)), fb * float(0.8 + 0.3 * u(m_rng)),
        fb * float(0.8 + 0.4 * u(m_rng)));
    const float wb = float(90 + 150 * u(m_rng));
    s.wallBgr = cv::Vec3f(wb * float(0.8 + 0.3 * u(m_rng)), wb * float(0.85 + 0.2 * u(m_rng)),
        wb * float(0.8 + 0.3 * u(m_rng)));
    s.lightAzimuth = 2.0 * kPi * u(m_rng);
    s.lightElevation = 0.35 + 1.0 * u(m_rng);
    s.lightIntensity = 0.45 + 0.9 * u(m_rng);
    s.ambient = 0.25 + 0.35 * u(m_rng);
    s.shadowStrength = 0.3 + 0.4 * u(m_rng);
    if (!m_backdrops.empty() && u(m_rng) < 0.7) {
        s.backdrops = m_backdrops;
    }
    return s;
}

SensorEffects SimWorld::randomEffects(int frameIndex)
{
    std::uniform_real_distribution<double> u(0.0, 1.0);
    SensorEffects e;
    e.seed = m_seed * 131u + std::uint32_t(frameIndex) * 7u + m_rng();
    e.noiseSigma = 1.0 + 5.0 * u(m_rng);
    e.motionBlurPx = u(m_rng) < 0.3 ? 2.0 + 3.0 * u(m_rng) : 0.0;
    e.defocusSigma = 0.3 + 0.6 * u(m_rng);
    e.jpegQuality = int(40 + 55 * u(m_rng));
    e.exposure = 0.8 + 0.4 * u(m_rng);
    e.contrast = 0.85 + 0.3 * u(m_rng);
    return e;
}

Mesh SimWorld::randomClutter(const Pose2D& follower, const Pose2D* leader, int count,
    double minRangeM, double maxRangeM, double halfSpreadRad, bool keepCorridor)
{
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Mesh mesh;
    const WifibotColours wifi;
    for (int i = 0; i < count; ++i) {
        const double range = minRangeM + (maxRangeM - minRangeM) * u(m_rng);
        const double relative = (2.0 * u(m_rng) - 1.0) * halfSpreadRad;
        const double bearing = follower.theta + relative;
        const Pose2D at{follower.x + range * std::cos(bearing),
            follower.y + range * std::sin(bearing), 2.0 * kPi * u(m_rng)};
        if (leader && std::hypot(at.x - leader->x, at.y - leader->y) < 0.6) {
            continue; // not on top of the leader
        }
        if (keepCorridor && std::cos(relative) > 0 && std::fabs(range * std::sin(relative)) < 1.5) {
            continue; // the lane a leader driving straight away takes
        }
        // Some clutter wears the batteries' colours, so that colour alone finds no robot.
        cv::Vec3f colour(
            float(40 + 200 * u(m_rng)), float(40 + 200 * u(m_rng)), float(40 + 200 * u(m_rng)));
        const double pick = u(m_rng);
        if (pick < 0.1) {
            colour = wifi.red;
        } else if (pick < 0.2) {
            colour = wifi.green;
        }
        const double kind = u(m_rng);
        if (kind < 0.4) {
            const cv::Vec3d size(
                0.15 + 0.6 * u(m_rng), 0.15 + 0.6 * u(m_rng), 0.1 + 0.7 * u(m_rng));
            mesh.addBox(at, {0, 0, size[2] / 2}, size, colour, SurfaceId::Clutter);
        } else if (kind < 0.65) {
            mesh.addColumn(at, {0, 0, 0}, 0.05 + 0.25 * u(m_rng), 0.2 + 1.0 * u(m_rng), colour,
                SurfaceId::Clutter);
        } else if (kind < 0.85) {
            // A table: a top on four legs.
            const double w = 0.5 + 0.6 * u(m_rng);
            const double d = 0.4 + 0.4 * u(m_rng);
            const double h = 0.45 + 0.35 * u(m_rng);
            mesh.addBox(at, {0, 0, h}, {w, d, 0.04}, colour, SurfaceId::Clutter);
            for (int sx : {-1, 1}) {
                for (int sy : {-1, 1}) {
                    mesh.addBox(at, {sx * (w / 2 - 0.03), sy * (d / 2 - 0.03), h / 2},
                        {0.04, 0.04, h}, colour * 0.7f, SurfaceId::Clutter);
                }
            }
        } else {
            // A chair-like shape: seat and back.
            const double s = 0.4 + 0.1 * u(m_rng);
            mesh.addBox(at, {0, 0, 0.45}, {s, s, 0.05}, colour, SurfaceId::Clutter);
            mesh.addBox(at, {-s / 2, 0, 0.7}, {0.04, s, 0.5}, colour, SurfaceId::Clutter);
            for (int sx : {-1, 1}) {
                for (int sy : {-1, 1}) {
                    mesh.addBox(at, {sx * (s / 2 - 0.03), sy * (s / 2 - 0.03), 0.225},
                        {0.035, 0.035, 0.45}, colour * 0.6f, SurfaceId::Clutter);
                }
            }
        }
    }
    return mesh;
}

SimFrame SimWorld::finish(const cv::Mat& image, const Pose2D& follower,
    const std::vector<Pose2D>& robots, const SensorEffects& effects)
{
    SimFrame frame;
    frame.image = image;
    SoftwareRenderer::applyEffects(frame.image, effects);
    frame.leaderInScene = !robots.empty();
    // One robot: any leader pixel is its (as before there were several).
    frame.truth = m_renderer.leaderTruth(30, 12, robots.size() > 1 ? 0 : -1);
    for (size_t k = 0; k < robots.size(); ++k) {
        RobotInFrame r;
        r.robot = int(k);
        r.truth = k == 0 ? frame.truth : m_renderer.leaderTruth(30, 12, int(k));
        r.geometry = leaderGeometry(m_renderer.camera(), follower, robots[k]);
        Mesh body = wifibotMesh(robots[k]);
        body.setRobot(std::uint8_t(k));
        m_renderer.measureBody(follower, body.triangles(), &r.truth);
        frame.robots.push_back(r);
    }
    if (!robots.empty()) {
        frame.truth = frame.robots.front().truth;
        frame.geometry = frame.robots.front().geometry;
    }
    return frame;
}

SimFrame SimWorld::renderRandom(double leaderFree)
{
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const PinholeCamera& cam = m_renderer.camera();
    const Pose2D follower{0, 0, 2.0 * kPi * u(m_rng)};
    const bool withLeader = u(m_rng) >= leaderFree;

    // Leader: depth 60-450 cm, image column of its centre across the frame and a little past
    // its edges, any heading.
    const double depth = 0.6 + 3.9 * u(m_rng);
    const double column = -0.1 + 1.2 * u(m_rng);
    const double lateral = (column * cam.size.width - cam.size.width / 2.0) / cam.focalPx * depth;
    const cv::Vec3d eye = cam.centre(follower);
    const double ct = std::cos(follower.theta);
    const double st = std::sin(follower.theta);
    Pose2D leader{eye[0] + depth * ct + lateral * st, eye[1] + depth * st - lateral * ct,
        2.0 * kPi * u(m_rng)};
    // A wanted view class: other headings at the same place (the classes cover a quarter of
    // the circle at least, so a few draws do).
    for (int tries = 0; !m_viewClasses.empty() && tries < 1000; ++tries) {
        const ViewClass c = leaderGeometry(cam, follower, leader).viewClass;
        if (std::find(m_viewClasses.begin(), m_viewClasses.end(), c) != m_viewClasses.end()) {
            break;
        }
        leader.theta = 2.0 * kPi * u(m_rng);
    }

    SceneStyle style = randomStyle();
    const FrameLight light = nextLight(0, 0);
    applyLight(style, light, follower, std::uniform_real_distribution<double>(0, 1)(m_lightRng));
    // Somewhere ahead of the camera, 0.8-8 m away, within +-60 degrees.
    Mesh scene = randomClutter(
        follower, withLeader ? &leader : nullptr, int(4 + 10 * u(m_rng)), 0.8, 8.0, 1.05, false);
    if (withLeader) {
        scene.append(wifibotMesh(leader));
    }
    const cv::Mat image = m_renderer.render(follower, scene.triangles(), style);
    SimFrame frame = finish(image, follower,
        withLeader ? std::vector<Pose2D>{leader} : std::vector<Pose2D>{}, randomEffects(0));
    frame.light = light;
    return frame;
}

SimFrame SimWorld::renderPoses(const Pose2D& follower, const Pose2D* leader, int frameIndex)
{
    return renderRobots(
        follower, leader ? std::vector<Pose2D>{*leader} : std::vector<Pose2D>{}, frameIndex);
}

SimFrame SimWorld::renderRobots(
    const Pose2D& follower, const std::vector<Pose2D>& robots, int frameIndex)
{
    if (!m_fixedReady) {
        m_style = randomStyle();
        m_style.roomHalfSizeM = 20.0;
        // A ring around the start, clear of where the leaders drive.
        m_clutter = randomClutter(follower, nullptr, 16, 3.5, 9.0, kPi, true);
        m_fixedReady = true;
    }
    Mesh scene = m_clutter;
    for (size_t k = 0; k < robots.size(); ++k) {
        Mesh robot = wifibotMesh(robots[k]);
        robot.setRobot(std::uint8_t(k));
        scene.append(robot);
    }
    // Mixed light changes every three seconds of a 15 fps drive.
    const FrameLight light = nextLight(frameIndex, 45);
    SceneStyle style = m_style;
    applyLight(style, light, follower, 0.5);
    const cv::Mat image = m_renderer.render(follower, scene.triangles(), style);
    SensorEffects effects;
    effects.seed = m_seed * 977u + std::uint32_t(frameIndex);
    effects.noiseSigma = 2.5;
    effects.defocusSigma = 0.5;
    effects.jpegQuality = 80;
    SimFrame frame = finish(image, follower, robots, effects);
    frame.light = light;
    return frame;
}

} // namespace tandem
