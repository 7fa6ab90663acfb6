#include "sim/renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace tandem {

namespace {

constexpr double kNearM = 0.05;

/** A hash of integer coordinates to [0, 1): the texture's randomness, the same on every run. */
double hash01(std::int64_t x, std::int64_t y, std::uint32_t seed)
{
    std::uint64_t h = std::uint64_t(x) * 0x9E3779B97F4A7C15ull
        ^ std::uint64_t(y) * 0xC2B2AE3D27D4EB4Full ^ (std::uint64_t(seed) << 32 | seed);
    h ^= h >> 31;
    h *= 0xBF58476D1CE4E5B9ull;
    h ^= h >> 29;
    return double(h >> 11) * (1.0 / 9007199254740992.0);
}

/** Smooth value noise at (x, y) in [0, 1). */
double valueNoise(double x, double y, std::uint32_t seed)
{
    const double fx = std::floor(x);
    const double fy = std::floor(y);
    const auto ix = std::int64_t(fx);
    const auto iy = std::int64_t(fy);
    double tx = x - fx;
    double ty = y - fy;
    tx = tx * tx * (3 - 2 * tx);
    ty = ty * ty * (3 - 2 * ty);
    const double a = hash01(ix, iy, seed);
    const double b = hash01(ix + 1, iy, seed);
    const double c = hash01(ix, iy + 1, seed);
    const double d = hash01(ix + 1, iy + 1, seed);
    return (a * (1 - tx) + b * tx) * (1 - ty) + (c * (1 - tx) + d * tx) * ty;
}

cv::Vec3d lightDirection(const SceneStyle& s)
{
    return {std::cos(s.lightElevation) * std::cos(s.lightAzimuth),
        std::cos(s.lightElevation) * std::sin(s.lightAzimuth), std::sin(s.lightElevation)};
}

struct ScreenVertex
{
    double u;
    double v;
    double z;
};

/** Clips a camera-frame polygon against the near plane z = kNearM. */
std::vector<cv::Vec3d> clipNear(const std::array<cv::Vec3d, 3>& in)
{
    std::vector<cv::Vec3d> out;
    for (int i = 0; i < 3; ++i) {
        const cv::Vec3d& a = in[size_t(i)];
        const cv::Vec3d& b = in[size_t((i + 1) % 3)];
        const bool aIn = a[2] >= kNearM;
        const bool bIn = b[2] >= kNearM;
        if (aIn) {
            out.push_back(a);
        }
        if (aIn != bIn) {
            const double t = (kNearM - a[2]) / (b[2] - a[2]);
            out.push_back(a + t * (b - a));
        }
    }
    return out;
}

} // namespace

cv::Vec3d PinholeCamera::centre(const Pose2D& f) const
{
    return {f.x + forwardOffsetM * std::cos(f.theta), f.y + forwardOffsetM * std::sin(f.theta),
        heightM};
}

cv::Vec3d PinholeCamera::toCamera(const Pose2D& f, const cv::Vec3d& world) const
{
    const cv::Vec3d d = world - centre(f);
    const double c = std::cos(f.theta);
    const double s = std::sin(f.theta);
    return {s * d[0] - c * d[1], -d[2], c * d[0] + s * d[1]};
}

SoftwareRenderer::SoftwareRenderer(PinholeCamera camera)
    : m_camera(camera)
{ }

