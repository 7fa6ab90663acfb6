#include "cliutil.h"

#include <cmath>
#include <cstdio>

#include <QRegularExpression>

namespace tandem::cli {

QTextStream& out()
{
    static QTextStream stream(stdout);
    return stream;
}

QTextStream& err()
{
    static QTextStream stream(stderr);
    return stream;
}

std::optional<int> parseCommandLine(QCommandLineParser& parser, const QStringList& arguments,
    const char* command, const char* usage)
{
    if (!parser.parse(arguments)) {
        err() << "tandem-cli " << command << ": " << parser.errorText() << "\n" << usage;
        return ExitUsage;
    }
    if (parser.isSet(QStringLiteral("help"))) {
        out() << usage << "\n" << parser.helpText().section(QLatin1Char('\n'), 2);
        return ExitOk;
    }
    return std::nullopt;
}

void OptionReader::fail(const QString& name, const QString& value, const QString& why)
{
    if (m_error.isEmpty()) {
        m_error = QStringLiteral("--%1: '%2' %3").arg(name, value, why);
    }
}

cv::Size OptionReader::size(const QString& name, cv::Size fallback)
{
    if (!m_parser.isSet(name)) {
        return fallback;
    }
    const QString value = m_parser.value(name);
    static const QRegularExpression form(QStringLiteral("^\\s*(\\d+)\\s*[xX]\\s*(\\d+)\\s*$"));
    const auto match = form.match(value);
    if (!match.hasMatch()) {
        fail(name, value, QStringLiteral("is not of the form WxH (e.g. 50x22)"));
        return fallback;
    }
    bool okW = false;
    bool okH = false;
    const int w = match.captured(1).toInt(&okW);
    const int h = match.captured(2).toInt(&okH);
    if (!okW || !okH || w < 1 || h < 1 || w > 100000 || h > 100000) {
        fail(name, value, QStringLiteral("must have a width and height from 1 to 100000"));
        return fallback;
    }
    return {w, h};
}

double OptionReader::number(const QString& name, double fallback, double min, double max)
{
    if (!m_parser.isSet(name)) {
        return fallback;
    }
    const QString value = m_parser.value(name);
    bool ok = false;
    const double v = value.trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(v)) {
        fail(name, value, QStringLiteral("is not a number"));
        return fallback;
    }
    if (v < min || v > max) {
        fail(name, value, QStringLiteral("is out of range [%1, %2]").arg(min).arg(max));
        return fallback;
    }
    return v;
}

int OptionReader::integer(const QString& name, int fallback, int min, int max)
{
    if (!m_parser.isSet(name)) {
        return fallback;
    }
    const QString value = m_parser.value(name);
    bool ok = false;
    const int v = value.trimmed().toInt(&ok);
    if (!ok) {
        fail(name, value, QStringLiteral("is not a whole number"));
        return fallback;
    }
    if (v < min || v > max) {
        fail(name, value, QStringLiteral("is out of range [%1, %2]").arg(min).arg(max));
        return fallback;
    }
    return v;
}

QString OptionReader::choice(
    const QString& name, const QString& fallback, const QStringList& choices)
{
    if (!m_parser.isSet(name)) {
        return fallback;
    }
    const QString value = m_parser.value(name);
    if (!choices.contains(value)) {
        fail(name, value,
            QStringLiteral("is not one of: %1").arg(choices.join(QStringLiteral(", "))));
        return fallback;
    }
    return value;
}

QList<QCommandLineOption> detectorKindOptions()
{
    return {
        {QStringLiteral("detector"),
            QStringLiteral("cascades (default) or bow: the SIFT + Bag-of-Words + SVM detector of "
                           "--model."),
            QStringLiteral("KIND")},
        {QStringLiteral("model"),
            QStringLiteral("With --detector bow: the model tandem-cli train-bow wrote."),
            QStringLiteral("MODEL.yml")},
        {QStringLiteral("score-threshold"),
            QStringLiteral("With --detector bow: the SVM score a window must exceed (default "
                           "the model's)."),
            QStringLiteral("S")},
    };
}

