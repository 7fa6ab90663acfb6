#include <cstring>
#include <limits>

#include <QTest>

#include "robot/wifibotprotocol.h"

using namespace tandem::wifibot;

namespace {

std::vector<std::uint8_t> bytes(std::initializer_list<int> list)
{
    std::vector<std::uint8_t> out;
    for (int b : list) {
        out.push_back(std::uint8_t(b));
    }
    return out;
}

// Vectors computed apart from this code (a bit-by-bit Modbus CRC written separately):
// left 200 forward, right 150 backward, both closed loop: flags 0xE0.
const std::vector<std::uint8_t> kDrive
    = bytes({0xFF, 0x07, 0xC8, 0x00, 0x96, 0x00, 0xE0, 0x01, 0xD8});
// A reply: speeds 120 and -80, battery 12.1 V, IR 10/20/30/40, odometry 123456 and -654321,
// current 15, version 0x12.
const std::vector<std::uint8_t> kReplyBytes = bytes({0x78, 0x00, 0x79, 0x0A, 0x14, 0x40, 0xE2, 0x01,
    0x00, 0xB0, 0xFF, 0x1E, 0x28, 0x0F, 0x04, 0xF6, 0xFF, 0x0F, 0x12, 0x25, 0xD4});

} // namespace

class TestWifibotProtocol : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void extremeSpeedsClamp()
    {
        // The extremes of int clamp to 360 in their direction (no std::abs(INT_MIN)).
        const auto extreme = encodeCommand(
            {std::numeric_limits<int>::min(), std::numeric_limits<int>::max(), false, false});
        QCOMPARE(int(extreme[2] | extreme[3] << 8), 360);
        QCOMPARE(int(extreme[4] | extreme[5] << 8), 360);
        QCOMPARE(int(extreme[6] & (LeftForward | RightForward)), int(RightForward));
    }

    void crcCheckValue()
    {
        const char* check = "123456789";
        QCOMPARE(crc16(reinterpret_cast<const std::uint8_t*>(check), 9), std::uint16_t(0x4B37));
    }

    void encodeDriveFrame()
    {
        const auto frame = encodeCommand({200, -150, true, true, false, 0});
        // Closed loop both, left forward; the right wheel backwards: its 0x10 bit is clear.
        QCOMPARE(frame[6], std::uint8_t(0xE0));
        QCOMPARE(std::vector<std::uint8_t>(frame.begin(), frame.end()), kDrive);
    }

    void flagsAndLimits()
    {
        const auto f = encodeCommand({-400, 50, false, true, true, 0x05});
        QCOMPARE(int(f[2] | f[3] << 8), 360); // clipped to the firmware's maximum
        QCOMPARE(int(f[4] | f[5] << 8), 50);
        QCOMPARE(f[6], std::uint8_t(RightForward | ClosedLoopRight | Pid10ms | 0x05));
        const auto back = decodeCommand(f.data());
        QVERIFY(back);
        QCOMPARE(back->left, -360);
        QCOMPARE(back->right, 50);
        QVERIFY(!back->closedLoopLeft);
        QVERIFY(back->pid10ms);
        QCOMPARE(int(back->relays), 5);
    }

    void badCrcIsRefused()
    {
        std::vector<std::uint8_t> f = kDrive;
        f[3] ^= 0x01;
        QVERIFY(!decodeCommand(f.data()));
    }

    void parserResynchronisesAfterGarbage()
    {
        CommandParser parser;
        std::vector<std::uint8_t> stream = bytes({0x00, 0x07, 0xFF, 0x12, 0xFF});
        stream.insert(stream.end(), kDrive.begin(), kDrive.end());
        std::vector<std::uint8_t> corrupt = kDrive;
        corrupt[4] ^= 0x40;
        stream.insert(stream.end(), corrupt.begin(), corrupt.end());
        const auto stop = encodeCommand({0, 0});
        stream.insert(stream.end(), stop.begin(), stop.end());

        // Fed a few bytes at a time, as TCP may deliver it.
        std::vector<Command> got;
        for (size_t i = 0; i < stream.size(); i += 4) {
            const auto part = parser.feed(&stream[i], std::min<size_t>(4, stream.size() - i));
            got.insert(got.end(), part.begin(), part.end());
        }
        QCOMPARE(int(got.size()), 2);
        QCOMPARE(got[0].left, 200);
        QCOMPARE(got[0].right, -150);
        QCOMPARE(got[1], (Command{0, 0}));
        QCOMPARE(parser.crcErrors(), std::uint64_t(1));
        QVERIFY(parser.skippedBytes() >= 5);
    }

    void frameHiddenInABadOneIsFound()
    {
        // A bad frame whose body contains the start of a good one.
        std::vector<std::uint8_t> stream = bytes({0xFF, 0x07, 0x01});
        stream.insert(stream.end(), kDrive.begin(), kDrive.end());
        CommandParser parser;
        const auto got = parser.feed(stream.data(), stream.size());
        QCOMPARE(int(got.size()), 1);
        QCOMPARE(got[0].left, 200);
    }

    void replyVector()
    {
        Reply r;
        r.leftSpeed = 120;
        r.batteryDeciVolts = 121;
        r.irFrontLeft = 10;
        r.irRearRight = 20;
        r.leftOdometry = 123456;
        r.rightSpeed = -80;
        r.irFrontRight = 30;
        r.irRearLeft = 40;
        r.rightOdometry = -654321;
        r.current = 15;
        r.version = 0x12;
        const auto b = encodeReply(r);
        QCOMPARE(std::vector<std::uint8_t>(b.begin(), b.end()), kReplyBytes);
        const auto back = decodeReply(kReplyBytes.data());
        QVERIFY(back);
        QCOMPARE(*back, r);
        std::vector<std::uint8_t> bad = kReplyBytes;
        bad[10] ^= 0x80;
        QVERIFY(!decodeReply(bad.data()));
    }

    void replyParserSlidesBackIntoStep()
    {
        Reply a;
        a.leftOdometry = 1;
        Reply b;
        b.leftOdometry = 2;
        const auto ea = encodeReply(a);
        const auto eb = encodeReply(b);
        std::vector<std::uint8_t> stream(ea.begin(), ea.end());
        stream.insert(stream.end(), {0x55, 0x66, 0x77}); // three stray bytes
        stream.insert(stream.end(), eb.begin(), eb.end());
        stream.insert(stream.end(), ea.begin(), ea.end());
        ReplyParser parser;
        std::vector<Reply> got;
        for (size_t i = 0; i < stream.size(); i += 5) {
            const auto part = parser.feed(&stream[i], std::min<size_t>(5, stream.size() - i));
            got.insert(got.end(), part.begin(), part.end());
        }
        QCOMPARE(int(got.size()), 3);
        QCOMPARE(got[1].leftOdometry, 2);
        QCOMPARE(parser.crcErrors(), std::uint64_t(1));
    }
};

QTEST_APPLESS_MAIN(TestWifibotProtocol)
#include "testwifibotprotocol.moc"
