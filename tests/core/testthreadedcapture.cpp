#include <condition_variable>
#include <mutex>

#include <opencv2/core.hpp>

#include <QProcess>
#include <QTest>

#include "sim/simsession.h"
#include "sim/simulatedsource.h"
#include "testsupport.h"
#include "video/framesource.h"
#include "video/threadedcapture.h"
#include "video/videocapturesource.h"

using namespace tandem;

namespace {

// A source the test controls: gives frames while open, blocks while closed (a camera that
// hangs), and ends or fails on request. The unit under test is the capture thread around it.
class GateSource final : public FrameSource
{
public:
    bool read(Frame& frame) override
    {
        std::unique_lock lock(m_mutex);
        m_changed.wait(lock, [this] { return m_open || m_end; });
        if (m_end) {
            return false;
        }
        lock.unlock();
        // About 200 frames a second: fast, without spinning.
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        frame.image = cv::Mat(8, 8, CV_8UC3, cv::Scalar::all(m_index % 256));
        frame.index = m_index++;
        return true;
    }
    QString errorString() const override
    {
        const std::lock_guard lock(m_mutex);
        return m_error;
    }
    QString description() const override { return QStringLiteral("gate source"); }

    void setOpen(bool open)
    {
        const std::lock_guard lock(m_mutex);
        m_open = open;
        m_changed.notify_all();
    }
    void end(const QString& error = {})
    {
        const std::lock_guard lock(m_mutex);
        m_end = true;
        m_error = error;
        m_changed.notify_all();
    }

private:
    mutable std::mutex m_mutex;
    std::condition_variable m_changed;
    bool m_open = true;
    bool m_end = false;
    QString m_error;
    int m_index = 0; // only the capture thread touches it
};

bool noQueue(const CaptureStatus& s)
{
    // Every frame captured was taken or dropped, but for at most the one waiting.
    return s.captured >= s.delivered + s.dropped && s.captured - s.delivered - s.dropped <= 1;
}

} // namespace

