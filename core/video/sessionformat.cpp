#include "video/sessionformat.h"

#include <cmath>
#include <limits>

#include <QCryptographicHash>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>
#include <QSaveFile>

#include "detection/viewclass.h"

namespace tandem {

namespace {

// The columns of telemetry.csv, in order; README "Recording and replay" documents them.
enum Column
{
    ColT,
    ColStep,
    ColFrame,
    ColFrameTime,
    ColFrameHash,
    ColLeftCommand,
    ColRightCommand,
    ColLeftOdometry,
    ColRightOdometry,
    ColSearch,
    ColSelected,
    ColHit,
    ColViewClass,
    ColX,
    ColY,
    ColWidth,
    ColHeight,
    ColCascadeHits,
    ColRawDistance,
    ColRawOffset,
    ColEkfDistance,
    ColEkfOffset,
    ColTrueDistance,
    ColTrueOffset,
    ColSettingsChange,
    ColumnCount
};

const char* const columnNames[ColumnCount] = {"t_s", "step", "frame", "frame_time_s", "frame_hash",
    "left_command", "right_command", "left_odometry", "right_odometry", "search", "selected", "hit",
    "view_class", "x", "y", "width", "height", "cascade_hits", "raw_distance_cm", "raw_offset_cm",
    "ekf_distance_cm", "ekf_offset_cm", "true_distance_cm", "true_offset_cm", "settings_change"};

QString number(double v)
{
    return QString::number(v, 'f', 3);
}

QString optionalNumber(const std::optional<double>& v)
{
    return v ? number(*v) : QString();
}

// Reads the fields of one line; remembers the first that does not parse.
class FieldReader
{
public:
    explicit FieldReader(const QStringList& fields)
        : m_fields(fields)
    { }

    const QString& text(Column c) const { return m_fields[c]; }

