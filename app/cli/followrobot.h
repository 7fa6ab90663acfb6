#pragma once

#include <QString>

#include "detection/detectorfactory.h"
#include "control/followcontroller.h"
#include "detection/searchoptions.h"

namespace tandem::cli {

/** @brief `tandem-cli follow --host`: a real Wifibot (or sim-serve) and its camera. */
struct FollowRobotOptions
{
    QString host;
    quint16 port = 15020;
    QString camera;           ///< its MJPEG stream URL (or camera:N)
    double durationS = 0;     ///< 0: until interrupted
    int stallMs = 500;        ///< a camera without a frame this long stops the robot and the run
    int firstFrameMs = 10000; ///< the first frame may take this long (a stream connecting)
    FollowOptions follow;
    QString cascadeDir;    ///< the five wifi_*.xml
    DetectorSpec detector; ///< instead of cascadeDir's five (a BoW model); empty: those
    SearchOptions search;
    DecisionOptions decision;
    QString csvPath;   ///< one row per period, empty for none
    QString recordDir; ///< a session folder, empty for none
    QString profilePath;
    QString filter; ///< raw, median or ekf, for the recording's settings
};

/**
 * @brief Follows with a robot over TCP through its camera: the FollowLoop every 50 ms on the
 *        event loop, the detection on a thread of its own, until the duration is up or SIGINT or
 *        SIGTERM comes (a stop frame last, exit status 128 + signal). A lost link, a camera that
 *        stalls for stallMs or fails, and a detection that throws stop the robot and end the run
 *        with a message and exit status 1.
 */
int runFollowRobot(const FollowRobotOptions& options);

} // namespace tandem::cli
