#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "detection/viewclass.h"
#include "sim/kinematics.h"
#include "sim/lighting.h"
#include "sim/renderer.h"
#include "sim/scene.h"

namespace tandem {

/**
 * @brief Where the leader is relative to the follower's camera.
 */
struct LeaderGeometry
{
    double distanceCm = 0; ///< depth of the leader's centre along the camera axis
    double offsetCm = 0;   ///< sideways, positive to the image's right
    double yawDeg = 0;     ///< (-180, 180]: 0 its back, +-180 its front, +90 its left side
    ViewClass viewClass = ViewClass::Unknown;
};

/** @brief The leader's geometry seen by @p camera on a follower at @p follower. */
LeaderGeometry leaderGeometry(
    const PinholeCamera& camera, const Pose2D& follower, const Pose2D& leader);

/** @brief One robot of a rendered frame: what of it shows, and where it is. */
struct RobotInFrame
{
    int robot = 0;           ///< 0 the leader, 1... the crossing robots (CrossingRobots)
    LeaderTruth truth;       ///< its own visible pixels only (others may hide it)
    LeaderGeometry geometry; ///< relative to the camera
};

/**
 * @brief One rendered camera frame with everything known about it.
 */
struct SimFrame
{
    cv::Mat image;              ///< 8-bit BGR, sensor effects applied
    bool leaderInScene = false; ///< false for leader-free frames
    LeaderTruth truth;          ///< what of the leader is visible (box, batteries)
    LeaderGeometry geometry;    ///< valid when leaderInScene
    FrameLight light;           ///< the light it was rendered in
    /** Every robot in the scene, the leader (robot 0, the same truth and geometry as above)
     *  first; empty for leader-free frames. */
    std::vector<RobotInFrame> robots;
};

/**
 * @brief The simulated world's camera: renders the leader among clutter in a room, with a
 *        light, a sensor and optional photographs on the walls, all drawn from one seed.
 */
class SimWorld
{
public:
    explicit SimWorld(std::uint32_t seed = 1, PinholeCamera camera = {});

    /** @brief renderRandom() draws leader headings until their view class is one of these;
     *         empty (the default) for any heading. */
    void setViewClasses(std::vector<ViewClass> classes) { m_viewClasses = std::move(classes); }
    /** @brief Photographs (8-bit BGR) to paint on the walls of some renders. */
    void setBackdrops(std::vector<cv::Mat> backdrops);
    /**
     * @brief The light of the renders (default normal). The light's own draws come from a
     *        generator of their own: the same seed renders the same poses, rooms and clutter in
     *        every light, so that light levels compare on the same frames.
     */
    void setLight(const LightOptions& light) { m_light = light; }

    /**
     * @brief A random pose: distance 60-450 cm, any yaw, offsets across the field of view
     *        (partly outside it at the edges), random room, light, clutter and sensor effects.
     * @param leaderFree probability that the frame has no leader
     */
    SimFrame renderRandom(double leaderFree = 0.0);

    /**
     * @brief The given poses with the world's fixed room and clutter (for sequences).
     * @param leader null for no leader
     * @param frameIndex varies the sensor noise from frame to frame
     */
    SimFrame renderPoses(const Pose2D& follower, const Pose2D* leader, int frameIndex);
    /**
     * @brief renderPoses() with several robots: @p robots[0] the leader, the others after it,
     *        each drawn where it is (the z-buffer hides the farther ones behind the nearer) and
     *        with its own truth in SimFrame::robots. One robot renders as renderPoses().
     */
    SimFrame renderRobots(
        const Pose2D& follower, const std::vector<Pose2D>& robots, int frameIndex);

    const PinholeCamera& camera() const { return m_renderer.camera(); }

private:
    SceneStyle randomStyle();
    SensorEffects randomEffects(int frameIndex);
    /** Clutter between @p minRangeM and @p maxRangeM from the follower, within
     *  +-@p halfSpreadRad of its heading, never within 0.6 m of @p leader nor, when
     *  @p keepCorridor, in the 3 m wide lane straight ahead of the follower. */
    Mesh randomClutter(const Pose2D& follower, const Pose2D* leader, int count, double minRangeM,
        double maxRangeM, double halfSpreadRad, bool keepCorridor);
    SimFrame finish(const cv::Mat& image, const Pose2D& follower, const std::vector<Pose2D>& robots,
        const SensorEffects& effects);
    /** The light of the next frame: mixed draws a condition per frame, or per @p period
     *  frames of a sequence (@p frameIndex), so that a drive's light does not flicker. */
    FrameLight nextLight(int frameIndex, int period);

    std::uint32_t m_seed;
    std::mt19937 m_rng;
    SoftwareRenderer m_renderer;
    std::vector<cv::Mat> m_backdrops;
    std::vector<ViewClass> m_viewClasses;
    LightOptions m_light;
    std::mt19937 m_lightRng;
    LightCondition m_sequenceCondition = LightCondition::Normal; ///< mixed: the period's
    int m_sequenceLightPeriod = -1;
    // The fixed world of renderPoses().
    SceneStyle m_style;
    Mesh m_clutter;
    bool m_fixedReady = false;
};

} // namespace tandem
