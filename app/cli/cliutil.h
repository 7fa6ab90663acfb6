#pragma once

#include <optional>

#include <opencv2/core/types.hpp>

#include <QCommandLineParser>
#include <QString>
#include <QTextStream>

#include "detection/detectorfactory.h"
#include "detection/searchoptions.h"

namespace tandem::cli {

/** Exit codes shared by every subcommand. */
enum ExitCode
{
    ExitOk = 0,
    ExitFailure = 1, ///< the work failed: unreadable input, lost link...
    ExitUsage = 2    ///< the command line is wrong
};

QTextStream& out();
QTextStream& err();

/**
 * @brief Parses a subcommand's @p arguments; handles `--help` and parse errors.
 * @param command the subcommand's name, for messages (`detect`)
 * @param usage its usage lines
 * @return an exit code when the command is done (help shown, or an error reported), else empty
 */
std::optional<int> parseCommandLine(QCommandLineParser& parser, const QStringList& arguments,
    const char* command, const char* usage);

/**
 * @brief Reads option values and remembers the first malformed one.
 *
 * Every reader names the option and the value it refused, e.g.
 * `--min-size: '20' is not of the form WxH (e.g. 50x22)`.
 */
class OptionReader
{
public:
    explicit OptionReader(const QCommandLineParser& parser)
        : m_parser(parser)
    { }

    /** @brief A size `WxH` with W, H >= 1; @p fallback when the option is absent. */
    cv::Size size(const QString& name, cv::Size fallback = {});
    /** @brief A number in [min, max]. */
    double number(const QString& name, double fallback, double min, double max);
    /** @brief A whole number in [min, max]. */
    int integer(const QString& name, int fallback, int min, int max);
    /** @brief One of @p choices. */
    QString choice(const QString& name, const QString& fallback, const QStringList& choices);

    bool ok() const { return m_error.isEmpty(); }
    const QString& error() const { return m_error; }

private:
    void fail(const QString& name, const QString& value, const QString& why);

    const QCommandLineParser& m_parser;
    QString m_error;
};

/**
 * @brief The options that choose the detector kind, for detect, evaluate and follow --sim:
 *        `--detector cascades|bow`, `--model MODEL.yml`, `--score-threshold S`.
 */
QList<QCommandLineOption> detectorKindOptions();

/**
 * @brief Reads detectorKindOptions() into @p spec (its bowModel and threshold).
 * @return false with @p error for `--detector bow` without `--model`, `--model` without
 *         `--detector bow`, or a malformed threshold
 */
bool readDetectorKind(const QCommandLineParser& parser, DetectorSpec* spec, QString* error);

/**
 * @brief The search's speed and edge options of detect, evaluate and follow:
 *        `--bank-search gated|every` (SearchOptions::gatedBank) and `--edge-reach R`
 *        (SearchOptions::edgeReach).
 */
QList<QCommandLineOption> searchSpeedOptions();

/**
 * @brief Reads searchSpeedOptions() into @p search (unset: its values stay).
 * @return false with @p error naming the option and the bad value
 */
bool readSearchSpeed(const QCommandLineParser& parser, SearchOptions* search, QString* error);

/** @brief `--history detected|selected` (DecisionOptions::historyCount), for detect and evaluate.
 */
QCommandLineOption historyCountOption();

/** @brief Reads historyCountOption() (unset: @p fallback; a bad value fails @p read). */
HistoryCount readHistoryCount(OptionReader& read, HistoryCount fallback);

} // namespace tandem::cli
