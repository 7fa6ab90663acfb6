#include <QTest>

#include "detection/decision.h"

using namespace tandem;

namespace {

const cv::Rect kAllRect{100, 100, 50, 22};
const cv::Rect kFrontRect{102, 101, 48, 21};
const cv::Rect kSideRect{98, 99, 52, 23};

/** Votes of a five-cascade bank: All, Front_Back, Side, FB_Extreme, Side_Extreme. */
std::vector<CascadeVote> wifiVotes(int all, int frontBack, int side, int fbExtreme, int sideExtreme)
{
    auto vote = [](int n, const cv::Rect& r, CascadeRole role) {
        return CascadeVote{n, n > 0 ? std::optional<cv::Rect>(r) : std::nullopt, role};
    };
    return {vote(all, kAllRect, CascadeRole::All),
        vote(frontBack, kFrontRect, CascadeRole::FrontBack),
        vote(side, kSideRect, CascadeRole::Side),
        vote(fbExtreme, kFrontRect, CascadeRole::FrontBackExtreme),
        vote(sideExtreme, kSideRect, CascadeRole::SideExtreme)};
}

std::vector<CascadeVote> single(int neighbours)
{
    return {CascadeVote{neighbours, cv::Rect(10, 10, 50, 22), CascadeRole::Other}};
}

} // namespace