void SoftwareRenderer::renderRoom(const Pose2D& follower, const SceneStyle& style)
{
    const cv::Vec3d c = m_camera.centre(follower);
    const double ct = std::cos(follower.theta);
    const double st = std::sin(follower.theta);
    const cv::Vec3d right(st, -ct, 0);
    const cv::Vec3d down(0, 0, -1);
    const cv::Vec3d forward(ct, st, 0);
    const cv::Vec3d light = lightDirection(style);
    const double cx = m_camera.size.width / 2.0;
    const double cy = m_camera.size.height / 2.0;
    // The hall always holds the camera: robots that drive far push its walls out.
    const double L = std::max({style.roomHalfSizeM, std::fabs(c[0]) + 5.0, std::fabs(c[1]) + 5.0});
    const double H = style.wallHeightM;
    const double floorLight = style.ambient + style.lightIntensity * std::max(0.0, light[2]);

    for (int v = 0; v < m_camera.size.height; ++v) {
        auto* colour = m_colour.ptr<cv::Vec3f>(v);
        auto* depth = m_depth.ptr<float>(v);
        for (int u = 0; u < m_camera.size.width; ++u) {
            const double x = (u + 0.5 - cx) / m_camera.focalPx;
            const double y = (v + 0.5 - cy) / m_camera.focalPx;
            const cv::Vec3d dir = forward + x * right + y * down;
            double t = 1e9;
            int surface = 0; // 0 floor, 1 wall x, 2 wall y, 3 ceiling
            if (dir[2] < 0) {
                t = -c[2] / dir[2];
            } else if (dir[2] > 0) {
                t = (H - c[2]) / dir[2];
                surface = 3;
            }
            if (dir[0] != 0) {
                const double tw = ((dir[0] > 0 ? L : -L) - c[0]) / dir[0];
                if (tw > 0 && tw < t) {
                    t = tw;
                    surface = 1;
                }
            }
            if (dir[1] != 0) {
                const double tw = ((dir[1] > 0 ? L : -L) - c[1]) / dir[1];
                if (tw > 0 && tw < t) {
                    t = tw;
                    surface = 2;
                }
            }
            const cv::Vec3d p = c + t * dir;
            cv::Vec3f base;
            double lit = 1.0;
            if (surface == 0) {
                // Tiles with grout, each tile its own tint, fine grain on top.
                const double tu = p[0] / style.floorTileM;
                const double tv = p[1] / style.floorTileM;
                const double fu = tu - std::floor(tu);
                const double fv = tv - std::floor(tv);
                const double tint = 0.85
                    + 0.3
                        * hash01(std::int64_t(std::floor(tu)), std::int64_t(std::floor(tv)),
                            style.textureSeed);
                const double grain
                    = 0.9 + 0.2 * valueNoise(p[0] * 12, p[1] * 12, style.textureSeed + 7);
                const bool grout = fu < 0.025 || fv < 0.025;
                base = style.floorBgr * float(tint * grain * (grout ? 0.55 : 1.0));
                lit = floorLight;
            } else if (surface == 3) {
                base = cv::Vec3f(200, 200, 200);
                lit = style.ambient + 0.3 * style.lightIntensity;
            } else {
                const double along = surface == 1 ? p[1] : p[0];
                const cv::Vec3d normal = surface == 1 ? cv::Vec3d(dir[0] > 0 ? -1 : 1, 0, 0)
                                                      : cv::Vec3d(0, dir[1] > 0 ? -1 : 1, 0);
                lit = style.ambient + style.lightIntensity * std::max(0.0, normal.dot(light)) * 0.8
                    + style.wallFill;
                if (!style.backdrops.empty()) {
                    // 4 m wide panels, each a photograph picked by its position.
                    const double panel = std::floor(along / 4.0);
                    const size_t which
                        = size_t(hash01(std::int64_t(panel), surface, style.textureSeed)
                              * double(style.backdrops.size()))
                        % style.backdrops.size();
                    const cv::Mat& photo = style.backdrops[which];
                    const double s = (along / 4.0 - panel);
                    const int px = std::clamp(int(s * photo.cols), 0, photo.cols - 1);
                    const int py
                        = std::clamp(int((1.0 - p[2] / H) * photo.rows), 0, photo.rows - 1);
                    const cv::Vec3b pix = photo.at<cv::Vec3b>(py, px);
                    base = cv::Vec3f(pix[0], pix[1], pix[2]);
                    lit = 0.6 + 0.4 * lit;
                } else {
                    const double plaster
                        = 0.85 + 0.2 * valueNoise(along * 3, p[2] * 3, style.textureSeed + 3);
                    const bool skirting = p[2] < 0.1;
                    base = (skirting ? cv::Vec3f(60, 60, 70) : style.wallBgr) * float(plaster);
                }
            }
            colour[u] = base * float(lit);
            depth[u] = float(t);
            // The floor is marked in the id buffer's high bit until shadows are cast on it.
            m_ids.at<uchar>(v, u) = surface == 0 ? 0x80 : 0;
        }
    }
}

