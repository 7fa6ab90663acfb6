#pragma once

#include <chrono>
#include <functional>

#include <QString>

namespace tandem::cli {

/**
 * @brief The progress of a long command on stderr.
 *
 * On a terminal: one line redrawn in place, `LABEL [#######.......] 340/1000 34% 12 s left`, at
 * most ten times a second, the time left from the pace so far. Otherwise (a pipe, a file, a
 * test) the command's own plain lines, through @p plainLine, as they were before.
 */
class ProgressBar
{
public:
    /**
     * @param label what is counted (`render`, `evaluate`...)
     * @param plainLine called with (done, total) when stderr is not a terminal; may be empty
     */
    explicit ProgressBar(QString label, std::function<void(int, int)> plainLine = {});
    /** @brief finish(). */
    ~ProgressBar();
    ProgressBar(const ProgressBar&) = delete;
    ProgressBar& operator=(const ProgressBar&) = delete;

    /** @brief @p done of @p total (total 0: not known yet). */
    void update(int done, int total);
    /** @brief Ends the bar's line (on a terminal), so the next output starts on its own line. */
    void finish();

    /** @brief Whether stderr is a terminal (the bar is drawn). */
    static bool stderrIsTerminal();
    /**
     * @brief The bar's line for @p done of @p total after @p elapsedS, @p width characters of
     *        bar (what update() draws; for tests).
     */
    static QString line(const QString& label, int done, int total, double elapsedS, int width = 30);

private:
    using Clock = std::chrono::steady_clock;
    QString m_label;
    std::function<void(int, int)> m_plainLine;
    bool m_terminal;
    Clock::time_point m_start = Clock::now();
    Clock::time_point m_drawn{};
    bool m_open = false; ///< a bar line is on the terminal, not ended yet
};

} // namespace tandem::cli
