#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "sim/kinematics.h"
#include "robot/wifibotmodel.h"

namespace tandem {

/** @brief What a rendered pixel shows; the leader's parts are told apart for the truth. */
enum class SurfaceId : std::uint8_t
{
    Background = 0, ///< floor, walls, ceiling
    Clutter,
    LeaderBody,
    LeaderTyre,
    LeaderHub,
    LeaderRedBattery,
    LeaderGreenBattery,
    LeaderMast
};

/** @brief True for the leader's parts. */
inline bool isLeader(SurfaceId id)
{
    return id >= SurfaceId::LeaderBody;
}

/** @brief One triangle of the scene in world coordinates (metres, z up). */
struct Triangle
{
    cv::Vec3d v[3];
    cv::Vec3f colourBgr; ///< 0-255, before lighting
    SurfaceId id = SurfaceId::Clutter;
    /** Which robot of the world a leader part belongs to (0: the leader, 1...: the others). */
    std::uint8_t robot = 0;
};

/**
 * @brief Triangle meshes of the scene's objects.
 */
class Mesh
{
public:
    /** @brief A box of @p size (x, y, z) centred at @p centre of a frame at @p pose. */
    void addBox(const Pose2D& pose, const cv::Vec3d& centre, const cv::Vec3d& size,
        const cv::Vec3f& colourBgr, SurfaceId id);
    /**
     * @brief A cylinder whose axis is the frame's y axis (a wheel): radius, width, centre; its
     *        tread gets @p colourBgr, its two faces too unless a hub is added over them.
     */
    void addWheel(const Pose2D& pose, const cv::Vec3d& centre, double radius, double width,
        const cv::Vec3f& colourBgr, SurfaceId id, int segments = 24);
    /** @brief A flat disc of @p radius facing +-y (sign of @p facing) at @p centre. */
    void addDiscY(const Pose2D& pose, const cv::Vec3d& centre, double radius, int facing,
        const cv::Vec3f& colourBgr, SurfaceId id, int segments = 20);
    /** @brief A vertical cylinder (z axis) standing on the ground. */
    void addColumn(const Pose2D& pose, const cv::Vec3d& base, double radius, double height,
        const cv::Vec3f& colourBgr, SurfaceId id, int segments = 20);

    const std::vector<Triangle>& triangles() const { return m_triangles; }
    void clear() { m_triangles.clear(); }
    void append(const Mesh& other);
    /** @brief Marks every triangle as a part of robot @p robot (Triangle::robot). */
    void setRobot(std::uint8_t robot);

private:
    void addQuad(const cv::Vec3d& a, const cv::Vec3d& b, const cv::Vec3d& c, const cv::Vec3d& d,
        const cv::Vec3f& colour, SurfaceId id);
    std::vector<Triangle> m_triangles;
};

/**
 * @brief The Wifibot colours. The two batteries have the same grey level (OpenCV's BGR to grey),
 *        so the cascades, which see grey, cannot tell them apart; the colour check can.
 */
struct WifibotColours
{
    cv::Vec3f body{60, 62, 70};
    cv::Vec3f tyre{34, 34, 36};
    cv::Vec3f hub{235, 235, 235};
    cv::Vec3f red{40, 40, 200};   ///< BGR
    cv::Vec3f green{29, 130, 28}; ///< BGR, grey level equal to red's (88)
    cv::Vec3f mast{150, 150, 155};
};

/**
 * @brief The leader Wifibot at @p pose as triangles: chassis, four wheels with white hubs,
 *        two batteries on top, a camera mast.
 *
 * The red battery sits on the robot's right side (-y), which is the image's left when its
 * front is seen: red-green from the image's left is a front view, green-red a back view, as the
 * paper paints them.
 */
Mesh wifibotMesh(
    const Pose2D& pose, const WifibotModel& model = {}, const WifibotColours& colours = {});

} // namespace tandem
