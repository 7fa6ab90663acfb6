// tandem-cli train-bow: the command line, its progress and its refusals, on renders.
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include "annotation/imglabdataset.h"
#include "bow/bowmodel.h"
#include "testsupport.h"

using namespace tandem;

namespace {

test::ProcessRun cli(const QStringList& args)
{
    return test::runProcess(QStringLiteral(TANDEM_CLI), args, 600000);
}

} // namespace

class TestCliTrainBow : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_data;

    QString path(const char* name) const { return m_dir.filePath(QString::fromLatin1(name)); }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        const test::ProcessRun r
            = cli({QStringLiteral("render"), QStringLiteral("--out"), path("renders"),
                QStringLiteral("--count"), QStringLiteral("40"), QStringLiteral("--seed"),
                QStringLiteral("43"), QStringLiteral("--leader-free"), QStringLiteral("0.2")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        m_data = path("renders/dataset.xml");
    }

    void trainsAModel()
    {
        const QString out = path("model.yml");
        const test::ProcessRun r = cli({QStringLiteral("train-bow"), QStringLiteral("--dataset"),
            m_data, QStringLiteral("--out"), out, QStringLiteral("--dictionary-size"),
            QStringLiteral("40"), QStringLiteral("--c"), QStringLiteral("120"),
            QStringLiteral("--window"), QStringLiteral("32"), QStringLiteral("--step"),
            QStringLiteral("8"), QStringLiteral("--seed"), QStringLiteral("3")});
        QVERIFY(!r.crashed);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err + r.out));
        // Progress per phase on stderr.
        for (const char* phase : {"reading images: 40/40", "descriptors: 40/40", "vocabulary: 1/1",
                 "features: 40/40", "svm: 1/1", "hard negatives: 40/40"}) {
            QVERIFY2(r.err.contains(QString::fromLatin1(phase)),
                qPrintable(QString::fromLatin1(phase) + r.err));
        }
        static const QRegularExpression wrote(QStringLiteral(
            "^wrote .*model\\.yml: 40 words, (\\d+) positive and (\\d+) negative windows, window "
            "32x32, [0-9.]+ s$"));
        const auto m = wrote.match(r.out.trimmed());
        QVERIFY2(m.hasMatch(), qPrintable(r.out));
        QVERIFY(m.captured(1).toInt() > 0);
        QVERIFY(m.captured(2).toInt() > m.captured(1).toInt());

        QString error;
        const auto model = BowModel::load(out, &error);
        QVERIFY2(model, qPrintable(error));
        QCOMPARE(model->vocabularySize(), 40);
        QCOMPARE(model->c, 120.0);
        QCOMPARE(model->seed, 3u);
        QCOMPARE(model->geometry.window, cv::Size(32, 32));
        QCOMPARE(model->positives, m.captured(1).toInt());
        QVERIFY(QFileInfo(out).size() > 10000);
        // Nothing but the model was left behind.
        QCOMPARE(
            QDir(m_dir.path()).entryList(QDir::Files), QStringList{QStringLiteral("model.yml")});
    }

    /** The model through the detector seam: detect, evaluate and follow --sim take it. */
    void theModelDetectsEvaluatesAndFollows()
    {
        const QString model = path("model.yml");
        QVERIFY(QFile::exists(model));
        const QStringList bow{
            QStringLiteral("--detector"), QStringLiteral("bow"), QStringLiteral("--model"), model};

        const test::ProcessRun detect = cli(QStringList{QStringLiteral("detect")} + bow
            + QStringList{QStringLiteral("--format"), QStringLiteral("json"),
                QStringLiteral("--max-frames"), QStringLiteral("4"), path("renders/images")});
        QVERIFY2(detect.exitCode == 0, qPrintable(detect.err));
        const QStringList lines = detect.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 4);
        for (const QString& line : lines) {
            const QJsonObject frame = QJsonDocument::fromJson(line.toUtf8()).object();
            const QJsonArray models = frame.value(QStringLiteral("cascades")).toArray();
            QCOMPARE(models.size(), 1);
            const QJsonObject m = models.first().toObject();
            QCOMPARE(m.value(QStringLiteral("cascade")).toString(), QStringLiteral("model"));
            QCOMPARE(m.value(QStringLiteral("scores")).toArray().size(),
                m.value(QStringLiteral("raw_hits")).toArray().size());
        }

        const test::ProcessRun evaluate = cli(
            QStringList{QStringLiteral("evaluate"), QStringLiteral("--dataset"), m_data} + bow);
        QVERIFY2(evaluate.exitCode == 0, qPrintable(evaluate.err));
        const QStringList out = evaluate.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QVERIFY2(
            out.first().startsWith(QStringLiteral("cascade=model TP=")), qPrintable(out.first()));
        QVERIFY2(
            QRegularExpression(QStringLiteral("^TP=\\d+ FP=\\d+ FN=\\d+ TN=\\d+ precision=\\S+ "
                                              "recall=\\S+ f=\\S+ ms_per_frame=\\S+$"))
                .match(out.last())
                .hasMatch(),
            qPrintable(out.last()));

        const test::ProcessRun follow
            = cli(QStringList{QStringLiteral("follow"), QStringLiteral("--sim"),
                      QStringLiteral("--duration"), QStringLiteral("2")}
                + bow);
        QVERIFY2(follow.exitCode == 0, qPrintable(follow.err));
        QVERIFY2(follow.out.contains(QStringLiteral(" detections=")), qPrintable(follow.out));

        // What does not go together is refused before any work, naming why.
        const auto refused = [&](const QStringList& args, int code, const QString& why) {
            const test::ProcessRun r = cli(args);
            QVERIFY2(r.exitCode == code && r.err.contains(why),
                qPrintable(QString::number(r.exitCode) + QLatin1Char(' ') + r.err));
        };
        refused({QStringLiteral("detect"), QStringLiteral("--detector"), QStringLiteral("bow"),
                    path("renders/images")},
            2, QStringLiteral("--detector bow needs --model MODEL.yml"));
        refused(
            {QStringLiteral("detect"), QStringLiteral("--model"), model, path("renders/images")}, 2,
            QStringLiteral("--model and --score-threshold go with --detector bow"));
        refused(
            QStringList{QStringLiteral("evaluate"), QStringLiteral("--dataset"), m_data,
                QStringLiteral("--cascade"), QStringLiteral(TANDEM_CASCADES_DIR "/wifi_all.xml")}
                + bow,
            2, QStringLiteral("--detector bow takes --model, not --cascade"));
        // A BoW recording names its model and replays through it.
        const test::ProcessRun recorded
            = cli(QStringList{QStringLiteral("follow"), QStringLiteral("--sim"),
                      QStringLiteral("--duration"), QStringLiteral("1.5"),
                      QStringLiteral("--score-threshold"), QStringLiteral("-0.25"),
                      QStringLiteral("--record"), path("rec")}
                + bow);
        QVERIFY2(recorded.exitCode == 0, qPrintable(recorded.err));
        QFile settingsFile(path("rec/settings.json"));
        QVERIFY(settingsFile.open(QIODevice::ReadOnly));
        const QJsonObject settings = QJsonDocument::fromJson(settingsFile.readAll()).object();
        const QJsonObject bowModel = settings.value(QStringLiteral("bow_model")).toObject();
        QCOMPARE(
            bowModel.value(QStringLiteral("file")).toString(), QFileInfo(model).absoluteFilePath());
        QCOMPARE(bowModel.value(QStringLiteral("sha256")).toString().size(), 64);
        QVERIFY(settings.value(QStringLiteral("cascades")).toArray().isEmpty());
        QCOMPARE(settings.value(QStringLiteral("search"))
                     .toObject()
                     .value(QStringLiteral("score_threshold"))
                     .toDouble(),
            -0.25);
        const test::ProcessRun replayed
            = cli({QStringLiteral("replay"), path("rec"), QStringLiteral("--check")});
        QVERIFY2(replayed.exitCode == 0, qPrintable(replayed.err + replayed.out));
        QVERIFY2(QRegularExpression(QStringLiteral("^frames=([1-9]\\d*) matched=\\1$"))
                     .match(replayed.out.trimmed())
                     .hasMatch(),
            qPrintable(replayed.out));
        QVERIFY(QDir(path("rec")).removeRecursively());
        QFile bad(path("bad.yml"));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write("%YAML:1.0\nnot: a model\n");
        bad.close();
        refused({QStringLiteral("detect"), QStringLiteral("--detector"), QStringLiteral("bow"),
                    QStringLiteral("--model"), path("bad.yml"), path("renders/images")},
            1, path("bad.yml"));
    }

    void trainsTheThesisWindowAndStep()
    {
        // --window 80 --step 50: cells of 10 (the largest that divides both), 8x8 per window,
        // descriptors of three cells.
        const QString out = path("thesis.yml");
        const test::ProcessRun r = cli({QStringLiteral("train-bow"), QStringLiteral("--dataset"),
            m_data, QStringLiteral("--out"), out, QStringLiteral("--dictionary-size"),
            QStringLiteral("20"), QStringLiteral("--window"), QStringLiteral("80"),
            QStringLiteral("--step"), QStringLiteral("50"),
            QStringLiteral("--hard-negative-rounds"), QStringLiteral("0")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err + r.out));
        QString error;
        const auto model = BowModel::load(out, &error);
        QVERIFY2(model, qPrintable(error));
        QCOMPARE(model->geometry.window, cv::Size(80, 80));
        QCOMPARE(model->geometry.step, 50);
        QCOMPARE(model->geometry.cell, 10);
        QCOMPARE(model->geometry.patch, 30);
        QVERIFY(QFile::remove(out));
    }

    void refusesBadCommandLines()
    {
        const QString out = path("never.yml");
        const test::ProcessRun noDataset
            = cli({QStringLiteral("train-bow"), QStringLiteral("--out"), out});
        QCOMPARE(noDataset.exitCode, 2);
        QVERIFY2(noDataset.err.contains(QStringLiteral("--dataset and --out are required")),
            qPrintable(noDataset.err));
        const test::ProcessRun badK = cli({QStringLiteral("train-bow"), QStringLiteral("--dataset"),
            m_data, QStringLiteral("--out"), out, QStringLiteral("--dictionary-size"),
            QStringLiteral("many")});
        QCOMPARE(badK.exitCode, 2);
        QVERIFY2(
            badK.err.contains(QStringLiteral("--dictionary-size: 'many'")), qPrintable(badK.err));
        const test::ProcessRun badStep
            = cli({QStringLiteral("train-bow"), QStringLiteral("--dataset"), m_data,
                QStringLiteral("--out"), out, QStringLiteral("--step"), QStringLiteral("50"),
                QStringLiteral("--cell"), QStringLiteral("8")});
        QCOMPARE(badStep.exitCode, 1);
        QVERIFY2(badStep.err.contains(QStringLiteral("the step (50) must be a multiple of the "
                                                     "cell (8)")),
            qPrintable(badStep.err));
        QVERIFY(!QFile::exists(out));
    }

    void refusesADatasetWithoutPositives()
    {
        QString error;
        const auto dataset = ImglabDataset::load(m_data, &error);
        QVERIFY2(dataset, qPrintable(error));
        // Every box marked ignore: no positives.
        ImglabDataset ignored = *dataset;
        for (ImglabImage& image : ignored.images) {
            image.file = QDir(path("renders")).filePath(image.file);
            for (ImglabBox& box : image.boxes) {
                box.ignore = true;
            }
        }
        const QString noPositives = path("no-positives.xml");
        QVERIFY2(ignored.save(noPositives, &error), qPrintable(error));
        const QString out = path("never.yml");
        const test::ProcessRun r = cli({QStringLiteral("train-bow"), QStringLiteral("--dataset"),
            noPositives, QStringLiteral("--out"), out});
        QVERIFY2(test::refusalProblem(r, noPositives + QStringLiteral(": no positives")).isEmpty(),
            qPrintable(r.err));
        QVERIFY(!QFile::exists(out));
        QFile::remove(noPositives);

        const test::ProcessRun missing = cli({QStringLiteral("train-bow"),
            QStringLiteral("--dataset"), path("nothing.xml"), QStringLiteral("--out"), out});
        QVERIFY2(
            test::refusalProblem(missing, path("nothing.xml")).isEmpty(), qPrintable(missing.err));
    }
};

QTEST_APPLESS_MAIN(TestCliTrainBow)
#include "testclitrainbow.moc"
