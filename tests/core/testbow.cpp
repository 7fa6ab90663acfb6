// The SIFT + Bag-of-Words + SVM detector (core/bow): trained on one seed's renders and measured
// on another's, its scan against its own histogram, the model file, and the refusals.
#include <set>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include "annotation/imglabdataset.h"
#include "bow/bowmodel.h"
#include "bow/bowscanner.h"
#include "bow/bowtrainer.h"
#include "evaluation/cascadeevaluation.h"
#include "evaluation/datasetevaluation.h"
#include "sim/datasetrenderer.h"

using namespace tandem;

namespace {

// Measured on these sets (train seed 1601, 120 renders; test seed 2602, 80 renders) with the
// default options but 100 words, seed 5: TP=23 FP=17 FN=11 TN=35, precision 0.575, recall
// 0.676, F 0.622 (34 leaders: a small sample; 0.486 before box voting, 0.575 before the
// refinement around the best windows). The bounds leave a margin below.
constexpr double kMinRecall = 0.58;
constexpr double kMinPrecision = 0.5;
constexpr double kMinF = 0.55;

cv::Mat readGrey(const QString& path)
{
    return cv::imread(QFile::encodeName(path).toStdString(), cv::IMREAD_GRAYSCALE);
}

/** TP/FP/FN/TN of a dataset with the frame's best detection (full search), as evaluate counts. */
DetectionCounts evaluate(const BowScanner& scanner, const QString& datasetPath)
{
    QString error;
    const auto dataset = ImglabDataset::load(datasetPath, &error);
    DetectionCounts counts;
    if (!dataset) {
        qWarning("%s", qPrintable(error));
        return counts;
    }
    for (const ImglabImage& image : dataset->images) {
        std::vector<cv::Rect> boxes;
        std::vector<cv::Rect> ignored;
        for (const ImglabBox& b : image.boxes) {
            (b.ignore ? ignored : boxes).push_back(b.rect);
        }
        const auto hits = scanner.detect(readGrey(ImglabDataset::resolve(datasetPath, image.file)));
        std::optional<cv::Rect> detection;
        if (!hits.empty()) {
            detection = hits.front().box;
        }
        counts.add(matchFrame(detection, boxes, ignored, 0.5));
    }
    return counts;
}

} // namespace

