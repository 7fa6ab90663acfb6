#include <cmath>
#include <random>

#include <QTest>

#include "estimation/distancemodel.h"
#include "estimation/ekf.h"
#include "estimation/rowprofile.h"
#include "estimation/measurementfilters.h"
#include "estimation/orderstatistics.h"

using namespace tandem;

class TestEstimation : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void paperProfile()
    {
        // d(w) = 50850 exp(-0.07287 w) + 311.2 exp(-0.005298 w), values from a calculator.
        const DistanceProfile paper;
        QCOMPARE(paper.distanceCm(133), 156.9650841241653);
        QCOMPARE(paper.distanceCm(100), 218.01113191801576);
        // The slope against a central difference.
        for (double w : {60.0, 133.0, 250.0}) {
            const double numeric = (paper.distanceCm(w + 1e-4) - paper.distanceCm(w - 1e-4)) / 2e-4;
            QVERIFY(std::fabs(paper.slope(w) - numeric) < 1e-6 * std::fabs(numeric));
        }
    }

    void inverseUndoesTheModel()
    {
        const DistanceProfile paper;
        for (double w = 20; w <= 600; w += 7.3) {
            QVERIFY2(std::fabs(paper.widthPx(paper.distanceCm(w)) - w) < 1e-9 * w,
                qPrintable(QString::number(w)));
        }
        for (double d : {80.0, 160.0, 300.0}) {
            QVERIFY(std::fabs(paper.distanceCm(paper.widthPx(d)) - d) < 1e-9 * d);
            QVERIFY(std::fabs(paper.widthSlope(d) * paper.slope(paper.widthPx(d)) - 1.0) < 1e-12);
        }
        // Beyond the model's reach the inverse is clamped, not wild.
        QCOMPARE(paper.widthPx(1e9), 0.5);
        QCOMPARE(paper.widthPx(0.0), 5000.0);
    }

    void calibrationRecoversThePaperConstants()
    {
        // Pairs over the range a follower sees (70-300 px, about 4.3 m to 70 cm), distances off
        // by 1 % noise; started 20-30 % away from the truth.
        const DistanceProfile paper;
        std::mt19937 rng(7);
        std::normal_distribution<double> noise(0.0, 0.01);
        std::vector<CalibrationSample> samples;
        for (double w = 70; w <= 300; w += 2) {
            samples.push_back({w, paper.distanceCm(w) * (1.0 + noise(rng))});
        }
        const DistanceProfile start{paper.a1 * 1.3, paper.b1 * 0.8, paper.a2 * 0.7, paper.b2 * 1.2};
        const CalibrationResult fit = calibrateDistanceProfile(samples, start);
        QVERIFY(fit.converged);
        QCOMPARE(int(fit.residualsCm.size()), int(samples.size()));
        const auto near = [](double got, double want, double tolerance) {
            return std::fabs(got - want) <= tolerance * std::fabs(want);
        };
        QVERIFY2(near(fit.profile.a1, paper.a1, 0.25) && near(fit.profile.b1, paper.b1, 0.05)
                && near(fit.profile.a2, paper.a2, 0.05) && near(fit.profile.b2, paper.b2, 0.05),
            qPrintable(QStringLiteral("%1 %2 %3 %4")
                           .arg(fit.profile.a1)
                           .arg(fit.profile.b1)
                           .arg(fit.profile.a2)
                           .arg(fit.profile.b2)));
        // The curve itself is recovered far better than the noise.
        for (double w = 80; w <= 290; w += 10) {
            QVERIFY(near(fit.profile.distanceCm(w), paper.distanceCm(w), 0.005));
        }
        // Residuals at the noise's level: 1 % of distances of about 0.7-4.3 m.
        QVERIFY(fit.rmsResidualCm > 0.5 && fit.rmsResidualCm < 3.0);

        // Exact pairs: exact constants.
        std::vector<CalibrationSample> exact;
        for (double w = 70; w <= 300; w += 10) {
            exact.push_back({w, paper.distanceCm(w)});
        }
        const CalibrationResult perfect = calibrateDistanceProfile(exact, start);
        QVERIFY(perfect.rmsResidualCm < 1e-6);
        QVERIFY(near(perfect.profile.b1, paper.b1, 1e-6));

        // Too few pairs to fit four constants: not converged, the start kept.
        const CalibrationResult few
            = calibrateDistanceProfile({{100, 200}, {150, 140}, {200, 110}}, start);
        QVERIFY(!few.converged);
        QCOMPARE(few.profile, start);
    }

    void offsetModel()
    {
        QCOMPARE(offsetCm(37, 37), 37.0);
        QCOMPARE(offsetCm(-50, 133), -50 * 37.0 / 133);
        QCOMPARE(offsetCm(10, 100, 40), 4.0);
        QCOMPARE(offsetCm(10, 0), 0.0);
    }

    void orderStatistics()
    {
        QCOMPARE(median({3, 1, 2}), 2.0);
        QCOMPARE(median({4, 1, 3, 2}), 2.5);
        QCOMPARE(median({}), 0.0);
        QCOMPARE(quantile({5}, 0.95), 5.0);
        // Type 7: h = (n - 1) q = 0.9 between the ranks 0 and 1 of {10, 20}.
        QCOMPARE(quantile({20, 10}, 0.9), 19.0);
        std::vector<double> ramp;
        for (int i = 100; i >= 0; --i) {
            ramp.push_back(i);
        }
        QCOMPARE(quantile(ramp, 0.95), 95.0);
        QCOMPARE(quantile(ramp, 0.0), 0.0);
        QCOMPARE(quantile(ramp, 1.0), 100.0);
        QCOMPARE(quantile(ramp, 2.0), 100.0);
        QCOMPARE(quantile({1, 1, 3, 3}, 0.5), 2.0);

        // In fixed memory: within half a bin of the exact quantile.
        StreamingQuantile streaming(0.0, 180.0, 0.01);
        QCOMPARE(streaming.quantile(0.5), 0.0);
        std::mt19937 random(7);
        std::exponential_distribution<double> errors(1.0 / 12.0);
        std::vector<double> all;
        for (int i = 0; i < 5001; ++i) {
            const double e = std::min(errors(random), 250.0);
            all.push_back(e);
            streaming.add(e);
        }
        QCOMPARE(streaming.count(), std::int64_t(5001));
        for (const double q : {0.0, 0.1, 0.5, 0.9, 0.95}) {
            const double exact = quantile(all, q);
            QVERIFY2(std::fabs(streaming.quantile(q) - std::min(exact, 180.0)) <= 0.005 + 1e-9,
                qPrintable(QStringLiteral("q %1: %2 against %3")
                               .arg(q)
                               .arg(streaming.quantile(q))
                               .arg(exact)));
        }
        // Beyond the range: counted in the end bin.
        streaming.add(250.0);
        QCOMPARE(streaming.quantile(1.0), 180.0);
    }

    void medianFilter()
    {
        MedianFilter m(3);
        QCOMPARE(m.filter(1), 1.0);
        QCOMPARE(m.filter(5), 3.0); // mean of the two middle values
        QCOMPARE(m.filter(2), 2.0);
        QCOMPARE(m.filter(8), 5.0);
        QCOMPARE(m.filter(3), 3.0);
        QCOMPARE(m.filter(100), 8.0); // one outlier does not get through
        m.reset();
        QCOMPARE(m.filter(-4), -4.0);
    }

    void maxChangeFilter()
    {
        MaxChangeFilter f(10);
        QCOMPARE(f.filter(0), 0.0);
        QCOMPARE(f.filter(100), 10.0);
        QCOMPARE(f.filter(100), 20.0);
        QCOMPARE(f.filter(15), 15.0);
        QCOMPARE(f.filter(-30), 5.0);
        f.reset();
        QCOMPARE(f.filter(-30), -30.0);
    }

    void ekfStepByHand()
    {
        // P0 = diag(10, 10), Q = diag(0.01, 0.01), R = 10, T = 0.05: one predict with an input
        // of -1, one update with H = 2 and an innovation of 4, worked out by hand.
        TwoStateEkf ekf;
        ekf.initialise(100);
        ekf.advance(-1);
        QCOMPARE(ekf.measurementState()[0], 99.0);
        QCOMPARE(ekf.measurementCovariance()(0, 0), 10.035);
        QCOMPARE(ekf.measurementCovariance()(0, 1), 0.5);
        QCOMPARE(ekf.measurementCovariance()(1, 1), 10.01);
        QVERIFY(ekf.update(202, 198, 2));
        QCOMPARE(ekf.lastInnovationVariance(), 50.14);
        QVERIFY(std::fabs(ekf.measurementState()[0] - 100.60111687275628) < 1e-12);
        QVERIFY(std::fabs(ekf.measurementState()[1] - 0.07977662544874352) < 1e-12);
        const Eigen::Matrix2d& p = ekf.measurementCovariance();
        QVERIFY(std::fabs(p(0, 0) - 2.001396090945353) < 1e-12);
        QVERIFY(std::fabs(p(0, 1) - 0.09972078181092942) < 1e-12);
        QVERIFY(std::fabs(p(1, 0) - 0.09972078181092942) < 1e-12);
        QVERIFY(std::fabs(p(1, 1) - 9.990055843637814) < 1e-12);
    }

    void velocityObservationByHand()
    {
        // H = [0 1]: from P = diag(10, 10) at (5, 0), z = 2 with r = 10 gives S = 20, K = (0,
        // 1/2): the velocity halfway, the position and its variance untouched.
        TwoStateEkf ekf;
        ekf.initialise(5);
        QVERIFY(ekf.updateVelocity(2, 10));
        QCOMPARE(ekf.lastInnovationVariance(), 20.0);
        QCOMPARE(ekf.measurementState()[0], 5.0);
        QCOMPARE(ekf.measurementState()[1], 1.0);
        QCOMPARE(ekf.measurementCovariance()(0, 0), 10.0);
        QCOMPARE(ekf.measurementCovariance()(1, 1), 5.0);
        // One period on: P = [[10.0225, 0.25], [0.25, 5.01]] at (5.05, 1); z = 3 moves the
        // position too, through the covariance: K = (0.25, 5.01) / 15.01, innovation 2.
        ekf.advance(0);
        QVERIFY(ekf.updateVelocity(3, 10));
        QVERIFY(std::fabs(ekf.measurementState()[0] - (5.05 + 2 * 0.25 / 15.01)) < 1e-12);
        QVERIFY(std::fabs(ekf.measurementState()[1] - (1 + 2 * 5.01 / 15.01)) < 1e-12);
        QVERIFY(
            std::fabs(ekf.measurementCovariance()(1, 1) - (5.01 - 5.01 * 5.01 / 15.01)) < 1e-12);
        // Gated like a position, but a rejected speed does not count towards a restart.
        EkfTuning gated;
        gated.gateSigma = 1;
        TwoStateEkf g(gated);
        g.initialise(0);
        QVERIFY(!g.updateVelocity(100, 1));
        QCOMPARE(g.rejectedInARow(), 0);
        QCOMPARE(g.measurementState()[1], 0.0);
    }

    void delayIsCarriedForward()
    {
        // A measurement that arrives three periods late, applied to the state of its time and
        // carried forward with the logged inputs, gives the estimate of a filter that had it
        // on time.
        EkfTuning late;
        late.delaySteps = 3;
        TwoStateEkf onTime;
        TwoStateEkf delayed(late);
        onTime.initialise(100);
        delayed.initialise(100);
        const double inputs[] = {-1.0, -0.5, 0.25, -2.0, 1.0, 0.0, -0.75, 0.5};
        for (int k = 0; k < 8; ++k) {
            onTime.advance(inputs[k]);
            delayed.advance(inputs[k]);
            if (k == 1) {
                onTime.update(95, onTime.measurementState()[0] * 2, 2);
            }
            if (k == 4) {
                // The measurement of step 1: the delayed filter's measurement state is there.
                delayed.update(95, delayed.measurementState()[0] * 2, 2);
            }
        }
        QVERIFY((onTime.estimate() - delayed.estimate()).norm() < 1e-12);
        QVERIFY((onTime.estimateCovariance() - delayed.estimateCovariance()).norm() < 1e-12);
        // Without the compensation the late measurement lands on the wrong state.
        TwoStateEkf naive;
        naive.initialise(100);
        for (int k = 0; k < 8; ++k) {
            naive.advance(inputs[k]);
            if (k == 4) {
                naive.update(95, naive.measurementState()[0] * 2, 2);
            }
        }
        QVERIFY((onTime.estimate() - naive.estimate()).norm() > 0.1);
    }

    void gateRejectsOutliersThenGivesIn()
    {
        EkfTuning gated;
        gated.gateSigma = 3;
        gated.maxRejections = 2;
        DistanceEkf ekf(DistanceProfile{}, gated);
        const DistanceProfile paper;
        const double w160 = paper.widthPx(160);
        QVERIFY(ekf.step(0, w160));
        for (int i = 0; i < 20; ++i) {
            QVERIFY(ekf.step(0, w160));
        }
        QVERIFY(std::fabs(ekf.distanceCm() - 160) < 0.5);
        // A window of a far-away robot: rejected, the estimate stays.
        const double w300 = paper.widthPx(300);
        QVERIFY(!ekf.step(0, w300));
        QVERIFY(!ekf.step(0, w300));
        QVERIFY(std::fabs(ekf.distanceCm() - 160) < 0.5);
        // A third in a row: the leader really is there; start again from it.
        QVERIFY(ekf.step(0, w300));
        QVERIFY(std::fabs(ekf.distanceCm() - 300) < 1e-6);
    }

    void distanceFilterTracksAnApproach()
    {
        // The follower drives at 20 cm/s towards a still leader 250 cm away for 5 s; the camera
        // sees the window width with 2 px of noise. The filter, told the wheel speeds, ends
        // closer to the truth than the raw measurements are on average.
        const DistanceProfile paper;
        DistanceEkf ekf;
        std::mt19937 rng(3);
        std::normal_distribution<double> noise(0.0, 2.0);
        double truth = 250;
        double rawError = 0;
        double ekfError = 0;
        int n = 0;
        for (int k = 0; k < 100; ++k) {
            truth -= 20 * 0.05;
            const double w = paper.widthPx(truth) + noise(rng);
            ekf.step(20, w);
            if (k >= 20) {
                rawError += std::pow(paper.distanceCm(w) - truth, 2);
                ekfError += std::pow(ekf.distanceCm() - truth, 2);
                ++n;
            }
        }
        QVERIFY2(std::sqrt(ekfError / n) < 0.5 * std::sqrt(rawError / n),
            qPrintable(QStringLiteral("ekf %1 raw %2")
                           .arg(std::sqrt(ekfError / n))
                           .arg(std::sqrt(rawError / n))));
        // Without detections it predicts with the wheels alone.
        const double before = ekf.distanceCm();
        QVERIFY(!ekf.step(20, std::nullopt));
        QVERIFY(std::fabs(ekf.distanceCm() - (before - 1.0 + 0.05 * ekf.velocityCmPerS())) < 1e-9);
    }

    void rowProfileFitRecoversItsConstants()
    {
        // d(y) = 8500 / (y - 240) + 14, sampled from 100 to 350 cm with 1 % noise.
        const RowProfile truth{8500, 240, 14};
        QVERIFY(std::fabs(truth.distanceCm(truth.rowPx(160)) - 160) < 1e-9);
        QVERIFY(std::fabs(truth.rowSlope(160) - (-8500.0 / (146.0 * 146.0))) < 1e-12);
        QVERIFY(std::isinf(truth.distanceCm(240)));
        std::mt19937 rng(9);
        std::normal_distribution<double> noise(0.0, 0.01);
        std::vector<RowSample> samples;
        for (int i = 0; i < 200; ++i) {
            const double d = 100 + 250.0 * i / 199;
            samples.push_back({truth.rowPx(d), d * (1 + noise(rng))});
        }
        const RowCalibrationResult fit = calibrateRowProfile(samples);
        QVERIFY(fit.converged);
        QVERIFY2(std::fabs(fit.profile.k - 8500) < 0.05 * 8500,
            qPrintable(QString::number(fit.profile.k)));
        QVERIFY2(std::fabs(fit.profile.y0 - 240) < 3, qPrintable(QString::number(fit.profile.y0)));
        QVERIFY(fit.rmsResidualCm < 3.0);
        // Too few samples, or all at one row: no fit.
        QVERIFY(!calibrateRowProfile({{300, 100}, {300, 120}, {300, 140}}).converged);
        QVERIFY(!calibrateRowProfile({{300, 100}}).converged);
    }

    void rowIsASecondSensor()
    {
        // With a row profile the distance filter makes two scalar updates per detection: the
        // row's with its own R, then the width's, as two sensors in sequence.
        const DistanceProfile paper;
        const RowProfile row{8500, 240, 14};
        EkfTuning t;
        DistanceEkf fused(paper, t);
        fused.setRowProfile(row, 4.0);
        fused.step(0, paper.widthPx(200));
        const double w = paper.widthPx(190);
        const double y = row.rowPx(180);
        QVERIFY(fused.step(0, w, y));
        TwoStateEkf byHand(t);
        byHand.initialise(paper.distanceCm(paper.widthPx(200))); // no row at the start
        byHand.advance(0);
        double d = byHand.measurementState()[0];
        QVERIFY(byHand.update(y, row.rowPx(d), row.rowSlope(d), 4.0));
        d = byHand.measurementState()[0];
        QVERIFY(byHand.update(w, paper.widthPx(d), paper.widthSlope(d)));
        QVERIFY(std::fabs(fused.distanceCm() - byHand.estimate()[0]) < 1e-9);
        // The row pulled it below where the width alone would leave it.
        DistanceEkf widthOnly(paper, t);
        widthOnly.step(0, paper.widthPx(200));
        widthOnly.step(0, w, y); // no row profile: the row is ignored
        QVERIFY(fused.distanceCm() < widthOnly.distanceCm());
    }

    void offsetFilter()
    {
        QVERIFY(std::fabs(OffsetEkf::paperRotationGain(30, 8) - 30.0 / 289.0) < 1e-15);
        // An ideal differential drive (c = 1/d): turning left at 0.1 rad/s (wheel speed
        // difference 3 cm/s on a 30 cm track) moves a leader 200 cm ahead 20 cm/s to the right.
        const DistanceProfile paper;
        OffsetEkf ekf(paper, {}, 1.0 / 30.0);
        const double scale = paper.widthPx(200) / 37.0;
        QVERIFY(ekf.step(0, 200, 200, 0.0));
        QCOMPARE(ekf.offsetCm(), 0.0);
        QVERIFY(!ekf.step(3, 200, 200, std::nullopt));
        QVERIFY(std::fabs(ekf.offsetCm() - 1.0) < 1e-12); // 20 cm/s for 50 ms
        // A measurement pulls it towards offsetPx / scale.
        QVERIFY(ekf.step(0, 200, 200, 10 * scale));
        QVERIFY(ekf.offsetCm() > 1.0 && ekf.offsetCm() < 10.0);
    }
};

QTEST_GUILESS_MAIN(TestEstimation)
#include "testestimation.moc"