    double real(Column c)
    {
        bool ok = false;
        const double v = m_fields[c].toDouble(&ok);
        if (!ok || !std::isfinite(v)) {
            fail(c, QStringLiteral("a number"));
            return 0.0;
        }
        return v;
    }
    std::optional<double> optionalReal(Column c)
    {
        if (m_fields[c].isEmpty()) {
            return std::nullopt;
        }
        return real(c);
    }
    std::int64_t whole(Column c)
    {
        bool ok = false;
        const qlonglong v = m_fields[c].toLongLong(&ok);
        if (!ok) {
            fail(c, QStringLiteral("a whole number"));
        }
        return v;
    }
    /** A whole number that fits an int (an index, a command, a pixel). */
    int integer(Column c)
    {
        const std::int64_t v = whole(c);
        if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
            fail(c, QStringLiteral("a whole number in range"));
            return 0;
        }
        return int(v);
    }
    bool flag(Column c)
    {
        if (m_fields[c] != QLatin1String("0") && m_fields[c] != QLatin1String("1")) {
            fail(c, QStringLiteral("0 or 1"));
        }
        return m_fields[c] == QLatin1String("1");
    }
    void fail(Column c, const QString& what)
    {
        if (m_error.isEmpty()) {
            m_error = QStringLiteral("field '%1': '%2' is not %3")
                          .arg(QLatin1String(columnNames[c]), m_fields[c], what);
        }
    }
    const QString& error() const { return m_error; }

private:
    const QStringList& m_fields;
    QString m_error;
};

// Reads settings.json's fields; remembers the first missing or mistyped one by its path.
class JsonReader
{
public:
    /** A finite number in [@p min, @p max] (above @p min when @p aboveMin). */
    double real(const QJsonObject& o, const QString& prefix, const char* key,
        double min = std::numeric_limits<double>::lowest(),
        double max = std::numeric_limits<double>::max(), bool aboveMin = false)
    {
        const QJsonValue v = o.value(QLatin1String(key));
        if (!v.isDouble() || !std::isfinite(v.toDouble())) {
            fail(prefix, key, QStringLiteral("a number"));
            return 0.0;
        }
        const double x = v.toDouble();
        if (x < min || x > max || (aboveMin && x == min)) {
            outOfRange(prefix, key, x, min, max, aboveMin);
            return 0.0;
        }
        return x;
    }
    /** A whole number in [@p min, @p max], checked before it is converted to int. */
    int whole(const QJsonObject& o, const QString& prefix, const char* key, int min = 0,
        int max = std::numeric_limits<int>::max())
    {
        const QJsonValue v = o.value(QLatin1String(key));
        const double x = v.toDouble();
        if (!v.isDouble() || !std::isfinite(x) || x != std::floor(x)) {
            fail(prefix, key, QStringLiteral("a whole number"));
            return 0;
        }
        if (x < double(min) || x > double(max)) {
            outOfRange(prefix, key, x, min, max, false);
            return 0;
        }
        return int(x);
    }
    bool boolean(const QJsonObject& o, const QString& prefix, const char* key)
    {
        const QJsonValue v = o.value(QLatin1String(key));
        if (!v.isBool()) {
            fail(prefix, key, QStringLiteral("true or false"));
        }
        return v.toBool();
    }
    QString string(const QJsonObject& o, const QString& prefix, const char* key)
    {
        const QJsonValue v = o.value(QLatin1String(key));
        if (!v.isString()) {
            fail(prefix, key, QStringLiteral("a string"));
        }
        return v.toString();
    }
    QJsonObject object(const QJsonObject& o, const QString& prefix, const char* key)
    {
        const QJsonValue v = o.value(QLatin1String(key));
        if (!v.isObject()) {
            fail(prefix, key, QStringLiteral("an object"));
        }
        return v.toObject();
    }
    /** [width, height], whole pixels from 0 to kMaxPixels. */
    cv::Size size(const QJsonObject& o, const QString& prefix, const char* key)
    {
        const QJsonArray a = o.value(QLatin1String(key)).toArray();
        const auto pixels = [](const QJsonValue& v) {
            const double x = v.toDouble(-1.0);
            return v.isDouble() && x >= 0 && x <= kMaxPixels && x == std::floor(x);
        };
        if (a.size() != 2 || !pixels(a[0]) || !pixels(a[1])) {
            fail(prefix, key,
                QStringLiteral("[width, height] in whole pixels up to %1").arg(kMaxPixels));
            return {};
        }
        return {a[0].toInt(), a[1].toInt()};
    }
    void fail(const QString& prefix, const char* key, const QString& what)
    {
        if (m_error.isEmpty()) {
            m_error = QStringLiteral("field '%1%2': missing or not %3")
                          .arg(prefix, QLatin1String(key), what);
        }
    }
    void outOfRange(
        const QString& prefix, const char* key, double value, double min, double max, bool aboveMin)
    {
        QString range = aboveMin ? QStringLiteral("above %1").arg(min)
                                 : QStringLiteral("at least %1").arg(min);
        if (max < std::numeric_limits<int>::max()) {
            range += QStringLiteral(" and at most %1").arg(max);
        }
        if (m_error.isEmpty()) {
            m_error = QStringLiteral("field '%1%2': %3 is not %4")
                          .arg(prefix, QLatin1String(key))
                          .arg(value)
                          .arg(range);
        }
    }
    const QString& error() const { return m_error; }

private:
    static constexpr int kMaxPixels = 100000;
    QString m_error;
};

QJsonArray sizeJson(const cv::Size& s)
{
    return QJsonArray{s.width, s.height};
}

// settings.json's `search` and `decision`; telemetry's settings_change holds the same fields.
QJsonObject searchJson(const SearchOptions& so)
{
    QJsonObject o{{QStringLiteral("scale_factor"), so.scaleFactor},
        {QStringLiteral("min_size"), sizeJson(so.minSize)},
        {QStringLiteral("max_size"), sizeJson(so.maxSize)},
        {QStringLiteral("equalize_histogram"), so.equalizeHistogram},
        {QStringLiteral("auto_gain"), so.autoGain}, {QStringLiteral("group_eps"), so.groupEps},
        {QStringLiteral("tracking"), so.tracking},
        {QStringLiteral("tracking_size_tolerance"), so.trackingSizeTolerance},
        {QStringLiteral("tracking_margin"), so.trackingMargin},
        {QStringLiteral("frames_to_reacquire"), so.framesToReacquire},
        {QStringLiteral("concurrent"), so.concurrent},
        {QStringLiteral("own_evaluator"), so.ownEvaluator},
        {QStringLiteral("gated_bank"), so.gatedBank},
        {QStringLiteral("gate_margin"), so.gateMargin},
        {QStringLiteral("gate_size_tolerance"), so.gateSizeTolerance},
        {QStringLiteral("edge_reach"), so.edgeReach}};
    if (so.scoreThreshold) {
        o.insert(QStringLiteral("score_threshold"), *so.scoreThreshold); // a BoW detector's
    }
    return o;
}

QJsonObject decisionJson(const DecisionOptions& d)
{
    return {{QStringLiteral("min_neighbours"), d.minNeighbours},
        {QStringLiteral("min_percentage"), d.minPercentage},
        {QStringLiteral("history_length"), d.historyLength},
        {QStringLiteral("history_count"), QLatin1String(historyCountName(d.historyCount))}};
}

SearchOptions readSearch(JsonReader& r, const QJsonObject& search)
{
    const QString sp = QStringLiteral("search.");
    SearchOptions so;
    so.scaleFactor = r.real(search, sp, "scale_factor", 1.0, 10.0, true);
    so.minSize = r.size(search, sp, "min_size");
    so.maxSize = r.size(search, sp, "max_size");
    so.equalizeHistogram = r.boolean(search, sp, "equalize_histogram");
    // Recordings before the gain existed detected without it.
    so.autoGain = search.contains(QLatin1String("auto_gain")) && r.boolean(search, sp, "auto_gain");
    so.groupEps = r.real(search, sp, "group_eps", 0.0, 10.0);
    so.tracking = r.boolean(search, sp, "tracking");
    so.trackingSizeTolerance = r.real(search, sp, "tracking_size_tolerance", 0.0, 10.0);
    so.trackingMargin = r.real(search, sp, "tracking_margin", 0.0, 100.0);
    so.framesToReacquire = r.whole(search, sp, "frames_to_reacquire", 0, 1000000);
    so.concurrent = r.boolean(search, sp, "concurrent");
    so.ownEvaluator = r.boolean(search, sp, "own_evaluator");
    if (search.contains(QLatin1String("score_threshold"))) { // recordings before it: none
        so.scoreThreshold = r.real(search, sp, "score_threshold", -1e6, 1e6);
    }
    // Sessions recorded before these two existed searched every cascade, inside the frame.
    so.gatedBank
        = search.contains(QLatin1String("gated_bank")) && r.boolean(search, sp, "gated_bank");
    if (search.contains(QLatin1String("gate_margin"))) {
        so.gateMargin = r.real(search, sp, "gate_margin", 0.0, 100.0);
    }
    if (search.contains(QLatin1String("gate_size_tolerance"))) {
        so.gateSizeTolerance = r.real(search, sp, "gate_size_tolerance", 0.0, 10.0);
    }
    so.edgeReach = search.contains(QLatin1String("edge_reach"))
        ? r.real(search, sp, "edge_reach", 0.0, 0.9)
        : 0.0;
    return so;
}

DecisionOptions readDecision(JsonReader& r, const QJsonObject& decision)
{
    const QString dp = QStringLiteral("decision.");
    DecisionOptions d;
    d.minNeighbours = r.whole(decision, dp, "min_neighbours", 0, 1000000);
    d.minPercentage = r.real(decision, dp, "min_percentage", 0.0, 100.0);
    d.historyLength = r.whole(decision, dp, "history_length", 1, 1000);
    // Sessions recorded before the field counted the frames in which the cascade was selected.
    d.historyCount = HistoryCount::Selected;
    if (decision.contains(QLatin1String("history_count"))) {
        const auto count = historyCountNamed(r.string(decision, dp, "history_count").toStdString());
        if (!count) {
            r.fail(dp, "history_count", QStringLiteral("'detected' or 'selected'"));
        }
        d.historyCount = count.value_or(HistoryCount::Selected);
    }
    return d;
}

// settings_change: `search.KEY=VALUE ... decision.KEY=VALUE ...`, settings.json's fields with
// sizes as WxH, numbers exact (17 digits) so a replay searches with the very same values.
QString formatSettingsChange(const DetectionOptions& options)
{
    QStringList pairs;
    const auto add = [&pairs](const char* prefix, const QJsonObject& o) {
        for (auto it = o.begin(); it != o.end(); ++it) {
            QString value;
            if (it->isBool()) {
                value = it->toBool() ? QStringLiteral("true") : QStringLiteral("false");
            } else if (it->isArray()) {
                const QJsonArray a = it->toArray();
                value = QStringLiteral("%1x%2").arg(a[0].toInt()).arg(a[1].toInt());
            } else if (it->isString()) {
                value = it->toString();
            } else {
                value = QString::number(it->toDouble(), 'g', 17);
            }
            pairs << QStringLiteral("%1.%2=%3").arg(QLatin1String(prefix), it.key(), value);
        }
    };
    add("search", searchJson(options.search));
    add("decision", decisionJson(options.decision));
    return pairs.join(QLatin1Char(' '));
}

std::optional<DetectionOptions> parseSettingsChange(const QString& text, QString* error)
{
    QJsonObject search;
    QJsonObject decision;
    for (const QString& pair : text.split(QLatin1Char(' '), Qt::SkipEmptyParts)) {
        const qsizetype eq = pair.indexOf(QLatin1Char('='));
        const QString key = pair.left(eq);
        const QString value = pair.mid(eq + 1);
        QJsonObject* target = key.startsWith(QLatin1String("search.")) ? &search
            : key.startsWith(QLatin1String("decision."))               ? &decision
                                                                       : nullptr;
        if (eq < 0 || !target) {
            *error = QStringLiteral("'%1' is not search.KEY=VALUE or decision.KEY=VALUE").arg(pair);
            return std::nullopt;
        }
        const QString name = key.mid(key.indexOf(QLatin1Char('.')) + 1);
        const QStringList wh = value.split(QLatin1Char('x'));
        bool ok = false;
        const double number = value.toDouble(&ok);
        if (value == QLatin1String("true") || value == QLatin1String("false")) {
            target->insert(name, value == QLatin1String("true"));
        } else if (ok) {
            target->insert(name, number);
        } else if (wh.size() == 2) {
            bool okW = false;
            bool okH = false;
            const int w = wh[0].toInt(&okW);
            const int h = wh[1].toInt(&okH);
            target->insert(name, okW && okH ? QJsonValue(QJsonArray{w, h}) : QJsonValue(value));
        } else {
            target->insert(name, value); // refused by the reader as not a number
        }
    }
    JsonReader r;
    DetectionOptions options;
    options.search = readSearch(r, search);
    options.decision = readDecision(r, decision);
    if (!r.error().isEmpty()) {
        *error = r.error();
        return std::nullopt;
    }
    return options;
}

} // namespace

