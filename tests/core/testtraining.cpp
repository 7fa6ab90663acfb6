#include <atomic>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include "detection/stumpcascade.h"
#include "testsupport.h"
#include "annotation/imglabdataset.h"
#include "training/cascadetrainer.h"
#include "training/samplegenerator.h"
#include "training/trainingjob.h"

using namespace tandem;

namespace {

const cv::Size kWindow(24, 12);

std::vector<cv::Mat> positives(int count)
{
    cv::RNG rng(11);
    std::vector<cv::Mat> out;
    for (int i = 0; i < count; ++i) {
        out.push_back(test::pattern(kWindow, rng));
    }
    return out;
}

std::vector<cv::Mat> backgrounds()
{
    return test::patternBackgrounds();
}

TrainerOptions smallRun(int stages)
{
    TrainerOptions o;
    o.window = kWindow;
    o.mode = HaarMode::All;
    o.numPos = 300;
    o.numNeg = 600;
    o.numStages = stages;
    o.maxWeakCount = 20;
    o.featuresPerRound = 400;
    o.seed = 3;
    return o;
}

} // namespace

class TestTraining : public QObject
{
    Q_OBJECT

    /** Saves @p cascade to @p xml and checks it against OpenCV: it loads, agrees with the
     *  trainer on every window, finds the pattern in an unseen scene, gives Tandem's own
     *  evaluator the same raw hits, and reads back as written. */
    void verifyAgainstOpenCv(
        const TrainedCascade* cascade, const QString& xml, int featureType, int minNeighbors)
    {
        QString error;
        QVERIFY2(cascade->save(xml, &error), qPrintable(error));
        QVERIFY(!QFile::exists(xml + QStringLiteral(".part.xml")));
        cv::CascadeClassifier opencv;
        QVERIFY(opencv.load(xml.toStdString()));
        QCOMPARE(opencv.getOriginalWindowSize(), kWindow);
        QCOMPARE(opencv.getFeatureType(), featureType);

        // The trainer and OpenCV agree on every window: the exact same arithmetic.
        cv::RNG rng(99);
        const std::vector<cv::Mat> scenes = backgrounds();
        int agreeing = 0;
        int acceptedPos = 0;
        for (int i = 0; i < 60; ++i) {
            cv::Mat window = i % 2 ? test::pattern(kWindow, rng) : cv::Mat(kWindow, CV_8U);
            if (i % 2 == 0) {
                const cv::Mat& bg = scenes[size_t(i / 2) % scenes.size()];
                bg(cv::Rect((37 * i) % (bg.cols - kWindow.width),
                       (23 * i) % (bg.rows - kWindow.height), kWindow.width, kWindow.height))
                    .copyTo(window);
            }
            SampleSet one(kWindow);
            one.add(window);
            std::vector<cv::Rect> hits;
            opencv.detectMultiScale(window, hits, 1.1, 0);
            const bool mine = cascade->accepts(one, 0);
            agreeing += mine == !hits.empty() ? 1 : 0;
            acceptedPos += (i % 2 && mine) ? 1 : 0;
        }
        QCOMPARE(agreeing, 60);
        QVERIFY(acceptedPos >= 27);

        // It finds the object in a scene it has never seen, at three sizes.
        cv::Mat scene;
        cv::cvtColor(test::readImage(QStringLiteral("messi5.jpg")), scene, cv::COLOR_BGR2GRAY);
        const std::vector<cv::Rect> placed{{30, 40, 48, 24}, {200, 200, 72, 36}, {380, 60, 96, 48}};
        for (const cv::Rect& r : placed) {
            test::pattern(r.size(), rng).copyTo(scene(r));
        }
        std::vector<cv::Rect> found;
        opencv.detectMultiScale(scene, found, 1.1, minNeighbors);
        for (const cv::Rect& r : placed) {
            double best = 0;
            for (const cv::Rect& f : found) {
                best = std::max(best, double((r & f).area()) / double((r | f).area()));
            }
            QVERIFY2(best >= 0.5,
                qPrintable(QStringLiteral("IoU %1 for %2x%3 at %4,%5; %6 found, %7 stages")
                               .arg(best)
                               .arg(r.width)
                               .arg(r.height)
                               .arg(r.x)
                               .arg(r.y)
                               .arg(found.size())
                               .arg(cascade->stages.size())));
        }
        QVERIFY2(found.size() <= placed.size() + 3, qPrintable(QString::number(found.size())));

        // Tandem's own evaluator reads the trained cascade too, with OpenCV's raw hits.
        StumpCascade own;
        QVERIFY(own.load(xml));
        std::vector<cv::Rect> raw;
        opencv.detectMultiScale(scene, raw, 1.1, 0);
        QCOMPARE(test::sorted(own.detectRaw(scene, 1.1, {}, {})), test::sorted(raw));

        // The file reads back as it was written.
        const auto back = TrainedCascade::load(xml, &error);
        QVERIFY2(back, qPrintable(error));
        QCOMPARE(back->stages.size(), cascade->stages.size());
        QCOMPARE(back->stages[1].threshold, cascade->stages[1].threshold);
        QCOMPARE(back->featureType, cascade->featureType);
        QCOMPARE(back->stages[1].weaks[0].threshold, cascade->stages[1].weaks[0].threshold);
        QCOMPARE(back->stages[1].weaks[0].subset, cascade->stages[1].weaks[0].subset);
        QCOMPARE(back->features.size(), cascade->features.size());
        QCOMPARE(back->lbpFeatures.size(), cascade->lbpFeatures.size());
        // What it reads back decides as the cascade did, window by window, stage by stage.
        cv::RNG again(7);
        for (int i = 0; i < 40; ++i) {
            SampleSet one(kWindow);
            if (i % 2) {
                one.add(test::pattern(kWindow, again));
            } else {
                const cv::Mat& bg = scenes[size_t(i / 2) % scenes.size()];
                one.add(
                    bg(cv::Rect((41 * i) % (bg.cols - kWindow.width),
                           (29 * i) % (bg.rows - kWindow.height), kWindow.width, kWindow.height))
                        .clone());
            }
            QCOMPARE(back->accepts(one, 0), cascade->accepts(one, 0));
            for (int st = 0; st < int(cascade->stages.size()); ++st) {
                QCOMPARE(back->stageSum(one, 0, st), cascade->stageSum(one, 0, st));
            }
        }
    }

private Q_SLOTS:
    void featurePools()
    {
        const auto basic = generateHaarFeatures({24, 24}, HaarMode::Basic);
        const auto core = generateHaarFeatures({24, 24}, HaarMode::Core);
        const auto all = generateHaarFeatures({24, 24}, HaarMode::All);
        QVERIFY(basic.size() > 50000);
        QVERIFY(core.size() > basic.size());
        QVERIFY(all.size() > core.size());
        int tilted = 0;
        for (const HaarFeature& f : all) {
            tilted += f.tilted ? 1 : 0;
            // Every tilted rectangle's four corners lie in the 25x25 integral image.
            if (f.tilted) {
                for (int k = 0; k < f.count; ++k) {
                    const cv::Rect& r = f.rect[k];
                    QVERIFY(r.x - r.height >= 0 && r.x + r.width <= 24
                        && r.y + r.width + r.height <= 24);
                }
            }
        }
        QVERIFY(tilted > 0);
        for (const HaarFeature& f : basic) {
            QVERIFY(!f.tilted);
        }

        // LBP: every 3x3 grid of equal blocks, (sum over w of W - 3w + 1) x (sum over h ...).
        QCOMPARE(generateLbpFeatures({50, 22}).size(), size_t(408 * 77));
        QCOMPARE(generateLbpFeatures({24, 12}).size(), size_t(92 * 22));
        for (const LbpFeature& f : generateLbpFeatures({24, 12})) {
            QVERIFY(f.block.x + 3 * f.block.width <= 24 && f.block.y + 3 * f.block.height <= 12);
        }
    }