class TestBow : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_train;
    QString m_test;
    std::optional<BowModel> m_model;

    QString path(const QString& name) const { return m_dir.filePath(name); }

    static QString render(const QString& dir, int count, std::uint32_t seed)
    {
        RenderDatasetOptions o;
        o.outDir = dir;
        o.count = count;
        o.seed = seed;
        o.leaderFree = 0.2;
        QString error;
        if (!renderDataset(o, &error)) {
            qWarning("%s", qPrintable(error));
            return {};
        }
        return QDir(dir).filePath(QStringLiteral("dataset.xml"));
    }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_train = render(path(QStringLiteral("train")), 120, 1601);
        m_test = render(path(QStringLiteral("test")), 80, 2602);
        QVERIFY(!m_train.isEmpty() && !m_test.isEmpty());
        BowTrainingOptions o;
        o.seed = 5;
        // 120 renders hold about 40 leaders: too few for the default 200 words (F 0.438 with
        // them); 100 words.
        o.dictionarySize = 100;
        QString error;
        QStringList phases;
        m_model = BowTrainer::train(m_train, o, &error, [&](const QString& phase, int, int) {
            if (!phases.contains(phase)) {
                phases << phase;
            }
        });
        QVERIFY2(m_model, qPrintable(error));
        QCOMPARE(phases,
            (QStringList{QStringLiteral("reading images"), QStringLiteral("descriptors"),
                QStringLiteral("vocabulary"), QStringLiteral("features"), QStringLiteral("svm"),
                QStringLiteral("hard negatives")}));
        QCOMPARE(m_model->vocabularySize(), o.dictionarySize);
        QCOMPARE(m_model->vocabulary.cols, 128);
        QVERIFY(m_model->positives > 0 && m_model->negatives > m_model->positives);
    }

    void findsTheLeaderOnAnotherSeed()
    {
        const BowScanner scanner(*m_model);
        const DetectionCounts c = evaluate(scanner, m_test);
        qInfo("TP=%d FP=%d FN=%d TN=%d precision=%.3f recall=%.3f f=%.3f", c.truePositives,
            c.falsePositives, c.falseNegatives, c.trueNegatives, c.precision(), c.recall(),
            c.fMeasure());
        QCOMPARE(c.frames, 80);
        QVERIFY2(c.recall() >= kMinRecall, qPrintable(QString::number(c.recall())));
        QVERIFY2(c.precision() >= kMinPrecision, qPrintable(QString::number(c.precision())));
        QVERIFY2(c.fMeasure() >= kMinF, qPrintable(QString::number(c.fMeasure())));
    }

    void scanScoresAreTheHistogramsScores()
    {
        // The scan's per-cell sums against the SVM's own decision on windowHistogram(): one
        // histogram for the trainer and the scanner.
        const BowScanner scanner(*m_model);
        const cv::Mat grey = readGrey(path(QStringLiteral("test/images/000001.png")));
        QVERIFY(!grey.empty());
        const std::vector<BowLevel> levels = scanLevels(*m_model, grey.size(), {}, {}, {});
        QVERIFY(levels.size() >= 3);
        const BowGeometry& g = m_model->geometry;
        int checked = 0;
        int positive = 0;
        for (const BowLevel& level : levels) {
            const cv::Mat words = scanner.words(grey, level);
            for (int r = 0; r + g.cellRows() <= level.rows; r += 3) {
                for (int c = 0; c + g.cellColumns() <= level.columns; c += 3) {
                    const cv::Mat h = windowHistogram(words, r, c, g, m_model->vocabularySize());
                    QCOMPARE(cv::sum(h.colRange(0, m_model->vocabularySize()))[0], 1.0);
                    const double fast = scanner.windowScore(words, r, c);
                    QVERIFY2(std::abs(fast - scanner.score(h)) < 1e-4,
                        qPrintable(QStringLiteral("%1 vs %2").arg(fast).arg(scanner.score(h))));
                    // Leader positive: the SVM's own label agrees with the sign.
                    const float label = m_model->svm->predict(h);
                    if (std::abs(fast) > 1e-3) {
                        QCOMPARE(label, fast > 0 ? 1.0f : -1.0f);
                    }
                    positive += fast > 0 ? 1 : 0;
                    ++checked;
                }
            }
        }
        QVERIFY(checked > 100);
        QVERIFY(positive < checked);
        // And scan() reports exactly those scores.
        const std::vector<ScoredWindow> all = scanner.scan(grey);
        QVERIFY(int(all.size()) > checked);
        const ScoredWindow& first = all.front();
        const cv::Mat words = scanner.words(grey, levels.front());
        QCOMPARE(first.score, scanner.windowScore(words, 0, 0));
        QCOMPARE(first.level, 0);
    }

    void trackingScanStaysInItsRegionAndSizes()
    {
        const BowScanner scanner(*m_model);
        const cv::Mat grey = readGrey(path(QStringLiteral("test/images/000002.png")));
        const cv::Rect region(200, 150, 240, 160);
        const cv::Size minSize(80, 35);
        const cv::Size maxSize(120, 53);
        const auto windows = scanner.scan(grey, region, minSize, maxSize);
        QVERIFY(!windows.empty());
        std::set<int> levels;
        for (const ScoredWindow& w : windows) {
            QVERIFY((w.box & region) == w.box
                || (w.box & region).area() >= w.box.area() - 2 * (w.box.width + w.box.height));
            QVERIFY(w.box.width >= minSize.width - 1 && w.box.width <= maxSize.width + 1);
            levels.insert(w.level);
        }
        QCOMPARE(int(levels.size()), 3); // the two ends and the middle of ±20 %
        QVERIFY(scanner.scan(grey, cv::Rect(0, 0, 20, 20), minSize, maxSize).empty());
    }

    void detectKeepsTheBestAboveTheThreshold()
    {
        BowScanner scanner(*m_model);
        const cv::Mat grey = readGrey(path(QStringLiteral("test/images/000002.png")));
        scanner.setScoreThreshold(1e9);
        QVERIFY(scanner.detect(grey).empty());
        scanner.setScoreThreshold(-1e9);
        const auto kept = scanner.detect(grey);
        QVERIFY(kept.size() > 1);
        QVERIFY(kept.size() < scanner.scan(grey).size());
        // The suppression's survivors, best first, their boxes voted by the windows around.
        std::vector<ScoredWindow> expected
            = nonMaximumSuppression(scanner.search(grey).above, m_model->nmsIou);
        QCOMPARE(kept.size(), expected.size());
        for (size_t i = 0; i < kept.size(); ++i) {
            QVERIFY(i == 0 || kept[i - 1].score >= kept[i].score);
            QCOMPARE(kept[i].score, expected[i].score);
        }
        // A BGR frame is the same frame.
        cv::Mat bgr;
        cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
        QVERIFY(scanner.detect(bgr) == kept);
    }

    void refinementSearchesAroundTheBestWindows()
    {
        const cv::Mat grey = readGrey(path(QStringLiteral("test/images/000002.png")));
        BowModel plain = *m_model;
        plain.refineWindows = 0;
        const BowScanner unrefined(plain);
        const BowScanner scanner(*m_model);
        QCOMPARE(m_model->refineWindows, 1);
        // Without it the search is the scan's windows above the threshold.
        QVERIFY(unrefined.search(grey).above == unrefined.scanAbove(grey));

        // Three scales √scaleFactor apart, centred on the box's, around the box.
        const cv::Rect box(200, 220, 120, 53);
        const std::vector<BowLevel> levels
            = scanner.refineLevels(box, grey.size(), {}, cv::Size(), cv::Size());
        QCOMPARE(int(levels.size()), 3);
        const BowGeometry& g = m_model->geometry;
        const double step = std::sqrt(m_model->scaleFactor);
        for (int i = 0; i < 3; ++i) {
            const double width
                = m_model->boxForWindow(levels[size_t(i)].window(g, 0, 0)).width / box.width;
            QVERIFY2(
                std::abs(width - std::pow(step, i - 1)) < 0.02, qPrintable(QString::number(width)));
        }
        // The caller's sizes bound it (tracking's ±20 %): one fine step below is outside.
        QCOMPARE(
            int(scanner.refineLevels(box, grey.size(), {}, cv::Size(118, 52), cv::Size(122, 54))
                    .size()),
            1);

        // With it, the scan's windows and more, each new one around the best (every window above
        // the threshold, so that this frame has several).
        BowModel low = *m_model;
        low.scoreThreshold = -1e9;
        const BowScanner lowScanner(low);
        const std::vector<ScoredWindow> scanned = lowScanner.scanAbove(grey);
        const std::vector<ScoredWindow> coarse = nonMaximumSuppression(scanned, low.nmsIou);
        QVERIFY(coarse.size() >= 2);
        const BowScanner::Search found = lowScanner.search(grey);
        QVERIFY(found.above.size() > scanned.size());
        QVERIFY(std::equal(scanned.begin(), scanned.end(), found.above.begin()));
        for (size_t i = scanned.size(); i < found.above.size(); ++i) {
            const cv::Rect& b = found.above[i].box;
            // Inside the box widened by a quarter each side and heightened by its height each
            // side (a pixel's rounding allowed).
            const bool near
                = std::any_of(coarse.begin(), coarse.begin() + 1, [&](const ScoredWindow& c) {
                      const int dx = (c.box.width + 3) / 4 + 1;
                      const cv::Rect around(c.box.x - dx, c.box.y - c.box.height - 1,
                          c.box.width + 2 * dx, 3 * c.box.height + 2);
                      return (b & around) == b;
                  });
            QVERIFY(near);
            QVERIFY(found.above[i].score > low.scoreThreshold);
        }

        // And it places more leaders: the same test set, refined against not.
        const DetectionCounts with = evaluate(scanner, m_test);
        const DetectionCounts without = evaluate(unrefined, m_test);
        qInfo("refined f=%.3f, unrefined f=%.3f", with.fMeasure(), without.fMeasure());
        QVERIFY(with.fMeasure() > without.fMeasure());
    }

    void nonMaximumSuppressionKeepsTheBest()
    {
        const std::vector<ScoredWindow> windows{{{0, 0, 100, 40}, {}, 1.0, 0},
            {{5, 0, 100, 40}, {}, 2.0, 0}, {{300, 0, 100, 40}, {}, 0.5, 0},
            {{10, 2, 100, 40}, {}, 1.5, 1}};
        const auto kept = nonMaximumSuppression(windows, 0.3);
        QCOMPARE(int(kept.size()), 2);
        QCOMPARE(kept[0].score, 2.0);
        QCOMPARE(kept[1].score, 0.5);
        QCOMPARE(int(nonMaximumSuppression(windows, 1.0).size()), 4);
    }

    void boxVotingPlacesTheBoxBetweenTheWindows()
    {
        BowModel model = *m_model;
        model.geometry.window = {32, 32};
        model.boxInWindow = {0, 0.25, 1, 0.5};
        // Two windows a step apart with the same score above the threshold 1: the box halfway;
        // one far away and one below the threshold take no part.
        const std::vector<ScoredWindow> windows{{{0, 0, 100, 40}, {}, 3.0, 0},
            {{20, 0, 100, 40}, {}, 3.0, 0}, {{400, 0, 100, 40}, {}, 9.0, 0},
            {{10, 10, 100, 40}, {}, 0.5, 0}};
        std::vector<ScoredWindow> kept{windows[0]};
        voteBoxes(kept, windows, 0.3, 1.0, model);
        QCOMPARE(kept[0].box, cv::Rect(10, 0, 100, 40));
        QCOMPARE(kept[0].window, cv::Rect(10, -30, 100, 100));
        QCOMPARE(kept[0].score, 3.0);
        // Weighted by the score above the threshold: 2 against 4.
        kept = {windows[0]};
        std::vector<ScoredWindow> uneven = windows;
        uneven[1].score = 5.0;
        voteBoxes(kept, uneven, 0.3, 1.0, model);
        QCOMPARE(kept[0].box, cv::Rect(13, 0, 100, 40));
    }

    void saveAndLoadGiveTheSameScores()
    {
        const QString file = path(QStringLiteral("model.yml"));
        QString error;
        QVERIFY2(m_model->save(file, &error), qPrintable(error));
        const auto loaded = BowModel::load(file, &error);
        QVERIFY2(loaded, qPrintable(error));
        QCOMPARE(loaded->geometry.window, m_model->geometry.window);
        QCOMPARE(loaded->boxInWindow, m_model->boxInWindow);
        QCOMPARE(loaded->minWindowPx, m_model->minWindowPx);
        QCOMPARE(loaded->maxWindowPx, m_model->maxWindowPx);
        QCOMPARE(cv::norm(loaded->vocabulary, m_model->vocabulary, cv::NORM_INF), 0.0);
        QCOMPARE(loaded->dataset, m_train);
        const cv::Mat grey = readGrey(path(QStringLiteral("test/images/000003.png")));
        const auto before = BowScanner(*m_model).scan(grey);
        const auto after = BowScanner(*loaded).scan(grey);
        QCOMPARE(after.size(), before.size());
        QVERIFY(after == before);
        // Saved again, byte for byte the same file.
        const QString again = path(QStringLiteral("again.yml"));
        QVERIFY2(loaded->save(again, &error), qPrintable(error));
        QFile a(file);
        QFile b(again);
        QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
        QCOMPARE(a.readAll(), b.readAll());
    }

    void badModelFilesAreRefusedByName()
    {
        const QString good = path(QStringLiteral("model.yml"));
        QString error;
        QVERIFY2(m_model->save(good, &error), qPrintable(error));
        QFile in(good);
        QVERIFY(in.open(QIODevice::ReadOnly));
        const QByteArray bytes = in.readAll();
        const auto write = [&](const QString& name, const QByteArray& content) {
            QFile f(path(name));
            f.open(QIODevice::WriteOnly);
            f.write(content);
            return path(name);
        };
        struct Case
        {
            QString file;
            QString mention;
        };
        QByteArray noWindow = bytes;
        noWindow.replace("window_width:", "window_widht:");
        QByteArray badCell = bytes;
        badCell.replace("\ncell: 8", "\ncell: 7");
        QByteArray badWords = bytes;
        badWords.replace(
            QByteArray("dictionary_size: ") + QByteArray::number(m_model->vocabularySize()),
            QByteArray("dictionary_size: ") + QByteArray::number(m_model->vocabularySize() - 1));
        const std::vector<Case> cases{
            {write(QStringLiteral("truncated.yml"), bytes.left(bytes.size() / 2)), QString()},
            {write(QStringLiteral("cut-at-svm.yml"), bytes.left(bytes.indexOf("\nsvm:"))),
                QStringLiteral("'svm'")},
            {write(QStringLiteral("empty.yml"), {}), QStringLiteral("empty")},
            {QStringLiteral(TANDEM_CASCADES_DIR "/wifi_all.xml"),
                QStringLiteral("not a Tandem BoW model")},
            {write(QStringLiteral("no-window.yml"), noWindow), QStringLiteral("'window_width'")},
            {write(QStringLiteral("bad-cell.yml"), badCell), QStringLiteral("'cell'")},
            {write(QStringLiteral("bad-words.yml"), badWords), QStringLiteral("'vocabulary'")},
            {path(QStringLiteral("missing.yml")), QStringLiteral("cannot be read")},
        };
        for (const Case& c : cases) {
            error.clear();
            QVERIFY2(!BowModel::load(c.file, &error), qPrintable(c.file));
            QVERIFY2(error.startsWith(c.file + QStringLiteral(": ")), qPrintable(error));
            QVERIFY2(error.contains(c.mention), qPrintable(error));
        }
    }

    void refusesDatasetsItCannotLearnFrom()
    {
        QString error;
        const auto train = ImglabDataset::load(m_train, &error);
        QVERIFY2(train, qPrintable(error));
        BowTrainingOptions o;
        o.dictionarySize = 10;

        // Only leader-free images (and ignored boxes): no positives.
        ImglabDataset noPositives;
        for (ImglabImage image : train->images) {
            image.file = ImglabDataset::resolve(m_train, image.file);
            for (ImglabBox& b : image.boxes) {
                b.ignore = true;
            }
            noPositives.images.push_back(image);
            if (noPositives.images.size() == 10) {
                break;
            }
        }
        const QString noPositivesFile = path(QStringLiteral("no-positives.xml"));
        QVERIFY(noPositives.save(noPositivesFile, &error));
        QVERIFY(!BowTrainer::train(noPositivesFile, o, &error));
        QVERIFY2(error.startsWith(noPositivesFile + QStringLiteral(": no positives")),
            qPrintable(error));

        // Crops of the leaders at one size, each box the whole image: every window's box
        // overlaps it (IoU >= 0.5 from the smallest scale up), none is away from a box.
        ImglabDataset crops;
        QVERIFY(QDir().mkpath(path(QStringLiteral("crops"))));
        for (const ImglabImage& image : train->images) {
            for (const ImglabBox& b : image.boxes) {
                if (b.ignore || crops.images.size() >= 8) {
                    continue;
                }
                const cv::Mat grey = readGrey(ImglabDataset::resolve(m_train, image.file));
                const QString file = path(QStringLiteral("crops/%1.png").arg(crops.images.size()));
                cv::Mat resized;
                cv::resize(grey(b.rect), resized, cv::Size(120, 53));
                QVERIFY(cv::imwrite(QFile::encodeName(file).toStdString(), resized));
                ImglabImage crop;
                crop.file = file;
                crop.boxes.push_back({});
                crop.boxes.back().rect = cv::Rect(0, 0, 120, 53);
                crops.images.push_back(crop);
            }
        }
        QCOMPARE(int(crops.images.size()), 8);
        const QString cropsFile = path(QStringLiteral("crops.xml"));
        QVERIFY(crops.save(cropsFile, &error));
        QVERIFY(!BowTrainer::train(cropsFile, o, &error));
        QVERIFY2(error.startsWith(cropsFile + QStringLiteral(": no negatives")), qPrintable(error));

        // A window larger than the images.
        BowTrainingOptions large = o;
        large.geometry.window = cv::Size(640, 640);
        large.geometry.cell = 160;
        large.geometry.step = 160;
        QVERIFY(!BowTrainer::train(m_train, large, &error));
        QVERIFY2(
            error.contains(QStringLiteral("smaller than the window (640x640)")), qPrintable(error));
        QVERIFY2(error.startsWith(QDir(path(QStringLiteral("train"))).path()), qPrintable(error));
    }

    void theSameSeedTrainsTheSameModel()
    {
        // A small set twice with one seed: the same vocabulary and the same scores.
        ImglabDataset small;
        QString error;
        const auto train = ImglabDataset::load(m_train, &error);
        QVERIFY(train);
        for (int i = 0; i < 24; ++i) {
            ImglabImage image = train->images[size_t(i)];
            image.file = ImglabDataset::resolve(m_train, image.file);
            small.images.push_back(image);
        }
        const QString file = path(QStringLiteral("small.xml"));
        QVERIFY(small.save(file, &error));
        BowTrainingOptions o;
        o.dictionarySize = 20;
        o.seed = 9;
        const auto a = BowTrainer::train(file, o, &error);
        QVERIFY2(a, qPrintable(error));
        const auto b = BowTrainer::train(file, o, &error);
        QVERIFY2(b, qPrintable(error));
        QCOMPARE(cv::norm(a->vocabulary, b->vocabulary, cv::NORM_INF), 0.0);
        const cv::Mat grey = readGrey(path(QStringLiteral("test/images/000004.png")));
        QVERIFY(BowScanner(*a).scan(grey) == BowScanner(*b).scan(grey));
        o.seed = 10;
        const auto c = BowTrainer::train(file, o, &error);
        QVERIFY2(c, qPrintable(error));
        QVERIFY(cv::norm(a->vocabulary, c->vocabulary, cv::NORM_INF) > 0);
    }
};

QTEST_APPLESS_MAIN(TestBow)
#include "testbow.moc"