TelemetryDetection telemetryDetection(const FrameDetection& detection)
{
    TelemetryDetection t;
    t.search = QLatin1String(searchModeName(detection.mode));
    t.selected = detection.decision.selected;
    t.hit = detection.decision.hit;
    t.viewClass
        = t.hit ? viewClassName(detection.decision.viewClass) : viewClassName(ViewClass::Unknown);
    if (t.hit) {
        t.window = detection.decision.location;
    }
    for (const CascadeDetection& c : detection.cascades) {
        t.cascadeHits.emplace_back(int(c.rawHits.size()), c.neighbours);
    }
    return t;
}

QString telemetryHeader()
{
    QStringList names;
    for (const char* name : columnNames) {
        names << QLatin1String(name);
    }
    return names.join(QLatin1Char(','));
}

QString telemetryHeaderWithoutSettings()
{
    QStringList names = telemetryHeader().split(QLatin1Char(','));
    names.removeLast();
    return names.join(QLatin1Char(','));
}

QString formatTelemetryRow(const TelemetryRow& row)
{
    QStringList f(ColumnCount);
    f[ColT] = number(row.tS);
    f[ColStep] = QString::number(row.step);
    f[ColFrame] = QString::number(row.frame);
    if (row.frame >= 0) {
        f[ColFrameTime] = number(row.frameTimeS);
        f[ColFrameHash] = QStringLiteral("%1").arg(row.frameHash, 16, 16, QLatin1Char('0'));
    }
    f[ColLeftCommand] = QString::number(row.leftCommand);
    f[ColRightCommand] = QString::number(row.rightCommand);
    f[ColLeftOdometry] = QString::number(row.leftOdometry);
    f[ColRightOdometry] = QString::number(row.rightOdometry);
    if (const auto& d = row.detection) {
        f[ColSearch] = d->search;
        f[ColSelected] = QString::number(d->selected);
        f[ColHit] = d->hit ? QStringLiteral("1") : QStringLiteral("0");
        f[ColViewClass] = d->viewClass;
        if (d->window) {
            f[ColX] = QString::number(d->window->x);
            f[ColY] = QString::number(d->window->y);
            f[ColWidth] = QString::number(d->window->width);
            f[ColHeight] = QString::number(d->window->height);
        }
        QStringList hits;
        for (const auto& [raw, neighbours] : d->cascadeHits) {
            hits << QStringLiteral("%1:%2").arg(raw).arg(neighbours);
        }
        f[ColCascadeHits] = hits.join(QLatin1Char(' '));
    }
    f[ColRawDistance] = optionalNumber(row.rawDistanceCm);
    f[ColRawOffset] = optionalNumber(row.rawOffsetCm);
    f[ColEkfDistance] = optionalNumber(row.ekfDistanceCm);
    f[ColEkfOffset] = optionalNumber(row.ekfOffsetCm);
    f[ColTrueDistance] = optionalNumber(row.trueDistanceCm);
    f[ColTrueOffset] = optionalNumber(row.trueOffsetCm);
    if (row.settingsChange) {
        f[ColSettingsChange] = formatSettingsChange(*row.settingsChange);
    }
    return f.join(QLatin1Char(','));
}