    void lbpCodeByHand()
    {
        // Nine 2x1 blocks around a centre of 50: clockwise from the top left 60, 40, 50, 10,
        // 90, 50, 30, 70 gives bits 128, -, 32, -, 8, 4, -, 1 (ties count as >=).
        const int grid[3][3] = {{60, 40, 50}, {70, 50, 10}, {30, 50, 90}};
        cv::Mat window(kWindow, CV_8U, cv::Scalar(0));
        for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 3; ++c) {
                window(cv::Rect(3 + 2 * c, 2 + r, 2, 1)).setTo(grid[r][c]);
            }
        }
        SampleSet one(kWindow);
        one.add(window);
        QCOMPARE(one.lbpCode({cv::Rect(3, 2, 2, 1)}, 0), 128 + 32 + 8 + 4 + 1);
        // 1x1 blocks from the same corner: 60 60 40 / 70 [70] 50 / 30 30 50; only the left
        // one reaches the centre.
        QCOMPARE(one.lbpCode({cv::Rect(3, 2, 1, 1)}, 0), 1);
    }

    void trainsACascadeOpenCvRuns()
    {
        QTemporaryDir dir;
        const QString checkpoint = dir.filePath(QStringLiteral("partial.xml"));
        // A first run of two stages, as if it had been interrupted there...
        TrainerOptions first = smallRun(2);
        first.checkpointPath = checkpoint;
        CascadeTrainer interrupted(first);
        interrupted.setPositives(positives(400));
        interrupted.setBackgrounds(backgrounds());
        QString error;
        const auto twoStages = interrupted.train({}, &error);
        QVERIFY2(twoStages && twoStages->stages.size() == 2, qPrintable(error));

        // ...resumed for up to six: the two come from the checkpoint, the rest are trained.
        TrainerOptions options = smallRun(6);
        options.checkpointPath = checkpoint;
        CascadeTrainer trainer(options);
        trainer.setPositives(positives(400));
        trainer.setBackgrounds(backgrounds());
        QCOMPARE(trainer.check(), QString());
        std::vector<StageReport> reports;
        const auto cascade
            = trainer.train([&](const StageReport& r) { reports.push_back(r); }, &error);
        QVERIFY2(cascade, qPrintable(error));
        QVERIFY(reports.size() >= 3);
        QVERIFY(reports[0].resumed && reports[1].resumed && !reports[2].resumed);
        // The resumed stages are the interrupted run's; the new one is trained on top of them.
        QCOMPARE(int(cascade->stages[0].weaks.size()), int(twoStages->stages[0].weaks.size()));
        QCOMPARE(cascade->stages[1].threshold, twoStages->stages[1].threshold);
        // With two dozen backgrounds the cascade may come to reject every window they hold:
        // training then stops early and says why.
        if (cascade->stages.size() < 6) {
            QVERIFY(trainer.stopReason().contains(QStringLiteral("ran out of windows")));
        }
        QVERIFY(cascade->stages.size() >= 3);
        QCOMPARE(reports.size(), cascade->stages.size());
        for (const StageReport& r : reports) {
            if (r.resumed) {
                continue;
            }
            QVERIFY(r.hitRate >= 0.995);
            QVERIFY(r.falseAlarm <= 0.5 || r.weakCount == 20);
        }
        QVERIFY(reports.back().negativeAcceptance < 0.05);
        qInfo("%d stages; last stage lets %.2g of the background windows through",
            int(cascade->stages.size()), reports.back().negativeAcceptance);

        verifyAgainstOpenCv(
            &*cascade, dir.filePath(QStringLiteral("pattern.xml")), 0 /* HAAR */, 3);
    }

    void trainsAnLbpCascadeOpenCvRuns()
    {
        TrainerOptions options = smallRun(6);
        options.featureType = FeatureType::Lbp;
        CascadeTrainer trainer(options);
        trainer.setPositives(positives(400));
        trainer.setBackgrounds(backgrounds());
        QCOMPARE(trainer.check(), QString());
        std::vector<StageReport> reports;
        QString error;
        const auto cascade
            = trainer.train([&](const StageReport& r) { reports.push_back(r); }, &error);
        QVERIFY2(cascade, qPrintable(error));
        QVERIFY(cascade->stages.size() >= 3);
        QVERIFY(cascade->features.empty() && !cascade->lbpFeatures.empty());
        for (const StageReport& r : reports) {
            QVERIFY(r.hitRate >= 0.995);
            QVERIFY(r.falseAlarm <= 0.5 || r.weakCount == 20);
        }
        qInfo("LBP: %d stages; last stage lets %.2g of the background windows through",
            int(cascade->stages.size()), reports.back().negativeAcceptance);
        // LBP codes flip with a pixel's shift, and these positives hardly move: each object
        // draws three raw hits, so it is found at minNeighbors 2 (a group needs more hits).
        QTemporaryDir dir;
        verifyAgainstOpenCv(&*cascade, dir.filePath(QStringLiteral("lbp.xml")), 1 /* LBP */, 2);
    }

    void sameSeedSameCascade()
    {
        QString error;
        TrainedCascade runs[2];
        for (TrainedCascade& run : runs) {
            CascadeTrainer trainer(smallRun(3));
            trainer.setPositives(positives(400));
            trainer.setBackgrounds(backgrounds());
            auto c = trainer.train({}, &error);
            QVERIFY2(c, qPrintable(error));
            run = *c;
        }
        QCOMPARE(runs[0].stages.size(), runs[1].stages.size());
        for (size_t s = 0; s < runs[0].stages.size(); ++s) {
            QCOMPARE(runs[0].stages[s].threshold, runs[1].stages[s].threshold);
            QCOMPARE(runs[0].stages[s].weaks.size(), runs[1].stages[s].weaks.size());
        }
    }

    void aJobHoldsOutAFixedPartAndResumesAfterACancel()
    {
        QTemporaryDir dir;
        const QString dataset = test::writePatternDataset(dir.path(), 40);
        QVERIFY(!dataset.isEmpty());
        TrainingJob job;
        job.dataset = dataset;
        job.backgrounds = {dir.filePath(QStringLiteral("bg"))};
        job.heldOutFraction = 0.25;
        job.trainer = smallRun(4);
        job.out = dir.filePath(QStringLiteral("plate.xml"));

        // Cancelled in the third stage: nothing written but the checkpoint of two stages.
        std::atomic<bool> cancel{false};
        TrainingOutcome outcome;
        QString error;
        int reports = 0;
        QVERIFY(!runTrainingJob(
            job, {},
            [&](const StageReport& r) {
                ++reports;
                if (r.stage == 1) {
                    cancel = true;
                }
            },
            &outcome, &error, &cancel));
        QVERIFY(outcome.cancelled);
        QVERIFY2(error.startsWith(QStringLiteral("cancelled after 2 stages")), qPrintable(error));
        QCOMPARE(reports, 2);
        QVERIFY(!QFile::exists(job.out));
        QVERIFY(QFile::exists(trainingCheckpointPath(job.out)));

        // The split: disjoint, whole, a share out (a draw per image: 3 of 40 for seed 3), on
        // absolute paths.
        const auto train = ImglabDataset::load(outcome.plan.trainDataset, &error);
        const auto held = ImglabDataset::load(outcome.plan.heldOutDataset, &error);
        QVERIFY2(train && held, qPrintable(error));
        QCOMPARE(int(train->images.size() + held->images.size()), 40);
        QVERIFY2(held->images.size() >= 2 && held->images.size() <= 18,
            qPrintable(QString::number(held->images.size())));
        QCOMPARE(outcome.plan.heldOutImages, int(held->images.size()));
        for (const ImglabImage& h : held->images) {
            QVERIFY(QFileInfo(h.file).isAbsolute());
            for (const ImglabImage& t : train->images) {
                QVERIFY(h.file != t.file);
            }
        }

        // Resumed: the two stages come from the checkpoint, the same images are held out.
        int resumed = 0;
        TrainingOutcome done;
        QVERIFY2(runTrainingJob(
                     job, {}, [&](const StageReport& r) { resumed += r.resumed ? 1 : 0; }, &done,
                     &error),
            qPrintable(error));
        QCOMPARE(resumed, 2);
        QVERIFY(done.cascade && done.cascade->stages.size() == 4);
        QVERIFY(QFile::exists(job.out));
        QVERIFY(!QFile::exists(trainingCheckpointPath(job.out)));
        const auto heldAgain = ImglabDataset::load(done.plan.heldOutDataset, &error);
        QVERIFY(heldAgain && heldAgain->images == held->images);
    }

    void largePhotographsAreScaledDownAsBackgrounds()
    {
        // A real photograph enlarged to a wallpaper's size, and a render-sized frame.
        const cv::Mat photo = test::readImage(QStringLiteral("messi5.jpg"));
        QVERIFY(!photo.empty());
        QTemporaryDir dir;
        cv::Mat wallpaper;
        cv::resize(photo, wallpaper, cv::Size(3840, 2160));
        QVERIFY(cv::imwrite(
            QFile::encodeName(dir.filePath(QStringLiteral("a.jpg"))).toStdString(), wallpaper));
        cv::Mat frame;
        cv::resize(photo, frame, cv::Size(640, 480));
        QVERIFY(cv::imwrite(
            QFile::encodeName(dir.filePath(QStringLiteral("b.png"))).toStdString(), frame));
        QString error;
        const std::vector<cv::Mat> images = loadBackgrounds(dir.path(), &error);
        QVERIFY2(error.isEmpty(), qPrintable(error));
        QCOMPARE(int(images.size()), 2);
        QCOMPARE(images[0].size(), cv::Size(kMaxBackgroundSide, 720));
        QCOMPARE(images[0].type(), CV_8UC1);
        QCOMPARE(images[1].size(), cv::Size(640, 480));
    }

    void refusesBadInputs()
    {
        TrainerOptions o = smallRun(2);
        {
            CascadeTrainer t(o);
            t.setBackgrounds(backgrounds());
            QVERIFY(t.check().contains(QStringLiteral("no positive")));
        }
        {
            CascadeTrainer t(o);
            std::vector<cv::Mat> pos = positives(5);
            pos.push_back(cv::Mat(10, 10, CV_8U, cv::Scalar(0)));
            t.setPositives(pos);
            t.setBackgrounds(backgrounds());
            QVERIFY2(t.check().contains(QStringLiteral("positive sample 5 is 10x10")),
                qPrintable(t.check()));
        }
        {
            CascadeTrainer t(o);
            t.setPositives(positives(5));
            QVERIFY(t.check().contains(QStringLiteral("no background")));
        }
        {
            CascadeTrainer t(o);
            t.setPositives(positives(5));
            t.setBackgrounds({cv::Mat(20, 20, CV_8U, cv::Scalar(1))});
            QVERIFY2(t.check().contains(QStringLiteral("fewer than the 600 negatives")),
                qPrintable(t.check()));
            QString error;
            QVERIFY(!t.train({}, &error));
            QVERIFY(error.contains(QStringLiteral("--num-neg")));
        }
    }
};

QTEST_APPLESS_MAIN(TestTraining)
#include "testtraining.moc"
