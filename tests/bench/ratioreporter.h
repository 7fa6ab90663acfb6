#pragma once

#include <map>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

namespace tandem::bench {

/**
 * @brief The console report, keeping each benchmark's time (in its unit) by function name, so
 *        that main() can print the ratios measured in the same run.
 */
class RatioReporter : public benchmark::ConsoleReporter
{
public:
    void ReportRuns(const std::vector<Run>& runs) override
    {
        ConsoleReporter::ReportRuns(runs);
        for (const Run& r : runs) {
            if (!r.error_occurred) {
                times[r.run_name.function_name] = r.GetAdjustedRealTime();
            }
        }
    }
    std::map<std::string, double> times;
};

} // namespace tandem::bench
