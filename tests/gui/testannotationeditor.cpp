#include <cstdio>

#include <opencv2/imgcodecs.hpp>

#include <QApplication>
#include <QFile>
#include <QFileInfo>
#include <QListView>
#include <QProcess>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <QWheelEvent>

#include "annotation/datasetdocument.h"
#include "annotation/imglabdataset.h"
#include "annotationeditor.h"
#include "annotationview.h"
#include "datasetimagemodel.h"
#include "detection/detector.h"
#include "detection/viewclass.h"
#include "evaluation/cascadeevaluation.h"
#include "framecache.h"
#include "mainwindow.h"
#include "sim/datasetrenderer.h"
#include "testsupport.h"

using namespace tandem;

namespace {

/** The child mode's variable: the dataset to edit before the parent kills the process. */
constexpr char kChildVariable[] = "TANDEM_ANNOTATE_CHILD";

/**
 * A rendered drive of @p count frames in @p dir: `dataset.xml` (the renderer's truth boxes)
 * and `edit.xml`, the same images with the boxes of only the frames in @p keep.
 */
QString renderFrames(const QString& dir, int count, const std::vector<int>& keep = {})
{
    RenderDatasetOptions o;
    o.outDir = dir;
    o.count = count;
    o.sequence = true;
    o.seed = 7;
    QString error;
    if (!renderDataset(o, &error)) {
        qWarning("%s", qPrintable(error));
        return {};
    }
    auto dataset = ImglabDataset::load(dir + QStringLiteral("/dataset.xml"), &error);
    if (!dataset) {
        qWarning("%s", qPrintable(error));
        return {};
    }
    for (int i = 0; i < int(dataset->images.size()); ++i) {
        if (std::find(keep.begin(), keep.end(), i) == keep.end()) {
            dataset->images[size_t(i)].boxes.clear();
        }
    }
    const QString edit = dir + QStringLiteral("/edit.xml");
    if (!dataset->save(edit, &error)) {
        qWarning("%s", qPrintable(error));
        return {};
    }
    return edit;
}

std::vector<ImglabBox> boxesOnDisk(const QString& path, int index)
{
    QString error;
    const auto d = ImglabDataset::load(path, &error);
    if (!d) {
        qWarning("%s", qPrintable(error));
        return {};
    }
    return d->images[size_t(index)].boxes;
}

/** Shift+drag on the view from image point @p from to @p to. */
void drawBox(AnnotationView* view, QPointF from, QPointF to)
{
    const QPoint a = view->imageToWidget(from).toPoint();
    const QPoint b = view->imageToWidget(to).toPoint();
    QTest::mousePress(view, Qt::LeftButton, Qt::ShiftModifier, a);
    QTest::mouseMove(view, (a + b) / 2);
    QTest::mouseMove(view, b);
    QTest::mouseRelease(view, Qt::LeftButton, Qt::ShiftModifier, b);
}

/** A plain drag (no Shift) from image point @p from to @p to. */
void drag(AnnotationView* view, QPointF from, QPointF to)
{
    const QPoint a = view->imageToWidget(from).toPoint();
    const QPoint b = view->imageToWidget(to).toPoint();
    QTest::mousePress(view, Qt::LeftButton, Qt::NoModifier, a);
    QTest::mouseMove(view, (a + b) / 2);
    QTest::mouseMove(view, b);
    QTest::mouseRelease(view, Qt::LeftButton, Qt::NoModifier, b);
}

/** @p rect within @p tolerance image pixels of (x, y, w, h) on every side. */
bool near(const cv::Rect& rect, int x, int y, int w, int h, int tolerance = 2)
{
    return std::abs(rect.x - x) <= tolerance && std::abs(rect.y - y) <= tolerance
        && std::abs(rect.x + rect.width - (x + w)) <= tolerance
        && std::abs(rect.y + rect.height - (y + h)) <= tolerance;
}

QString describe(const cv::Rect& r)
{
    return QStringLiteral("%1x%2 at (%3, %4)").arg(r.width).arg(r.height).arg(r.x).arg(r.y);
}

/** A window in the editor on @p path, shown, active, its first frame read. */
struct Session
{
    MainWindow window;
    AnnotationEditor* editor = nullptr;
    AnnotationView* view = nullptr;

