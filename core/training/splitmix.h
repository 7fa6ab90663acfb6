#pragma once

#include <cstdint>

namespace tandem {

/**
 * @brief splitmix64: a small, fast, seedable generator whose stream is the same on every
 *        platform and standard library (std::uniform_*_distribution are not), so that a seed
 *        trains the same cascade everywhere.
 */
class SplitMix64
{
public:
    explicit SplitMix64(std::uint64_t seed = 0)
        : m_state(seed)
    { }

    std::uint64_t next()
    {
        std::uint64_t z = (m_state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }

    /** @brief Uniform in [0, 1). */
    double uniform() { return double(next() >> 11) * (1.0 / 9007199254740992.0); }
    /** @brief Uniform in [lo, hi). */
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

    /** @brief Skips ahead, e.g. past what an interrupted run drew. */
    void skip(std::uint64_t amount) { m_state += amount; }

private:
    std::uint64_t m_state;
};

} // namespace tandem
