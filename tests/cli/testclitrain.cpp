#include <opencv2/objdetect.hpp>

#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include "testsupport.h"

using namespace tandem;

namespace {

test::ProcessRun cli(const QStringList& args)
{
    return test::runProcess(QStringLiteral(TANDEM_CLI), args, 600000);
}

} // namespace

class TestCliTrain : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_data;

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        const test::ProcessRun r = cli({QStringLiteral("render"), QStringLiteral("--out"),
            m_dir.filePath(QStringLiteral("renders")), QStringLiteral("--count"),
            QStringLiteral("160"), QStringLiteral("--seed"), QStringLiteral("41"),
            QStringLiteral("--leader-free"), QStringLiteral("0.4")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        m_data = m_dir.filePath(QStringLiteral("renders/dataset.xml"));
    }

    void trainsOnRenders()
    {
        const QString out = m_dir.filePath(QStringLiteral("wifi_all.xml"));
        const test::ProcessRun r = cli({QStringLiteral("train"), QStringLiteral("--data"), m_data,
            QStringLiteral("--bg"), m_data, QStringLiteral("--out"), out,
            QStringLiteral("--num-pos"), QStringLiteral("60"), QStringLiteral("--num-neg"),
            QStringLiteral("120"), QStringLiteral("--num-stages"), QStringLiteral("3"),
            QStringLiteral("--max-weak-count"), QStringLiteral("10"),
            QStringLiteral("--features-per-round"), QStringLiteral("200"), QStringLiteral("--mode"),
            QStringLiteral("ALL")});
        QVERIFY(!r.crashed);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err + r.out));
        QVERIFY(r.out.contains(QStringLiteral("stage 0: ")));
        QVERIFY(r.out.contains(QStringLiteral("hit rate")));
        QVERIFY(r.out.contains(QStringLiteral("wrote ")));
        QVERIFY(!QFile::exists(out + QStringLiteral(".checkpoint.xml")));
        cv::CascadeClassifier opencv;
        QVERIFY(opencv.load(out.toStdString()));
        QCOMPARE(opencv.getOriginalWindowSize(), cv::Size(50, 22));
    }

    void evaluatesTheTrainedCascade()
    {
        // Trained above on seed 41; evaluated on the same frames it has every chance on, and
        // with a face cascade that can find no robot.
        const QString cascade = m_dir.filePath(QStringLiteral("wifi_all.xml"));
        const QString data = m_dir.filePath(QStringLiteral("renders"));
        const QStringList firstFrames{QStringLiteral("--max-frames"), QStringLiteral("20"),
            QStringLiteral("--scale-factor"), QStringLiteral("1.25")};
        const test::ProcessRun r
            = cli(QStringList{QStringLiteral("evaluate"), QStringLiteral("--cascade"), cascade,
                      QStringLiteral("--data"), data}
                + firstFrames);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        static const QRegularExpression line(QStringLiteral(
            "^frames=20 leaders=(\\d+) found=(\\d+) found_percent=[0-9.]+ "
            "false_positives_per_frame=[0-9.]+ overlapping=\\d+ mean_best_iou=[0-9.]+ "
            "leader_free_frames=(\\d+) leader_free_false_positives=\\d+$"));
        const auto m = line.match(r.out.trimmed());
        QVERIFY2(m.hasMatch(), qPrintable(r.out));
        QVERIFY(m.captured(1).toInt() >= 3);
        QVERIFY(m.captured(3).toInt() >= 3);

        const test::ProcessRun face
            = cli(QStringList{QStringLiteral("evaluate"), QStringLiteral("--cascade"),
                      test::stockCascade(QStringLiteral("haarcascade_frontalface_alt.xml")),
                      QStringLiteral("--data"), data}
                + firstFrames);
        QVERIFY2(face.exitCode == 0, qPrintable(face.err));
        QVERIFY2(face.out.contains(QStringLiteral(" found=0 ")), qPrintable(face.out));

        QVERIFY(cli({QStringLiteral("evaluate"), QStringLiteral("--cascade"),
                        QStringLiteral("/nonexistent.xml"), QStringLiteral("--data"), data})
                    .err.contains(QStringLiteral("/nonexistent.xml")));
        const test::ProcessRun noData
            = cli({QStringLiteral("evaluate"), QStringLiteral("--cascade"), cascade,
                QStringLiteral("--data"), QStringLiteral(TANDEM_TEST_DATA_DIR)});
        QVERIFY(noData.exitCode != 0);
        QVERIFY(noData.err.contains(QStringLiteral("truth.csv")));
    }

    void refusals_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("mention");
        const QString t = QStringLiteral("train");
        const QString out = QDir::tempPath() + QStringLiteral("/tandem-train-refused.xml");
        QTest::newRow("no positives") << QStringList{t, QStringLiteral("--data"), m_data,
            QStringLiteral("--labels"), QStringLiteral("nothing"), QStringLiteral("--bg"), m_data,
            QStringLiteral("--out"), out}
                                      << QStringLiteral("no positives");
        QTest::newRow("unreadable backgrounds") << QStringList{t, QStringLiteral("--data"), m_data,
            QStringLiteral("--bg"), QStringLiteral("/nonexistent/bg"), QStringLiteral("--out"), out}
                                                << QStringLiteral("/nonexistent/bg");
        QTest::newRow("crops smaller than the window") << QStringList{t, QStringLiteral("--crops"),
            QStringLiteral(TANDEM_TEST_DATA_DIR "/small"), QStringLiteral("--bg"), m_data,
            QStringLiteral("--out"), out} << QStringLiteral("smaller than the 50x22 window");
        QTest::newRow("too few negatives") << QStringList{t, QStringLiteral("--data"), m_data,
            QStringLiteral("--bg"), QStringLiteral(TANDEM_TEST_DATA_DIR "/small"),
            QStringLiteral("--out"), out} << QStringLiteral("--num-neg");
        QTest::newRow("lbp") << QStringList{t, QStringLiteral("--data"), m_data,
            QStringLiteral("--bg"), m_data, QStringLiteral("--out"), out,
            QStringLiteral("--feature-type"), QStringLiteral("LBP")}
                             << QStringLiteral("LBP");
        QTest::newRow("bad mode") << QStringList{t, QStringLiteral("--data"), m_data,
            QStringLiteral("--bg"), m_data, QStringLiteral("--out"), out, QStringLiteral("--mode"),
            QStringLiteral("TILTED")}
                                  << QStringLiteral("--mode");
        QTest::newRow("missing dataset") << QStringList{t, QStringLiteral("--data"),
            QStringLiteral("/nonexistent/d.xml"), QStringLiteral("--bg"), m_data,
            QStringLiteral("--out"), out} << QStringLiteral("/nonexistent/d.xml");
        QTest::newRow("no out") << QStringList{t, QStringLiteral("--data"), m_data,
            QStringLiteral("--bg"), m_data}
                                << QStringLiteral("--out");
    }
    void refusals()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, mention);
        const QString problem = test::refusalProblem(cli(args), mention);
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
    }
};

QTEST_APPLESS_MAIN(TestCliTrain)
#include "testclitrain.moc"