std::optional<TelemetryRow> parseTelemetryRow(
    const QString& line, QString* error, bool withSettings)
{
    QStringList fields = line.split(QLatin1Char(','));
    const int expected = withSettings ? ColumnCount : ColumnCount - 1;
    if (fields.size() != expected) {
        *error = QStringLiteral("%1 fields, the header has %2").arg(fields.size()).arg(expected);
        return std::nullopt;
    }
    if (!withSettings) {
        fields << QString();
    }
    FieldReader r(fields);
    TelemetryRow row;
    row.tS = r.real(ColT);
    row.step = r.integer(ColStep);
    row.frame = r.integer(ColFrame);
    if (row.frame < -1) {
        r.fail(ColFrame, QStringLiteral("a frame index (-1 for none)"));
    }
    if (row.frame >= 0) {
        row.frameTimeS = r.real(ColFrameTime);
        bool ok = false;
        row.frameHash = r.text(ColFrameHash).toULongLong(&ok, 16);
        if (!ok || r.text(ColFrameHash).size() != 16) {
            r.fail(ColFrameHash, QStringLiteral("16 hex digits"));
        }
    }
    row.leftCommand = r.integer(ColLeftCommand);
    row.rightCommand = r.integer(ColRightCommand);
    row.leftOdometry = r.whole(ColLeftOdometry);
    row.rightOdometry = r.whole(ColRightOdometry);
    if (!r.text(ColSearch).isEmpty()) {
        TelemetryDetection d;
        d.search = r.text(ColSearch);
        if (d.search != QLatin1String(searchModeName(SearchMode::Full))
            && d.search != QLatin1String(searchModeName(SearchMode::Tracking))) {
            r.fail(ColSearch, QStringLiteral("full or tracking"));
        }
        d.selected = r.integer(ColSelected);
        d.hit = r.flag(ColHit);
        d.viewClass = r.text(ColViewClass);
        if (viewClassName(viewClassFromName(d.viewClass)) != d.viewClass) {
            r.fail(ColViewClass, QStringLiteral("a view class"));
        }
        if (!r.text(ColX).isEmpty()) {
            d.window = cv::Rect(
                r.integer(ColX), r.integer(ColY), r.integer(ColWidth), r.integer(ColHeight));
        }
        const QString hits = r.text(ColCascadeHits);
        for (const QString& pair : hits.split(QLatin1Char(' '), Qt::SkipEmptyParts)) {
            const QStringList parts = pair.split(QLatin1Char(':'));
            bool okRaw = false;
            bool okNeighbours = false;
            const int raw = parts.size() == 2 ? parts[0].toInt(&okRaw) : 0;
            const int neighbours = parts.size() == 2 ? parts[1].toInt(&okNeighbours) : 0;
            if (!okRaw || !okNeighbours) {
                r.fail(ColCascadeHits, QStringLiteral("'RAW:NEIGHBOURS ...' per cascade"));
                break;
            }
            d.cascadeHits.emplace_back(raw, neighbours);
        }
        row.detection = d;
    }
    row.rawDistanceCm = r.optionalReal(ColRawDistance);
    row.rawOffsetCm = r.optionalReal(ColRawOffset);
    row.ekfDistanceCm = r.optionalReal(ColEkfDistance);
    row.ekfOffsetCm = r.optionalReal(ColEkfOffset);
    row.trueDistanceCm = r.optionalReal(ColTrueDistance);
    row.trueOffsetCm = r.optionalReal(ColTrueOffset);
    if (!r.text(ColSettingsChange).isEmpty()) {
        QString why;
        row.settingsChange = parseSettingsChange(r.text(ColSettingsChange), &why);
        if (!row.settingsChange) {
            r.fail(ColSettingsChange, QStringLiteral("the detector's settings (%1)").arg(why));
        }
    }
    if (!r.error().isEmpty()) {
        *error = r.error();
        return std::nullopt;
    }
    return row;
}

