#include "progressbar.h"

#include <algorithm>
#include <cmath>

#include <unistd.h>

#include "cliutil.h"

namespace tandem::cli {

namespace {

QString duration(double seconds)
{
    const long s = std::lround(std::max(0.0, seconds));
    if (s < 60) {
        return QStringLiteral("%1 s").arg(s);
    }
    if (s < 3600) {
        return QStringLiteral("%1 min %2 s").arg(s / 60).arg(s % 60);
    }
    return QStringLiteral("%1 h %2 min").arg(s / 3600).arg((s % 3600) / 60);
}

} // namespace

ProgressBar::ProgressBar(QString label, std::function<void(int, int)> plainLine)
    : m_label(std::move(label))
    , m_plainLine(std::move(plainLine))
    , m_terminal(stderrIsTerminal())
{ }

ProgressBar::~ProgressBar()
{
    finish();
}

bool ProgressBar::stderrIsTerminal()
{
    return isatty(STDERR_FILENO) == 1;
}

QString ProgressBar::line(const QString& label, int done, int total, double elapsedS, int width)
{
    if (total <= 0) {
        return QStringLiteral("%1 %2, %3").arg(label).arg(done).arg(duration(elapsedS));
    }
    done = std::clamp(done, 0, total);
    const double fraction = double(done) / total;
    const int filled = int(std::floor(fraction * width));
    QString bar = QString(filled, QLatin1Char('#')) + QString(width - filled, QLatin1Char('.'));
    QString left;
    if (done == total) {
        left = QStringLiteral("done in %1").arg(duration(elapsedS));
    } else if (done > 0) {
        left = QStringLiteral("%1 left").arg(duration(elapsedS / done * (total - done)));
    } else {
        left = QStringLiteral("starting");
    }
    return QStringLiteral("%1 [%2] %3/%4 %5% %6")
        .arg(label, bar)
        .arg(done)
        .arg(total)
        .arg(int(std::floor(100.0 * fraction)))
        .arg(left);
}

void ProgressBar::update(int done, int total)
{
    if (!m_terminal) {
        if (m_plainLine) {
            m_plainLine(done, total);
        }
        return;
    }
    const Clock::time_point now = Clock::now();
    if (m_open && done < total && now - m_drawn < std::chrono::milliseconds(100)) {
        return;
    }
    m_drawn = now;
    const double elapsed = std::chrono::duration<double>(now - m_start).count();
    // \r back to the line's start, \x1b[K clears what a longer line left.
    err() << '\r' << line(m_label, done, total, elapsed) << "\x1b[K";
    err().flush();
    m_open = true;
}

void ProgressBar::finish()
{
    if (m_open) {
        err() << '\n';
        err().flush();
        m_open = false;
    }
}

} // namespace tandem::cli
