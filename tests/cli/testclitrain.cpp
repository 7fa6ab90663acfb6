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

    void roleAllTakesAnyLabels()
    {
        // The renders' boxes relabelled as a user would: --role all takes them whole, a view
        // role finds none of its labels.
        QFile in(m_data);
        QVERIFY(in.open(QIODevice::ReadOnly));
        QString xml = QString::fromUtf8(in.readAll());
        xml.replace(QRegularExpression(QStringLiteral("<label>[^<]*</label>")),
            QStringLiteral("<label>robot_a</label>"));
        QVERIFY(xml.contains(QStringLiteral("<label>robot_a</label>")));
        const QString relabelled = m_dir.filePath(QStringLiteral("renders/relabelled.xml"));
        QFile out(relabelled);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(xml.toUtf8());
        out.close();
        const QString cascade = m_dir.filePath(QStringLiteral("robot_a.xml"));
        const QStringList common{QStringLiteral("--bg"), m_data, QStringLiteral("--out"), cascade,
            QStringLiteral("--num-pos"), QStringLiteral("40"), QStringLiteral("--num-neg"),
            QStringLiteral("80"), QStringLiteral("--num-stages"), QStringLiteral("1"),
            QStringLiteral("--max-weak-count"), QStringLiteral("5"),
            QStringLiteral("--features-per-round"), QStringLiteral("100")};
        const test::ProcessRun all
            = cli(QStringList{QStringLiteral("train"), QStringLiteral("--data"), relabelled,
                      QStringLiteral("--role"), QStringLiteral("all")}
                + common);
        QVERIFY2(all.exitCode == 0, qPrintable(all.err + all.out));
        QVERIFY(all.out.contains(QStringLiteral("stage 0: ")));
        QVERIFY(QFile::exists(cascade));
        const test::ProcessRun side
            = cli(QStringList{QStringLiteral("train"), QStringLiteral("--data"), relabelled,
                      QStringLiteral("--role"), QStringLiteral("side")}
                + common);
        QCOMPARE(side.exitCode, 1);
        QVERIFY2(side.err.contains(QStringLiteral("no positives")), qPrintable(side.err));
    }

    void trainsAnLbpCascadeOnRenders()
    {
        const QString out = m_dir.filePath(QStringLiteral("wifi_all_lbp.xml"));
        const test::ProcessRun r = cli({QStringLiteral("train"), QStringLiteral("--data"), m_data,
            QStringLiteral("--bg"), m_data, QStringLiteral("--out"), out,
            QStringLiteral("--num-pos"), QStringLiteral("60"), QStringLiteral("--num-neg"),
            QStringLiteral("120"), QStringLiteral("--num-stages"), QStringLiteral("3"),
            QStringLiteral("--max-weak-count"), QStringLiteral("10"),
            QStringLiteral("--features-per-round"), QStringLiteral("200"),
            QStringLiteral("--feature-type"), QStringLiteral("LBP")});
        QVERIFY(!r.crashed);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err + r.out));
        QVERIFY2(r.out.contains(QStringLiteral("LBP features")), qPrintable(r.out));
        QVERIFY(r.out.contains(QStringLiteral("stage 2: ")));
        QVERIFY2(!r.out.contains(QStringLiteral(" 0 features")), qPrintable(r.out));
        cv::CascadeClassifier opencv;
        QVERIFY(opencv.load(out.toStdString()));
        QCOMPARE(opencv.getFeatureType(), 1); // LBP
        QCOMPARE(opencv.getOriginalWindowSize(), cv::Size(50, 22));
        // evaluate reads it like any other cascade.
        const test::ProcessRun e = cli({QStringLiteral("evaluate"), QStringLiteral("--cascade"),
            out, QStringLiteral("--data"), m_dir.filePath(QStringLiteral("renders")),
            QStringLiteral("--max-frames"), QStringLiteral("10")});
        QVERIFY2(e.exitCode == 0, qPrintable(e.err));
        QVERIFY2(e.out.startsWith(QStringLiteral("frames=10 ")), qPrintable(e.out));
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

    void evaluatesABankAndItsPostures()
    {
        // The trained cascade under all five names: the bank's report has a line per cascade,
        // and five equal cascades can never tell front/back from side (ties are not right).
        const QString bank = m_dir.filePath(QStringLiteral("bank"));
        QVERIFY(QDir().mkpath(bank));
        const QStringList names{QStringLiteral("wifi_all"), QStringLiteral("wifi_front_back"),
            QStringLiteral("wifi_side"), QStringLiteral("wifi_fb_extreme"),
            QStringLiteral("wifi_side_extreme")};
        for (const QString& name : names) {
            QFile::remove(QDir(bank).filePath(name + QStringLiteral(".xml")));
            QVERIFY(QFile::copy(m_dir.filePath(QStringLiteral("wifi_all.xml")),
                QDir(bank).filePath(name + QStringLiteral(".xml"))));
        }
        const QString data = m_dir.filePath(QStringLiteral("renders"));
        const test::ProcessRun r = cli({QStringLiteral("evaluate"), QStringLiteral("--cascades"),
            bank, QStringLiteral("--data"), data, QStringLiteral("--max-frames"),
            QStringLiteral("12"), QStringLiteral("--scale-factor"), QStringLiteral("1.5")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QStringList lines = r.out.trimmed().split(QLatin1Char('\n'));
        QCOMPARE(lines.size(), 7);
        for (int i = 0; i < 5; ++i) {
            QVERIFY2(lines[i].startsWith(QStringLiteral("cascade=") + names[i]
                         + QStringLiteral(" frames=12 leaders=")),
                qPrintable(lines[i]));
        }
        static const QRegularExpression orientation(
            QStringLiteral("^orientation leaders=(\\d+) told_apart=0 told_apart_percent=0.0 "
                           "front_back=0/(\\d+) side=0/(\\d+) undetected=(\\d+)$"));
        const auto m = orientation.match(lines[5]);
        QVERIFY2(m.hasMatch(), qPrintable(lines[5]));
        QCOMPARE(m.captured(2).toInt() + m.captured(3).toInt(), m.captured(1).toInt());
        // The yaw of every leader an oriented cascade found, from colours and hubs.
        static const QRegularExpression yaw(
            QStringLiteral("^yaw leaders=(\\d+) estimated=(\\d+) median_error_deg=[0-9.]+ "
                           "within_30_deg=(\\d+) within_30_percent=[0-9.]+$"));
        const auto y = yaw.match(lines[6]);
        QVERIFY2(y.hasMatch(), qPrintable(lines[6]));
        QVERIFY(y.captured(2).toInt() <= y.captured(1).toInt());
        // Every leader an oriented cascade detected has a yaw try: at least the told-apart
        // leaders less the undetected ones.
        QVERIFY2(y.captured(1).toInt() >= m.captured(1).toInt() - m.captured(4).toInt(),
            qPrintable(lines[6]));
        QVERIFY(y.captured(3).toInt() <= y.captured(2).toInt());

        // Fig. 15a, two postures at one distance, two frames each.
        const QString csv = m_dir.filePath(QStringLiteral("postures.csv"));
        const test::ProcessRun p = cli({QStringLiteral("postures"), QStringLiteral("--cascades"),
            bank, QStringLiteral("--frames"), QStringLiteral("2"), QStringLiteral("--yaws"),
            QStringLiteral("0,90"), QStringLiteral("--distances"), QStringLiteral("150"),
            QStringLiteral("--scale-factor"), QStringLiteral("1.5"), QStringLiteral("--csv"), csv});
        QVERIFY2(p.exitCode == 0, qPrintable(p.err));
        const QStringList table = p.out.trimmed().split(QLatin1Char('\n'));
        QCOMPARE(table.size(), 4);
        QVERIFY(table[0].contains(QStringLiteral("wifi_side_extreme")));
        QVERIFY2(table[2].startsWith(QStringLiteral("| 1 | 0° | 150 cm | fb_extreme |")),
            qPrintable(table[2]));
        QVERIFY2(table[3].startsWith(QStringLiteral("| 2 | 90° | 150 cm | side_extreme |")),
            qPrintable(table[3]));
        QVERIFY(!table[2].contains(QLatin1Char('*'))); // equal cascades: none dominates
        QFile file(csv);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QStringList rows = QString::fromUtf8(file.readAll()).trimmed().split(u'\n');
        QCOMPARE(rows.size(), 3);
        QCOMPARE(rows[0],
            QStringLiteral("image,yaw_deg,distance_cm,view_class,wifi_all,wifi_front_back,"
                           "wifi_side,wifi_fb_extreme,wifi_side_extreme"));
        const QStringList cells = rows[1].split(u',');
        QCOMPARE(cells.size(), 9);
        for (int k = 5; k < 9; ++k) {
            QCOMPARE(cells[k], cells[4]);
        }

        // A bank without one of its cascades: the missing file is named.
        QVERIFY(QFile::remove(QDir(bank).filePath(QStringLiteral("wifi_side.xml"))));
        for (const QString& command : {QStringLiteral("evaluate"), QStringLiteral("postures")}) {
            QStringList args{command, QStringLiteral("--cascades"), bank,
                QStringLiteral("--frames"), QStringLiteral("1")};
            if (command == QLatin1String("evaluate")) {
                args = QStringList{
                    command, QStringLiteral("--cascades"), bank, QStringLiteral("--data"), data};
            }
            const test::ProcessRun missing = cli(args);
            QCOMPARE(missing.exitCode, 1);
            QVERIFY2(
                missing.err.contains(QStringLiteral("wifi_side.xml")), qPrintable(missing.err));
        }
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
        QTest::newRow("second background unreadable") << QStringList{t, QStringLiteral("--data"),
            m_data, QStringLiteral("--bg"), m_data, QStringLiteral("--bg"),
            QStringLiteral("/nonexistent/bg2"), QStringLiteral("--out"), out}
                                                      << QStringLiteral("/nonexistent/bg2");
        QTest::newRow("crops smaller than the window") << QStringList{t, QStringLiteral("--crops"),
            QStringLiteral(TANDEM_TEST_DATA_DIR "/small"), QStringLiteral("--bg"), m_data,
            QStringLiteral("--out"), out} << QStringLiteral("smaller than the 50x22 window");
        QTest::newRow("too few negatives") << QStringList{t, QStringLiteral("--data"), m_data,
            QStringLiteral("--bg"), QStringLiteral(TANDEM_TEST_DATA_DIR "/small"),
            QStringLiteral("--out"), out} << QStringLiteral("--num-neg");
        QTest::newRow("lbp with a mode") << QStringList{t, QStringLiteral("--data"), m_data,
            QStringLiteral("--bg"), m_data, QStringLiteral("--out"), out,
            QStringLiteral("--feature-type"), QStringLiteral("LBP"), QStringLiteral("--mode"),
            QStringLiteral("ALL")} << QStringLiteral("--mode applies to HAAR");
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
