#pragma once

#include <deque>
#include <optional>
#include <vector>

#include <opencv2/core/types.hpp>

#include "detection/neighbours.h"
#include "detection/searchoptions.h"
#include "detection/viewclass.h"

namespace tandem {

/**
 * @brief A frame's decision: which cascade, whether it is a hit, where and which view.
 */
struct Decision
{
    /** Cascade with the most neighbours, -1 when no cascade has any. */
    int selected = -1;
    /** Selected cascade's neighbours > min_neighbours and its share of recent frames is enough. */
    bool hit = false;
    /** The selected cascade's share (0-100 %) of the recent frames, this one included. */
    double sharePercent = 0.0;
    /** Representative window of the selected cascade, when hit. */
    std::optional<cv::Rect> location;
    /** Angle-of-view class from the best oriented cascade, when hit. */
    ViewClass viewClass = ViewClass::Unknown;
    /** The oriented cascade that gave the class, -1 when none did. */
    int classCascade = -1;
    /**
     * The hit's window reaches past the frame's edge (a leader cut by it, found while
     * tracking): its width and row do not range, its offset is that of the window as found.
     * Set by Detector, which knows the frame.
     */
    bool partial = false;
};

/**
 * @brief One cascade's contribution to a decision.
 */
struct CascadeVote
{
    int neighbours = 0;
    std::optional<cv::Rect> representative;
    CascadeRole role = CascadeRole::Other;
};

/** @brief Which of a frame's votes lead (the first step of the decision). */
struct VoteLead
{
    int selected = -1;  ///< the vote with the most neighbours (ties to the first), -1: none has any
    int neighbours = 0; ///< its neighbours
    int classCascade = -1; ///< the oriented vote with the most neighbours above minNeighbours
};

/** @brief The leading votes of @p votes: the selection and the class of the paper's rule. */
VoteLead leadingVotes(const std::vector<CascadeVote>& votes, int minNeighbours);

/**
 * @brief One agent (robot) of a frame: the clusters of every cascade on it, merged.
 */
struct AgentDetection
{
    /** The representative of the agent's cluster with the most neighbours. */
    cv::Rect location;
    int selected = -1;  ///< the cascade of that cluster
    int neighbours = 0; ///< its neighbours
    /** From the agent's oriented cascade with the most neighbours, as Decision::viewClass. */
    ViewClass viewClass = ViewClass::Unknown;
    int classCascade = -1;
    /** The window reaches past the frame's edge (as Decision::partial). */
    bool partial = false;
};

/**
 * @brief The frame's agents (several robots in view, beyond the paper): every cluster of every
 *        cascade with more than @p minNeighbours neighbours, merged across cascades.
 *
 * Clusters are taken by neighbours, most first (ties in cascade order); a cluster joins the
 * first agent it overlaps (intersection over union at least @p mergeIou, or at least
 * @p mergeInside of its own area inside the agent's window), or is left out when that agent
 * already has a cluster of its cascade (a fragment of the same robot); one that overlaps no
 * agent starts one. Each agent is then decided by the paper's rule over
 * its own clusters (leadingVotes()): its location from its cluster with the most neighbours,
 * its view class from its best oriented one. Agents are ordered by neighbours, most first.
 * With one robot in view the first agent's location and class are the decision's.
 *
 * @param clusters per cascade (in bank order) every cluster of its raw hits
 * @param roles the cascades' roles, in bank order
 */
std::vector<AgentDetection> decideAgents(const std::vector<std::vector<NeighbourCluster>>& clusters,
    const std::vector<CascadeRole>& roles, int minNeighbours, double mergeIou = 0.3,
    double mergeInside = 0.7);

/**
 * @brief The paper's decision rule with its ten-frame history (paper §3.3).
 *
 * In each frame the cascade with the most neighbours is *selected* (ties to the first in bank
 * order). It is a *candidate* when its neighbours exceed `minNeighbours`. The history holds the
 * last `historyLength` frames, this one included; the candidate is a hit when the share of
 * those frames that count for it exceeds `minPercentage`: those in which it was the candidate
 * (HistoryCount::Selected) or those in which it detected (HistoryCount::Detected).
 * Until the history is full the share is taken over the frames seen so far, so a single still
 * image decides on its own.
 *
 * The location is the selected cascade's representative; the class comes from the oriented
 * cascade (Front_Back, Side, FB_Extreme, Side_Extreme) with the most neighbours above
 * `minNeighbours`, as the paper reads its Fig. 15a.
 */
class DecisionMaker
{
public:
    explicit DecisionMaker(DecisionOptions options = {});

    void setOptions(const DecisionOptions& options);
    const DecisionOptions& options() const { return m_options; }

    /** @brief Decides this frame and records it in the history. */
    Decision decide(const std::vector<CascadeVote>& votes);

    /** @brief Decides this frame against the current history without recording it. */
    Decision evaluate(const std::vector<CascadeVote>& votes) const;

    /** @brief Forgets the history (a new sequence starts). */
    void reset();

    /** @brief The recorded candidates, oldest first (-1: no candidate in that frame). */
    std::deque<int> history() const;

private:
    Decision evaluateWith(const std::vector<CascadeVote>& votes, int* candidate) const;

    /** One recorded frame. */
    struct Recorded
    {
        int candidate = -1;         ///< its candidate, -1: none
        std::vector<bool> detected; ///< per cascade: neighbours above minNeighbours
    };

    DecisionOptions m_options;
    std::deque<Recorded> m_history; ///< the last historyLength frames, oldest first
};

} // namespace tandem