void SoftwareRenderer::renderShadows(
    const Pose2D& follower, const std::vector<Triangle>& objects, const SceneStyle& style)
{
    const cv::Vec3d light = lightDirection(style);
    if (light[2] < 0.05 || style.shadowStrength <= 0) {
        return;
    }
    cv::Mat mask = cv::Mat::zeros(m_camera.size, CV_8U);
    const double cx = m_camera.size.width / 2.0;
    const double cy = m_camera.size.height / 2.0;
    for (const Triangle& t : objects) {
        std::array<cv::Vec3d, 3> cam;
        for (int i = 0; i < 3; ++i) {
            const cv::Vec3d& p = t.v[i];
            const cv::Vec3d onFloor = p - (p[2] / light[2]) * light;
            cam[size_t(i)] = m_camera.toCamera(follower, onFloor);
        }
        const std::vector<cv::Vec3d> poly = clipNear(cam);
        if (poly.size() < 3) {
            continue;
        }
        std::vector<cv::Point> pts;
        for (const cv::Vec3d& q : poly) {
            pts.emplace_back(int(std::lround((m_camera.focalPx * q[0] / q[2] + cx) * 4)),
                int(std::lround((m_camera.focalPx * q[1] / q[2] + cy) * 4)));
        }
        cv::fillConvexPoly(mask, pts, cv::Scalar(255), cv::LINE_8, 2);
    }
    const double darken = 1.0
        - style.shadowStrength * style.lightIntensity * light[2]
            / (style.ambient + style.lightIntensity * light[2]);
    cv::GaussianBlur(mask, mask, cv::Size(5, 5), 1.2);
    for (int v = 0; v < mask.rows; ++v) {
        const uchar* m = mask.ptr<uchar>(v);
        uchar* id = m_ids.ptr<uchar>(v);
        auto* colour = m_colour.ptr<cv::Vec3f>(v);
        for (int u = 0; u < mask.cols; ++u) {
            if (m[u] && (id[u] & 0x80)) {
                const double a = m[u] / 255.0;
                colour[u] *= float(1.0 - a * (1.0 - darken));
            }
        }
    }
}

void SoftwareRenderer::rasterise(const Pose2D& follower, const Triangle& t, const cv::Vec3f& shaded)
{
    rasteriseInto(follower, t, shaded, m_depth, m_ids, &m_colour, &m_robots);
}

void SoftwareRenderer::rasteriseInto(const Pose2D& follower, const Triangle& t,
    const cv::Vec3f& shaded, cv::Mat& depthBuffer, cv::Mat& idBuffer, cv::Mat* colourBuffer,
    cv::Mat* robotBuffer) const
{
    std::array<cv::Vec3d, 3> cam;
    for (int i = 0; i < 3; ++i) {
        cam[size_t(i)] = m_camera.toCamera(follower, t.v[i]);
    }
    const std::vector<cv::Vec3d> poly = clipNear(cam);
    if (poly.size() < 3) {
        return;
    }
    const double cx = m_camera.size.width / 2.0;
    const double cy = m_camera.size.height / 2.0;
    std::vector<ScreenVertex> s;
    for (const cv::Vec3d& q : poly) {
        s.push_back(
            {m_camera.focalPx * q[0] / q[2] + cx, m_camera.focalPx * q[1] / q[2] + cy, q[2]});
    }
    const auto id = uchar(t.id);
    for (size_t k = 1; k + 1 < s.size(); ++k) {
        const ScreenVertex& a = s[0];
        const ScreenVertex& b = s[k];
        const ScreenVertex& c = s[k + 1];
        const double area = (b.u - a.u) * (c.v - a.v) - (b.v - a.v) * (c.u - a.u);
        if (std::fabs(area) < 1e-9) {
            continue;
        }
        const int u0 = std::max(0, int(std::floor(std::min({a.u, b.u, c.u}))));
        const int u1 = std::min(m_camera.size.width - 1, int(std::ceil(std::max({a.u, b.u, c.u}))));
        const int v0 = std::max(0, int(std::floor(std::min({a.v, b.v, c.v}))));
        const int v1
            = std::min(m_camera.size.height - 1, int(std::ceil(std::max({a.v, b.v, c.v}))));
        const double inv = 1.0 / area;
        for (int v = v0; v <= v1; ++v) {
            auto* colour = colourBuffer ? colourBuffer->ptr<cv::Vec3f>(v) : nullptr;
            auto* depth = depthBuffer.ptr<float>(v);
            uchar* ids = idBuffer.ptr<uchar>(v);
            uchar* robots = robotBuffer ? robotBuffer->ptr<uchar>(v) : nullptr;
            const double pv = v + 0.5;
            for (int u = u0; u <= u1; ++u) {
                const double pu = u + 0.5;
                const double w0 = ((b.u - pu) * (c.v - pv) - (b.v - pv) * (c.u - pu)) * inv;
                const double w1 = ((c.u - pu) * (a.v - pv) - (c.v - pv) * (a.u - pu)) * inv;
                const double w2 = 1.0 - w0 - w1;
                if (w0 < 0 || w1 < 0 || w2 < 0) {
                    continue;
                }
                // Perspective-correct depth: 1/z is linear on the screen.
                const double z = 1.0 / (w0 / a.z + w1 / b.z + w2 / c.z);
                if (z < depth[u]) {
                    depth[u] = float(z);
                    if (colour) {
                        colour[u] = shaded;
                    }
                    ids[u] = id;
                    if (robots) {
                        robots[u] = t.robot;
                    }
                }
            }
        }
    }
}