bool readTelemetry(const QString& path, std::vector<TelemetryRow>* rows, QString* error)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) {
        *error = QStringLiteral("%1: cannot be read: %2").arg(path, file.errorString());
        return false;
    }
    rows->clear();
    int lineNumber = 0;
    bool withSettings = true;
    while (!file.atEnd()) {
        QString line = QString::fromUtf8(file.readLine());
        ++lineNumber;
        const bool complete = line.endsWith(QLatin1Char('\n'));
        if (complete) {
            line.chop(1);
        }
        if (lineNumber == 1) {
            withSettings = line == telemetryHeader();
            if (!withSettings && line != telemetryHeaderWithoutSettings()) {
                *error = QStringLiteral("%1 line 1: not the telemetry header (expected '%2')")
                             .arg(path, telemetryHeader());
                return false;
            }
            continue;
        }
        if (!complete) {
            *error = QStringLiteral("%1 line %2: cut short (no end of line): the recording did "
                                    "not finish")
                         .arg(path)
                         .arg(lineNumber);
            return false;
        }
        QString why;
        const auto row = parseTelemetryRow(line, &why, withSettings);
        if (!row) {
            *error = QStringLiteral("%1 line %2: %3").arg(path).arg(lineNumber).arg(why);
            return false;
        }
        rows->push_back(*row);
    }
    if (lineNumber == 0) {
        *error = QStringLiteral("%1: empty (no header)").arg(path);
        return false;
    }
    return true;
}

