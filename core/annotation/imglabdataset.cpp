#include "annotation/imglabdataset.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QStringDecoder>
#include <QXmlStreamReader>

namespace tandem {

namespace {

// ---- Reading ---------------------------------------------------------------------------------

/** Line and column (both from 1) of character offsets in the decoded text. */
class Positions
{
public:
    explicit Positions(const QString& text)
    {
        m_lineStarts.push_back(0);
        for (qsizetype i = 0; i < text.size(); ++i) {
            if (text[i] == QLatin1Char('\n')) {
                m_lineStarts.push_back(i + 1);
            }
        }
    }

    QString at(qint64 offset) const
    {
        const auto it = std::upper_bound(m_lineStarts.begin(), m_lineStarts.end(), offset);
        const qsizetype line = it - m_lineStarts.begin();
        return QStringLiteral("%1:%2").arg(line).arg(offset - *(it - 1) + 1);
    }

private:
    std::vector<qint64> m_lineStarts;
};

bool isSpace(char c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

/**
 * @brief A whole number as dlib's `string_cast<long>` reads it: leading blanks, an optional
 *        sign, decimal digits, or hexadecimal after `0x`; nothing after the number.
 */
std::optional<long long> parseInteger(const QString& text)
{
    const std::string s = text.toStdString();
    if (s.size() > 2 && s[0] == '0' && s[1] == 'x') {
        unsigned long long v = 0;
        const auto [end, ec] = std::from_chars(s.data() + 2, s.data() + s.size(), v, 16);
        if (ec != std::errc() || end != s.data() + s.size()
            || v > static_cast<unsigned long long>(std::numeric_limits<long long>::max())) {
            return std::nullopt;
        }
        return static_cast<long long>(v);
    }
    const char* p = s.data();
    const char* const last = s.data() + s.size();
    while (p != last && isSpace(*p)) {
        ++p;
    }
    if (p != last && *p == '+') {
        ++p;
    }
    long long v = 0;
    const auto [end, ec] = std::from_chars(p, last, v);
    if (ec != std::errc() || end != last) {
        return std::nullopt;
    }
    return v;
}

/** @brief A double as dlib's `string_cast<double>` (an `istream`) reads it; finite only. */
std::optional<double> parseDouble(const QString& text)
{
    const std::string s = text.toStdString();
    const char* p = s.data();
    const char* const last = s.data() + s.size();
    while (p != last && isSpace(*p)) {
        ++p;
    }
    if (p != last && *p == '+' && p + 1 != last && *(p + 1) != '-') {
        ++p;
    }
    double v = 0;
    const auto [end, ec] = std::from_chars(p, last, v, std::chars_format::general);
    if (ec != std::errc() || end != last || !std::isfinite(v)) {
        return std::nullopt;
    }
    return v;
}

/** @brief A bool as dlib's `string_cast<bool>`: `1`, `0`, `true`, `false` (any case). */
std::optional<bool> parseBool(const QString& text)
{
    if (text == QLatin1String("1")
        || text.compare(QLatin1String("true"), Qt::CaseInsensitive) == 0) {
        return true;
    }
    if (text == QLatin1String("0")
        || text.compare(QLatin1String("false"), Qt::CaseInsensitive) == 0) {
        return false;
    }
    return std::nullopt;
}

/** The reader: one pass of QXmlStreamReader over the decoded text, collecting problems. */
class Reader
{
public:
    Reader(const QString& text, const QString& path, QStringList* errors, bool firstOnly,
        QStringList* imagePositions)
        : m_text(text)
        , m_positions(text)
        , m_xml(text)
        , m_path(path)
        , m_errors(errors)
        , m_firstOnly(firstOnly)
        , m_imagePositions(imagePositions)
    { }

    std::optional<ImglabDataset> read()
    {
        ImglabDataset dataset;
        bool sawRoot = false;
        while (!stop() && next() != QXmlStreamReader::Invalid) {
            if (m_token == QXmlStreamReader::EndDocument) {
                break;
            }
            if (m_token == QXmlStreamReader::DTD) {
                // dlib writes none; one would declare entities that a kept element may use.
                problem(m_xml.characterOffset(),
                    QStringLiteral("a document type declaration (<!DOCTYPE>) is not part of "
                                   "the imglab format"));
                return std::nullopt;
            }
            if (m_token != QXmlStreamReader::StartElement) {
                continue;
            }
            if (m_xml.name() != QLatin1String("dataset")) {
                problem(m_start,
                    QStringLiteral("the root element must be <dataset>, not <%1>")
                        .arg(m_xml.qualifiedName().toString()));
                return std::nullopt;
            }
            sawRoot = true;
            dataset.extras = attributeExtras({});
            readDataset(&dataset);
        }
        if (m_xml.hasError() && !stop()) {
            problem(m_xml.characterOffset(), m_xml.errorString());
        } else if (!sawRoot && !stop()) {
            problem(m_xml.characterOffset(), QStringLiteral("no <dataset> element"));
        }
        if (!m_errors->isEmpty()) {
            return std::nullopt;
        }
        return dataset;
    }

private:
    QXmlStreamReader::TokenType next()
    {
        m_token = m_xml.readNext();
        if (m_token == QXmlStreamReader::StartElement) {
            // A start tag holds no '<' but its first: the last one before its end is where it
            // begins (the reader's offset before the token is past it already).
            m_start = std::max<qint64>(
                0, m_text.lastIndexOf(QLatin1Char('<'), m_xml.characterOffset() - 1));
        }
        return m_token;
    }

    bool stop() const { return m_fatal || (m_firstOnly && !m_errors->isEmpty()); }

    void problem(qint64 offset, const QString& what)
    {
        if (m_firstOnly && !m_errors->isEmpty()) {
            return;
        }
        m_errors->append(QStringLiteral("%1:%2: %3").arg(m_path, m_positions.at(offset), what));
    }

    /**
     * @brief Reads the children of the current element up to its end tag; @p child handles a
     *        start element and returns false when it does not know it (it is then kept whole
     *        in @p extras).
     */
    template <typename Child> void readChildren(std::vector<XmlExtra>* extras, Child child)
    {
        while (!stop()) {
            switch (next()) {
            case QXmlStreamReader::StartElement:
                if (!child()) {
                    keepElement(extras);
                }
                break;
            case QXmlStreamReader::EndElement:
                return;
            case QXmlStreamReader::Invalid:
                m_fatal = true;
                problem(m_xml.characterOffset(), m_xml.errorString());
                return;
            default:
                break;
            }
        }
    }

    /** The current start element, copied as written up to and including its end tag. */
    void keepElement(std::vector<XmlExtra>* extras)
    {
        const qint64 from = m_start;
        const QString name = m_xml.qualifiedName().toString();
        m_xml.skipCurrentElement();
        if (m_xml.hasError()) {
            m_fatal = true;
            problem(m_xml.characterOffset(), m_xml.errorString());
            return;
        }
        extras->push_back({name, {}, m_text.mid(from, m_xml.characterOffset() - from)});
    }

    /** The element's text, trimmed (dlib trims `name`, `comment` and `label`). */
    QString text()
    {
        const QString t = m_xml.readElementText(QXmlStreamReader::IncludeChildElements).trimmed();
        if (m_xml.hasError()) {
            m_fatal = true;
            problem(m_xml.characterOffset(), m_xml.errorString());
        }
        return t;
    }

    /** The attributes of the current element not in @p known. */
    std::vector<XmlExtra> attributeExtras(std::initializer_list<const char*> known) const
    {
        std::vector<XmlExtra> extras;
        // Namespace declarations too: a kept attribute or element may use their prefixes.
        for (const QXmlStreamNamespaceDeclaration& n : m_xml.namespaceDeclarations()) {
            extras.push_back(
                {n.prefix().isEmpty() ? QStringLiteral("xmlns")
                                      : QStringLiteral("xmlns:") + n.prefix().toString(),
                    n.namespaceUri().toString(), {}});
        }
        for (const QXmlStreamAttribute& a : m_xml.attributes()) {
            const bool isKnown = std::any_of(known.begin(), known.end(),
                [&](const char* k) { return a.qualifiedName() == QLatin1String(k); });
            if (!isKnown) {
                extras.push_back({a.qualifiedName().toString(), a.value().toString(), {}});
            }
        }
        return extras;
    }

    /** A required whole-number attribute of the current element, within int. */
    std::optional<int> integer(const char* element, const char* name, bool required)
    {
        const QXmlStreamAttributes a = m_xml.attributes();
        if (!a.hasAttribute(QLatin1String(name))) {
            if (required) {
                problem(m_start,
                    QStringLiteral("<%1> without the '%2' attribute")
                        .arg(QLatin1String(element), QLatin1String(name)));
            }
            return std::nullopt;
        }
        const QString value = a.value(QLatin1String(name)).toString();
        const auto v = parseInteger(value);
        if (!v) {
            problem(m_start,
                QStringLiteral("<%1> %2='%3' is not a whole number")
                    .arg(QLatin1String(element), QLatin1String(name), value));
            return std::nullopt;
        }
        if (*v < std::numeric_limits<int>::min() || *v > std::numeric_limits<int>::max()) {
            problem(m_start,
                QStringLiteral("<%1> %2='%3' is out of range")
                    .arg(QLatin1String(element), QLatin1String(name), value));
            return std::nullopt;
        }
        return int(*v);
    }

    void readBool(const char* name, bool* out)
    {
        const QXmlStreamAttributes a = m_xml.attributes();
        if (!a.hasAttribute(QLatin1String(name))) {
            return;
        }
        const QString value = a.value(QLatin1String(name)).toString();
        if (const auto v = parseBool(value)) {
            *out = *v;
        } else {
            problem(m_start,
                QStringLiteral("<box> %1='%2' is not 0, 1, true or false")
                    .arg(QLatin1String(name), value));
        }
    }

    void readDouble(const char* name, double* out)
    {
        const QXmlStreamAttributes a = m_xml.attributes();
        if (!a.hasAttribute(QLatin1String(name))) {
            return;
        }
        const QString value = a.value(QLatin1String(name)).toString();
        if (const auto v = parseDouble(value)) {
            *out = *v;
        } else {
            problem(m_start,
                QStringLiteral("<box> %1='%2' is not a number").arg(QLatin1String(name), value));
        }
    }

    void readDataset(ImglabDataset* dataset)
    {
        readChildren(&dataset->extras, [&] {
            const auto name = m_xml.name();
            if (name == QLatin1String("name")) {
                dataset->name = text();
            } else if (name == QLatin1String("comment")) {
                dataset->comment = text();
            } else if (name == QLatin1String("images")) {
                // A second <images> adds its images; of its attributes only new names, as
                // one element is written back.
                for (XmlExtra& e : attributeExtras({})) {
                    auto& kept = dataset->imagesExtras;
                    const bool known = std::any_of(kept.begin(), kept.end(),
                        [&](const XmlExtra& k) { return !k.isElement() && k.name == e.name; });
                    if (!known) {
                        kept.push_back(std::move(e));
                    }
                }
                readChildren(&dataset->imagesExtras, [&] {
                    if (m_xml.name() != QLatin1String("image")) {
                        return false;
                    }
                    readImage(dataset);
                    return true;
                });
            } else {
                return false;
            }
            return true;
        });
    }

    void readImage(ImglabDataset* dataset)
    {
        ImglabImage image;
        if (m_imagePositions) {
            m_imagePositions->append(m_positions.at(m_start));
        }
        const QXmlStreamAttributes a = m_xml.attributes();
        if (a.hasAttribute(QLatin1String("file"))) {
            image.file = a.value(QLatin1String("file")).toString();
        } else {
            problem(m_start, QStringLiteral("<image> without the 'file' attribute"));
        }
        const auto width = integer("image", "width", false);
        const auto height = integer("image", "height", false);
        image.width = width.value_or(0);
        image.height = height.value_or(0);
        if (image.width < 0 || image.height < 0) {
            problem(m_start, QStringLiteral("<image> with a negative width or height"));
        }
        image.extras = attributeExtras({"file", "width", "height"});
        readChildren(&image.extras, [&] {
            if (m_xml.name() != QLatin1String("box")) {
                return false;
            }
            readBox(&image);
            return true;
        });
        dataset->images.push_back(std::move(image));
    }

    void readBox(ImglabImage* image)
    {
        ImglabBox box;
        const qint64 at = m_start;
        const auto top = integer("box", "top", true);
        const auto left = integer("box", "left", true);
        const auto width = integer("box", "width", true);
        const auto height = integer("box", "height", true);
        if ((width && *width < 0) || (height && *height < 0)) {
            problem(at, QStringLiteral("<box> with a negative width or height"));
        }
        if (top && left && width && height) {
            if (std::int64_t(*left) + *width > std::numeric_limits<int>::max()
                || std::int64_t(*top) + *height > std::numeric_limits<int>::max()) {
                problem(at, QStringLiteral("<box> reaches beyond the largest coordinate"));
            }
            box.rect = cv::Rect(*left, *top, *width, *height);
        }
        readBool("difficult", &box.difficult);
        readBool("truncated", &box.truncated);
        readBool("occluded", &box.occluded);
        readBool("ignore", &box.ignore);
        readDouble("angle", &box.angle);
        readDouble("age", &box.age);
        readDouble("pose", &box.pose);
        readDouble("detection_score", &box.detectionScore);
        const QXmlStreamAttributes a = m_xml.attributes();
        if (a.hasAttribute(QLatin1String("gender"))) {
            const auto g = a.value(QLatin1String("gender"));
            if (g == QLatin1String("male")) {
                box.gender = ImglabBox::Gender::Male;
            } else if (g == QLatin1String("female")) {
                box.gender = ImglabBox::Gender::Female;
            } else if (g != QLatin1String("unknown")) {
                problem(at,
                    QStringLiteral("<box> gender='%1' is not male, female or unknown")
                        .arg(g.toString()));
            }
        }
        box.extras = attributeExtras({"top", "left", "width", "height", "difficult", "truncated",
            "occluded", "ignore", "angle", "age", "gender", "pose", "detection_score"});
        readChildren(&box.extras, [&] {
            const auto name = m_xml.name();
            if (name == QLatin1String("label")) {
                box.label = text();
                return true;
            }
            if (name != QLatin1String("part")) {
                return false;
            }
            ImglabBox::Part part;
            const QXmlStreamAttributes pa = m_xml.attributes();
            if (pa.hasAttribute(QLatin1String("name"))) {
                part.name = pa.value(QLatin1String("name")).toString();
                const bool twice = std::any_of(box.parts.begin(), box.parts.end(),
                    [&](const ImglabBox::Part& p) { return p.name == part.name; });
                if (twice) {
                    problem(m_start,
                        QStringLiteral("<part> name='%1' appears twice in one <box>")
                            .arg(part.name));
                }
            } else {
                problem(m_start, QStringLiteral("<part> without the 'name' attribute"));
            }
            part.position.x = integer("part", "x", true).value_or(0);
            part.position.y = integer("part", "y", true).value_or(0);
            part.extras = attributeExtras({"name", "x", "y"});
            readChildren(&part.extras, [] { return false; });
            box.parts.push_back(std::move(part));
            return true;
        });
        image->boxes.push_back(std::move(box));
    }

    const QString& m_text;
    Positions m_positions;
    QXmlStreamReader m_xml;
    QString m_path;
    QStringList* m_errors;
    bool m_firstOnly;
    QStringList* m_imagePositions;
    bool m_fatal = false;
    qint64 m_start = 0; ///< where the current start tag begins
    QXmlStreamReader::TokenType m_token = QXmlStreamReader::NoToken;
};

// ---- Writing ---------------------------------------------------------------------------------

/**
 * Writes text in the dataset's encoding. In ISO-8859-1, a character it lacks becomes a
 * reference in escaped text; in markup (a kept element, an attribute's name) it cannot, and
 * the encoder notes that it failed.
 */
class Encoder
{
public:
    explicit Encoder(bool latin1)
        : m_latin1(latin1)
    { }

    QByteArray operator()(const QString& s, bool markup = false)
    {
        if (!m_latin1) {
            return s.toUtf8();
        }
        QByteArray out;
        out.reserve(s.size());
        for (const char32_t c : s.toUcs4()) {
            if (c <= 0xFF) {
                out += char(c);
            } else {
                m_failed = m_failed || markup;
                out += "&#" + QByteArray::number(uint(c)) + ';';
            }
        }
        return out;
    }

    bool failed() const { return m_failed; }

private:
    bool m_latin1;
    bool m_failed = false;
};

/** @p s escaped for XML: text keeps newlines and tabs, an attribute (single-quoted) does not. */
QString escape(const QString& s, bool attribute)
{
    QString out;
    out.reserve(s.size());
    for (const QChar c : s) {
        switch (c.unicode()) {
        case '&':
            out += QLatin1String("&amp;");
            break;
        case '<':
            out += QLatin1String("&lt;");
            break;
        case '>':
            out += QLatin1String("&gt;");
            break;
        case '\r':
            out += QLatin1String("&#13;");
            break;
        case '\'':
            out += attribute ? QLatin1String("&apos;") : QLatin1String("'");
            break;
        case '\n':
            out += attribute ? QLatin1String("&#10;") : QLatin1String("\n");
            break;
        case '\t':
            out += attribute ? QLatin1String("&#9;") : QLatin1String("\t");
            break;
        default:
            out += c;
        }
    }
    return out;
}

QString escapeText(const QString& s)
{
    return escape(s, false);
}

QString escapeAttribute(const QString& s)
{
    return escape(s, true);
}

/** A double as dlib writes it (`ostream`, 6 significant digits), more only when 6 lose it. */
QByteArray number(double v)
{
    char buffer[40];
    for (int digits = 6; digits <= 17; ++digits) {
        std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
        if (std::strtod(buffer, nullptr) == v) {
            break;
        }
    }
    return QByteArray(buffer);
}

class Writer
{
public:
    explicit Writer(bool latin1)
        : m_encode(latin1)
    { }

    void attribute(const char* name, const QByteArray& value)
    {
        m_out += ' ';
        m_out += name;
        m_out += "='" + value + '\'';
    }
    void attribute(const char* name, long long value)
    {
        attribute(name, QByteArray::number(value));
    }
    void attribute(const char* name, double value) { attribute(name, number(value)); }
    void attribute(const char* name, const QString& value)
    {
        attribute(name, m_encode(escapeAttribute(value)));
    }
    /** The unknown attributes of @p extras. */
    void attributes(const std::vector<XmlExtra>& extras)
    {
        for (const XmlExtra& e : extras) {
            if (!e.isElement()) {
                m_out += ' ' + m_encode(e.name, true) + "='" + m_encode(escapeAttribute(e.value))
                    + '\'';
            }
        }
    }
    static bool hasElements(const std::vector<XmlExtra>& extras)
    {
        return std::any_of(
            extras.begin(), extras.end(), [](const XmlExtra& e) { return e.isElement(); });
    }
    /** The unknown elements of @p extras, one a line at @p indent. */
    void elements(const std::vector<XmlExtra>& extras, const char* indent)
    {
        for (const XmlExtra& e : extras) {
            if (e.isElement()) {
                m_out += indent + m_encode(e.xml, true) + '\n';
            }
        }
    }
    void text(const QString& s) { m_out += m_encode(escapeText(s)); }
    void raw(const char* s) { m_out += s; }

    QByteArray& bytes() { return m_out; }
    bool failed() const { return m_encode.failed(); }

private:
    Encoder m_encode;
    QByteArray m_out;
};

void writeBox(Writer& w, const ImglabBox& b)
{
    w.raw("    <box");
    w.attribute("top", (long long)b.rect.y);
    w.attribute("left", (long long)b.rect.x);
    w.attribute("width", (long long)b.rect.width);
    w.attribute("height", (long long)b.rect.height);
    if (b.difficult) {
        w.attribute("difficult", QByteArray("1"));
    }
    if (b.truncated) {
        w.attribute("truncated", QByteArray("1"));
    }
    if (b.occluded) {
        w.attribute("occluded", QByteArray("1"));
    }
    if (b.ignore) {
        w.attribute("ignore", QByteArray("1"));
    }
    if (b.angle != 0) {
        w.attribute("angle", b.angle);
    }
    if (b.age != 0) {
        w.attribute("age", b.age);
    }
    if (b.gender == ImglabBox::Gender::Female) {
        w.attribute("gender", QByteArray("female"));
    } else if (b.gender == ImglabBox::Gender::Male) {
        w.attribute("gender", QByteArray("male"));
    }
    if (b.pose != 0) {
        w.attribute("pose", b.pose);
    }
    if (b.detectionScore != 0) {
        w.attribute("detection_score", b.detectionScore);
    }
    w.attributes(b.extras);
    if (b.label.isEmpty() && b.parts.empty() && !Writer::hasElements(b.extras)) {
        w.raw("/>\n");
        return;
    }
    w.raw(">\n");
    if (!b.label.isEmpty()) {
        w.raw("      <label>");
        w.text(b.label);
        w.raw("</label>\n");
    }
    // dlib's std::map<std::string, point> orders the parts by the bytes of their names.
    std::vector<const ImglabBox::Part*> parts;
    for (const ImglabBox::Part& p : b.parts) {
        parts.push_back(&p);
    }
    std::stable_sort(
        parts.begin(), parts.end(), [](const ImglabBox::Part* l, const ImglabBox::Part* r) {
            return l->name.toUtf8() < r->name.toUtf8();
        });
    for (const ImglabBox::Part* p : parts) {
        w.raw("      <part");
        w.attribute("name", p->name);
        w.attribute("x", (long long)p->position.x);
        w.attribute("y", (long long)p->position.y);
        w.attributes(p->extras);
        if (Writer::hasElements(p->extras)) {
            w.raw(">\n");
            w.elements(p->extras, "        ");
            w.raw("      </part>\n");
        } else {
            w.raw("/>\n");
        }
    }
    w.elements(b.extras, "      ");
    w.raw("    </box>\n");
}

} // namespace

QByteArray ImglabDataset::toXml() const
{
    if (!latin1Bytes) {
        return write(false);
    }
    // ISO-8859-1 as read, unless markup needs more, or unless the bytes would read back as
    // UTF-8 (all their high bytes happening to form UTF-8): UTF-8 then keeps every string.
    bool failed = false;
    QByteArray bytes = write(true, &failed);
    QStringDecoder utf8(QStringDecoder::Utf8, QStringDecoder::Flag::Stateless);
    const QString asUtf8 = utf8.decode(bytes);
    const bool readsAsUtf8 = !utf8.hasError() && asUtf8.size() != bytes.size();
    return failed || readsAsUtf8 ? write(false) : bytes;
}

QByteArray ImglabDataset::write(bool latin1, bool* failed) const
{
    Writer w(latin1);
    w.raw("<?xml version='1.0' encoding='ISO-8859-1'?>\n"
          "<?xml-stylesheet type='text/xsl' href='image_metadata_stylesheet.xsl'?>\n"
          "<dataset");
    w.attributes(extras);
    w.raw(">\n<name>");
    w.text(name);
    w.raw("</name>\n<comment>");
    w.text(comment);
    w.raw("</comment>\n");
    w.elements(extras, "");
    w.raw("<images");
    w.attributes(imagesExtras);
    w.raw(">\n");
    w.elements(imagesExtras, "");
    for (const ImglabImage& image : images) {
        w.raw("  <image");
        w.attribute("file", image.file);
        // dlib writes both when both are set; one alone is written too (with the other's 0),
        // which dlib reads as it is, rather than lost.
        if (image.width != 0 || image.height != 0) {
            w.attribute("width", (long long)image.width);
            w.attribute("height", (long long)image.height);
        }
        w.attributes(image.extras);
        w.raw(">\n");
        for (const ImglabBox& b : image.boxes) {
            writeBox(w, b);
        }
        w.elements(image.extras, "    ");
        w.raw("  </image>\n");
    }
    w.raw("</images>\n</dataset>");
    if (failed) {
        *failed = w.failed();
    }
    return w.bytes();
}

std::optional<ImglabDataset> ImglabDataset::fromXml(const QByteArray& bytes, const QString& path,
    QStringList* errors, bool firstOnly, QStringList* imagePositions)
{
    // dlib writes the bytes of its strings under an ISO-8859-1 declaration: UTF-8 when they are
    // UTF-8 (they are on Linux), else each byte is one ISO-8859-1 character.
    QStringDecoder utf8(QStringDecoder::Utf8, QStringDecoder::Flag::Stateless);
    QString text = utf8.decode(bytes);
    const bool latin1 = utf8.hasError();
    if (latin1) {
        text = QString::fromLatin1(bytes);
    }
    errors->clear();
    if (imagePositions) {
        imagePositions->clear();
    }
    Reader reader(text, path, errors, firstOnly, imagePositions);
    auto dataset = reader.read();
    if (dataset) {
        dataset->latin1Bytes = latin1;
    }
    return dataset;
}

std::optional<ImglabDataset> ImglabDataset::load(const QString& path, QString* error)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        *error = QStringLiteral("%1: cannot be opened: %2").arg(path, file.errorString());
        return std::nullopt;
    }
    QStringList errors;
    auto dataset = fromXml(file.readAll(), path, &errors, true);
    if (!dataset) {
        *error = errors.value(0);
    }
    return dataset;
}

std::optional<ImglabDataset> ImglabDataset::check(
    const QString& path, QStringList* errors, QStringList* imagePositions)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        errors->clear();
        errors->append(
            QStringLiteral("%1:1:1: cannot be opened: %2").arg(path, file.errorString()));
        return std::nullopt;
    }
    return fromXml(file.readAll(), path, errors, false, imagePositions);
}

bool ImglabDataset::save(const QString& path, QString* error) const
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        *error = QStringLiteral("%1: cannot be written: %2").arg(path, file.errorString());
        return false;
    }
    const QByteArray bytes = toXml();
    if (file.write(bytes) != bytes.size() || !file.commit()) {
        *error = QStringLiteral("%1: write failed: %2").arg(path, file.errorString());
        return false;
    }
    return true;
}

QString ImglabDataset::resolve(const QString& datasetPath, const QString& file)
{
    if (QFileInfo(file).isAbsolute()) {
        return file;
    }
    return QFileInfo(datasetPath).absoluteDir().filePath(file);
}

} // namespace tandem