    bool open(const QString& path)
    {
        window.resize(1280, 800);
        window.show();
        if (!QTest::qWaitForWindowActive(&window)) {
            return false;
        }
        editor = window.annotationEditor();
        view = editor->view();
        if (!window.openDataset(path) || !window.isAnnotating()) {
            return false;
        }
        view->setFocus();
        return QTest::qWaitFor([&] { return !view->image().isNull(); }, 10000);
    }
};

/** The child mode: opens the dataset, draws a box, says so once the journal holds it, waits. */
int runChild(const QString& path)
{
    Session s;
    if (!s.open(path)) {
        std::fprintf(stderr, "child: cannot open %s\n", qPrintable(path));
        return 3;
    }
    drawBox(s.view, QPointF(120, 200), QPointF(220, 244));
    const QString journal = path + QStringLiteral(".journal");
    if (!QTest::qWaitFor([&] { return QFileInfo(journal).size() > 0; }, 10000)) {
        std::fprintf(stderr, "child: no journal\n");
        return 4;
    }
    std::printf("EDITED %d\n", int(s.editor->document()->image(0).boxes.size()));
    std::fflush(stdout);
    return QApplication::exec(); // until killed
}

} // namespace

class TestAnnotationEditor : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void drawUndoRedoSave()
    {
        QTemporaryDir dir;
        const QString path = renderFrames(dir.path(), 4);
        QVERIFY(!path.isEmpty());
        Session s;
        QVERIFY(s.open(path));
        QCOMPARE(s.editor->model()->rowCount(), 4);
        QVERIFY(!s.window.isWindowModified());

        drawBox(s.view, QPointF(100, 100), QPointF(200, 144));
        DatasetDocument* doc = s.editor->document();
        QCOMPARE(int(doc->image(0).boxes.size()), 1);
        QVERIFY2(near(doc->image(0).boxes[0].rect, 100, 100, 100, 44),
            qPrintable(describe(doc->image(0).boxes[0].rect)));
        QCOMPARE(s.view->boxes().size(), size_t(1));
        QCOMPARE(s.editor->model()
                     ->data(s.editor->model()->index(0), DatasetImageModel::BoxCountRole)
                     .toInt(),
            1);
        QVERIFY(s.window.isWindowModified());
        QVERIFY(s.window.windowTitle().startsWith(QStringLiteral("edit.xml")));

        QTest::keyClick(s.view, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(int(doc->image(0).boxes.size()), 0);
        QTest::keyClick(s.view, Qt::Key_Y, Qt::ControlModifier);
        QCOMPARE(int(doc->image(0).boxes.size()), 1);
        QTest::keyClick(s.view, Qt::Key_Z, Qt::ControlModifier);
        QTest::keyClick(s.view, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QCOMPARE(int(doc->image(0).boxes.size()), 1);

        QTest::keyClick(s.view, Qt::Key_S, Qt::ControlModifier);
        QVERIFY(!doc->isModified());
        QVERIFY(!s.window.isWindowModified());
        QVERIFY(!QFileInfo::exists(path + QStringLiteral(".journal")));
        const auto saved = boxesOnDisk(path, 0);
        QCOMPARE(int(saved.size()), 1);
        QVERIFY2(near(saved[0].rect, 100, 100, 100, 44), qPrintable(describe(saved[0].rect)));
        QVERIFY(saved[0].label.isEmpty());
        QVERIFY(!saved[0].ignore);
    }

    void deleteIgnoreLabelMoveResize()
    {
        QTemporaryDir dir;
        const QString path = renderFrames(dir.path(), 3);
        Session s;
        QVERIFY(s.open(path));
        DatasetDocument* doc = s.editor->document();
        s.editor->setLabel(datasetLabel(int(ViewClass::Side)));
        drawBox(s.view, QPointF(50, 60), QPointF(150, 104));
        QCOMPARE(doc->image(0).boxes.at(0).label, QStringLiteral("side"));
        QCOMPARE(s.view->selected(), 0);

        QTest::keyClick(s.view, Qt::Key_I);
        QVERIFY(doc->image(0).boxes.at(0).ignore);
        QTest::keyClick(s.view, Qt::Key_I);
        QVERIFY(!doc->image(0).boxes.at(0).ignore);
        QTest::keyClick(s.view, Qt::Key_I);

        s.editor->setLabel(QStringLiteral("front_back"));
        QCOMPARE(doc->image(0).boxes.at(0).label, QStringLiteral("front_back"));
        s.editor->setLabel(QStringLiteral("my own label"));
        QCOMPARE(doc->image(0).boxes.at(0).label, QStringLiteral("my own label"));

        // A drag inside the box moves it; a drag of its bottom-right handle resizes it.
        drag(s.view, QPointF(100, 80), QPointF(130, 90));
        QVERIFY2(near(doc->image(0).boxes.at(0).rect, 80, 70, 100, 44),
            qPrintable(describe(doc->image(0).boxes.at(0).rect)));
        drag(s.view, QPointF(180, 114), QPointF(230, 134));
        QVERIFY2(near(doc->image(0).boxes.at(0).rect, 80, 70, 150, 64),
            qPrintable(describe(doc->image(0).boxes.at(0).rect)));
        // With the aspect lock, the resized box keeps the cascades' 50:22.
        const cv::Rect resized = doc->image(0).boxes.at(0).rect;
        QTest::keyClick(s.view, Qt::Key_A);
        QVERIFY(s.view->isAspectLocked());
        drag(s.view, QPointF(resized.br().x, resized.br().y), QPointF(300, 150));
        const cv::Rect locked = doc->image(0).boxes.at(0).rect;
        QVERIFY2(std::abs(double(locked.width) / locked.height - 50.0 / 22.0) < 0.05,
            qPrintable(describe(locked)));
        QCOMPARE(locked.tl(), resized.tl()); // the corner opposite the handle stays
        QVERIFY(locked.width > resized.width);
        // A box drawn with the lock too.
        drawBox(s.view, QPointF(300, 300), QPointF(400, 310));
        const cv::Rect drawn = doc->image(0).boxes.at(1).rect;
        QVERIFY2(near(drawn, 300, 300, 100, 44), qPrintable(describe(drawn)));

        QTest::keyClick(s.view, Qt::Key_Delete);
        QCOMPARE(int(doc->image(0).boxes.size()), 1);
        QCOMPARE(s.editor->undoStack()->undoText(), QStringLiteral("Delete box"));
        // Every edit one step back: delete, draw, resize, resize, move, label, label, ignore...
        const int steps = s.editor->undoStack()->count();
        QCOMPARE(steps, 11);
        for (int i = 0; i < steps; ++i) {
            QTest::keyClick(s.view, Qt::Key_Z, Qt::ControlModifier);
        }
        QVERIFY(doc->image(0).boxes.empty());
        // All redone, the file holds the last state once saved.
        for (int i = 0; i < steps; ++i) {
            QTest::keyClick(s.view, Qt::Key_Y, Qt::ControlModifier);
        }
        QVERIFY(s.editor->save());
        const auto saved = boxesOnDisk(path, 0);
        QCOMPARE(int(saved.size()), 1);
        QCOMPARE(saved[0].label, QStringLiteral("my own label"));
        QVERIFY(saved[0].ignore);
        QCOMPARE(saved[0].rect, locked);
    }

    void navigationCopyAndUndoAcrossImages()
    {
        QTemporaryDir dir;
        const QString path = renderFrames(dir.path(), 5);
        Session s;
        QVERIFY(s.open(path));
        DatasetDocument* doc = s.editor->document();
        QCOMPARE(s.editor->currentIndex(), 0);
        QTest::keyClick(s.view, Qt::Key_Down);
        QCOMPARE(s.editor->currentIndex(), 1);
        QTest::keyClick(s.view, Qt::Key_S);
        QCOMPARE(s.editor->currentIndex(), 2);
        QTest::keyClick(s.view, Qt::Key_W);
        QCOMPARE(s.editor->currentIndex(), 1);
        QTest::keyClick(s.view, Qt::Key_Up);
        QCOMPARE(s.editor->currentIndex(), 0);
        QTest::keyClick(s.view, Qt::Key_Up);
        QCOMPARE(s.editor->currentIndex(), 0);
        QCOMPARE(s.editor->imageList()->currentIndex().row(), 0);
        // The frame shown is the one read for that image.
        QTest::keyClick(s.view, Qt::Key_Down);
        QTest::keyClick(s.view, Qt::Key_Down);
        QTRY_VERIFY(!s.view->image().isNull());
        const QImage expected(doc->imagePath(2));
        QCOMPARE(s.view->image().convertToFormat(QImage::Format_RGB32),
            expected.convertToFormat(QImage::Format_RGB32));
        QCOMPARE(s.editor->imageList()->currentIndex().row(), 2);

        // Copy to the next frame: frame 3 gets frame 2's boxes, and shows.
        drawBox(s.view, QPointF(10, 10), QPointF(110, 54));
        QTest::keyClick(s.view, Qt::Key_C);
        QCOMPARE(s.editor->currentIndex(), 3);
        QCOMPARE(int(doc->image(3).boxes.size()), 1);
        QCOMPARE(doc->image(3).boxes[0].rect, doc->image(2).boxes[0].rect);
        // An undo of an edit of another image goes back to that image.
        QTest::keyClick(s.view, Qt::Key_Down);
        QCOMPARE(s.editor->currentIndex(), 4);
        QTest::keyClick(s.view, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(s.editor->currentIndex(), 3);
        QVERIFY(doc->image(3).boxes.empty());
        QTest::keyClick(s.view, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(s.editor->currentIndex(), 2);
        QVERIFY(doc->image(2).boxes.empty());
        QTest::keyClick(s.view, Qt::Key_Y, Qt::ControlModifier);
        QTest::keyClick(s.view, Qt::Key_Y, Qt::ControlModifier);
        QCOMPARE(s.editor->currentIndex(), 3);
        QCOMPARE(int(doc->image(3).boxes.size()), 1);

        // A click on the list shows that image.
        QListView* list = s.editor->imageList();
        const QRect row = list->visualRect(s.editor->model()->index(1));
        QTest::mouseClick(list->viewport(), Qt::LeftButton, Qt::NoModifier, row.center());
        QCOMPARE(s.editor->currentIndex(), 1);
    }

    void trackerProposalsAcceptedAndRejected()
    {
        QTemporaryDir dir;
        const int frames = 10;
        const QString path = renderFrames(dir.path(), frames, {0});
        const QString truthPath = dir.filePath(QStringLiteral("dataset.xml"));
        Session s;
        QVERIFY(s.open(path));
        DatasetDocument* doc = s.editor->document();
        QCOMPARE(int(doc->image(0).boxes.size()), 1);
        QSignalSpy ready(s.editor, &AnnotationEditor::proposalsReady);
        s.editor->setPropagationFrames(frames - 1);
        QTest::keyClick(s.view, Qt::Key_T);
        QVERIFY(ready.wait(60000));
        QVERIFY2(s.editor->statusText().contains(QStringLiteral("proposed")),
            qPrintable(s.editor->statusText()));
        int overlapping = 0;
        int truths = 0;
        for (int i = 1; i < frames; ++i) {
            const auto truth = boxesOnDisk(truthPath, i);
            if (truth.empty() || truth[0].ignore) {
                continue;
            }
            ++truths;
            const auto p = s.editor->proposals(i);
            if (!p.empty() && intersectionOverUnion(p[0].rect, truth[0].rect) >= 0.5) {
                ++overlapping;
            }
        }
        QVERIFY(truths >= 6);
        QVERIFY2(overlapping == truths,
            qPrintable(QStringLiteral("%1 of %2").arg(overlapping).arg(truths)));
        // The first frame with a proposal shows: Enter makes it a box with the tracked label,
        // Backspace drops the next one; each moves on to the next frame with a proposal.
        QCOMPARE(s.editor->currentIndex(), 1);
        QCOMPARE(int(s.view->proposals().size()), 1);
        const cv::Rect proposed = s.view->proposals()[0].rect;
        QTest::keyClick(s.view, Qt::Key_Return);
        QCOMPARE(int(doc->image(1).boxes.size()), 1);
        QCOMPARE(doc->image(1).boxes[0].rect, proposed);
        QCOMPARE(doc->image(1).boxes[0].label, doc->image(0).boxes[0].label);
        QCOMPARE(s.editor->currentIndex(), 2);
        QTest::keyClick(s.view, Qt::Key_Backspace);
        QVERIFY(doc->image(2).boxes.empty());
        QVERIFY(s.editor->proposals(2).empty());
        QCOMPARE(s.editor->currentIndex(), 3);
        QCOMPARE(s.editor->undoStack()->undoText(), QStringLiteral("Accept proposal"));
    }

    void detectionsAsProposals()
    {
        QTemporaryDir dir;
        const QString path = renderFrames(dir.path(), 4);
        const QStringList cascades = test::shippedCascades();
        Session s;
        QVERIFY(s.open(path));
        QVERIFY(s.window.setCascades(cascades));
        // The window's detector on the same frame, as one acquisition, decides this window.
        CascadeBank bank;
        bank.load(cascades);
        SearchOptions search = s.window.searchOptions();
        search.tracking = false;
        Detector reference(std::move(bank), search, s.window.decisionOptions());
        const FrameDetection d
            = reference.detect(cv::imread(s.editor->document()->imagePath(0).toStdString()));
        QVERIFY2(d.decision.hit, "the shipped cascades miss the first rendered frame");
        QSignalSpy ready(s.editor, &AnnotationEditor::proposalsReady);
        QTest::keyClick(s.view, Qt::Key_D);
        QVERIFY(ready.wait(60000));
        const auto p = s.editor->proposals(0);
        QCOMPARE(int(p.size()), 1);
        QCOMPARE(p[0].rect, *d.decision.location);
        const auto truth = boxesOnDisk(dir.filePath(QStringLiteral("dataset.xml")), 0);
        QVERIFY(!truth.empty());
        QVERIFY(intersectionOverUnion(p[0].rect, truth[0].rect) >= 0.5);
        QCOMPARE(int(s.view->proposals().size()), 1);
    }

    void nextDisagreementHook()
    {
        QTemporaryDir dir;
        const QString path = renderFrames(dir.path(), 6);
        Session s;
        QVERIFY(s.open(path));
        QTest::keyClick(s.view, Qt::Key_N);
        QCOMPARE(s.editor->currentIndex(), 0);
        QVERIFY2(s.editor->statusText().contains(QStringLiteral("No evaluation")),
            qPrintable(s.editor->statusText()));
        s.editor->setNextErrorProvider(
            [](int from) -> std::optional<int> { return from + 3 < 6 ? from + 3 : -1; });
        QTest::keyClick(s.view, Qt::Key_N);
        QCOMPARE(s.editor->currentIndex(), 3);
        QTest::keyClick(s.view, Qt::Key_N);
        QCOMPARE(s.editor->currentIndex(), 3);
        QVERIFY(s.editor->statusText().contains(QStringLiteral("No frame after")));
        // The public slot the Evaluation dock opens frames with.
        s.editor->showImage(5);
        QCOMPARE(s.editor->currentIndex(), 5);
    }

    void closingWithUnsavedEditsSaves()
    {
        QTemporaryDir dir;
        const QString path = renderFrames(dir.path(), 2);
        {
            Session s;
            QVERIFY(s.open(path));
            drawBox(s.view, QPointF(20, 20), QPointF(120, 64));
            s.editor->setUnsavedAnswer(AnnotationEditor::Answer::Yes);
            QVERIFY(s.window.close());
        }
        QCOMPARE(int(boxesOnDisk(path, 0).size()), 1);
        {
            Session s;
            QVERIFY(s.open(path));
            QTest::keyClick(s.view, Qt::Key_Down);
            drawBox(s.view, QPointF(20, 20), QPointF(120, 64));
            s.editor->setUnsavedAnswer(AnnotationEditor::Answer::No);
            QVERIFY(s.window.close());
        }
        QVERIFY(boxesOnDisk(path, 1).empty());
        QVERIFY(!DatasetDocument::hasRecoverableJournal(path));
    }

    void killedMidEditRecoversTheJournal()
    {
        QTemporaryDir dir;
        const QString path = renderFrames(dir.path(), 3);
        QProcess child;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QString::fromLatin1(kChildVariable), path);
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        child.setProcessEnvironment(env);
        child.start(QCoreApplication::applicationFilePath(), {});
        QVERIFY(child.waitForStarted());
        QByteArray out;
        QVERIFY2(QTest::qWaitFor(
                     [&] {
                         child.waitForReadyRead(100);
                         out += child.readAllStandardOutput();
                         return out.contains("EDITED") || child.state() == QProcess::NotRunning;
                     },
                     60000),
            child.readAllStandardError().constData());
        QVERIFY2(out.contains("EDITED 1"), (out + child.readAllStandardError()).constData());
        child.kill(); // SIGKILL: nothing saved, nothing cleaned up
        QVERIFY(child.waitForFinished(10000));
        QCOMPARE(child.exitStatus(), QProcess::CrashExit);

        QVERIFY(boxesOnDisk(path, 0).empty()); // never saved
        QVERIFY(DatasetDocument::hasRecoverableJournal(path));
        Session s;
        s.window.annotationEditor()->setRecoverAnswer(AnnotationEditor::Answer::Yes);
        QVERIFY(s.open(path));
        DatasetDocument* doc = s.editor->document();
        QCOMPARE(int(doc->image(0).boxes.size()), 1);
        QVERIFY2(near(doc->image(0).boxes[0].rect, 120, 200, 100, 44),
            qPrintable(describe(doc->image(0).boxes[0].rect)));
        QVERIFY(doc->isModified());
        QVERIFY(s.window.isWindowModified());
        QVERIFY(s.editor->statusText().contains(QStringLiteral("Recovered")));
        QVERIFY(s.editor->save());
        QCOMPARE(int(boxesOnDisk(path, 0).size()), 1);
    }

    void recoveryDeclinedDropsTheJournal()
    {
        QTemporaryDir dir;
        const QString path = renderFrames(dir.path(), 2);
        {
            DatasetDocument doc;
            QString error;
            QVERIFY2(doc.open(path, &error), qPrintable(error));
            ImglabBox box;
            box.rect = cv::Rect(1, 2, 50, 22);
            QVERIFY(doc.setBoxes(1, {box}, &error));
        } // closed without saving, as a crash leaves it
        QVERIFY(DatasetDocument::hasRecoverableJournal(path));
        Session s;
        s.window.annotationEditor()->setRecoverAnswer(AnnotationEditor::Answer::No);
        QVERIFY(s.open(path));
        QVERIFY(s.editor->document()->image(1).boxes.empty());
        QVERIFY(!DatasetDocument::hasRecoverableJournal(path));
    }

    void viewZoomsAboutTheCursorAndPans()
    {
        AnnotationView view;
        view.resize(800, 600);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        view.setImage(QImage(test::opencvData(QStringLiteral("messi5.jpg"))));
        QVERIFY(view.isFit());
        const double fit = view.scale();
        const QPointF at(300, 200);
        const QPointF under = view.widgetToImage(at);
        QWheelEvent wheel(at, view.mapToGlobal(at), QPoint(), QPoint(0, 240), Qt::NoButton,
            Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(&view, &wheel);
        QVERIFY(!view.isFit());
        const double zoomed = view.scale();
        QVERIFY(std::abs(zoomed / fit - 1.25 * 1.25) < 1e-6); // two notches
        const QPointF still = view.imageToWidget(under);
        QVERIFY(std::abs(still.x() - at.x()) < 0.5 && std::abs(still.y() - at.y()) < 0.5);
        // A drag where no box is pans: the image point under the press follows the mouse.
        QTest::mousePress(&view, Qt::LeftButton, Qt::NoModifier, QPoint(400, 300));
        const QPointF grabbed = view.widgetToImage(QPointF(400, 300));
        QTest::mouseMove(&view, QPoint(430, 320));
        QTest::mouseRelease(&view, Qt::LeftButton, Qt::NoModifier, QPoint(430, 320));
        const QPointF moved = view.imageToWidget(grabbed);
        QVERIFY2(std::abs(moved.x() - 430) < 1 && std::abs(moved.y() - 320) < 1,
            qPrintable(QStringLiteral("%1, %2").arg(moved.x()).arg(moved.y())));
        QCOMPARE(view.scale(), zoomed);
        QVERIFY(view.boxes().empty()); // a plain drag draws nothing
        QTest::keyClick(&view, Qt::Key_0);
        QVERIFY(view.isFit());
    }

    void scrollingReadsNoFrames()
    {
        // 3000 images (the same four frames over and over): the list scrolled end to end
        // reads only the frames shown and the few around them.
        QTemporaryDir dir;
        const QString base = renderFrames(dir.path(), 4);
        QString error;
        auto dataset = ImglabDataset::load(base, &error);
        QVERIFY2(dataset, qPrintable(error));
        const std::vector<ImglabImage> four = dataset->images;
        dataset->images.clear();
        for (int i = 0; i < 3000; ++i) {
            dataset->images.push_back(four[size_t(i % 4)]);
        }
        const QString path = dir.filePath(QStringLiteral("many.xml"));
        QVERIFY(dataset->save(path, &error));
        Session s;
        QVERIFY(s.open(path));
        QCOMPARE(s.editor->model()->rowCount(), 3000);
        QListView* list = s.editor->imageList();
        list->scrollToBottom();
        QApplication::processEvents();
        list->scrollToTop();
        QApplication::processEvents();
        QTest::qWait(300); // reads under way come in
        QVERIFY2(s.editor->frameCache()->readCount() <= FrameCache::kAhead + 2,
            qPrintable(QString::number(s.editor->frameCache()->readCount())));
        // Stepping on finds the next frames read ahead.
        QTRY_VERIFY(s.editor->frameCache()->contains(1) && s.editor->frameCache()->contains(3));
        QTest::keyClick(s.view, Qt::Key_Down);
        QVERIFY(!s.view->image().isNull()); // at once: no "Reading..." in between
    }

    void newDatasetFromVideo()
    {
        QTemporaryDir dir;
        Session s;
        s.window.resize(1280, 800);
        s.window.show();
        QVERIFY(QTest::qWaitForWindowActive(&s.window));
        AnnotationEditor* editor = s.window.annotationEditor();
        QSignalSpy opened(editor, &AnnotationEditor::datasetOpened);
        QVERIFY(editor->newDatasetFromVideo(
            test::opencvData(QStringLiteral("vtest.avi")), dir.path(), 100));
        QVERIFY(editor->isBusy());
        QVERIFY(opened.wait(120000));
        QVERIFY(s.window.isAnnotating());
        const QString path = dir.filePath(QStringLiteral("dataset.xml"));
        QCOMPARE(editor->document()->path(), path);
        // 795 frames, every 100th: 0, 100, ..., 700.
        QCOMPARE(editor->document()->imageCount(), 8);
        QCOMPARE(editor->document()->image(1).file, QStringLiteral("frames/000100.png"));
        QVERIFY(QFileInfo::exists(dir.filePath(QStringLiteral("frames/000700.png"))));
        QString error;
        const auto d = ImglabDataset::load(path, &error);
        QVERIFY2(d, qPrintable(error));
        QCOMPARE(int(d->images.size()), 8);
        QTRY_VERIFY(!editor->view()->image().isNull());
        QCOMPARE(editor->view()->image().size(), QSize(768, 576));
    }

    void guiCreatesADatasetFromAnImageFolder()
    {
        // tandem --annotate NEW.xml --images DIR: the file is created with DIR's frames.
        QTemporaryDir dir;
        const auto frames = test::readFrames(QStringLiteral("vtest.avi"), 3);
        QCOMPARE(int(frames.size()), 3);
        QDir(dir.path()).mkdir(QStringLiteral("frames"));
        for (int i = 0; i < 3; ++i) {
            QVERIFY(cv::imwrite(
                dir.filePath(QStringLiteral("frames/%1.png").arg(i, 4, 10, QLatin1Char('0')))
                    .toStdString(),
                frames[size_t(i)]));
        }
        const QString path = dir.filePath(QStringLiteral("new.xml"));
        const test::ProcessRun run = test::runProcess(QStringLiteral(TANDEM_GUI),
            {QStringLiteral("--annotate"), path, QStringLiteral("--images"),
                dir.filePath(QStringLiteral("frames")), QStringLiteral("--quit-after"),
                QStringLiteral("1")});
        QVERIFY2(run.exitCode == 0 && !run.crashed, qPrintable(run.err));
        QString error;
        const auto d = ImglabDataset::load(path, &error);
        QVERIFY2(d, qPrintable(error));
        QCOMPARE(int(d->images.size()), 3);
        QCOMPARE(d->images[0].file, QStringLiteral("frames/0000.png"));
        // A dataset that cannot be read is refused with its file and line.
        const QString broken = dir.filePath(QStringLiteral("broken.xml"));
        QFile f(broken);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("<dataset><images>\n<image file='a.png'><box left='1' width='2' height='3'/>"
                "</image>\n</images></dataset>\n");
        f.close();
        const test::ProcessRun refused = test::runProcess(QStringLiteral(TANDEM_GUI),
            {QStringLiteral("--annotate"), broken, QStringLiteral("--quit-after"),
                QStringLiteral("1")});
        QVERIFY2(test::refusalProblem(refused, broken + QStringLiteral(":2:")).isEmpty(),
            qPrintable(refused.err));
        // --images without --annotate is refused.
        const test::ProcessRun bad = test::runProcess(QStringLiteral(TANDEM_GUI),
            {QStringLiteral("--images"), dir.path(), QStringLiteral("--quit-after"),
                QStringLiteral("1")});
        QVERIFY(test::refusalProblem(bad, QStringLiteral("--annotate")).isEmpty());
    }
};

int main(int argc, char* argv[])
{
    QApplication app(argc, argv);
    const QString child = qEnvironmentVariable(kChildVariable);
    if (!child.isEmpty()) {
        return runChild(child);
    }
    TestAnnotationEditor test;
    return QTest::qExec(&test, argc, argv);
}

#include "testannotationeditor.moc"