class TestDecision : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void minNeighboursIsStrict()
    {
        DecisionMaker d({3, 50.0, 10});
        const Decision three = d.decide(single(3));
        QCOMPARE(three.selected, 0);
        QVERIFY(!three.hit);
        QVERIFY(!three.location);
        DecisionMaker e({3, 50.0, 10});
        const Decision four = e.decide(single(4));
        QVERIFY(four.hit);
        QCOMPARE(*four.location, cv::Rect(10, 10, 50, 22));
        QCOMPARE(four.sharePercent, 100.0);
    }

    void nothingFound()
    {
        DecisionMaker d;
        const Decision none = d.decide(wifiVotes(0, 0, 0, 0, 0));
        QCOMPARE(none.selected, -1);
        QVERIFY(!none.hit);
        QCOMPARE(d.history().back(), -1);
    }

    void minPercentageOverTheLastTenFrames()
    {
        // Frames 1..10: the cascade is a candidate in frames 1-4 only (40 %), then again.
        DecisionMaker d({3, 50.0, 10});
        for (int i = 0; i < 4; ++i) {
            QVERIFY(d.decide(single(8)).hit);
        }
        for (int i = 0; i < 6; ++i) {
            QVERIFY(!d.decide(single(1)).hit);
        }
        // Frame 11: history is frames 2-10 (3 candidates) + this one = 4 of 10 = 40 %.
        Decision eleventh = d.decide(single(8));
        QCOMPARE(eleventh.sharePercent, 40.0);
        QVERIFY(!eleventh.hit);
        // Frame 12: frames 3-11 hold 3, + this = 4 of 10 (frame 2 dropped out).
        Decision twelfth = d.decide(single(8));
        QCOMPARE(twelfth.sharePercent, 40.0);
        QVERIFY(!twelfth.hit);
        // Frames 13, 14: the old candidates 3 and 4 drop out as new ones come in: still 40 %.
        QCOMPARE(d.decide(single(8)).sharePercent, 40.0);
        QCOMPARE(d.decide(single(8)).sharePercent, 40.0);
        // Frame 15: 50 % is not enough (strictly greater); frame 16: 60 % is.
        const Decision fifteenth = d.decide(single(8));
        QCOMPARE(fifteenth.sharePercent, 50.0);
        QVERIFY(!fifteenth.hit);
        const Decision sixteenth = d.decide(single(8));
        QCOMPARE(sixteenth.sharePercent, 60.0);
        QVERIFY(sixteenth.hit);
        QCOMPARE(int(d.history().size()), 10);
    }

    void lowerPercentageAcceptsSooner()
    {
        DecisionMaker d({3, 30.0, 10});
        for (int i = 0; i < 9; ++i) {
            d.decide(single(0));
        }
        // 1 of 10 = 10 %: no.  Then 2, 3 of 10; the 4th is 40 % > 30 %.
        QVERIFY(!d.decide(single(9)).hit);
        QVERIFY(!d.decide(single(9)).hit);
        QVERIFY(!d.decide(single(9)).hit);
        QVERIFY(d.decide(single(9)).hit);
    }

    void switchingCascadesNeedsHistory()
    {
        // Side view for ten frames, then the robot turns: Front_Back takes over.
        DecisionMaker d({3, 50.0, 10});
        for (int i = 0; i < 10; ++i) {
            const Decision side = d.decide(wifiVotes(5, 2, 9, 0, 7));
            QCOMPARE(side.selected, 2);
            QVERIFY(side.hit);
            QCOMPARE(side.viewClass, ViewClass::Side);
            QCOMPARE(*side.location, kSideRect);
        }
        int firstFrontHit = -1;
        for (int i = 0; i < 10; ++i) {
            const Decision front = d.decide(wifiVotes(5, 11, 2, 6, 0));
            QCOMPARE(front.selected, 1);
            if (front.hit && firstFrontHit < 0) {
                firstFrontHit = i;
                QCOMPARE(front.viewClass, ViewClass::FrontBack);
                QCOMPARE(*front.location, kFrontRect);
            }
        }
        // Front_Back must hold more than 5 of the last 10 frames: its 6th frame.
        QCOMPARE(firstFrontHit, 5);
    }

    void cascadesTakingTurnsShareTheHistory()
    {
        // Wifi_All and Side both detect in every frame and take turns at having the most
        // neighbours (a side view of the retrained Wifi_All): by the frames of selection
        // neither holds more than half of them; by the frames of detection both hold all.
        DecisionOptions selected{3, 50.0, 10};
        selected.historyCount = HistoryCount::Selected;
        DecisionOptions detected = selected;
        detected.historyCount = HistoryCount::Detected;
        QVERIFY(DecisionOptions{}.historyCount == HistoryCount::Detected);
        DecisionMaker bySelection(selected);
        DecisionMaker byDetection(detected);
        int selectionHits = 0;
        for (int i = 0; i < 20; ++i) {
            const auto votes = i % 2 == 0 ? wifiVotes(12, 0, 11, 0, 4) : wifiVotes(11, 0, 12, 0, 4);
            const Decision s = bySelection.decide(votes);
            const Decision d = byDetection.decide(votes);
            QCOMPARE(s.selected, i % 2 == 0 ? 0 : 2);
            QCOMPARE(d.selected, s.selected);
            selectionHits += s.hit ? 1 : 0;
            QVERIFY(!s.hit || i < 9);
            QVERIFY(d.hit);
            QCOMPARE(d.sharePercent, 100.0);
            QCOMPARE(d.viewClass, ViewClass::Side);
        }
        // Wifi_All's frames 0, 2, 4, 6, 8 while the history fills, none after.
        QCOMPARE(selectionHits, 5);
        // A cascade that detected but was not selected counts; below minNeighbours it does not.
        DecisionMaker d(detected);
        for (int i = 0; i < 5; ++i) {
            d.decide(wifiVotes(12, 0, 4, 0, 0)); // Side detects, Wifi_All selected
        }
        for (int i = 0; i < 5; ++i) {
            d.decide(wifiVotes(12, 0, 3, 0, 0)); // Side at minNeighbours: not detecting
        }
        const Decision side = d.decide(wifiVotes(2, 0, 9, 0, 0));
        QCOMPARE(side.selected, 2);
        QCOMPARE(side.sharePercent, 50.0); // frames 2-5 and this one, of ten
        QVERIFY(!side.hit);
        // Each new frame of Side replaces one of its old ones until the non-detecting five leave.
        for (int i = 0; i < 4; ++i) {
            QCOMPARE(d.decide(wifiVotes(2, 0, 9, 0, 0)).sharePercent, 50.0);
        }
        QCOMPARE(d.decide(wifiVotes(2, 0, 9, 0, 0)).sharePercent, 60.0);
    }

    void locationFromAllClassFromOriented()
    {
        // Wifi_All has the most neighbours: it gives the location; the class comes from
        // the best oriented cascade (Front_Back beats Side, FB_Extreme, Side_Extreme).
        DecisionMaker d;
        const Decision dec = d.decide(wifiVotes(20, 8, 5, 4, 6));
        QVERIFY(dec.hit);
        QCOMPARE(dec.selected, 0);
        QCOMPARE(*dec.location, kAllRect);
        QCOMPARE(dec.classCascade, 1);
        QCOMPARE(dec.viewClass, ViewClass::FrontBack);
    }

    void orientedBelowThresholdGivesNoClass()
    {
        DecisionMaker d({3, 50.0, 10});
        const Decision dec = d.decide(wifiVotes(20, 3, 2, 0, 1));
        QVERIFY(dec.hit);
        QCOMPARE(dec.viewClass, ViewClass::Unknown);
        QCOMPARE(dec.classCascade, -1);
    }

    void tiesGoToTheFirstCascade()
    {
        DecisionMaker d;
        QCOMPARE(d.decide(wifiVotes(6, 6, 0, 0, 6)).selected, 0);
        DecisionMaker e;
        const Decision dec = e.decide(wifiVotes(0, 0, 7, 0, 7));
        QCOMPARE(dec.selected, 2);
        QCOMPARE(dec.viewClass, ViewClass::Side);
    }

    void evaluateLeavesTheHistoryAlone()
    {
        DecisionMaker d({3, 50.0, 10});
        d.decide(single(9));
        d.decide(single(0));
        const auto before = d.history();
        const Decision e = d.evaluate(single(9));
        QCOMPARE(e.sharePercent, 100.0 * 2 / 3);
        QVERIFY(e.hit);
        QCOMPARE(d.history(), before);
        // A stricter threshold applied to the same frame: recomputed at once, no hit.
        d.setOptions({3, 70.0, 10});
        QVERIFY(!d.evaluate(single(9)).hit);
        d.setOptions({10, 50.0, 10});
        QVERIFY(!d.evaluate(single(9)).hit);
    }

    void shorterHistoryTrims()
    {
        DecisionMaker d({3, 50.0, 10});
        for (int i = 0; i < 10; ++i) {
            d.decide(single(0));
        }
        d.setOptions({3, 50.0, 2});
        QCOMPARE(int(d.history().size()), 2);
        // One no-candidate frame + this one: 50 % is not > 50 %; the next frame has 100 %.
        QVERIFY(!d.decide(single(9)).hit);
        QVERIFY(d.decide(single(9)).hit);
    }
};

QTEST_APPLESS_MAIN(TestDecision)
#include "testdecision.moc"