class TestThreadedCapture : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void slowConsumerGetsTheNewestFrame()
    {
        // The simulated camera renders frames as fast as it can on the capture thread.
        SimSession::Options options;
        SimSession session(options);
        ThreadedCapture capture(std::make_unique<SimulatedSource>(session));
        int lastIndex = -1;
        for (int take = 0; take < 5; ++take) {
            // Consume slowly: only after the source has moved on by at least three frames.
            const std::uint64_t target = capture.status().captured + 3;
            QTRY_VERIFY_WITH_TIMEOUT(capture.status().captured >= target, 20000);
            const auto frame = capture.latest();
            QVERIFY(frame);
            // The newest frame, not the oldest unread one: index = captured - 1 at least.
            QVERIFY2(frame->index >= int(target) - 1,
                qPrintable(QStringLiteral("took %1, captured %2").arg(frame->index).arg(target)));
            QVERIFY(frame->index > lastIndex + 2);
            QCOMPARE(frame->image.cols, 640);
            lastIndex = frame->index;
            QVERIFY(noQueue(capture.status()));
        }
        capture.stop();
        const CaptureStatus s = capture.status();
        QCOMPARE(s.delivered, std::uint64_t(5));
        QVERIFY2(s.dropped >= 10, qPrintable(QString::number(s.dropped)));
        QVERIFY(noQueue(s));
        QCOMPARE(s.state, CaptureState::Ended);
        QVERIFY2(s.message.contains(QStringLiteral("stopped")), qPrintable(s.message));
    }

    void blockedSourceIsStalledThenRecovers()
    {
        auto owned = std::make_unique<GateSource>();
        GateSource* gate = owned.get();
        ThreadedCapture capture(std::move(owned), ThreadedCaptureOptions{100});
        Frame frame;
        QVERIFY(capture.waitForNext(frame, 10000));
        QCOMPARE(capture.status().state, CaptureState::Running);

        gate->setOpen(false);
        QTRY_COMPARE_WITH_TIMEOUT(capture.status().state, CaptureState::Stalled, 10000);
        CaptureStatus s = capture.status();
        QVERIFY2(s.message.contains(QStringLiteral("gate source")), qPrintable(s.message));
        QVERIFY2(s.message.contains(QStringLiteral("stalled")), qPrintable(s.message));
        QVERIFY(s.msSinceLastFrame > 100);
        const std::uint64_t stallsBefore = s.stalls; // counted when a stall ends
        // A stall is neither the end nor an error: nothing is reported as failed.
        QVERIFY(capture.errorString().isEmpty());
        capture.latest(); // the frame left over from before the stall
        QVERIFY(!capture.waitForNext(frame, 50));

        gate->setOpen(true);
        QVERIFY(capture.waitForNext(frame, 10000));
        QTRY_COMPARE_WITH_TIMEOUT(capture.status().state, CaptureState::Running, 10000);
        QVERIFY(capture.status().stalls >= stallsBefore + 1);

        gate->end();
        QTRY_COMPARE_WITH_TIMEOUT(capture.status().state, CaptureState::Ended, 10000);
        while (capture.read(frame)) { }
        QVERIFY(capture.errorString().isEmpty());
        QVERIFY(capture.status().message.contains(QStringLiteral("end of frames")));
        QVERIFY(!capture.waitForNext(frame, 10));
    }

    void failureIsReportedWithTheSourcesMessage()
    {
        auto owned = std::make_unique<GateSource>();
        GateSource* gate = owned.get();
        ThreadedCapture capture(std::move(owned), ThreadedCaptureOptions{100});
        Frame frame;
        QVERIFY(capture.waitForNext(frame, 10000));
        gate->end(QStringLiteral("camera 'gate': unplugged"));
        QTRY_COMPARE_WITH_TIMEOUT(capture.status().state, CaptureState::Failed, 10000);
        QCOMPARE(capture.errorString(), QStringLiteral("camera 'gate': unplugged"));
        QCOMPARE(capture.status().message, QStringLiteral("camera 'gate': unplugged"));
        while (capture.read(frame)) { }
        QCOMPARE(capture.status().state, CaptureState::Failed);
    }

    void mjpegStreamIsReadOnItsOwnThread()
    {
        // The simulated follower's camera over HTTP, as a robot's mjpg-streamer serves it.
        QProcess server;
        const test::SimServePorts ports
            = test::startSimServe(server, QStringLiteral(TANDEM_CLI), 8);
        QVERIFY2(ports.camera != 0, ports.banner.constData());
        const QString url = QStringLiteral("http://127.0.0.1:%1/?action=stream").arg(ports.camera);
        QString error;
        auto source = openFrameSource(url, &error);
        QVERIFY2(source, qPrintable(error));
        auto* capture = dynamic_cast<ThreadedCapture*>(source.get());
        QVERIFY2(capture, "a stream URL is a live source: it must be read on its own thread");
        for (int take = 0; take < 3; ++take) {
            const std::uint64_t target = capture->status().captured + 3;
            QTRY_VERIFY_WITH_TIMEOUT(capture->status().captured >= target, 20000);
            const auto frame = capture->latest();
            QVERIFY(frame);
            QCOMPARE(frame->image.cols, 640);
            QVERIFY(frame->index >= int(target) - 1);
            QVERIFY(noQueue(capture->status()));
        }
        QVERIFY(capture->status().dropped >= 6);
        // The server quits: the stream is lost, which is a failure naming the URL.
        QVERIFY(server.waitForFinished(20000));
        Frame frame;
        while (capture->read(frame)) { }
        QCOMPARE(capture->status().state, CaptureState::Failed);
        QVERIFY2(capture->errorString().contains(url), qPrintable(capture->errorString()));
    }

    void videoFileEndsCleanly()
    {
        // A real decoder on the thread; a consumer that takes every frame it can.
        auto video
            = std::make_unique<VideoCaptureSource>(test::opencvData(QStringLiteral("vtest.avi")));
        QVERIFY(video->isOpen());
        ThreadedCapture capture(std::move(video));
        Frame frame;
        int previous = -1;
        int taken = 0;
        while (capture.read(frame)) {
            QVERIFY(frame.index > previous);
            previous = frame.index;
            ++taken;
        }
        const CaptureStatus s = capture.status();
        QCOMPARE(s.state, CaptureState::Ended);
        QVERIFY(capture.errorString().isEmpty());
        QCOMPARE(s.captured, std::uint64_t(795)); // vtest.avi's frames
        QCOMPARE(s.delivered, std::uint64_t(taken));
        QCOMPARE(s.captured, s.delivered + s.dropped);
        QCOMPARE(previous, 794); // the last frame is never dropped
    }
};

QTEST_APPLESS_MAIN(TestThreadedCapture)
#include "testthreadedcapture.moc"
