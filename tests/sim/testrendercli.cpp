#include <array>
#include <optional>
#include <cmath>
#include <tuple>

#include <opencv2/imgcodecs.hpp>

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>

#include "annotation/imglabdataset.h"
#include "sim/datasetrenderer.h"
#include "testsupport.h"

using namespace tandem;

namespace {

test::ProcessRun cli(const QStringList& args)
{
    return test::runProcess(QStringLiteral(TANDEM_CLI), args, 300000);
}

QStringList lines(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text)) {
        return {};
    }
    return QString::fromUtf8(f.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
}

QByteArray bytes(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

} // namespace

class TestRenderCli : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void progressBarOnATerminalPlainLinesElsewhere()
    {
        QTemporaryDir dir;
        // Not a terminal: the plain lines, as scripts read them.
        const test::ProcessRun plain = cli({QStringLiteral("render"), QStringLiteral("--out"),
            dir.filePath(QStringLiteral("plain")), QStringLiteral("--count"), QStringLiteral("30"),
            QStringLiteral("--seed"), QStringLiteral("4")});
        QCOMPARE(plain.exitCode, 0);
        QVERIFY2(plain.err.contains(QStringLiteral("rendered 30/30\n")), qPrintable(plain.err));
        QVERIFY(!plain.err.contains(QLatin1Char('\r')));
        QVERIFY(!plain.err.contains(QLatin1Char('[')));
        // On a terminal (util-linux's script gives the command a pseudo-terminal): one bar
        // redrawn in place, with the time left, then done.
        const QString command
            = QStringLiteral("'%1' render --out '%2' --count 30 --seed 4")
                  .arg(QStringLiteral(TANDEM_CLI), dir.filePath(QStringLiteral("tty")));
        const test::ProcessRun tty = test::runProcess(QStringLiteral("script"),
            {QStringLiteral("-qec"), command, QStringLiteral("/dev/null")}, 300000);
        QCOMPARE(tty.exitCode, 0);
        QVERIFY2(tty.out.contains(QStringLiteral("\rrender [")), qPrintable(tty.out));
        QVERIFY2(tty.out.contains(QStringLiteral("30/30 100% done in")), qPrintable(tty.out));
        QVERIFY2(!tty.out.contains(QStringLiteral("rendered 30/30")), qPrintable(tty.out));
        QVERIFY2(tty.out.contains(QStringLiteral("frames=30")), qPrintable(tty.out));
    }

    void randomPoses()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("set"));
        const test::ProcessRun r = cli({QStringLiteral("render"), QStringLiteral("--out"), out,
            QStringLiteral("--count"), QStringLiteral("24"), QStringLiteral("--seed"),
            QStringLiteral("5"), QStringLiteral("--leader-free"), QStringLiteral("0.3")});
        QVERIFY(!r.crashed);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY(r.err.contains(QStringLiteral("frames=24")));

        const QStringList truth = lines(QDir(out).filePath(QStringLiteral("truth.csv")));
        QCOMPARE(truth.size(), 25);
        QVERIFY(truth[0].startsWith(QStringLiteral(
            "file,leader_visible,distance_cm,offset_cm,yaw_deg,view_class,left,top,width,height,"
            "visible_pixels,red_visible,green_visible,leader_in_scene,window_left,window_top,"
            "window_width,window_height,visible_fraction,light,light_level")));
        QString error;
        const auto dataset
            = ImglabDataset::load(QDir(out).filePath(QStringLiteral("dataset.xml")), &error);
        QVERIFY2(dataset, qPrintable(error));
        QCOMPARE(int(dataset->images.size()), 24);
        int boxes = 0;
        for (int i = 0; i < 24; ++i) {
            const QStringList cols = truth[i + 1].split(QLatin1Char(','));
            const ImglabImage& image = dataset->images[size_t(i)];
            QCOMPARE(image.file, cols[0]);
            QVERIFY(QFile::exists(QDir(out).filePath(cols[0])));
            if (cols[1] == QLatin1String("1")) {
                QCOMPARE(int(image.boxes.size()), 1);
                // The data set's box is the window box of truth.csv; the tight box holds the
                // visible pixels, all but the mast inside the window box.
                const cv::Rect b = image.boxes[0].rect;
                QCOMPARE(b,
                    cv::Rect(
                        cols[14].toInt(), cols[15].toInt(), cols[16].toInt(), cols[17].toInt()));
                QCOMPARE(image.boxes[0].label, cols[5]);
                QVERIFY(std::abs(b.width * 22.0 / 50.0 - b.height) <= 1.0);
                const cv::Rect tight(
                    cols[6].toInt(), cols[7].toInt(), cols[8].toInt(), cols[9].toInt());
                QVERIFY(tight.x >= b.x - 1 && tight.br().x <= b.br().x + 1);
                const double fraction = cols[18].toDouble();
                QVERIFY(fraction >= 0.0 && fraction <= 1.0);
                const bool cut = (b & cv::Rect(0, 0, 640, 480)) != b;
                QCOMPARE(image.boxes[0].ignore, cut || fraction < kMinVisibleFraction);
                ++boxes;
            } else {
                QVERIFY(image.boxes.empty());
            }
        }
        QVERIFY(boxes >= 6);
        // Nothing half-written is left behind.
        QVERIFY(QDir(QDir(out).filePath(QStringLiteral("images")))
                    .entryList({QStringLiteral("*.part*")}, QDir::Files)
                    .isEmpty());
    }

    void onlyTheViewClassesAsked()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("side"));
        const test::ProcessRun r = cli(
            {QStringLiteral("render"), QStringLiteral("--out"), out, QStringLiteral("--count"),
                QStringLiteral("12"), QStringLiteral("--seed"), QStringLiteral("9"),
                QStringLiteral("--view-classes"), QStringLiteral("side_extreme,fb_extreme")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QStringList truth = lines(QDir(out).filePath(QStringLiteral("truth.csv")));
        QCOMPARE(truth.size(), 13);
        QSet<QString> seen;
        for (int i = 1; i < truth.size(); ++i) {
            const QString viewClass = truth[i].split(QLatin1Char(','))[5];
            QVERIFY2(viewClass == QLatin1String("side_extreme")
                    || viewClass == QLatin1String("fb_extreme"),
                qPrintable(truth[i]));
            seen.insert(viewClass);
        }
        QCOMPARE(seen.size(), 2);
        const test::ProcessRun bad = cli({QStringLiteral("render"), QStringLiteral("--out"), out,
            QStringLiteral("--count"), QStringLiteral("2"), QStringLiteral("--seed"),
            QStringLiteral("9"), QStringLiteral("--view-classes"), QStringLiteral("sideways")});
        QCOMPARE(bad.exitCode, 2);
        QVERIFY(bad.err.contains(QStringLiteral("'sideways'")));
    }

    void sameSeedSameFiles()
    {
        QTemporaryDir dir;
        for (const char* name : {"a", "b"}) {
            QVERIFY(cli({QStringLiteral("render"), QStringLiteral("--out"),
                            dir.filePath(QString::fromLatin1(name)), QStringLiteral("--count"),
                            QStringLiteral("3"), QStringLiteral("--seed"), QStringLiteral("9")})
                        .exitCode
                == 0);
        }
        for (const char* f : {"truth.csv", "dataset.xml", "images/000002.png"}) {
            const QString file = QString::fromLatin1(f);
            QCOMPARE(bytes(dir.filePath(QStringLiteral("a/") + file)),
                bytes(dir.filePath(QStringLiteral("b/") + file)));
        }
    }

    void sequenceOfADrive()
    {
        QTemporaryDir dir;
        const test::ProcessRun r = cli({QStringLiteral("render"), QStringLiteral("--out"),
            dir.path(), QStringLiteral("--count"), QStringLiteral("30"), QStringLiteral("--seed"),
            QStringLiteral("2"), QStringLiteral("--sequence"), QStringLiteral("--trajectory"),
            QStringLiteral("line")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QStringList truth = lines(dir.filePath(QStringLiteral("truth.csv")));
        QCOMPARE(truth.size(), 31);
        // Driving straight away from a still follower at 0.2 m/s and 15 fps: the distance
        // grows by 1.33 cm a frame and the leader stays visible, back to the camera.
        const double d0 = truth[1].split(QLatin1Char(','))[2].toDouble();
        const double d29 = truth[30].split(QLatin1Char(','))[2].toDouble();
        QVERIFY(std::fabs(d0 - 160.0) < 0.01);
        QVERIFY(std::fabs(d29 - (160.0 + 29 * 20.0 / 15.0)) < 0.5);
        for (int i = 1; i <= 30; ++i) {
            const QStringList cols = truth[i].split(QLatin1Char(','));
            QCOMPARE(cols[1], QStringLiteral("1"));
            QCOMPARE(cols[5], QStringLiteral("fb_extreme"));
        }
    }

    void lightLevelsRenderAsAsked()
    {
        // The same seed in every light: the same poses, the light alone changes.
        QTemporaryDir dir;
        const int count = 10;
        const auto render = [&](const QString& name, const QStringList& light) {
            const QString out = dir.filePath(name);
            const test::ProcessRun r
                = cli(QStringList{QStringLiteral("render"), QStringLiteral("--out"), out,
                          QStringLiteral("--count"), QString::number(count),
                          QStringLiteral("--seed"), QStringLiteral("31")}
                    + light);
            return r.exitCode == 0 ? out : QString();
        };
        const QString normal = render(QStringLiteral("normal"), {});
        const QString dim
            = render(QStringLiteral("dim"), {QStringLiteral("--light"), QStringLiteral("dim")});
        const QString bright = render(
            QStringLiteral("bright"), {QStringLiteral("--light"), QStringLiteral("bright")});
        const QString backlit = render(
            QStringLiteral("backlit"), {QStringLiteral("--light"), QStringLiteral("backlit")});
        const QString level = render(
            QStringLiteral("level"), {QStringLiteral("--light-level"), QStringLiteral("0.6")});
        const QString mixed = render(QStringLiteral("mixed"),
            {QStringLiteral("--light"), QStringLiteral("mixed"), QStringLiteral("--count"),
                QStringLiteral("24")});
        for (const QString& out : {normal, dim, bright, backlit, level, mixed}) {
            QVERIFY(!out.isEmpty());
        }
        const QStringList t0 = lines(QDir(normal).filePath(QStringLiteral("truth.csv")));
        const auto column = [](const QString& row, int i) { return row.split(u',')[i]; };
        const auto meanGrey = [](const QString& out, int i, const cv::Rect& inside = {}) {
            const cv::Mat grey = cv::imread(
                QFile::encodeName(
                    QDir(out).filePath(
                        QStringLiteral("images/%1.png").arg(i, 6, 10, QLatin1Char('0'))))
                    .toStdString(),
                cv::IMREAD_GRAYSCALE);
            return cv::mean(inside.empty() ? grey : grey(inside))[0];
        };
        const auto truthOf = [](const QString& out) {
            return lines(QDir(out).filePath(QStringLiteral("truth.csv")));
        };
        const QStringList tDim = truthOf(dim);
        const QStringList tBright = truthOf(bright);
        const QStringList tBacklit = truthOf(backlit);
        const QStringList tLevel = truthOf(level);
        for (int i = 0; i < count; ++i) {
            const QString row = t0[i + 1];
            QCOMPARE(column(row, 19), QStringLiteral("normal"));
            QCOMPARE(column(row, 20), QStringLiteral("1.00"));
            for (const auto& [truth, name, lvl] :
                std::vector<std::tuple<const QStringList*, QString, QString>>{
                    {&tDim, QStringLiteral("dim"), QStringLiteral("0.35")},
                    {&tBright, QStringLiteral("bright"), QStringLiteral("1.80")},
                    {&tBacklit, QStringLiteral("backlit"), QStringLiteral("1.00")},
                    {&tLevel, QStringLiteral("normal"), QStringLiteral("0.60")}}) {
                const QString other = (*truth)[i + 1];
                // Pose, view class and window box as in normal light.
                for (int c : {1, 2, 3, 4, 5, 14, 15, 16, 17}) {
                    QCOMPARE(column(other, c), column(row, c));
                }
                QCOMPARE(column(other, 19), name);
                QCOMPARE(column(other, 20), lvl);
            }
            const double n = meanGrey(normal, i);
            QVERIFY2(meanGrey(dim, i) < 0.7 * n, qPrintable(QString::number(i)));
            QVERIFY2(meanGrey(level, i) < meanGrey(normal, i), qPrintable(QString::number(i)));
            QVERIFY2(meanGrey(bright, i) > 1.15 * n, qPrintable(QString::number(i)));
        }
        // Backlit: the leader 1.6 m ahead, its back to the camera and to the low sun behind it,
        // dark against the glowing walls (the inner half of its box, against the frame).
        const QString aheadNormal = render(QStringLiteral("ahead-normal"),
            {QStringLiteral("--sequence"), QStringLiteral("--count"), QStringLiteral("1")});
        const QString aheadBacklit = render(QStringLiteral("ahead-backlit"),
            {QStringLiteral("--sequence"), QStringLiteral("--count"), QStringLiteral("1"),
                QStringLiteral("--light"), QStringLiteral("backlit")});
        QVERIFY(!aheadNormal.isEmpty() && !aheadBacklit.isEmpty());
        const QString ahead = lines(QDir(aheadNormal).filePath(QStringLiteral("truth.csv")))[1];
        QCOMPARE(column(ahead, 1), QStringLiteral("1"));
        const cv::Rect box(column(ahead, 6).toInt(), column(ahead, 7).toInt(),
            column(ahead, 8).toInt(), column(ahead, 9).toInt());
        const cv::Rect inner(
            box.x + box.width / 4, box.y + box.height / 4, box.width / 2, box.height / 2);
        const double normalContrast = meanGrey(aheadNormal, 0, inner) / meanGrey(aheadNormal, 0);
        const double backlitContrast = meanGrey(aheadBacklit, 0, inner) / meanGrey(aheadBacklit, 0);
        QVERIFY2(backlitContrast < 0.7 * normalContrast,
            qPrintable(QStringLiteral("%1 %2").arg(backlitContrast).arg(normalContrast)));
        // Mixed: every frame one of the four.
        QSet<QString> seen;
        const QStringList tm = lines(QDir(mixed).filePath(QStringLiteral("truth.csv")));
        QCOMPARE(tm.size(), 25);
        for (int i = 1; i < tm.size(); ++i) {
            seen.insert(column(tm[i], 19));
        }
        QVERIFY2(seen.size() >= 3, qPrintable(QStringList(seen.values()).join(u' ')));
        QVERIFY(!seen.contains(QStringLiteral("mixed")));

        // evaluate counts a mixed set per light, after the lines it always prints.
        const test::ProcessRun e = cli({QStringLiteral("evaluate"), QStringLiteral("--cascade"),
            QStringLiteral(TANDEM_CASCADES_DIR "/wifi_all.xml"), QStringLiteral("--data"), mixed});
        QVERIFY2(e.exitCode == 0, qPrintable(e.err));
        const QStringList out = e.out.trimmed().split(u'\n');
        QVERIFY(out[0].startsWith(QStringLiteral("frames=24 leaders=")));
        QCOMPARE(out.size(), 1 + int(seen.size()));
        static const QRegularExpression perLight(QStringLiteral(
            "^light=(normal|dim|bright|backlit) frames=(\\d+) leaders=(\\d+) "
            "found=(\\d+) found_percent=[0-9.]+ false_positives_per_frame=[0-9.]+$"));
        int frames = 0;
        for (int i = 1; i < out.size(); ++i) {
            const auto m = perLight.match(out[i]);
            QVERIFY2(m.hasMatch(), qPrintable(out[i]));
            frames += m.captured(2).toInt();
        }
        QCOMPARE(frames, 24);

        // A light the evaluation does not know is named by file and line.
        QStringList rows = tm;
        QStringList third = rows[2].split(u',');
        third[19] = QStringLiteral("dusk");
        rows[2] = third.join(u',');
        QFile truth(QDir(mixed).filePath(QStringLiteral("truth.csv")));
        QVERIFY(truth.open(QIODevice::WriteOnly | QIODevice::Truncate));
        truth.write((rows.join(u'\n') + u'\n').toUtf8());
        truth.close();
        const test::ProcessRun bad = cli({QStringLiteral("evaluate"), QStringLiteral("--cascade"),
            QStringLiteral(TANDEM_CASCADES_DIR "/wifi_all.xml"), QStringLiteral("--data"), mixed});
        QVERIFY(bad.exitCode != 0 && !bad.crashed);
        QVERIFY2(bad.err.contains(QStringLiteral("truth.csv:3: light 'dusk' is not normal, dim, "
                                                 "bright or backlit")),
            qPrintable(bad.err));
    }

    void autoGainFindsTheDimLeaders()
    {
        // The README's dim set (Light and shadows): Wifi_All finds 54 of its 77 leaders, 69
        // with the frames brightened by the automatic gain.
        QTemporaryDir dir;
        const QString dim = dir.filePath(QStringLiteral("dim"));
        const test::ProcessRun r = cli({QStringLiteral("render"), QStringLiteral("--out"), dim,
            QStringLiteral("--count"), QStringLiteral("300"), QStringLiteral("--seed"),
            QStringLiteral("9100"), QStringLiteral("--leader-free"), QStringLiteral("0.2"),
            QStringLiteral("--light"), QStringLiteral("dim")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const auto found = [&](const QStringList& extra) {
            const test::ProcessRun e
                = cli(QStringList{QStringLiteral("evaluate"), QStringLiteral("--cascade"),
                          QStringLiteral(TANDEM_CASCADES_DIR "/wifi_all.xml"),
                          QStringLiteral("--data"), dim}
                    + extra);
            static const QRegularExpression line(
                QStringLiteral("^frames=300 leaders=(\\d+) found=(\\d+) .*"
                               "false_positives_per_frame=([0-9.]+)"));
            const auto m = line.match(e.out.trimmed().split(u'\n').value(0));
            return m.hasMatch() ? std::optional<std::array<double, 3>>({m.captured(1).toDouble(),
                       m.captured(2).toDouble(), m.captured(3).toDouble()})
                                : std::nullopt;
        };
        const auto plain = found({});
        const auto gained = found({QStringLiteral("--auto-gain")});
        QVERIFY(plain && gained);
        QCOMPARE((*plain)[0], 77.0);
        qInfo("dim leaders found: %.0f, with the gain %.0f (FP/frame %.3f)", (*plain)[1],
            (*gained)[1], (*gained)[2]);
        QVERIFY2((*gained)[1] >= (*plain)[1] + 10, "the gain finds 10 dim leaders more");
        QVERIFY2((*gained)[1] >= 66, "measured 69 of 77");
        QVERIFY((*gained)[2] < 0.05);
    }

    void badOptions_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("mention");
        const QString r = QStringLiteral("render");
        const QString o = QStringLiteral("--out");
        const QString c = QStringLiteral("--count");
        const QString s = QStringLiteral("--seed");
        const QString dir = QDir::tempPath() + QStringLiteral("/tandem-render-bad");
        QTest::newRow("no out") << QStringList{r, c, QStringLiteral("3"), s, QStringLiteral("1")}
                                << QStringLiteral("--out");
        QTest::newRow("zero count") << QStringList{r, o, dir, c, QStringLiteral("0"), s,
            QStringLiteral("1")} << QStringLiteral("--count");
        QTest::newRow("bad fraction") << QStringList{r, o, dir, c, QStringLiteral("2"), s,
            QStringLiteral("1"), QStringLiteral("--leader-free"), QStringLiteral("1.5")}
                                      << QStringLiteral("--leader-free");
        QTest::newRow("bad trajectory") << QStringList{r, o, dir, c, QStringLiteral("2"), s,
            QStringLiteral("1"), QStringLiteral("--sequence"), QStringLiteral("--trajectory"),
            QStringLiteral("spiral")} << QStringLiteral("spiral");
        QTest::newRow("trajectory without sequence") << QStringList{r, o, dir, c,
            QStringLiteral("2"), s, QStringLiteral("1"), QStringLiteral("--trajectory"),
            QStringLiteral("line")} << QStringLiteral("--sequence");
        QTest::newRow("missing backgrounds")
            << QStringList{r, o, dir, c, QStringLiteral("2"), s, QStringLiteral("1"),
                   QStringLiteral("--backgrounds"), QStringLiteral("/nonexistent/photos")}
            << QStringLiteral("/nonexistent/photos");
        QTest::newRow("bad light") << QStringList{r, o, dir, c, QStringLiteral("2"), s,
            QStringLiteral("1"), QStringLiteral("--light"), QStringLiteral("dusk")}
                                   << QStringLiteral("dusk");
        QTest::newRow("bad light level") << QStringList{r, o, dir, c, QStringLiteral("2"), s,
            QStringLiteral("1"), QStringLiteral("--light-level"), QStringLiteral("0")}
                                         << QStringLiteral("--light-level");
        QTest::newRow("unwritable out") << QStringList{r, o, QStringLiteral("/proc/tandem"), c,
            QStringLiteral("2"), s, QStringLiteral("1")}
                                        << QStringLiteral("/proc/tandem");
    }
    void badOptions()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, mention);
        const QString problem = test::refusalProblem(cli(args), mention);
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
    }

    void imglabRoundTripAndErrors()
    {
        QTemporaryDir dir;
        ImglabDataset d;
        d.name = QStringLiteral("n & <m>");
        ImglabBox box;
        box.rect = cv::Rect(3, 4, 50, 22);
        box.label = QStringLiteral("side");
        box.ignore = true;
        box.parts.push_back({QStringLiteral("hub"), {10, 12}});
        d.images.push_back({QStringLiteral("images/a b.png"), {box}});
        d.images.push_back({QStringLiteral("images/empty.png"), {}});
        QString error;
        const QString path = dir.filePath(QStringLiteral("d.xml"));
        QVERIFY2(d.save(path, &error), qPrintable(error));
        const auto back = ImglabDataset::load(path, &error);
        QVERIFY2(back, qPrintable(error));
        QCOMPARE(back->name, d.name);
        QCOMPARE(int(back->images.size()), 2);
        QCOMPARE(back->images[0].file, QStringLiteral("images/a b.png"));
        QCOMPARE(back->images[0].boxes[0].rect, box.rect);
        QCOMPARE(back->images[0].boxes[0].label, QStringLiteral("side"));
        QVERIFY(back->images[0].boxes[0].ignore);
        QCOMPARE(back->images[0].boxes[0].parts[0].position, cv::Point(10, 12));
        QCOMPARE(ImglabDataset::resolve(path, QStringLiteral("images/x.png")),
            dir.filePath(QStringLiteral("images/x.png")));

        QFile bad(dir.filePath(QStringLiteral("bad.xml")));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write("<dataset>\n<images>\n<image file='a.png'>\n<box top='x' left='1' width='2' "
                  "height='3'/>\n</image></images></dataset>\n");
        bad.close();
        QVERIFY(!ImglabDataset::load(bad.fileName(), &error));
        QVERIFY2(error.contains(bad.fileName() + QStringLiteral(":4:")), qPrintable(error));
    }
};

QTEST_APPLESS_MAIN(TestRenderCli)
#include "testrendercli.moc"