std::uint64_t frameHash(const cv::Mat& image)
{
    std::uint64_t h = 14695981039346656037ull;
    const std::size_t rowBytes = image.cols * image.elemSize();
    for (int y = 0; y < image.rows; ++y) {
        const uchar* p = image.ptr(y);
        for (std::size_t i = 0; i < rowBytes; ++i) {
            h = (h ^ p[i]) * 1099511628211ull;
        }
    }
    return h ? h : 1;
}

QString fileSha256(const QString& path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        return {};
    }
    QCryptographicHash hash(QCryptographicHash::Sha256);
    hash.addData(&file);
    return QString::fromLatin1(hash.result().toHex());
}

bool saveSessionSettings(const QString& path, const SessionSettings& s, QString* error)
{
    QJsonArray cascades;
    for (qsizetype i = 0; i < s.cascadeFiles.size(); ++i) {
        cascades.append(QJsonObject{{QStringLiteral("file"), s.cascadeFiles[i]},
            {QStringLiteral("sha256"), s.cascadeSha256.value(i)}});
    }
    const QJsonObject search = searchJson(s.search);
    const QJsonObject decision = decisionJson(s.decision);
    QJsonObject root{{QStringLiteral("format"), s.format}, {QStringLiteral("source"), s.source},
        {QStringLiteral("fps"), s.fps},
        {QStringLiteral("frames_codec"), QLatin1String(session::kFramesFourcc)},
        {QStringLiteral("cascades"), cascades}, {QStringLiteral("search"), search},
        {QStringLiteral("decision"), decision}, {QStringLiteral("run"), s.run}};
    if (!s.bowModel.isEmpty()) {
        root.insert(QStringLiteral("bow_model"),
            QJsonObject{{QStringLiteral("file"), s.bowModel},
                {QStringLiteral("sha256"), s.bowModelSha256}});
    }
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        *error = QStringLiteral("%1: cannot be written: %2").arg(path, file.errorString());
        return false;
    }
    file.write(QJsonDocument(root).toJson(QJsonDocument::Indented));
    if (!file.commit()) {
        *error = QStringLiteral("%1: write failed: %2").arg(path, file.errorString());
        return false;
    }
    return true;
}

