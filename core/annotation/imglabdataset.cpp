#include "annotation/imglabdataset.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QXmlStreamReader>
#include <QXmlStreamWriter>

namespace tandem {

namespace {

bool readInt(const QXmlStreamAttributes& a, const char* name, int* out)
{
    bool ok = false;
    *out = a.value(QLatin1String(name)).toInt(&ok);
    return ok;
}

} // namespace

std::optional<ImglabDataset> ImglabDataset::load(const QString& path, QString* error)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        *error = QStringLiteral("%1: cannot be opened: %2").arg(path, file.errorString());
        return std::nullopt;
    }
    QXmlStreamReader xml(&file);
    ImglabDataset dataset;
    auto fail = [&](const QString& problem) {
        *error = QStringLiteral("%1:%2: %3").arg(path).arg(xml.lineNumber()).arg(problem);
        return std::nullopt;
    };
    bool sawDataset = false;
    ImglabImage* image = nullptr;
    ImglabBox* box = nullptr;
    while (!xml.atEnd()) {
        const auto token = xml.readNext();
        if (token == QXmlStreamReader::StartElement) {
            const auto name = xml.name();
            const QXmlStreamAttributes a = xml.attributes();
            if (name == QLatin1String("dataset")) {
                sawDataset = true;
            } else if (!sawDataset) {
                return fail(QStringLiteral("the root element must be <dataset>, not <%1>")
                                .arg(name.toString()));
            } else if (name == QLatin1String("name")) {
                dataset.name = xml.readElementText();
            } else if (name == QLatin1String("comment")) {
                dataset.comment = xml.readElementText();
            } else if (name == QLatin1String("image")) {
                if (!a.hasAttribute(QLatin1String("file"))) {
                    return fail(QStringLiteral("<image> without a file attribute"));
                }
                dataset.images.push_back({a.value(QLatin1String("file")).toString(), {}});
                image = &dataset.images.back();
            } else if (name == QLatin1String("box")) {
                if (!image) {
                    return fail(QStringLiteral("<box> outside an <image>"));
                }
                ImglabBox b;
                int top = 0;
                int left = 0;
                int width = 0;
                int height = 0;
                if (!readInt(a, "top", &top) || !readInt(a, "left", &left)
                    || !readInt(a, "width", &width) || !readInt(a, "height", &height)) {
                    return fail(QStringLiteral("<box> needs whole-number top, left, width and "
                                               "height attributes"));
                }
                if (width < 0 || height < 0) {
                    return fail(QStringLiteral("<box> with a negative width or height"));
                }
                b.rect = cv::Rect(left, top, width, height);
                b.ignore = a.value(QLatin1String("ignore")) == QLatin1String("1");
                image->boxes.push_back(b);
                box = &image->boxes.back();
            } else if (name == QLatin1String("label")) {
                if (!box) {
                    return fail(QStringLiteral("<label> outside a <box>"));
                }
                box->label = xml.readElementText().trimmed();
            } else if (name == QLatin1String("part")) {
                if (!box) {
                    return fail(QStringLiteral("<part> outside a <box>"));
                }
                int x = 0;
                int y = 0;
                if (!readInt(a, "x", &x) || !readInt(a, "y", &y)) {
                    return fail(QStringLiteral("<part> needs whole-number x and y attributes"));
                }
                box->parts.push_back({a.value(QLatin1String("name")).toString(), {x, y}});
            }
        } else if (token == QXmlStreamReader::EndElement) {
            if (xml.name() == QLatin1String("box")) {
                box = nullptr;
            } else if (xml.name() == QLatin1String("image")) {
                image = nullptr;
                box = nullptr;
            }
        }
    }
    if (xml.hasError()) {
        return fail(xml.errorString());
    }
    if (!sawDataset) {
        return fail(QStringLiteral("no <dataset> element"));
    }
    return dataset;
}

bool ImglabDataset::save(const QString& path, QString* error) const
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        *error = QStringLiteral("%1: cannot be written: %2").arg(path, file.errorString());
        return false;
    }
    QXmlStreamWriter xml(&file);
    xml.setAutoFormatting(true);
    xml.setAutoFormattingIndent(2);
    xml.writeStartDocument();
    xml.writeStartElement(QStringLiteral("dataset"));
    xml.writeTextElement(QStringLiteral("name"), name);
    xml.writeTextElement(QStringLiteral("comment"), comment);
    xml.writeStartElement(QStringLiteral("images"));
    for (const ImglabImage& image : images) {
        xml.writeStartElement(QStringLiteral("image"));
        xml.writeAttribute(QStringLiteral("file"), image.file);
        for (const ImglabBox& b : image.boxes) {
            xml.writeStartElement(QStringLiteral("box"));
            xml.writeAttribute(QStringLiteral("top"), QString::number(b.rect.y));
            xml.writeAttribute(QStringLiteral("left"), QString::number(b.rect.x));
            xml.writeAttribute(QStringLiteral("width"), QString::number(b.rect.width));
            xml.writeAttribute(QStringLiteral("height"), QString::number(b.rect.height));
            if (b.ignore) {
                xml.writeAttribute(QStringLiteral("ignore"), QStringLiteral("1"));
            }
            if (!b.label.isEmpty()) {
                xml.writeTextElement(QStringLiteral("label"), b.label);
            }
            for (const ImglabBox::Part& p : b.parts) {
                xml.writeStartElement(QStringLiteral("part"));
                xml.writeAttribute(QStringLiteral("name"), p.name);
                xml.writeAttribute(QStringLiteral("x"), QString::number(p.position.x));
                xml.writeAttribute(QStringLiteral("y"), QString::number(p.position.y));
                xml.writeEndElement();
            }
            xml.writeEndElement();
        }
        xml.writeEndElement();
    }
    xml.writeEndElement();
    xml.writeEndElement();
    xml.writeEndDocument();
    if (xml.hasError() || !file.commit()) {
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
