#pragma once

#include <optional>

#include <opencv2/core/mat.hpp>

#include <QString>
#include <QStringList>

#include "estimation/distancemodel.h"
#include "estimation/ekf.h"
#include "estimation/measurementfilters.h"
#include "estimation/profilefile.h"

namespace tandem {

/** @brief Which measurement the controller acts on (paper §4-5). */
enum class MeasurementPath
{
    /** The last detection's distance and offset, held between detections; the distance is
     *  the row's range when the row is in use, else the width's. */
    Raw,
    Median, ///< raw through Median then MaxChange, the paper's loop before the EKF
    Ekf     ///< the two EKFs, with the wheels' inputs and the camera delay
};

QString measurementPathName(MeasurementPath path);
/** @brief `raw`, `median` or `ekf`; false for anything else. */
bool measurementPathFromName(const QString& name, MeasurementPath* path);
QStringList measurementPathNames();

/** @brief Everything the follow loop can be tuned with; the defaults follow the paper. */
struct FollowOptions
{
    double setPointCm = 160.0;
    /** Forward speed per cm of distance error, cm/s per cm. */
    double distanceGain = 2.0;
    /** Turn rate per radian of bearing (offset / distance), 1/s. */
    double bearingGain = 3.0;
    double maxForwardCmS = 60.0;
    double maxTurnCmS = 40.0; ///< largest wheel-speed difference
    double trackCm = 30.0;    ///< the follower's wheel track
    /** With the EKF path: add the leader's own speed estimates to the command. */
    bool feedForward = true;
    MeasurementPath path = MeasurementPath::Ekf;
    /** False: estimate only and command zero speeds (following paused, e.g. from the GUI). */
    bool driving = true;
    /** Stop after this many periods without a detection. */
    int lostAfterPeriods = 20;

    /** The camera's distance profiles (every view, per view group) and offset constant. */
    DistanceCalibration calibration;
    int medianWindow = 5;
    double maxChangeDistanceCm = 15.0;
    double maxChangeOffsetCm = 10.0;
    EkfTuning tuning = defaultTuning();
    /** The offset EKF's own tuning. */
    EkfTuning offsetTuning = defaultOffsetTuning();
    /** The distance EKF also observes the window centre's row when the calibration has a row
     *  profile (ground-plane ranging, beyond the paper); false: the width alone. */
    bool useRow = true;
    double rowVariancePx2 = 2.0; ///< R of the row measurement
    /**
     * @brief With the row in use: a detection whose width range and row range differ by more
     *        than this factor (either way) ranges for no path; the raw and median paths drop
     *        it whole, the offset EKF still observes its offset (0: keep all).
     *
     * A window on part of the leader (the front face of a diagonal view, say) is too narrow
     * and sits too low: the width reads far and the row near, tens of cm apart, while a
     * window on the whole robot gives two ranges within about 15 % of each other.
     */
    double maxRangeRatio = 1.25;
    /**
     * @brief The leader's heading as its yaw shows it tells the offset EKF which way it moves
     *        (beyond the paper): a wheeled robot moves along its heading, so seen at yaw ψ it
     *        moves sideways at -s sin ψ, s its speed. With this on, the offset EKF observes
     *        that sideways speed at every side-view detection with a yaw.
     *
     * s is the distance filter's speed and the speed of a paper offset filter run beside it
     * (which no heading observation fed) projected on the heading, smoothed over
     * leaderSpeedTimeS. Measured on the simulated circle (seeds 1-6) against the paper's
     * filter: where the leader turns in front of the follower and shows its sides (seed 1) the
     * offset error falls from 0.78 to 0.74 of raw (0.84 to 0.71 over every period), on the
     * other seeds it stays within a few per cent; front and back views, whose yaw errs by 20°
     * and more, are not used.
     */
    bool useHeading = true;
    /** Variance of that sideways-speed observation, (cm/s)². */
    double headingVelocityVariance = 100.0;
    double leaderSpeedTimeS = 1.0;
    /** The offset EKF's c: the paper's d/R² by default; 1/track for an ideal diff drive. */
    double offsetRotationGain = OffsetEkf::paperRotationGain();

