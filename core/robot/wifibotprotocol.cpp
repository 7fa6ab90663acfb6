#include "robot/wifibotprotocol.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>

namespace tandem::wifibot {

namespace {

void putU16(std::uint8_t* p, std::uint16_t v)
{
    p[0] = std::uint8_t(v & 0xFF);
    p[1] = std::uint8_t(v >> 8);
}

std::uint16_t getU16(const std::uint8_t* p)
{
    return std::uint16_t(p[0] | (p[1] << 8));
}

void putI32(std::uint8_t* p, std::int32_t v)
{
    const auto u = std::uint32_t(v);
    for (int i = 0; i < 4; ++i) {
        p[i] = std::uint8_t(u >> (8 * i));
    }
}

std::int32_t getI32(const std::uint8_t* p)
{
    std::uint32_t u = 0;
    for (int i = 0; i < 4; ++i) {
        u |= std::uint32_t(p[i]) << (8 * i);
    }
    return std::int32_t(u);
}

} // namespace

std::uint16_t crc16(const std::uint8_t* data, std::size_t size)
{
    std::uint16_t crc = 0xFFFF;
    for (std::size_t i = 0; i < size; ++i) {
        crc ^= data[i];
        for (int bit = 0; bit < 8; ++bit) {
            crc = (crc & 1) ? std::uint16_t((crc >> 1) ^ 0xA001) : std::uint16_t(crc >> 1);
        }
    }
    return crc;
}

std::array<std::uint8_t, kCommandSize> encodeCommand(const Command& c)
{
    std::array<std::uint8_t, kCommandSize> f{};
    f[0] = 0xFF;
    f[1] = 0x07;
    // The magnitude in 64 bits: std::abs of the most negative int is undefined.
    const auto magnitude = [](int speed) {
        return std::uint16_t(std::min<std::int64_t>(std::llabs(std::int64_t(speed)), kMaxSpeed));
    };
    putU16(&f[2], magnitude(c.left));
    putU16(&f[4], magnitude(c.right));
    std::uint8_t flags = c.relays & RelayMask;
    flags |= c.closedLoopLeft ? ClosedLoopLeft : 0;
    flags |= c.left >= 0 ? LeftForward : 0;
    flags |= c.closedLoopRight ? ClosedLoopRight : 0;
    flags |= c.right >= 0 ? RightForward : 0;
    flags |= c.pid10ms ? Pid10ms : 0;
    f[6] = flags;
    putU16(&f[7], crc16(&f[1], 6));
    return f;
}

std::optional<Command> decodeCommand(const std::uint8_t* f)
{
    if (f[0] != 0xFF || f[1] != 0x07 || crc16(f + 1, 6) != getU16(f + 7)) {
        return std::nullopt;
    }
    const std::uint8_t flags = f[6];
    Command c;
    c.left = std::min<int>(getU16(f + 2), kMaxSpeed) * ((flags & LeftForward) ? 1 : -1);
    c.right = std::min<int>(getU16(f + 4), kMaxSpeed) * ((flags & RightForward) ? 1 : -1);
    c.closedLoopLeft = (flags & ClosedLoopLeft) != 0;
    c.closedLoopRight = (flags & ClosedLoopRight) != 0;
    c.pid10ms = (flags & Pid10ms) != 0;
    c.relays = flags & RelayMask;
    return c;
}

std::vector<Command> CommandParser::feed(const std::uint8_t* data, std::size_t size)
{
    m_buffer.insert(m_buffer.end(), data, data + size);
    std::vector<Command> out;
    std::size_t i = 0;
    while (m_buffer.size() - i >= 2) {
        if (m_buffer[i] != 0xFF || m_buffer[i + 1] != 0x07) {
            ++i;
            ++m_skipped;
            continue;
        }
        if (m_buffer.size() - i < kCommandSize) {
            break; // the rest of this frame has not arrived yet
        }
        if (auto c = decodeCommand(&m_buffer[i])) {
            out.push_back(*c);
            i += kCommandSize;
        } else {
            ++m_crcErrors;
            ++i; // look for a header inside the bad frame
            ++m_skipped;
        }
    }
    // A lone trailing 0xFF may start the next frame; anything else before it is garbage.
    if (m_buffer.size() - i == 1 && m_buffer[i] != 0xFF) {
        ++i;
        ++m_skipped;
    }
    m_buffer.erase(m_buffer.begin(), m_buffer.begin() + std::ptrdiff_t(i));
    return out;
}

std::array<std::uint8_t, kReplySize> encodeReply(const Reply& r)
{
    std::array<std::uint8_t, kReplySize> b{};
    putU16(&b[0], std::uint16_t(r.leftSpeed));
    b[2] = r.batteryDeciVolts;
    b[3] = r.irFrontLeft;
    b[4] = r.irRearRight;
    putI32(&b[5], r.leftOdometry);
    putU16(&b[9], std::uint16_t(r.rightSpeed));
    b[11] = r.irFrontRight;
    b[12] = r.irRearLeft;
    putI32(&b[13], r.rightOdometry);
    b[17] = r.current;
    b[18] = r.version;
    putU16(&b[19], crc16(b.data(), 19));
    return b;
}

std::optional<Reply> decodeReply(const std::uint8_t* b)
{
    if (crc16(b, 19) != getU16(b + 19)) {
        return std::nullopt;
    }
    Reply r;
    r.leftSpeed = std::int16_t(getU16(b));
    r.batteryDeciVolts = b[2];
    r.irFrontLeft = b[3];
    r.irRearRight = b[4];
    r.leftOdometry = getI32(b + 5);
    r.rightSpeed = std::int16_t(getU16(b + 9));
    r.irFrontRight = b[11];
    r.irRearLeft = b[12];
    r.rightOdometry = getI32(b + 13);
    r.current = b[17];
    r.version = b[18];
    return r;
}

std::vector<Reply> ReplyParser::feed(const std::uint8_t* data, std::size_t size)
{
    m_buffer.insert(m_buffer.end(), data, data + size);
    std::vector<Reply> out;
    std::size_t i = 0;
    while (m_buffer.size() - i >= kReplySize) {
        if (auto r = decodeReply(&m_buffer[i])) {
            out.push_back(*r);
            i += kReplySize;
            m_inSync = true;
        } else {
            if (m_inSync) {
                ++m_crcErrors; // count a lost reply once, not once per byte slid over
                m_inSync = false;
            }
            ++i;
        }
    }
    m_buffer.erase(m_buffer.begin(), m_buffer.begin() + std::ptrdiff_t(i));
    return out;
}

} // namespace tandem::wifibot
