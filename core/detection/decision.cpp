#include "detection/decision.h"

#include <algorithm>

#include "evaluation/cascadeevaluation.h"

namespace tandem {

DecisionMaker::DecisionMaker(DecisionOptions options)
    : m_options(options)
{ }

void DecisionMaker::setOptions(const DecisionOptions& options)
{
    m_options = options;
    while (int(m_history.size()) > std::max(1, m_options.historyLength)) {
        m_history.pop_front();
    }
}

Decision DecisionMaker::decide(const std::vector<CascadeVote>& votes)
{
    Recorded frame;
    const Decision decision = evaluateWith(votes, &frame.candidate);
    frame.detected.resize(votes.size());
    for (size_t i = 0; i < votes.size(); ++i) {
        frame.detected[i] = votes[i].neighbours > m_options.minNeighbours;
    }
    m_history.push_back(std::move(frame));
    while (int(m_history.size()) > std::max(1, m_options.historyLength)) {
        m_history.pop_front();
    }
    return decision;
}

std::deque<int> DecisionMaker::history() const
{
    std::deque<int> candidates;
    for (const Recorded& r : m_history) {
        candidates.push_back(r.candidate);
    }
    return candidates;
}

Decision DecisionMaker::evaluate(const std::vector<CascadeVote>& votes) const
{
    int candidate = -1;
    return evaluateWith(votes, &candidate);
}

void DecisionMaker::reset()
{
    m_history.clear();
}

VoteLead leadingVotes(const std::vector<CascadeVote>& votes, int minNeighbours)
{
    VoteLead lead;
    int bestOriented = minNeighbours;
    for (int i = 0; i < int(votes.size()); ++i) {
        const CascadeVote& v = votes[size_t(i)];
        if (v.neighbours > lead.neighbours) {
            lead.neighbours = v.neighbours;
            lead.selected = i;
        }
        if (isOriented(v.role) && v.neighbours > bestOriented) {
            bestOriented = v.neighbours;
            lead.classCascade = i;
        }
    }
    return lead;
}

std::vector<AgentDetection> decideAgents(const std::vector<std::vector<NeighbourCluster>>& clusters,
    const std::vector<CascadeRole>& roles, int minNeighbours, double mergeIou, double mergeInside)
{
    struct Candidate
    {
        int cascade;
        NeighbourCluster cluster;
    };
    std::vector<Candidate> candidates;
    for (int i = 0; i < int(clusters.size()); ++i) {
        for (const NeighbourCluster& c : clusters[size_t(i)]) {
            if (c.neighbours > minNeighbours) {
                candidates.push_back({i, c});
            }
        }
    }
    std::stable_sort(
        candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
            return a.cluster.neighbours > b.cluster.neighbours;
        });
    // Each agent's votes, one per cascade (no cluster: no neighbours).
    std::vector<std::vector<CascadeVote>> agents;
    std::vector<cv::Rect> windows; // the first (largest) cluster's
    for (const Candidate& c : candidates) {
        const cv::Rect& r = c.cluster.representative;
        int joined = -1;
        bool fragment = false;
        for (size_t a = 0; a < agents.size() && joined < 0 && !fragment; ++a) {
            const double inter = double((r & windows[a]).area());
            if (intersectionOverUnion(r, windows[a]) >= mergeIou
                || (r.area() > 0 && inter / double(r.area()) >= mergeInside)) {
                // A second, smaller cluster of a cascade already on this agent is a part of
                // the same robot, not another one.
                fragment = agents[a][size_t(c.cascade)].neighbours > 0;
                joined = fragment ? -1 : int(a);
            }
        }
        if (fragment) {
            continue;
        }
        if (joined < 0) {
            std::vector<CascadeVote> votes(clusters.size());
            for (size_t i = 0; i < votes.size(); ++i) {
                votes[i].role = i < roles.size() ? roles[i] : CascadeRole::Other;
            }
            agents.push_back(std::move(votes));
            windows.push_back(r);
            joined = int(agents.size()) - 1;
        }
        CascadeVote& v = agents[size_t(joined)][size_t(c.cascade)];
        v.neighbours = c.cluster.neighbours;
        v.representative = r;
    }
    std::vector<AgentDetection> out;
    for (const std::vector<CascadeVote>& votes : agents) {
        const VoteLead lead = leadingVotes(votes, minNeighbours);
        AgentDetection a;
        a.selected = lead.selected;
        a.neighbours = lead.neighbours;
        a.location = *votes[size_t(lead.selected)].representative;
        a.classCascade = lead.classCascade;
        if (lead.classCascade >= 0) {
            a.viewClass = viewClassOf(votes[size_t(lead.classCascade)].role);
        }
        out.push_back(a);
    }
    return out;
}

Decision DecisionMaker::evaluateWith(const std::vector<CascadeVote>& votes, int* candidate) const
{
    Decision d;
    const VoteLead lead = leadingVotes(votes, m_options.minNeighbours);
    d.selected = lead.selected;
    d.classCascade = lead.classCascade;
    const int best = lead.neighbours;
    *candidate = (d.selected >= 0 && best > m_options.minNeighbours) ? d.selected : -1;
    if (d.selected < 0) {
        return d;
    }

    // The history window holds this frame plus at most historyLength - 1 earlier ones.
    const int window = std::max(1, m_options.historyLength);
    const int earlier = std::min(int(m_history.size()), window - 1);
    // This frame counts when the selection is a candidate, under either rule.
    int count = (*candidate == d.selected) ? 1 : 0;
    const size_t sel = size_t(d.selected);
    for (int k = 0; k < earlier; ++k) {
        const Recorded& r = m_history[m_history.size() - 1 - size_t(k)];
        if (m_options.historyCount == HistoryCount::Selected) {
            count += (r.candidate == d.selected) ? 1 : 0;
        } else {
            count += (sel < r.detected.size() && r.detected[sel]) ? 1 : 0;
        }
    }
    d.sharePercent = 100.0 * count / double(earlier + 1);

    d.hit = *candidate >= 0 && d.sharePercent > m_options.minPercentage;
    if (d.hit) {
        d.location = votes[size_t(d.selected)].representative;
        if (d.classCascade >= 0) {
            d.viewClass = viewClassOf(votes[size_t(d.classCascade)].role);
        }
    } else {
        d.classCascade = -1;
    }
    return d;
}

} // namespace tandem
