#include "detection/decision.h"

#include <algorithm>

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
    int candidate = -1;
    const Decision decision = evaluateWith(votes, &candidate);
    m_history.push_back(candidate);
    while (int(m_history.size()) > std::max(1, m_options.historyLength)) {
        m_history.pop_front();
    }
    return decision;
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

Decision DecisionMaker::evaluateWith(const std::vector<CascadeVote>& votes, int* candidate) const
{
    Decision d;
    int best = 0;
    int bestOriented = m_options.minNeighbours;
    for (int i = 0; i < int(votes.size()); ++i) {
        const CascadeVote& v = votes[size_t(i)];
        if (v.neighbours > best) {
            best = v.neighbours;
            d.selected = i;
        }
        if (isOriented(v.role) && v.neighbours > bestOriented) {
            bestOriented = v.neighbours;
            d.classCascade = i;
        }
    }
    *candidate = (d.selected >= 0 && best > m_options.minNeighbours) ? d.selected : -1;
    if (d.selected < 0) {
        return d;
    }

    // The history window holds this frame plus at most historyLength - 1 earlier ones.
    const int window = std::max(1, m_options.historyLength);
    const int earlier = std::min(int(m_history.size()), window - 1);
    int count = (*candidate == d.selected) ? 1 : 0;
    for (int k = 0; k < earlier; ++k) {
        count += (m_history[m_history.size() - 1 - size_t(k)] == d.selected) ? 1 : 0;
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