cv::Mat SoftwareRenderer::render(
    const Pose2D& follower, const std::vector<Triangle>& objects, const SceneStyle& style)
{
    m_colour.create(m_camera.size, CV_32FC3);
    m_depth.create(m_camera.size, CV_32F);
    m_ids.create(m_camera.size, CV_8U);
    m_robots.create(m_camera.size, CV_8U);
    m_robots.setTo(cv::Scalar(0));
    renderRoom(follower, style);
    renderShadows(follower, objects, style);

    const cv::Vec3d light = lightDirection(style);
    const cv::Vec3d eye = m_camera.centre(follower);
    for (const Triangle& t : objects) {
        cv::Vec3d n = (t.v[1] - t.v[0]).cross(t.v[2] - t.v[0]);
        const double len = cv::norm(n);
        if (len < 1e-12) {
            continue;
        }
        n *= 1.0 / len;
        if (n.dot(eye - t.v[0]) < 0) {
            n = -n; // the side the camera sees
        }
        const double lit = style.ambient + style.lightIntensity * std::max(0.0, n.dot(light));
        rasterise(follower, t, t.colourBgr * float(lit));
    }
    // Clear the floor marks: the id buffer holds SurfaceId values only.
    cv::bitwise_and(m_ids, cv::Scalar(0x7F), m_ids);

    cv::Mat out;
    m_colour.convertTo(out, CV_8UC3);
    return out;
}

LeaderTruth SoftwareRenderer::leaderTruth(int minPixels, int minBatteryPixels, int robot) const
{
    LeaderTruth truth;
    int x0 = m_ids.cols;
    int y0 = m_ids.rows;
    int x1 = -1;
    int y1 = -1;
    long redX = 0;
    long greenX = 0;
    for (int v = 0; v < m_ids.rows; ++v) {
        const uchar* ids = m_ids.ptr<uchar>(v);
        const uchar* robots = m_robots.ptr<uchar>(v);
        for (int u = 0; u < m_ids.cols; ++u) {
            const auto id = SurfaceId(ids[u]);
            if (!isLeader(id) || (robot >= 0 && robots[u] != robot)) {
                continue;
            }
            ++truth.visiblePixels;
            x0 = std::min(x0, u);
            y0 = std::min(y0, v);
            x1 = std::max(x1, u);
            y1 = std::max(y1, v);
            if (id == SurfaceId::LeaderRedBattery) {
                ++truth.redPixels;
                redX += u;
            } else if (id == SurfaceId::LeaderGreenBattery) {
                ++truth.greenPixels;
                greenX += u;
            }
        }
    }
    truth.visible = truth.visiblePixels >= minPixels;
    if (x1 >= 0) {
        truth.box = cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
    }
    truth.redVisible = truth.redPixels >= minBatteryPixels;
    truth.greenVisible = truth.greenPixels >= minBatteryPixels;
    truth.redCentroidX = truth.redPixels > 0 ? int(redX / truth.redPixels) : -1;
    truth.greenCentroidX = truth.greenPixels > 0 ? int(greenX / truth.greenPixels) : -1;
    return truth;
}

