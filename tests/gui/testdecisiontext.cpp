#include <QTest>

#include "decisiontext.h"
#include "detection/decision.h"

using namespace tandem;

namespace {

/** A frame of two cascades with @p neighbours each, decided by a maker with @p history. */
FrameDetection decided(
    DecisionMaker& maker, int first, int second, const std::optional<cv::Rect>& at = {})
{
    FrameDetection f;
    f.cascades.resize(2);
    f.cascades[0].neighbours = first;
    f.cascades[1].neighbours = second;
    f.cascades[0].representative = at;
    f.cascades[1].representative = at;
    std::vector<CascadeVote> votes;
    for (const CascadeDetection& c : f.cascades) {
        votes.push_back({c.neighbours, c.representative, CascadeRole::Other});
    }
    f.decision = maker.decide(votes);
    return f;
}

const QStringList kNames{QStringLiteral("wifi_all"), QStringLiteral("wifi_side")};

} // namespace

class TestDecisionText : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void neighboursPassedShareFailed()
    {
        // The case: 17 > 3 but the cascade was the candidate in too few recent frames.
        const DecisionOptions o{3, 50.0, 10};
        DecisionMaker maker(o);
        decided(maker, 0, 9, cv::Rect(1, 1, 50, 22));
        decided(maker, 0, 9, cv::Rect(1, 1, 50, 22));
        const FrameDetection f = decided(maker, 17, 2, cv::Rect(1, 1, 50, 22));
        QVERIFY(!f.decision.hit);
        QCOMPARE(decisionText(f, kNames, o),
            QStringLiteral("No hit: best is wifi_all. Neighbours 17 > 3: passed. Share of the "
                           "recent frames 33 % > 50 %: failed."));
    }

    void neighboursFailedSharePassed()
    {
        const DecisionOptions o{20, 0.0, 10};
        DecisionMaker maker(o);
        const FrameDetection f = decided(maker, 5, 17, cv::Rect(1, 1, 50, 22));
        QVERIFY(!f.decision.hit);
        QCOMPARE(decisionText(f, kNames, o),
            QStringLiteral("No hit: best is wifi_side. Neighbours 17 > 20: failed. Share of the "
                           "recent frames 0 % > 0 %: failed."));
        // min_percentage below zero cannot be set; with an earlier candidate the share passes.
        DecisionMaker again({4, 10.0, 10});
        decided(again, 0, 9, cv::Rect(1, 1, 50, 22));
        const FrameDetection g = decided(again, 0, 3, cv::Rect(1, 1, 50, 22));
        QCOMPARE(decisionText(g, kNames, {4, 10.0, 10}),
            QStringLiteral("No hit: best is wifi_side. Neighbours 3 > 4: failed. Share of the "
                           "recent frames 50 % > 10 %: passed."));
    }

    void hitAndNothing()
    {
        const DecisionOptions o;
        DecisionMaker maker(o);
        const FrameDetection f = decided(maker, 8, 2, cv::Rect(1, 1, 50, 22));
        QVERIFY(f.decision.hit);
        QCOMPARE(decisionText(f, kNames, o),
            QStringLiteral("Hit: wifi_all with 8 neighbours (class: unknown)"));
        DecisionMaker none(o);
        QCOMPARE(decisionText(decided(none, 0, 0), kNames, o),
            QStringLiteral("No cascade found anything."));
    }
};

QTEST_APPLESS_MAIN(TestDecisionText)
#include "testdecisiontext.moc"
