#include "detection/detectionformat.h"

#include <QJsonArray>

namespace tandem {

namespace {

QJsonArray rectToJson(const cv::Rect& r)
{
    return QJsonArray{r.x, r.y, r.width, r.height};
}

} // namespace

QString csvField(const QString& text)
{
    if (!text.contains(QLatin1Char(',')) && !text.contains(QLatin1Char('"'))
        && !text.contains(QLatin1Char('\n'))) {
        return text;
    }
    QString quoted = text;
    quoted.replace(QLatin1String("\""), QLatin1String("\"\""));
    return QLatin1Char('"') + quoted + QLatin1Char('"');
}

QString detectionCsvHeader()
{
    return QStringLiteral(
        "frame,cascade,raw_hits,neighbours,x,y,width,height,selected,hit,search,view_class,file,"
        "partial");
}

QStringList detectionCsvRows(
    int frame, const QString& file, const FrameDetection& detection, const QStringList& names)
{
    QStringList rows;
    const Decision& d = detection.decision;
    const QString viewClass = viewClassName(d.viewClass);
    const QString mode = QString::fromLatin1(searchModeName(detection.mode));
    for (int i = 0; i < int(detection.cascades.size()); ++i) {
        const CascadeDetection& c = detection.cascades[size_t(i)];
        QString rect = QStringLiteral(",,,");
        if (c.representative) {
            const cv::Rect& r = *c.representative;
            rect = QStringLiteral("%1,%2,%3,%4").arg(r.x).arg(r.y).arg(r.width).arg(r.height);
        }
        rows << QStringLiteral("%1,%2,%3,%4,%5,%6,%7,%8,%9,%10,%11")
                    .arg(frame)
                    .arg(csvField(names.value(i)))
                    .arg(c.rawHits.size())
                    .arg(c.neighbours)
                    .arg(rect)
                    .arg(d.selected == i ? 1 : 0)
                    .arg(d.selected == i && d.hit ? 1 : 0)
                    .arg(mode, viewClass, csvField(file))
                    .arg(d.selected == i && d.hit && d.partial ? 1 : 0);
    }
    return rows;
}

QJsonObject detectionToJson(
    int frame, const QString& file, const FrameDetection& detection, const QStringList& names)
{
    QJsonArray cascades;
    for (int i = 0; i < int(detection.cascades.size()); ++i) {
        const CascadeDetection& c = detection.cascades[size_t(i)];
        QJsonArray raw;
        for (const cv::Rect& r : c.rawHits) {
            raw.append(rectToJson(r));
        }
        QJsonObject cascade{{QStringLiteral("cascade"), names.value(i)},
            {QStringLiteral("raw_hits"), raw}, {QStringLiteral("neighbours"), c.neighbours}};
        cascade.insert(QStringLiteral("representative"),
            c.representative ? QJsonValue(rectToJson(*c.representative)) : QJsonValue());
        if (!c.scores.empty() || c.score) {
            // A kind that scores its windows (the BoW detector): each raw hit's and the
            // representative's score; cascades' objects stay as they are.
            QJsonArray scores;
            for (const double v : c.scores) {
                scores.append(v);
            }
            cascade.insert(QStringLiteral("scores"), scores);
            cascade.insert(QStringLiteral("score"), c.score ? QJsonValue(*c.score) : QJsonValue());
        }
        cascades.append(cascade);
    }
    const Decision& d = detection.decision;
    QJsonObject decision{{QStringLiteral("selected"),
                             d.selected >= 0 ? QJsonValue(names.value(d.selected)) : QJsonValue()},
        {QStringLiteral("hit"), d.hit}, {QStringLiteral("share_percent"), d.sharePercent},
        {QStringLiteral("view_class"), viewClassName(d.viewClass)},
        {QStringLiteral("partial"), d.partial}};
    decision.insert(QStringLiteral("location"),
        d.location ? QJsonValue(rectToJson(*d.location)) : QJsonValue());

    QJsonObject search{
        {QStringLiteral("mode"), QString::fromLatin1(searchModeName(detection.mode))},
        {QStringLiteral("region"), rectToJson(detection.searchRegion)},
        {QStringLiteral("min_size"), QJsonArray{detection.minSize.width, detection.minSize.height}},
        {QStringLiteral("max_size"),
            QJsonArray{detection.maxSize.width, detection.maxSize.height}}};

    QJsonObject out{{QStringLiteral("frame"), frame}, {QStringLiteral("cascades"), cascades},
        {QStringLiteral("decision"), decision}, {QStringLiteral("search"), search},
        {QStringLiteral("detect_ms"), detection.detectMs}};
    if (!detection.agents.empty() || !detection.searchRegions.empty()) {
        // Several agents (SearchOptions::agents): only then, so one leader's objects stay.
        QJsonArray agents;
        for (const AgentDetection& a : detection.agents) {
            agents.append(QJsonObject{{QStringLiteral("location"), rectToJson(a.location)},
                {QStringLiteral("selected"), names.value(a.selected)},
                {QStringLiteral("neighbours"), a.neighbours},
                {QStringLiteral("view_class"), viewClassName(a.viewClass)},
                {QStringLiteral("partial"), a.partial}});
        }
        out.insert(QStringLiteral("agents"), agents);
        QJsonArray regions;
        for (const cv::Rect& r : detection.searchRegions) {
            regions.append(rectToJson(r));
        }
        out.insert(QStringLiteral("search_regions"), regions);
    }
    if (!file.isEmpty()) {
        out.insert(QStringLiteral("file"), file);
    }
    return out;
}

} // namespace tandem
