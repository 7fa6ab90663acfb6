#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include <QString>
#include <QStringList>

#include "robot/wifibotmodel.h"

namespace tandem {

/** @brief A planar pose in the world frame: metres, and heading in radians from the x axis. */
struct Pose2D
{
    double x = 0.0;
    double y = 0.0;
    double theta = 0.0;
};

/**
 * @brief A differential-drive robot with wheel encoders.
 *
 * Each step moves the robot along the exact arc of its two wheel speeds (unicycle model with
 * v = (v_L + v_R)/2, \f$\omega = (v_R - v_L)/d\f$) and advances the encoders by the distance each
 * wheel travelled, plus optional Gaussian noise in ticks.
 */
class DiffDrive
{
public:
    explicit DiffDrive(WifibotModel model = {}, Pose2D start = {});

    /**
     * @brief Moves for @p dtS seconds at wheel speeds @p leftMps, @p rightMps (m/s), each
     *        clipped to the model's speed limit.
     */
    void step(double leftMps, double rightMps, double dtS);

    /** @brief Encoder noise: standard deviation in ticks added per step; 0 for none. */
    void setEncoderNoise(double ticksPerStep, std::uint32_t seed);

    const Pose2D& pose() const { return m_pose; }
    void setPose(const Pose2D& pose) { m_pose = pose; }
    const WifibotModel& model() const { return m_model; }

    /** @brief Cumulative encoder counts (the firmware's 32-bit odometry). */
    std::int32_t leftTicks() const;
    std::int32_t rightTicks() const;
    /** @brief Wheel speeds of the last step, m/s (after the limit). */
    double leftSpeedMps() const { return m_leftMps; }
    double rightSpeedMps() const { return m_rightMps; }

private:
    WifibotModel m_model;
    Pose2D m_pose;
    double m_leftTicks = 0.0;
    double m_rightTicks = 0.0;
    double m_leftMps = 0.0;
    double m_rightMps = 0.0;
    double m_noiseTicks = 0.0;
    std::mt19937 m_rng;
};

/** @brief The leader's programmed drives. */
enum class TrajectoryKind
{
    Circle,  ///< a small circle (the paper's experiment): 0.5 m radius at 0.2 m/s
    Line,    ///< straight ahead at 0.2 m/s
    Figure8, ///< two 0.6 m circles, one each way, at 0.2 m/s
    StopGo,  ///< 4 s at 0.25 m/s, 2 s standing, again and again
    Random   ///< speed and turn rate drawn anew every 1-3 s (seeded)
};

/** @brief `circle`, `line`, `figure8`, `stopgo`, `random`. */
QString trajectoryName(TrajectoryKind kind);
/** @brief The names trajectoryName() gives, in enum order. */
QStringList trajectoryNames();
/** @brief Parses a trajectory name; false when unknown. */
bool trajectoryFromName(const QString& name, TrajectoryKind* kind);

/**
 * @brief The leader's commanded forward speed (m/s) and turn rate (rad/s) over time.
 */
class LeaderTrajectory
{
public:
    explicit LeaderTrajectory(TrajectoryKind kind = TrajectoryKind::Circle, std::uint32_t seed = 1);

    struct Command
    {
        double speedMps = 0.0;
        double turnRadPerS = 0.0;
    };

    /** @brief The command at @p tS seconds since the start; deterministic for the seed. */
    Command at(double tS) const;

    /** @brief Wheel speeds (left, right) in m/s for a command, for a robot of track @p trackM. */
    static std::pair<double, double> wheelSpeeds(const Command& c, double trackM);

    TrajectoryKind kind() const { return m_kind; }

private:
    struct Segment
    {
        double endS;
        Command command;
    };

    TrajectoryKind m_kind;
    std::uint32_t m_seed;
    /** The random walk's segments drawn so far (each from the seed and its index). */
    mutable std::vector<Segment> m_segments;
};

} // namespace tandem