    /**
     * @brief The distance EKF's tuning in the follow loop: the paper's P0 with Q = diag(1, 10)
     *        and R = 200 px², a 3-sigma gate and the 250 ms camera delay. Measured on the
     *        simulated circle: the paper's Q = diag(0.01, 0.01) cannot follow a circling
     *        leader's line-of-sight speed; the width errs by about 7 px at random but by up to
     *        20 cm for whole stretches of one view (a side view's window), two to four times
     *        what the row errs, so the width weighs less than the row (R = 2 px²) and cannot
     *        pull the state away from it far enough to have the row gated out.
     */
    static EkfTuning defaultTuning();
    /** @brief The offset EKF's: as defaultTuning() with Q = diag(1, 100) and R = 10 px². */
    static EkfTuning defaultOffsetTuning();
};

/** @brief A detection as the follow loop needs it: its window's width and horizontal offset. */
struct FollowMeasurement
{
    double widthPx = 0;
    double offsetPx = 0; ///< window centre minus image centre, positive to the right
    /** The decided view class: picks the profile of its group when the calibration has one. */
    ViewClass viewClass = ViewClass::Unknown;
    /** The window centre's image row, for the row profile. */
    std::optional<double> centreRowPx;
    /** The leader's yaw the image shows (estimateYaw()), degrees: 0 its back. */
    std::optional<double> yawDeg;
    /** The window reaches past the frame's edge (Decision::partial): it ranges for no path,
     *  as an inconsistent one; the offset EKF still observes its offset. */
    bool partial = false;
};

struct Decision;

/**
 * @brief What the follow loop measures of a decided detection in the 8-bit BGR @p image: its
 *        window's width, centre offset and row, its class, and the yaw the image shows
 *        (estimateYaw()); none without a hit.
 */
std::optional<FollowMeasurement> measureDecision(const cv::Mat& image, const Decision& decision);

struct AgentDetection;

/** @brief measureDecision() of one agent of a frame (FrameDetection::agents), as a hit. */
FollowMeasurement measureAgent(const cv::Mat& image, const AgentDetection& agent);

/** @brief A measurement on the calibration's every-view scale and the ranges it gives. */
struct RangedMeasurement
{
    /** Its width and row as the every-view profiles read them (standardWidth(),
     *  standardRow()). */
    FollowMeasurement standard;
    double widthDistanceCm = 0;          ///< the width's range
    std::optional<double> rowDistanceCm; ///< the row's, with a valid row profile and useRow
    /** Width and row ranges differ by more than FollowOptions::maxRangeRatio. */
    bool inconsistent = false;
    /** @brief Whether it may range a filter: neither inconsistent nor partial. */
    bool ranges() const { return !inconsistent && !standard.partial; }
};

/**
 * @brief One mechanism for the follow loop and every agent's filters: @p measurement put on
 *        the every-view scale and ranged by its width and (with @p useRow) its row, which must
 *        agree within @p maxRangeRatio (0: always) for it to range.
 */
RangedMeasurement rangeMeasurement(const DistanceCalibration& calibration,
    FollowMeasurement measurement, bool useRow, double maxRangeRatio);

/** @brief What one control period computed. */
struct FollowStep
{
    std::optional<double> rawDistanceCm; ///< this period's measurement, if it had one
    /** The same detection's ground-plane range from its row, with a row profile. */
    std::optional<double> rowDistanceCm;
    std::optional<double> rawOffsetCm;
    /** The detection's width and row ranges disagree (maxRangeRatio): no path ranged by it. */
    bool inconsistent = false;
    /** The detection's window was cut by the frame's edge (FollowMeasurement::partial): its
     *  distance and offset are shown, no path ranged by it. */
    bool partial = false;
    /** @brief Whether this period's detection (if any) may range: neither inconsistent nor
     *         partial. */
    bool ranges() const { return !inconsistent && !partial; }
    double medianDistanceCm = 0;
    double medianOffsetCm = 0;
    double ekfDistanceCm = 0;
    double ekfOffsetCm = 0;
    /** The leader's own speed along its heading, cm/s (useHeading). */
    double leaderSpeedCmS = 0;
    bool tracking = false; ///< a leader seen within lostAfterPeriods
    double leftCmS = 0;    ///< the command
    double rightCmS = 0;
    double distanceErrorCm = 0; ///< of the path in use
    double offsetErrorCm = 0;
};

/**
 * @brief The paper's follower: detections to distance and offset, the chosen filter, and two
 *        proportional controllers (distance error to forward speed, bearing to rotation), with
 *        saturation; one call per control period.
 */
class FollowController
{
public:
    explicit FollowController(const FollowOptions& options = {});

    /**
     * @brief One control period.
     * @param leftCmS, rightCmS the follower's wheel speeds over the last period (odometry)
     * @param measurement this period's new detection, if any
     */
    FollowStep step(double leftCmS, double rightCmS, std::optional<FollowMeasurement> measurement);

    void reset();
    /**
     * @brief New settings from the next period on. The filters keep their state and the
     *        tuning they were made with: set point, gains, limits, path and driving change.
     */
    void setOptions(const FollowOptions& options) { m_options = options; }
    const FollowOptions& options() const { return m_options; }

private:
    /** The leader's speed and its sideways motion from a detection's yaw (useHeading). */
    void observeHeading(double yawDeg, ViewClass viewClass);

    FollowOptions m_options;
    MedianFilter m_medianDistance;
    MedianFilter m_medianOffset;
    MaxChangeFilter m_maxChangeDistance;
    MaxChangeFilter m_maxChangeOffset;
    DistanceEkf m_distanceEkf;
    OffsetEkf m_offsetEkf;
    /** The paper's offset filter beside it when useHeading: its speed, which no heading
     *  observation fed, gives the leader's speed. */
    OffsetEkf m_plainOffsetEkf;
    std::optional<double> m_heldDistance;
    std::optional<double> m_heldOffset;
    double m_medianDistanceValue = 0;
    double m_medianOffsetValue = 0;
    double m_leaderSpeed = 0;
    int m_periodsWithout = 1 << 20;
};

} // namespace tandem