bool readDetectorKind(const QCommandLineParser& parser, DetectorSpec* spec, QString* error)
{
    OptionReader read(parser);
    const QString kind = read.choice(QStringLiteral("detector"), QStringLiteral("cascades"),
        {QStringLiteral("cascades"), QStringLiteral("bow")});
    const bool bow = kind == QLatin1String("bow");
    const QString model = parser.value(QStringLiteral("model"));
    if (parser.isSet(QStringLiteral("score-threshold"))) {
        spec->bowScoreThreshold = read.number(QStringLiteral("score-threshold"), 0, -1e6, 1e6);
    }
    if (!read.ok()) {
        *error = read.error();
        return false;
    }
    if (bow && model.isEmpty()) {
        *error = QStringLiteral("--detector bow needs --model MODEL.yml");
        return false;
    }
    if (!bow && (!model.isEmpty() || spec->bowScoreThreshold)) {
        *error = QStringLiteral("--model and --score-threshold go with --detector bow");
        return false;
    }
    if (bow && (!spec->cascadeFiles.isEmpty() || !spec->cascadesDir.isEmpty())) {
        *error = QStringLiteral("--detector bow takes --model, not --cascade or --cascades-dir");
        return false;
    }
    spec->bowModel = model;
    return true;
}

QCommandLineOption historyCountOption()
{
    return {QStringLiteral("history"),
        QStringLiteral("Which of the recent frames count for the selected cascade: those it "
                       "detected in (default) or those it was selected in."),
        QStringLiteral("detected|selected")};
}

HistoryCount readHistoryCount(OptionReader& read, HistoryCount fallback)
{
    const auto name = [](HistoryCount c) { return QString::fromLatin1(historyCountName(c)); };
    const QString value = read.choice(QStringLiteral("history"), name(fallback),
        {name(HistoryCount::Detected), name(HistoryCount::Selected)});
    return historyCountNamed(value.toStdString()).value_or(fallback);
}

QList<QCommandLineOption> searchSpeedOptions()
{
    return {
        {QStringLiteral("bank-search"),
            QStringLiteral("gated (default: wifi_all searches, the other cascades only around "
                           "its raw hits) or every (each cascade searches the whole region)."),
            QStringLiteral("gated|every")},
        {QStringLiteral("gate-margin"),
            QStringLiteral("With the gated search: a cluster's region grows on each side by M "
                           "of its largest window (default 1.0)."),
            QStringLiteral("M")},
        {QStringLiteral("gate-size-tolerance"),
            QStringLiteral("With the gated search: window sizes from the cluster's smallest x "
                           "(1 - T) to its largest x (1 + T) (default 0.2)."),
            QStringLiteral("T")},
        {QStringLiteral("auto-gain"),
            QStringLiteral("Brighten a dark frame by one gain first, its 99th-percentile grey "
                           "level taken to 255 (at most 4x): the cascades' fix for dim light.")},
        {QStringLiteral("edge-reach"),
            QStringLiteral("Share of a window that may lie past the frame's edge (default 0.5; "
                           "0: windows inside the frame)."),
            QStringLiteral("R")},
        {QStringLiteral("agents"),
            QStringLiteral("Find every robot of a frame, not one leader: the clusters of all "
                           "cascades merged into agents, tracking around each of them.")},
        {QStringLiteral("full-search-every"),
            QStringLiteral("With --agents: a full search every K frames while tracking, to "
                           "acquire new robots (default 10)."),
            QStringLiteral("K")},
        {QStringLiteral("near-search"),
            QStringLiteral("With --agents: between full searches, search the whole frame every "
                           "frame for windows at least F of its width, for near robots "
                           "(default 0: off)."),
            QStringLiteral("F")},
    };
}

bool readSearchSpeed(const QCommandLineParser& parser, SearchOptions* search, QString* error)
{
    OptionReader read(parser);
    search->gatedBank = read.choice(QStringLiteral("bank-search"),
                            search->gatedBank ? QStringLiteral("gated") : QStringLiteral("every"),
                            {QStringLiteral("gated"), QStringLiteral("every")})
        == QLatin1String("gated");
    search->gateMargin = read.number(QStringLiteral("gate-margin"), search->gateMargin, 0.0, 100.0);
    search->gateSizeTolerance
        = read.number(QStringLiteral("gate-size-tolerance"), search->gateSizeTolerance, 0.0, 0.95);
    search->edgeReach = read.number(QStringLiteral("edge-reach"), search->edgeReach, 0.0, 0.9);
    search->autoGain = search->autoGain || parser.isSet(QStringLiteral("auto-gain"));
    search->agents = search->agents || parser.isSet(QStringLiteral("agents"));
    search->agentFullSearchEvery = read.integer(
        QStringLiteral("full-search-every"), search->agentFullSearchEvery, 1, 100000);
    search->agentNearWidth
        = read.number(QStringLiteral("near-search"), search->agentNearWidth, 0.0, 1.0);
    if (!read.ok()) {
        *error = read.error();
        return false;
    }
    return true;
}

} // namespace tandem::cli
