#include "sim/scene.h"

#include <cmath>
#include <numbers>

namespace tandem {

namespace {

/** A point of a frame at @p pose (x forward, y left, z up) in world coordinates. */
cv::Vec3d toWorld(const Pose2D& pose, const cv::Vec3d& p)
{
    const double c = std::cos(pose.theta);
    const double s = std::sin(pose.theta);
    return {pose.x + c * p[0] - s * p[1], pose.y + s * p[0] + c * p[1], p[2]};
}

} // namespace

void Mesh::addQuad(const cv::Vec3d& a, const cv::Vec3d& b, const cv::Vec3d& c, const cv::Vec3d& d,
    const cv::Vec3f& colour, SurfaceId id)
{
    m_triangles.push_back({{a, b, c}, colour, id});
    m_triangles.push_back({{a, c, d}, colour, id});
}

void Mesh::append(const Mesh& other)
{
    m_triangles.insert(m_triangles.end(), other.m_triangles.begin(), other.m_triangles.end());
}

void Mesh::setRobot(std::uint8_t robot)
{
    for (Triangle& t : m_triangles) {
        t.robot = robot;
    }
}

void Mesh::addBox(const Pose2D& pose, const cv::Vec3d& centre, const cv::Vec3d& size,
    const cv::Vec3f& colour, SurfaceId id)
{
    cv::Vec3d p[8];
    for (int i = 0; i < 8; ++i) {
        const cv::Vec3d corner(centre[0] + ((i & 1) ? 0.5 : -0.5) * size[0],
            centre[1] + ((i & 2) ? 0.5 : -0.5) * size[1],
            centre[2] + ((i & 4) ? 0.5 : -0.5) * size[2]);
        p[i] = toWorld(pose, corner);
    }
    addQuad(p[0], p[1], p[3], p[2], colour, id); // bottom
    addQuad(p[4], p[5], p[7], p[6], colour, id); // top
    addQuad(p[0], p[1], p[5], p[4], colour, id); // right (-y)
    addQuad(p[2], p[3], p[7], p[6], colour, id); // left (+y)
    addQuad(p[0], p[2], p[6], p[4], colour, id); // back (-x)
    addQuad(p[1], p[3], p[7], p[5], colour, id); // front (+x)
}

void Mesh::addWheel(const Pose2D& pose, const cv::Vec3d& centre, double radius, double width,
    const cv::Vec3f& colour, SurfaceId id, int segments)
{
    const double half = 0.5 * width;
    for (int i = 0; i < segments; ++i) {
        const double a0 = 2.0 * std::numbers::pi * i / segments;
        const double a1 = 2.0 * std::numbers::pi * (i + 1) / segments;
        auto at = [&](double a, double dy) {
            return toWorld(pose,
                {centre[0] + radius * std::cos(a), centre[1] + dy,
                    centre[2] + radius * std::sin(a)});
        };
        addQuad(at(a0, -half), at(a1, -half), at(a1, half), at(a0, half), colour, id);
        const cv::Vec3d c0 = toWorld(pose, {centre[0], centre[1] - half, centre[2]});
        const cv::Vec3d c1 = toWorld(pose, {centre[0], centre[1] + half, centre[2]});
        m_triangles.push_back({{c0, at(a0, -half), at(a1, -half)}, colour, id});
        m_triangles.push_back({{c1, at(a1, half), at(a0, half)}, colour, id});
    }
}

void Mesh::addDiscY(const Pose2D& pose, const cv::Vec3d& centre, double radius, int facing,
    const cv::Vec3f& colour, SurfaceId id, int segments)
{
    const cv::Vec3d c = toWorld(pose, centre);
    for (int i = 0; i < segments; ++i) {
        const double a0 = 2.0 * std::numbers::pi * i / segments;
        const double a1 = 2.0 * std::numbers::pi * (i + 1) / segments;
        const cv::Vec3d p0 = toWorld(pose,
            {centre[0] + radius * std::cos(a0), centre[1], centre[2] + radius * std::sin(a0)});
        const cv::Vec3d p1 = toWorld(pose,
            {centre[0] + radius * std::cos(a1), centre[1], centre[2] + radius * std::sin(a1)});
        m_triangles.push_back({{c, facing > 0 ? p0 : p1, facing > 0 ? p1 : p0}, colour, id});
    }
}

void Mesh::addColumn(const Pose2D& pose, const cv::Vec3d& base, double radius, double height,
    const cv::Vec3f& colour, SurfaceId id, int segments)
{
    const cv::Vec3d top = toWorld(pose, {base[0], base[1], base[2] + height});
    for (int i = 0; i < segments; ++i) {
        const double a0 = 2.0 * std::numbers::pi * i / segments;
        const double a1 = 2.0 * std::numbers::pi * (i + 1) / segments;
        auto at = [&](double a, double z) {
            return toWorld(pose,
                {base[0] + radius * std::cos(a), base[1] + radius * std::sin(a), base[2] + z});
        };
        addQuad(at(a0, 0), at(a1, 0), at(a1, height), at(a0, height), colour, id);
        m_triangles.push_back({{top, at(a0, height), at(a1, height)}, colour, id});
    }
}

Mesh wifibotMesh(const Pose2D& pose, const WifibotModel& m, const WifibotColours& c)
{
    Mesh mesh;
    const double bodyZ = m.chassisBottomM + 0.5 * m.chassisHeightM;
    mesh.addBox(pose, {0, 0, bodyZ}, {m.chassisLengthM, m.chassisWidthM, m.chassisHeightM}, c.body,
        SurfaceId::LeaderBody);
    // A darker bumper plate front and back, so that the two ends are not plain walls.
    for (int end : {-1, 1}) {
        mesh.addBox(pose, {end * (0.5 * m.chassisLengthM + 0.006), 0, bodyZ - 0.02},
            {0.012, m.chassisWidthM * 0.8, 0.05}, c.tyre, SurfaceId::LeaderBody);
    }
    const double top = m.chassisBottomM + m.chassisHeightM;
    // Batteries: red on the right (-y), green on the left (+y).
    mesh.addBox(
        pose, {0.01, -0.055, top + 0.02}, {0.16, 0.075, 0.04}, c.red, SurfaceId::LeaderRedBattery);
    mesh.addBox(pose, {0.01, 0.055, top + 0.02}, {0.16, 0.075, 0.04}, c.green,
        SurfaceId::LeaderGreenBattery);
    // Camera mast at the front, a small camera head on it.
    mesh.addBox(pose, {0.085, 0, top + 0.06}, {0.02, 0.02, 0.12}, c.mast, SurfaceId::LeaderMast);
    mesh.addBox(pose, {0.09, 0, top + 0.13}, {0.04, 0.05, 0.035}, c.tyre, SurfaceId::LeaderMast);
    // Wheels with white elliptic hubs on their outer faces.
    for (int sx : {-1, 1}) {
        for (int sy : {-1, 1}) {
            const cv::Vec3d centre(sx * m.halfWheelBaseM, sy * 0.5 * m.trackM, m.wheelRadiusM);
            mesh.addWheel(
                pose, centre, m.wheelRadiusM, m.wheelWidthM, c.tyre, SurfaceId::LeaderTyre);
            const cv::Vec3d face(
                centre[0], centre[1] + sy * (0.5 * m.wheelWidthM + 0.002), centre[2]);
            mesh.addDiscY(pose, face, 0.5 * m.wheelRadiusM, sy, c.hub, SurfaceId::LeaderHub);
        }
    }
    return mesh;
}

} // namespace tandem
