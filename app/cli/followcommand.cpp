#include "followcommand.h"

#include <QCommandLineParser>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonObject>
#include <QSaveFile>
#include <QTextStream>

#include "cliutil.h"
#include "progressbar.h"
#include "followcsv.h"
#include "followrobot.h"
#include "detection/viewclass.h"
#include "estimation/profilefile.h"
#include "evaluation/cascadeevaluation.h"
#include "install/datapaths.h"
#include "sim/crossingrobots.h"
#include "sim/datasetrenderer.h"
#include "sim/followsimulation.h"
#include "sim/followrecording.h"
#include "video/sessionrecorder.h"

namespace tandem::cli {

namespace {

const char* const followUsage
    = "Usage: tandem-cli follow --sim [--trajectory T] [--duration S] [--set-point CM] [--seed N]\n"
      "                         [--robots N [--leader ID]] [--agents [--full-search-every K]\n"
      "                         [--near-search F]]\n"
      "       tandem-cli follow --host H [--port 15020] --camera URL [--duration S]\n"
      "                         [--set-point CM] [--stall-ms 500] [--offset-rotation-gain C]\n"
      "       with either:\n"
      "                         [--filter raw|median|ekf] [--csv FILE]\n"
      "                         [--cascades DIR] [--profile FILE] [--no-gate] [--no-delay]\n"
      "                         [--r PX2] [--q-position Q] [--q-velocity Q]\n"
      "                         [--distance-gain K] [--bearing-gain K] [--no-feed-forward]\n"
      "                         [--ideal-detections] [--no-row] [--r-row PX2] [--record DIR]\n"
      "                         [--offset-r PX2] [--offset-q-position Q] [--offset-q-velocity Q]\n"
      "                         [--max-range-ratio R] [--bank-search gated|every]\n"
      "                         [--edge-reach R] [--history detected|selected] [--auto-gain]\n"
      "                         [--detector cascades|bow --model MODEL.yml [--score-threshold "
      "S]]\n";

const char* const calibrateUsage
    = "Usage: tandem-cli calibrate --data DIR [--cascade FILE] [--out PROFILE.json]\n"
      "                            [--min-distance 60] [--max-distance 450]\n";

QString shippedProfile()
{
    return dataPath(QStringLiteral("cascades/sim-distance-profile.json"));
}

} // namespace

int runFollow(const QStringList& arguments)
{
    QCommandLineParser parser;
    parser.addOptions({
        {QStringLiteral("sim"), QStringLiteral("Follow in the built-in simulated world.")},
        {QStringLiteral("host"),
            QStringLiteral("Follow with the Wifibot at this address (its TCP protocol)."),
            QStringLiteral("H")},
        {QStringLiteral("port"), QStringLiteral("The robot's protocol port (15020)."),
            QStringLiteral("P")},
        {QStringLiteral("camera"),
            QStringLiteral("The robot's camera: its MJPEG stream, e.g. "
                           "http://H:8080/?action=stream (or camera:N)."),
            QStringLiteral("URL")},
        {QStringLiteral("stall-ms"),
            QStringLiteral("With --host: a camera that gives no frame this long stops the robot "
                           "and the run (500)."),
            QStringLiteral("MS")},
        {QStringLiteral("offset-rotation-gain"),
            QStringLiteral("The offset EKF's rotation gain c, 1/cm: 1/track (0.0333, an ideal "
                           "differential drive, as the window uses) by default; the paper's "
                           "d/R^2 for its skid-steer Wifibot is 0.104."),
            QStringLiteral("C")},
        {QStringLiteral("trajectory"),
            QStringLiteral("The leader's: circle (default), line, figure8, stopgo, random."),
            QStringLiteral("T")},
        {QStringLiteral("duration"), QStringLiteral("Seconds of simulated time (60)."),
            QStringLiteral("S")},
        {QStringLiteral("set-point"), QStringLiteral("Distance to keep, cm (160)."),
            QStringLiteral("CM")},
        {QStringLiteral("seed"), QStringLiteral("Seed of the world (1)."), QStringLiteral("N")},
        {QStringLiteral("robots"),
            QStringLiteral("With --sim: robots in the world, the leader included (1-4; 1): the "
                           "others cross the camera's line of sight; more than one finds every "
                           "robot (--agents)."),
            QStringLiteral("N")},
        {QStringLiteral("leader"),
            QStringLiteral("With several agents: follow the agent of this identity (0, 1, ... in "
                           "the order they were confirmed; default: the nearest)."),
            QStringLiteral("ID")},
        {QStringLiteral("filter"), QStringLiteral("What the controller uses: raw, median, ekf."),
            QStringLiteral("F")},
        {QStringLiteral("csv"), QStringLiteral("One row per control period to FILE."),
            QStringLiteral("FILE")},
        {QStringLiteral("cascades"), QStringLiteral("The five cascades (the shipped ones)."),
            QStringLiteral("DIR")},
        {QStringLiteral("profile"),
            QStringLiteral("Distance profile JSON (the shipped simulated-camera fit)."),
            QStringLiteral("FILE")},
        {QStringLiteral("no-gate"), QStringLiteral("EKFs without the innovation gate.")},
        {QStringLiteral("distance-gain"),
            QStringLiteral("Forward speed per cm of distance error, 1/s (2)."),
            QStringLiteral("K")},
        {QStringLiteral("bearing-gain"),
            QStringLiteral("Turn rate per radian of bearing, 1/s (3)."), QStringLiteral("K")},
        {QStringLiteral("ideal-detections"),
            QStringLiteral("Measure the true window instead of detecting: the loop's own limit.")},
        {QStringLiteral("no-feed-forward"),
            QStringLiteral("Do not add the EKFs' leader speeds to the command.")},
        {QStringLiteral("r"),
            QStringLiteral(
                "Distance EKF measurement variance R of the width, px^2 (200; the paper's "
                "10)."),
            QStringLiteral("PX2")},
        {QStringLiteral("q-position"),
            QStringLiteral("Distance EKF process noise of the position (1; the paper's 0.01)."),
            QStringLiteral("Q")},
        {QStringLiteral("q-velocity"),
            QStringLiteral("Distance EKF process noise of the velocity (10; the paper's 0.01)."),
            QStringLiteral("Q")},
        {QStringLiteral("no-delay"), QStringLiteral("EKFs without the delay compensation.")},
        {QStringLiteral("no-row"),
            QStringLiteral("Distance EKF on the window width alone (the paper), without the "
                           "window row's ground-plane range.")},
        {QStringLiteral("offset-r"), QStringLiteral("The offset EKF's own R, px^2 (default: --r)."),
            QStringLiteral("PX2")},
        {QStringLiteral("offset-q-position"), QStringLiteral("The offset EKF's position Q (1)."),
            QStringLiteral("Q")},
        {QStringLiteral("offset-q-velocity"), QStringLiteral("The offset EKF's velocity Q (100)."),
            QStringLiteral("Q")},
        {QStringLiteral("max-range-ratio"),
            QStringLiteral("A detection whose width and row ranges differ by more than this "
                           "factor (a window on part of the leader) ranges for no path (1.25; "
                           "0: keep all)."),
            QStringLiteral("R")},
        {QStringLiteral("no-heading"),
            QStringLiteral("Offset EKF without the leader's sideways speed from its heading "
                           "(the yaw of side views): the paper's filter.")},
        {QStringLiteral("heading-r"),
            QStringLiteral("Variance of the sideways speed from the heading, (cm/s)^2 (100)."),
            QStringLiteral("V")},
        {QStringLiteral("leader-speed-time"),
            QStringLiteral("Smoothing time of the leader's speed estimate, s (1)."),
            QStringLiteral("S")},
        {QStringLiteral("r-row"),
            QStringLiteral("Measurement variance of the window row, px^2 (2)."),
            QStringLiteral("PX2")},
        {QStringLiteral("record"),
            QStringLiteral("Record the run as a session folder (frames, telemetry, settings)."),
            QStringLiteral("DIR")},
        {QStringLiteral("help"), QStringLiteral("Show this help.")},
    });
    parser.addOptions(detectorKindOptions());
    parser.addOptions(searchSpeedOptions());
    parser.addOption(historyCountOption());
    if (const auto done = parseCommandLine(parser, arguments, "follow", followUsage)) {
        return *done;
    }
    const bool sim = parser.isSet(QStringLiteral("sim"));
    const bool robot = parser.isSet(QStringLiteral("host"));
    if (sim == robot) {
        err() << "tandem-cli follow: either --sim (the simulated world) or --host (a Wifibot)\n"
              << followUsage;
        return ExitUsage;
    }
    if (robot && !parser.isSet(QStringLiteral("camera"))) {
        err() << "tandem-cli follow: --host needs --camera (the robot's MJPEG stream)\n"
              << followUsage;
        return ExitUsage;
    }
    FollowSimulationOptions o;
    if (QString why; !readDetectorKind(parser, &o.detector, &why)) {
        err() << "tandem-cli follow: " << why << "\n" << followUsage;
        return ExitUsage;
    }
    if (!o.detector.isEmpty()) {
        o.decision = o.detector.defaultDecision();
    }
    if (QString why; !readSearchSpeed(parser, &o.search, &why)) {
        err() << "tandem-cli follow: " << why << "\n";
        return ExitUsage;
    }
    OptionReader read(parser);
    o.decision.historyCount = readHistoryCount(read, o.decision.historyCount);
    // A robot follows until the time is up or it is interrupted (0: until interrupted).
    o.durationS = read.number(
        QStringLiteral("duration"), robot ? 0.0 : o.durationS, robot ? 0.0 : 0.05, 86400);
    o.follow.setPointCm = read.number(QStringLiteral("set-point"), 160, 60, 450);
    o.seed = std::uint32_t(read.integer(QStringLiteral("seed"), 1, 0, 1 << 30));
    o.robots = read.integer(QStringLiteral("robots"), 1, 1, CrossingRobots::kMaxRobots);
    o.leaderId = read.integer(QStringLiteral("leader"), -1, 0, 1 << 20);
    o.follow.distanceGain
        = read.number(QStringLiteral("distance-gain"), o.follow.distanceGain, 0, 100);
    o.follow.bearingGain
        = read.number(QStringLiteral("bearing-gain"), o.follow.bearingGain, 0, 100);
    o.follow.feedForward = !parser.isSet(QStringLiteral("no-feed-forward"));
    o.idealDetections = parser.isSet(QStringLiteral("ideal-detections"));
    o.follow.useRow = !parser.isSet(QStringLiteral("no-row"));
    o.follow.rowVariancePx2
        = read.number(QStringLiteral("r-row"), o.follow.rowVariancePx2, 1e-6, 1e9);
    o.follow.useHeading = !parser.isSet(QStringLiteral("no-heading"));
    o.follow.headingVelocityVariance
        = read.number(QStringLiteral("heading-r"), o.follow.headingVelocityVariance, 1e-6, 1e9);
    o.follow.leaderSpeedTimeS
        = read.number(QStringLiteral("leader-speed-time"), o.follow.leaderSpeedTimeS, 0.05, 1e4);
    o.follow.maxRangeRatio
        = read.number(QStringLiteral("max-range-ratio"), o.follow.maxRangeRatio, 0, 100);
    if (o.follow.maxRangeRatio > 0 && o.follow.maxRangeRatio < 1) {
        err() << "tandem-cli follow: --max-range-ratio: 0 or at least 1\n";
        return ExitUsage;
    }
    EkfTuning& tuning = o.follow.tuning;
    tuning.r = read.number(QStringLiteral("r"), tuning.r, 1e-6, 1e9);
    tuning.q(0, 0) = read.number(QStringLiteral("q-position"), tuning.q(0, 0), 0, 1e9);
    tuning.q(1, 1) = read.number(QStringLiteral("q-velocity"), tuning.q(1, 1), 0, 1e9);
    const QString trajectory
        = read.choice(QStringLiteral("trajectory"), QStringLiteral("circle"), trajectoryNames());
    const QString filter
        = read.choice(QStringLiteral("filter"), QStringLiteral("ekf"), measurementPathNames());
    if (!read.ok()) {
        err() << "tandem-cli follow: " << read.error() << "\n";
        return ExitUsage;
    }
    if (robot
        && (parser.isSet(QStringLiteral("robots")) || parser.isSet(QStringLiteral("leader"))
            || o.search.agents)) {
        err() << "tandem-cli follow: --robots, --leader and --agents: only with --sim\n";
        return ExitUsage;
    }
    if (parser.isSet(QStringLiteral("leader")) && o.robots < 2 && !o.search.agents) {
        err() << "tandem-cli follow: --leader: with --robots N (N > 1) or --agents\n";
        return ExitUsage;
    }
    if (o.idealDetections && (o.robots > 1 || o.search.agents)) {
        err() << "tandem-cli follow: --ideal-detections: not with several agents\n";
        return ExitUsage;
    }
    if (robot && o.idealDetections) {
        err() << "tandem-cli follow: --ideal-detections: only with --sim\n";
        return ExitUsage;
    }
    if (parser.isSet(QStringLiteral("record")) && o.idealDetections) {
        err() << "tandem-cli follow: --record: not with --ideal-detections (no detection to "
                 "record)\n";
        return ExitUsage;
    }
    trajectoryFromName(trajectory, &o.trajectory);
    measurementPathFromName(filter, &o.follow.path);
    o.cascadeDir = parser.isSet(QStringLiteral("cascades"))
        ? parser.value(QStringLiteral("cascades"))
        : dataPath(QStringLiteral("cascades"));
    const QString profilePath = parser.isSet(QStringLiteral("profile"))
        ? parser.value(QStringLiteral("profile"))
        : shippedProfile();
    QString error;
    const auto calibration = loadDistanceCalibration(profilePath, &error);
    if (!calibration) {
        err() << "tandem-cli follow: " << error << "\n";
        return ExitFailure;
    }
    o.follow.calibration = *calibration;
    // c = 1/track, an ideal differential drive, as the window follows a robot; the paper's d/R²
    // (0.104) models its skid-steer Wifibot and is one option away.
    o.follow.offsetRotationGain
        = read.number(QStringLiteral("offset-rotation-gain"), 1.0 / o.follow.trackCm, 0, 100);
    if (parser.isSet(QStringLiteral("no-gate"))) {
        o.follow.tuning.gateSigma = 0;
    }
    if (parser.isSet(QStringLiteral("no-delay"))) {
        o.follow.tuning.delaySteps = 0;
    }
    {
        // The offset EKF: its own defaults, with the shared switches applied.
        EkfTuning offset = o.follow.offsetTuning;
        offset.gateSigma = o.follow.tuning.gateSigma;
        offset.delaySteps = o.follow.tuning.delaySteps;
        offset.r = read.number(QStringLiteral("offset-r"), offset.r, 1e-6, 1e9);
        offset.q(0, 0) = read.number(QStringLiteral("offset-q-position"), offset.q(0, 0), 0, 1e9);
        offset.q(1, 1) = read.number(QStringLiteral("offset-q-velocity"), offset.q(1, 1), 0, 1e9);
        if (!read.ok()) {
            err() << "tandem-cli follow: " << read.error() << "\n";
            return ExitUsage;
        }
        o.follow.offsetTuning = offset;
    }
    if (robot) {
        FollowRobotOptions r;
        r.host = parser.value(QStringLiteral("host"));
        r.port = quint16(read.integer(QStringLiteral("port"), 15020, 1, 65535));
        r.camera = parser.value(QStringLiteral("camera"));
        r.durationS = o.durationS;
        r.stallMs = read.integer(QStringLiteral("stall-ms"), r.stallMs, 50, 60000);
        if (!read.ok()) {
            err() << "tandem-cli follow: " << read.error() << "\n";
            return ExitUsage;
        }
        r.follow = o.follow;
        r.cascadeDir = o.cascadeDir;
        r.detector = o.detector;
        r.search = o.search;
        r.decision = o.decision;
        r.csvPath = parser.value(QStringLiteral("csv"));
        r.recordDir = parser.value(QStringLiteral("record"));
        r.profilePath = QFileInfo(profilePath).absoluteFilePath();
        r.filter = filter;
        return runFollowRobot(r);
    }

    FollowCsv csv;
    if (parser.isSet(QStringLiteral("csv"))
        && !csv.open(parser.value(QStringLiteral("csv")), true, &error)) {
        err() << "tandem-cli follow: " << error << "\n";
        return ExitFailure;
    }
    std::unique_ptr<SessionRecorder> recorder;
    if (parser.isSet(QStringLiteral("record"))) {
        recorder = SessionRecorder::create(parser.value(QStringLiteral("record")),
            followSessionSettings(o, QStringLiteral("tandem-cli follow --sim"),
                {{QStringLiteral("profile"), QFileInfo(profilePath).absoluteFilePath()}}),
            &error);
        if (!recorder) {
            err() << "tandem-cli follow: --record: " << error << "\n";
            return ExitFailure;
        }
    }
    QString recordError;
    int step = 0;
    FollowSimulationSummary s;
    const bool ran = runFollowSimulation(
        o,
        [&](const FollowSimulationRow& r) {
            if (recorder && recordError.isEmpty() && !recordFollowRow(*recorder, r, step)) {
                recordError = recorder->errorString();
            }
            ++step;
            const FollowCsvTruth truth{r.trueDistanceCm, r.trueOffsetCm, r.trueYawDeg,
                r.capturedDistanceCm, r.capturedOffsetCm};
            csv.write(r.tS, r.tick.step, r.viewClass, r.estimatedYawDeg, &truth);
        },
        &s, &error);
    if (!ran) {
        err() << "tandem-cli follow: " << error << "\n";
        return ExitFailure;
    }
    if (!csv.commit(&error)) {
        err() << "tandem-cli follow: " << error << "\n";
        return ExitFailure;
    }
    if (recorder && (!recordError.isEmpty() || !recorder->close())) {
        err() << "tandem-cli follow: --record: "
              << (recordError.isEmpty() ? recorder->errorString() : recordError) << "\n";
        return ExitFailure;
    }
    // `NAME RAW=… median=… ekf=… ekf_over_raw=…`, RAW the raw path's key.
    const auto rmseLine = [](const QString& nameAndRaw, const PathRmse& r) {
        return QStringLiteral("%1=%2 median=%3 ekf=%4 ekf_over_raw=%5\n")
            .arg(nameAndRaw)
            .arg(r.raw, 0, 'f', 2)
            .arg(r.median, 0, 'f', 2)
            .arg(r.ekf, 0, 'f', 2)
            .arg(r.raw > 0 ? r.ekf / r.raw : 0.0, 0, 'f', 3);
    };
    out() << QStringLiteral("filter=%1 trajectory=%2 set_point_cm=%3 judged_s=%4 detections=%5\n")
                 .arg(filter, trajectory)
                 .arg(o.follow.setPointCm, 0, 'f', 0)
                 .arg(s.periods * 0.05, 0, 'f', 1)
                 .arg(s.detections)
          << QStringLiteral(
                 "within_10cm_percent=%1 within_5cm_percent=%2 distance_rms_error_cm=%3\n")
                 .arg(s.within10Percent, 0, 'f', 1)
                 .arg(s.within5Percent, 0, 'f', 1)
                 .arg(s.trueDistanceRmsErrorCm, 0, 'f', 2)
          << rmseLine(QStringLiteral("distance_rmse_cm raw"), s.distance)
          << rmseLine(QStringLiteral("offset_rmse_cm raw"), s.offset)
          << rmseLine(
                 QStringLiteral("all_periods_distance_rmse_cm held_raw"), s.everyPeriodDistance)
          << rmseLine(QStringLiteral("all_periods_offset_rmse_cm held_raw"), s.everyPeriodOffset)
          << QStringLiteral("yaw estimates=%1 median_error_deg=%2\n")
                 .arg(s.yawEstimates)
                 .arg(s.medianYawErrorDeg, 0, 'f', 1)
          << QStringLiteral("wall_seconds=%1\n").arg(s.seconds, 0, 'f', 1);
    if (o.robots > 1 || o.search.agents) {
        // Several agents: the identities' figures, beyond the lines above (which are the
        // chosen leader's, against the truth of the robot it was when chosen).
        const double minutes = s.framesS / 60.0;
        out() << QStringLiteral("robots=%1 leader_id=%2 leader_robot=%3 leader_choices=%4 "
                                "identities=%5 identity_switches=%6 "
                                "identity_switches_per_min=%7 identity_swaps=%8 "
                                "detect_ms_mean=%9 leader_frames=%10 leader_on_other_robot=%11\n")
                     .arg(o.robots)
                     .arg(s.leaderId)
                     .arg(s.leaderRobot)
                     .arg(s.leaderChoices)
                     .arg(s.identities)
                     .arg(s.identitySwitches)
                     .arg(minutes > 0 ? s.identitySwitches / minutes : 0.0, 0, 'f', 2)
                     .arg(s.identitySwaps)
                     .arg(s.meanDetectMs, 0, 'f', 2)
                     .arg(s.leaderFrames)
                     .arg(s.leaderOnOtherRobot);
        for (size_t r = 0; r < s.visibleFrames.size(); ++r) {
            out() << QStringLiteral("robot=%1 visible_frames=%2 agent_frames=%3 recall=%4\n")
                         .arg(r)
                         .arg(s.visibleFrames[r])
                         .arg(s.agentFrames[r])
                         .arg(s.visibleFrames[r] ? double(s.agentFrames[r]) / s.visibleFrames[r]
                                                 : 0.0,
                             0, 'f', 3);
        }
    }
    return ExitOk;
}

int runCalibrate(const QStringList& arguments)
{
    QCommandLineParser parser;
    parser.addOptions({
        {QStringLiteral("data"), QStringLiteral("A folder written by tandem-cli render."),
            QStringLiteral("DIR")},
        {QStringLiteral("cascade"),
            QStringLiteral("Pair the widths of this cascade's detections with the distances; "
                           "without it the truth window boxes' widths."),
            QStringLiteral("FILE")},
        {QStringLiteral("out"), QStringLiteral("Write the profile as JSON."),
            QStringLiteral("FILE")},
        {QStringLiteral("min-distance"), QStringLiteral("From this distance, cm (60)."),
            QStringLiteral("CM")},
        {QStringLiteral("max-distance"), QStringLiteral("Up to this distance, cm (450)."),
            QStringLiteral("CM")},
        {QStringLiteral("help"), QStringLiteral("Show this help.")},
    });
    if (const auto done = parseCommandLine(parser, arguments, "calibrate", calibrateUsage)) {
        return *done;
    }
    OptionReader read(parser);
    CascadeEvaluationOptions o;
    o.minDistanceCm = read.number(QStringLiteral("min-distance"), 60, 0, 100000);
    o.maxDistanceCm = read.number(QStringLiteral("max-distance"), 450, 0, 100000);
    const QString data = parser.value(QStringLiteral("data"));
    if (!read.ok() || data.isEmpty()) {
        err() << "tandem-cli calibrate: "
              << (read.ok() ? QStringLiteral("--data is required") : read.error()) << "\n"
              << calibrateUsage;
        return ExitUsage;
    }
    std::vector<CalibrationPair> pairs;
    QString error;
    ProgressBar bar(QStringLiteral("calibrate"));
    o.progress = [&bar](int done, int total) { bar.update(done, total); };
    const bool collected
        = collectCalibrationPairs(parser.value(QStringLiteral("cascade")), data, o, &pairs, &error);
    bar.finish();
    if (!collected) {
        err() << "tandem-cli calibrate: " << error << "\n";
        return ExitFailure;
    }
    // Every view, then each group of views on its own.
    const auto fit = [&](const QStringList& classes, CalibrationResult* result) {
        std::vector<CalibrationSample> samples;
        for (const CalibrationPair& p : pairs) {
            if (classes.isEmpty() || classes.contains(p.viewClass)) {
                samples.push_back({p.widthPx, p.distanceCm});
            }
        }
        if (samples.size() < 8) {
            return 0;
        }
        *result = calibrateDistanceProfile(samples);
        return int(samples.size());
    };
    CalibrationResult all;
    CalibrationResult frontBack;
    CalibrationResult side;
    const int nAll = fit({}, &all);
    if (nAll == 0 || !all.converged) {
        err() << "tandem-cli calibrate: " << data << ": " << pairs.size()
              << " leaders, not enough for a fit of the four constants\n";
        return ExitFailure;
    }
    DistanceCalibration calibration;
    calibration.profile = all.profile;
    const int nFrontBack = fit(datasetLabelsForRole(CascadeRole::FrontBack), &frontBack);
    const int nSide = fit(datasetLabelsForRole(CascadeRole::Side), &side);
    if (nFrontBack && frontBack.converged) {
        calibration.frontBack = frontBack.profile;
    }
    if (nSide && side.converged) {
        calibration.side = side.profile;
    }
    // The offset constant: least squares of true offset against offset px / standard width.
    double num = 0;
    double den = 0;
    for (const CalibrationPair& p : pairs) {
        const double u
            = p.offsetPx / calibration.standardWidth(p.widthPx, viewClassFromName(p.viewClass));
        num += u * p.offsetCm;
        den += u * u;
    }
    if (den > 0) {
        calibration.robotWidthCm = num / den;
    }
    // Ground-plane ranging: the window centre's row against the distance, over every view and
    // per group of views.
    const auto fitRow = [&](const QStringList& classes, RowCalibrationResult* result) {
        std::vector<RowSample> samples;
        for (const CalibrationPair& p : pairs) {
            if (classes.isEmpty() || classes.contains(p.viewClass)) {
                samples.push_back({p.centreRowPx, p.distanceCm});
            }
        }
        if (samples.size() < 8) {
            return 0;
        }
        *result = calibrateRowProfile(samples);
        return result->converged ? int(samples.size()) : 0;
    };
    RowCalibrationResult rowFit;
    RowCalibrationResult rowFrontBack;
    RowCalibrationResult rowSide;
    const int nRow = fitRow({}, &rowFit);
    const int nRowFrontBack
        = nRow ? fitRow(datasetLabelsForRole(CascadeRole::FrontBack), &rowFrontBack) : 0;
    const int nRowSide = nRow ? fitRow(datasetLabelsForRole(CascadeRole::Side), &rowSide) : 0;
    if (nRow) {
        calibration.row = rowFit.profile;
    }
    if (nRowFrontBack) {
        calibration.rowFrontBack = rowFrontBack.profile;
    }
    if (nRowSide) {
        calibration.rowSide = rowSide.profile;
    }
    const auto line = [](const char* name, int n, const CalibrationResult& r) {
        return QStringLiteral("%1 pairs=%2 a1=%3 b1=%4 a2=%5 b2=%6 rms_residual_cm=%7 "
                              "max_abs_residual_cm=%8 converged=%9\n")
            .arg(QLatin1String(name))
            .arg(n)
            .arg(r.profile.a1, 0, 'g', 8)
            .arg(r.profile.b1, 0, 'g', 8)
            .arg(r.profile.a2, 0, 'g', 8)
            .arg(r.profile.b2, 0, 'g', 8)
            .arg(r.rmsResidualCm, 0, 'f', 2)
            .arg(r.maxAbsResidualCm, 0, 'f', 2)
            .arg(r.converged ? 1 : 0);
    };
    out() << line("all", nAll, all);
    if (nFrontBack) {
        out() << line("front_back", nFrontBack, frontBack);
    }
    if (nSide) {
        out() << line("side", nSide, side);
    }
    const auto rowLine = [](const char* name, int n, const RowCalibrationResult& r) {
        return QStringLiteral(
            "%1 pairs=%2 k=%3 y0=%4 c=%5 rms_residual_cm=%6 max_abs_residual_cm=%7\n")
            .arg(QLatin1String(name))
            .arg(n)
            .arg(r.profile.k, 0, 'g', 8)
            .arg(r.profile.y0, 0, 'g', 8)
            .arg(r.profile.c, 0, 'g', 8)
            .arg(r.rmsResidualCm, 0, 'f', 2)
            .arg(r.maxAbsResidualCm, 0, 'f', 2);
    };
    if (nRow) {
        out() << rowLine("row", nRow, rowFit);
    }
    if (nRowFrontBack) {
        out() << rowLine("row_front_back", nRowFrontBack, rowFrontBack);
    }
    if (nRowSide) {
        out() << rowLine("row_side", nRowSide, rowSide);
    }
    out() << QStringLiteral("robot_width_cm=%1\n").arg(calibration.robotWidthCm, 0, 'f', 2);
    const QString comment
        = QStringLiteral("tandem-cli calibrate from %1 (%2 leaders, %3)")
              .arg(QDir(data).dirName())
              .arg(pairs.size())
              .arg(parser.isSet(QStringLiteral("cascade")) ? QStringLiteral("detections of ")
                          + QFileInfo(parser.value(QStringLiteral("cascade"))).fileName()
                                                           : QStringLiteral("truth window boxes"));
    if (parser.isSet(QStringLiteral("out"))
        && !saveDistanceCalibration(
            parser.value(QStringLiteral("out")), calibration, comment, &error)) {
        err() << "tandem-cli calibrate: " << error << "\n";
        return ExitFailure;
    }
    return ExitOk;
}

} // namespace tandem::cli