std::optional<SessionSettings> loadSessionSettings(const QString& path, QString* error)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        *error = QStringLiteral("%1: cannot be read: %2").arg(path, file.errorString());
        return std::nullopt;
    }
    const QByteArray data = file.readAll();
    QJsonParseError parseError;
    const QJsonDocument document = QJsonDocument::fromJson(data, &parseError);
    if (parseError.error != QJsonParseError::NoError) {
        const int line = 1 + int(data.left(parseError.offset).count('\n'));
        *error = QStringLiteral("%1 line %2: not valid JSON: %3")
                     .arg(path)
                     .arg(line)
                     .arg(parseError.errorString());
        return std::nullopt;
    }
    if (!document.isObject()) {
        *error = QStringLiteral("%1: not a JSON object").arg(path);
        return std::nullopt;
    }
    const QJsonObject root = document.object();
    JsonReader r;
    SessionSettings s;
    s.format = r.whole(root, {}, "format", 1);
    if (r.error().isEmpty() && s.format != session::kFormatVersion) {
        *error = QStringLiteral("%1: field 'format': %2, this Tandem reads format %3")
                     .arg(path)
                     .arg(s.format)
                     .arg(session::kFormatVersion);
        return std::nullopt;
    }
    s.source = r.string(root, {}, "source");
    s.fps = r.real(root, {}, "fps", 0.0, 1000.0, true);
    // The detector: cascades, or (recordings with a BoW detector) a model and no cascades.
    if (root.contains(QLatin1String("bow_model"))) {
        const QJsonObject bow = r.object(root, {}, "bow_model");
        const QString bp = QStringLiteral("bow_model.");
        s.bowModel = r.string(bow, bp, "file");
        s.bowModelSha256 = r.string(bow, bp, "sha256");
    }
    const QJsonArray cascades = root.value(QLatin1String("cascades")).toArray();
    if (cascades.isEmpty() && s.bowModel.isEmpty()) {
        r.fail({}, "cascades", QStringLiteral("a list of {file, sha256} (or a bow_model)"));
    } // both: refused by the factory, which names the conflict
    for (qsizetype i = 0; i < cascades.size(); ++i) {
        const QString prefix = QStringLiteral("cascades[%1].").arg(i);
        const QJsonObject c = cascades[i].toObject();
        s.cascadeFiles << r.string(c, prefix, "file");
        s.cascadeSha256 << r.string(c, prefix, "sha256");
    }
    s.search = readSearch(r, r.object(root, {}, "search"));
    s.decision = readDecision(r, r.object(root, {}, "decision"));
    s.run = root.value(QLatin1String("run")).toObject();
    if (!r.error().isEmpty()) {
        *error = QStringLiteral("%1: %2").arg(path, r.error());
        return std::nullopt;
    }
    return s;
}

} // namespace tandem
