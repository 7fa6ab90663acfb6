// libFuzzer target for the Wifibot codec (core/robot/wifibotprotocol): arbitrary bytes go to the
// command and the reply stream parsers, whole, a byte at a time and in uneven chunks, and every
// way of feeding must give what a plain reading of BRIEF §5 gives. Anything else aborts, which
// libFuzzer reports as a crash and keeps as an artifact.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "robot/wifibotprotocol.h"

using namespace tandem::wifibot;

namespace {

#define FUZZ_CHECK(condition)                                                                      \
    do {                                                                                           \
        if (!(condition)) {                                                                        \
            std::fprintf(stderr, "%s:%d: invariant broken: %s\n", __FILE__, __LINE__, #condition); \
            std::abort();                                                                          \
        }                                                                                          \
    } while (false)

/** Modbus CRC-16 written from its definition, apart from the codec's own. */
std::uint16_t referenceCrc(const std::uint8_t* data, std::size_t size)
{
    std::uint32_t crc = 0xFFFF;
    for (std::size_t i = 0; i < size; ++i) {
        crc ^= data[i];
        for (int bit = 0; bit < 8; ++bit) {
            const bool lsb = (crc & 1u) != 0;
            crc >>= 1;
            if (lsb) {
                crc ^= 0xA001;
            }
        }
    }
    return std::uint16_t(crc);
}

bool crcMatches(const std::uint8_t* frame, std::size_t from, std::size_t to)
{
    const std::uint16_t sent = std::uint16_t(frame[to] | (frame[to + 1] << 8));
    return referenceCrc(frame + from, to - from) == sent;
}

struct Expected
{
    std::vector<std::size_t> commandAt; ///< offsets of the valid command frames
    std::uint64_t commandCrcErrors = 0;
    std::uint64_t skipped = 0;
    std::size_t commandPending = 0; ///< bytes the parser must still hold
    std::vector<std::size_t> replyAt;
    std::uint64_t replyCrcErrors = 0;
};

/** How the firmware reads commands and Tandem reads replies, straight from the protocol. */
Expected readStream(const std::uint8_t* data, std::size_t size)
{
    Expected e;
    std::size_t i = 0;
    while (size - i >= 2) {
        if (data[i] != 0xFF || data[i + 1] != 0x07) {
            ++i;
            ++e.skipped;
        } else if (size - i < kCommandSize) {
            break;
        } else if (crcMatches(data + i, 1, 7)) {
            e.commandAt.push_back(i);
            i += kCommandSize;
        } else {
            ++e.commandCrcErrors;
            ++e.skipped;
            ++i;
        }
    }
    if (size - i == 1 && data[i] != 0xFF) {
        ++i;
        ++e.skipped;
    }
    e.commandPending = size - i;

    bool inSync = true;
    for (i = 0; size - i >= kReplySize;) {
        if (crcMatches(data + i, 0, 19)) {
            e.replyAt.push_back(i);
            i += kReplySize;
            inSync = true;
        } else {
            e.replyCrcErrors += inSync ? 1 : 0;
            inSync = false;
            ++i;
        }
    }
    return e;
}

/** The frame a decoded command re-encodes to: as sent, but magnitudes above 360 are clipped
 *  and a zero speed is always "forward" (its direction bit means nothing). */
std::array<std::uint8_t, kCommandSize> canonical(const std::uint8_t* frame)
{
    std::array<std::uint8_t, kCommandSize> f{};
    std::memcpy(f.data(), frame, kCommandSize);
    for (int side = 0; side < 2; ++side) {
        const int at = 2 + 2 * side;
        const std::uint8_t forwardBit = side == 0 ? LeftForward : RightForward;
        int speed = f[at] | (f[at + 1] << 8);
        speed = speed > kMaxSpeed ? kMaxSpeed : speed;
        f[at] = std::uint8_t(speed & 0xFF);
        f[at + 1] = std::uint8_t(speed >> 8);
        if (speed == 0) {
            f[6] |= forwardBit;
        }
    }
    const std::uint16_t crc = referenceCrc(&f[1], 6);
    f[7] = std::uint8_t(crc & 0xFF);
    f[8] = std::uint8_t(crc >> 8);
    return f;
}

struct Parsed
{
    std::vector<Command> commands;
    std::vector<Reply> replies;
    CommandParser commandParser;
    ReplyParser replyParser;

    void feed(const std::uint8_t* data, std::size_t size)
    {
        const auto c = commandParser.feed(data, size);
        commands.insert(commands.end(), c.begin(), c.end());
        const auto r = replyParser.feed(data, size);
        replies.insert(replies.end(), r.begin(), r.end());
    }
};

void check(const Parsed& p, const Expected& e, const std::uint8_t* data, std::size_t size)
{
    FUZZ_CHECK(p.commands.size() == e.commandAt.size());
    FUZZ_CHECK(p.commandParser.crcErrors() == e.commandCrcErrors);
    FUZZ_CHECK(p.commandParser.skippedBytes() == e.skipped);
    // Consumed never exceeds given: frames, skipped bytes and what waits add up to the input.
    FUZZ_CHECK(p.commands.size() * kCommandSize + p.commandParser.skippedBytes() <= size);
    FUZZ_CHECK(p.commands.size() * kCommandSize + e.skipped + e.commandPending == size);
    FUZZ_CHECK(e.commandPending < kCommandSize);
    for (std::size_t k = 0; k < p.commands.size(); ++k) {
        const std::uint8_t* frame = data + e.commandAt[k];
        FUZZ_CHECK(crcMatches(frame, 1, 7));
        const auto again = encodeCommand(p.commands[k]);
        FUZZ_CHECK(again == canonical(frame));
        FUZZ_CHECK(decodeCommand(again.data()) == p.commands[k]);
        FUZZ_CHECK(p.commands[k].left >= -kMaxSpeed && p.commands[k].left <= kMaxSpeed);
        FUZZ_CHECK(p.commands[k].right >= -kMaxSpeed && p.commands[k].right <= kMaxSpeed);
    }

    FUZZ_CHECK(p.replies.size() == e.replyAt.size());
    FUZZ_CHECK(p.replyParser.crcErrors() == e.replyCrcErrors);
    FUZZ_CHECK(p.replies.size() * kReplySize <= size);
    FUZZ_CHECK(p.replyParser.crcErrors() <= size);
    for (std::size_t k = 0; k < p.replies.size(); ++k) {
        const std::uint8_t* bytes = data + e.replyAt[k];
        FUZZ_CHECK(crcMatches(bytes, 0, 19));
        const auto again = encodeReply(p.replies[k]);
        FUZZ_CHECK(std::memcmp(again.data(), bytes, kReplySize) == 0);
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const bool checkValue = [] {
        const char text[] = "123456789";
        const auto* bytes = reinterpret_cast<const std::uint8_t*>(text);
        FUZZ_CHECK(crc16(bytes, 9) == 0x4B37);
        FUZZ_CHECK(referenceCrc(bytes, 9) == 0x4B37);
        return true;
    }();
    (void)checkValue;

    const Expected expected = readStream(data, size);

    Parsed whole;
    whole.feed(data, size);
    check(whole, expected, data, size);

    Parsed bytewise;
    for (std::size_t i = 0; i < size; ++i) {
        bytewise.feed(data + i, 1);
    }
    check(bytewise, expected, data, size);

    // Uneven chunks, as TCP delivers them, sized by the input itself; empty feeds included.
    Parsed chunked;
    std::uint32_t state = std::uint32_t(size) * 2654435761u + 1;
    for (std::size_t i = 0; i < size;) {
        state = state * 1664525u + 1013904223u;
        const std::size_t chunk = std::min<std::size_t>((state >> 24) % 40, size - i);
        chunked.feed(data + i, chunk);
        i += chunk;
    }
    check(chunked, expected, data, size);
    return 0;
}