void SoftwareRenderer::measureBody(
    const Pose2D& follower, const std::vector<Triangle>& leader, LeaderTruth* truth) const
{
    // The body alone: where its pixels would be with nothing in front, and how far it reaches
    // past the image (from the projected vertices).
    cv::Mat depth(m_camera.size, CV_32F, cv::Scalar(std::numeric_limits<float>::max()));
    cv::Mat ids(m_camera.size, CV_8U, cv::Scalar(0));
    double u0 = std::numeric_limits<double>::max();
    double v0 = u0;
    double u1 = -u0;
    double v1 = -u0;
    const int robot = leader.empty() ? 0 : leader.front().robot;
    for (const Triangle& t : leader) {
        if (!isLeader(t.id) || t.id == SurfaceId::LeaderMast) {
            continue;
        }
        rasteriseInto(follower, t, {}, depth, ids, nullptr);
        for (const cv::Vec3d& world : t.v) {
            const cv::Vec3d q = m_camera.toCamera(follower, world);
            if (q[2] <= 0.05) {
                continue;
            }
            const double u = m_camera.focalPx * q[0] / q[2] + m_camera.size.width / 2.0;
            const double v = m_camera.focalPx * q[1] / q[2] + m_camera.size.height / 2.0;
            u0 = std::min(u0, u);
            v0 = std::min(v0, v);
            u1 = std::max(u1, u);
            v1 = std::max(v1, v);
        }
    }
    if (u1 < u0) {
        truth->bodyBox = {};
        truth->windowBox = {};
        truth->visibleFraction = 0;
        return;
    }
    truth->bodyBox = cv::Rect(cv::Point(int(std::floor(u0)), int(std::floor(v0))),
        cv::Point(int(std::ceil(u1)), int(std::ceil(v1))));
    truth->windowBox = windowAround(truth->bodyBox, kLeaderWindow);

    int unhidden = 0;
    int seen = 0;
    for (int v = 0; v < ids.rows; ++v) {
        const uchar* alone = ids.ptr<uchar>(v);
        const uchar* rendered = m_ids.ptr<uchar>(v);
        const uchar* robots = m_robots.ptr<uchar>(v);
        for (int u = 0; u < ids.cols; ++u) {
            if (alone[u] != 0) {
                ++unhidden;
                // Its own mast may cover the body in a front view: that is not hiding it;
                // another robot is.
                seen += isLeader(SurfaceId(rendered[u])) && robots[u] == robot;
            }
        }
    }
    truth->visibleFraction = unhidden ? double(seen) / unhidden : 0.0;
}

cv::Rect windowAround(const cv::Rect& box, const cv::Size& window)
{
    const double aspect = double(window.width) / window.height;
    double w = box.width;
    double h = box.height;
    if (w < h * aspect) {
        w = h * aspect;
    } else {
        h = w / aspect;
    }
    const double cx = box.x + box.width / 2.0;
    const double cy = box.y + box.height / 2.0;
    return {int(std::lround(cx - w / 2)), int(std::lround(cy - h / 2)), int(std::lround(w)),
        int(std::lround(h))};
}

void SoftwareRenderer::applyEffects(cv::Mat& image, const SensorEffects& e)
{
    if (e.exposure != 1.0 || e.contrast != 1.0) {
        image.convertTo(
            image, -1, e.exposure * e.contrast, e.exposure * 128.0 * (1.0 - e.contrast));
    }
    if (e.defocusSigma > 0.05) {
        cv::GaussianBlur(image, image, cv::Size(0, 0), e.defocusSigma);
    }
    if (e.motionBlurPx >= 1.5) {
        const int k = int(std::lround(e.motionBlurPx));
        const cv::Mat kernel = cv::Mat::ones(1, k, CV_32F) / float(k);
        cv::filter2D(image, image, -1, kernel);
    }
    if (e.noiseSigma > 0) {
        cv::RNG rng(e.seed);
        cv::Mat noise(image.size(), CV_16SC3);
        rng.fill(noise, cv::RNG::NORMAL, 0, e.noiseSigma);
        cv::Mat sum;
        image.convertTo(sum, CV_16SC3);
        sum += noise;
        sum.convertTo(image, CV_8UC3);
    }
    if (e.jpegQuality > 0) {
        std::vector<uchar> bytes;
        cv::imencode(
            ".jpg", image, bytes, {cv::IMWRITE_JPEG_QUALITY, std::clamp(e.jpegQuality, 1, 100)});
        image = cv::imdecode(bytes, cv::IMREAD_COLOR);
    }
}

} // namespace tandem
