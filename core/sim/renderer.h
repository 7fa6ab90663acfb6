#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "sim/kinematics.h"
#include "sim/scene.h"

namespace tandem {

/**
 * @brief The follower's camera: a pinhole at its mast, looking along its heading.
 *
 * 640x480 with a focal length of 575 px puts a 37 cm wide robot at 133 px wide at 160 cm,
 * the paper's figure (BRIEF §6). Camera frame: x right, y down, z forward.
 */
struct PinholeCamera
{
    cv::Size size{640, 480};
    double focalPx = 575.0;
    double heightM = 0.25;       ///< above the ground
    double forwardOffsetM = 0.1; ///< ahead of the follower's centre

    /** @brief A world point in the camera frame of a follower at @p follower. */
    cv::Vec3d toCamera(const Pose2D& follower, const cv::Vec3d& world) const;
    /** @brief The world position of the camera centre. */
    cv::Vec3d centre(const Pose2D& follower) const;
};

/**
 * @brief The room, the light and the sensor of one render.
 */
struct SceneStyle
{
    double roomHalfSizeM = 20.0; ///< the hall: walls at +-this in x and y
    double wallHeightM = 3.0;
    std::uint32_t textureSeed = 1;
    cv::Vec3f floorBgr{120, 135, 150};
    cv::Vec3f wallBgr{170, 175, 180};
    double floorTileM = 0.5;
    /** Light: direction towards the light (azimuth, elevation in radians), intensity. */
    double lightAzimuth = 0.8;
    double lightElevation = 0.9;
    double lightIntensity = 1.0;
    double ambient = 0.45;
    double shadowStrength = 0.45; ///< fraction of the light a shadow takes away
    /** Light every wall gets whatever its side (light bounced off the room; a window's glow). */
    double wallFill = 0.15;
    /** Photographs painted on the walls (8-bit BGR); empty: plaster. */
    std::vector<cv::Mat> backdrops;
};

/** @brief Sensor effects applied after rendering; all zero is a clean image. */
struct SensorEffects
{
    double noiseSigma = 0.0;   ///< Gaussian pixel noise, grey levels
    double motionBlurPx = 0.0; ///< length of a horizontal blur, pixels
    double defocusSigma = 0.0; ///< Gaussian blur
    int jpegQuality = 0;       ///< 1-100: re-encode as JPEG at that quality; 0: no
    double exposure = 1.0;     ///< brightness gain
    double contrast = 1.0;
    std::uint32_t seed = 1;
};

/**
 * @brief What the renderer knows about the leader in a rendered frame.
 */
struct LeaderTruth
{
    bool visible = false;
    cv::Rect box; ///< tight around the leader's visible pixels
    int visiblePixels = 0;
    bool redVisible = false; ///< enough red-battery pixels seen
    bool greenVisible = false;
    int redPixels = 0;
    int greenPixels = 0;
    int redCentroidX = -1; ///< image column of the red battery's pixels, -1 when unseen
    int greenCentroidX = -1;

    /** The body (chassis, wheels, batteries; not the mast) as if nothing hid it; it may reach
     *  past the image. Set by SoftwareRenderer::measureBody(). */
    cv::Rect bodyBox;
    /** bodyBox grown to the detection window's aspect about its centre: the box a cascade
     *  should find, and the box a data set labels. */
    cv::Rect windowBox;
    /** Of the body's pixels inside the image, the share not hidden by clutter (0-1). */
    double visibleFraction = 0;
};

/** @brief The window of the Wifibot cascades, the paper's 50x22. */
inline const cv::Size kLeaderWindow{50, 22};

/** @brief The smallest box of @p window's aspect that holds @p box, with the same centre. */
cv::Rect windowAround(const cv::Rect& box, const cv::Size& window);

/**
 * @brief A small software rasteriser: ray-cast room (textured floor, walls), z-buffered
 *        triangles with Lambert shading, floor shadows, a surface-id buffer for the truth.
 *
 * Deterministic: the same inputs give the same pixels.
 */
class SoftwareRenderer
{
public:
    explicit SoftwareRenderer(PinholeCamera camera = {});

    /**
     * @brief Renders @p objects seen from a follower at @p follower.
     * @return 8-bit BGR image of the camera's size
     */
    cv::Mat render(
        const Pose2D& follower, const std::vector<Triangle>& objects, const SceneStyle& style);

    /** @brief The surface id of every pixel of the last render (CV_8U, SurfaceId values). */
    const cv::Mat& idBuffer() const { return m_ids; }
    /** @brief The robot (Triangle::robot) of every pixel of the last render (CV_8U); only
     *         meaningful where idBuffer() shows a leader part. */
    const cv::Mat& robotBuffer() const { return m_robots; }
    /**
     * @brief The leader's truth read off the last render's id buffer.
     * @param robot only the parts of this robot (Triangle::robot); -1: of any robot
     */
    LeaderTruth leaderTruth(int minPixels = 30, int minBatteryPixels = 12, int robot = -1) const;
    /**
     * @brief Fills @p truth's bodyBox, windowBox and visibleFraction: @p leader's triangles
     *        (the leader's mesh) rasterised alone and compared with the last render; a pixel
     *        counts as seen when the render shows a part of the same robot there.
     */
    void measureBody(
        const Pose2D& follower, const std::vector<Triangle>& leader, LeaderTruth* truth) const;

    const PinholeCamera& camera() const { return m_camera; }

    /** @brief Applies @p effects to @p image in place (noise, blur, JPEG...). */
    static void applyEffects(cv::Mat& image, const SensorEffects& effects);

private:
    void renderRoom(const Pose2D& follower, const SceneStyle& style);
    void renderShadows(
        const Pose2D& follower, const std::vector<Triangle>& objects, const SceneStyle& style);
    void rasterise(const Pose2D& follower, const Triangle& t, const cv::Vec3f& shaded);
    void rasteriseInto(const Pose2D& follower, const Triangle& t, const cv::Vec3f& shaded,
        cv::Mat& depthBuffer, cv::Mat& idBuffer, cv::Mat* colourBuffer,
        cv::Mat* robotBuffer = nullptr) const;

    PinholeCamera m_camera;
    cv::Mat m_colour; // CV_32FC3
    cv::Mat m_depth;  // CV_32F, metres along z
    cv::Mat m_ids;    // CV_8U
    cv::Mat m_robots; // CV_8U, Triangle::robot
};

} // namespace tandem
