#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace tandem::wifibot {

/** @brief The command frame's length: 0xFF, 0x07, two speeds, flags, CRC. */
constexpr std::size_t kCommandSize = 9;
/** @brief The reply's length. */
constexpr std::size_t kReplySize = 21;
/** @brief The largest speed magnitude a command carries (ticks per 50 ms). */
constexpr int kMaxSpeed = 360;

/** @brief Command flag bits (BRIEF §5). */
enum Flag : std::uint8_t
{
    ClosedLoopLeft = 0x80,
    LeftForward = 0x40,
    ClosedLoopRight = 0x20,
    RightForward = 0x10,
    Pid10ms = 0x08,
    RelayMask = 0x07
};

/**
 * @brief Modbus CRC-16: initial 0xFFFF, reflected polynomial 0xA001, no final xor.
 *
 * The check value of the ASCII bytes "123456789" is 0x4B37.
 */
std::uint16_t crc16(const std::uint8_t* data, std::size_t size);

/**
 * @brief A motor command: signed wheel speeds (negative = backwards), ticks per 50 ms.
 */
struct Command
{
    int left = 0;
    int right = 0;
    bool closedLoopLeft = true;
    bool closedLoopRight = true;
    bool pid10ms = false;
    std::uint8_t relays = 0; ///< bits 0-2

    bool operator==(const Command&) const = default;
};

/**
 * @brief The 9-byte frame of @p command: magnitudes clipped to kMaxSpeed, directions in the
 *        flags, CRC over bytes 1..6 sent low byte first.
 */
std::array<std::uint8_t, kCommandSize> encodeCommand(const Command& command);

/** @brief The command of a 9-byte frame; empty when the header or the CRC is wrong. */
std::optional<Command> decodeCommand(const std::uint8_t* frame);

/**
 * @brief Splits a byte stream into command frames, as the firmware reads it.
 *
 * Bytes before a 0xFF 0x07 header are skipped; a frame with a bad CRC is dropped and the search
 * for the next header starts one byte after its 0xFF, so a frame hidden inside garbage is found.
 */
class CommandParser
{
public:
    /** @brief Appends @p size bytes; returns the complete valid frames they finish. */
    std::vector<Command> feed(const std::uint8_t* data, std::size_t size);

    std::uint64_t crcErrors() const { return m_crcErrors; }
    std::uint64_t skippedBytes() const { return m_skipped; }

private:
    std::vector<std::uint8_t> m_buffer;
    std::uint64_t m_crcErrors = 0;
    std::uint64_t m_skipped = 0;
};

/**
 * @brief The robot's state as one reply reports it (BRIEF §5).
 */
struct Reply
{
    std::int16_t leftSpeed = 0; ///< ticks per 50 ms, signed
    std::int16_t rightSpeed = 0;
    std::uint8_t batteryDeciVolts = 0;
    std::uint8_t irFrontLeft = 0;
    std::uint8_t irRearRight = 0;
    std::uint8_t irFrontRight = 0;
    std::uint8_t irRearLeft = 0;
    std::int32_t leftOdometry = 0; ///< cumulative ticks
    std::int32_t rightOdometry = 0;
    std::uint8_t current = 0;
    std::uint8_t version = 0;

    bool operator==(const Reply&) const = default;
};

/** @brief The 21 bytes of @p reply with its CRC over bytes 0..18. */
std::array<std::uint8_t, kReplySize> encodeReply(const Reply& reply);

/** @brief The reply in 21 bytes; empty when the CRC is wrong. */
std::optional<Reply> decodeReply(const std::uint8_t* bytes);

/**
 * @brief Splits a byte stream into replies. Replies have no header: the parser keeps to the
 *        21-byte grid while CRCs match and, after one fails, slides a byte at a time until a
 *        21-byte window with a valid CRC comes along.
 */
class ReplyParser
{
public:
    std::vector<Reply> feed(const std::uint8_t* data, std::size_t size);

    std::uint64_t crcErrors() const { return m_crcErrors; }

private:
    std::vector<std::uint8_t> m_buffer;
    std::uint64_t m_crcErrors = 0;
    bool m_inSync = true;
};

} // namespace tandem::wifibot
