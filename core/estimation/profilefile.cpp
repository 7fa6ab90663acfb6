#include "estimation/profilefile.h"

#include <cmath>

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

namespace tandem {

namespace {

QJsonObject profileObject(const DistanceProfile& p)
{
    return {{QStringLiteral("a1"), p.a1}, {QStringLiteral("b1"), p.b1},
        {QStringLiteral("a2"), p.a2}, {QStringLiteral("b2"), p.b2}};
}

bool readProfile(const QJsonObject& o, const QString& path, const QString& prefix,
    DistanceProfile* p, QString* error)
{
    for (auto [name, value] : {std::pair{"a1", &p->a1}, std::pair{"b1", &p->b1},
             std::pair{"a2", &p->a2}, std::pair{"b2", &p->b2}}) {
        const QJsonValue v = o.value(QLatin1String(name));
        if (!v.isDouble() || !(v.toDouble() > 0)) {
            *error = QStringLiteral("%1: field '%2%3' must be a positive number")
                         .arg(path, prefix, QLatin1String(name));
            return false;
        }
        *value = v.toDouble();
    }
    return true;
}

QJsonObject rowObject(const RowProfile& r)
{
    return {{QStringLiteral("k"), r.k}, {QStringLiteral("y0"), r.y0}, {QStringLiteral("c"), r.c}};
}

bool readRow(
    const QJsonObject& o, const QString& path, const QString& prefix, RowProfile* r, QString* error)
{
    for (auto [name, value] :
        {std::pair{"k", &r->k}, std::pair{"y0", &r->y0}, std::pair{"c", &r->c}}) {
        const QJsonValue v = o.value(QLatin1String(name));
        if (!v.isDouble()) {
            *error = QStringLiteral("%1: field '%2%3' must be a number")
                         .arg(path, prefix, QLatin1String(name));
            return false;
        }
        *value = v.toDouble();
    }
    if (!r->valid()) {
        *error = QStringLiteral("%1: field '%2k' must be positive").arg(path, prefix);
        return false;
    }
    return true;
}

std::optional<QJsonObject> readObject(const QString& path, QString* error)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        *error = QStringLiteral("%1: cannot be read: %2").arg(path, file.errorString());
        return std::nullopt;
    }
    QJsonParseError parse;
    const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &parse);
    if (parse.error != QJsonParseError::NoError || !doc.isObject()) {
        *error = QStringLiteral("%1: not a JSON object (%2 at byte %3)")
                     .arg(path, parse.errorString())
                     .arg(parse.offset);
        return std::nullopt;
    }
    return doc.object();
}

} // namespace

double DistanceCalibration::standardWidth(double widthPx, ViewClass c) const
{
    const std::optional<DistanceProfile>& own = roleCovers(CascadeRole::FrontBack, c) ? frontBack
        : roleCovers(CascadeRole::Side, c)                                            ? side
                                           : std::nullopt;
    return own ? profile.widthPx(own->distanceCm(widthPx)) : widthPx;
}

double DistanceCalibration::standardRow(double rowPx, ViewClass c) const
{
    const std::optional<RowProfile>& own = roleCovers(CascadeRole::FrontBack, c) ? rowFrontBack
        : roleCovers(CascadeRole::Side, c)                                       ? rowSide
                                                                                 : std::nullopt;
    if (!own || !row.valid()) {
        return rowPx;
    }
    const double d = own->distanceCm(rowPx);
    return std::isfinite(d) ? row.rowPx(d) : rowPx;
}

bool saveDistanceCalibration(
    const QString& path, const DistanceCalibration& c, const QString& comment, QString* error)
{
    QJsonObject o = profileObject(c.profile);
    o.insert(QStringLiteral("model"), QStringLiteral("d(w) = a1 exp(-b1 w) + a2 exp(-b2 w)"));
    o.insert(QStringLiteral("comment"), comment);
    o.insert(QStringLiteral("robot_width_cm"), c.robotWidthCm);
    if (c.frontBack) {
        o.insert(QStringLiteral("front_back"), profileObject(*c.frontBack));
    }
    if (c.side) {
        o.insert(QStringLiteral("side"), profileObject(*c.side));
    }
    if (c.row.valid()) {
        QJsonObject row = rowObject(c.row);
        row.insert(QStringLiteral("model"), QStringLiteral("d(y) = k / (y - y0) + c"));
        if (c.rowFrontBack) {
            row.insert(QStringLiteral("front_back"), rowObject(*c.rowFrontBack));
        }
        if (c.rowSide) {
            row.insert(QStringLiteral("side"), rowObject(*c.rowSide));
        }
        o.insert(QStringLiteral("row"), row);
    }
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)
        || file.write(QJsonDocument(o).toJson(QJsonDocument::Indented)) < 0 || !file.commit()) {
        *error = QStringLiteral("%1: cannot be written: %2").arg(path, file.errorString());
        return false;
    }
    return true;
}

std::optional<DistanceCalibration> loadDistanceCalibration(const QString& path, QString* error)
{
    const auto o = readObject(path, error);
    if (!o) {
        return std::nullopt;
    }
    DistanceCalibration c;
    if (!readProfile(*o, path, QString(), &c.profile, error)) {
        return std::nullopt;
    }
    for (auto [name, group] : {std::pair{"front_back", &c.frontBack}, std::pair{"side", &c.side}}) {
        if (!o->contains(QLatin1String(name))) {
            continue;
        }
        DistanceProfile p;
        if (!readProfile(o->value(QLatin1String(name)).toObject(), path,
                QLatin1String(name) + QLatin1Char('.'), &p, error)) {
            return std::nullopt;
        }
        *group = p;
    }
    if (o->contains(QStringLiteral("robot_width_cm"))) {
        const QJsonValue v = o->value(QStringLiteral("robot_width_cm"));
        if (!v.isDouble() || !(v.toDouble() > 0)) {
            *error
                = QStringLiteral("%1: field 'robot_width_cm' must be a positive number").arg(path);
            return std::nullopt;
        }
        c.robotWidthCm = v.toDouble();
    }
    if (o->contains(QStringLiteral("row"))) {
        const QJsonObject row = o->value(QStringLiteral("row")).toObject();
        if (!readRow(row, path, QStringLiteral("row."), &c.row, error)) {
            return std::nullopt;
        }
        for (auto [name, group] :
            {std::pair{"front_back", &c.rowFrontBack}, std::pair{"side", &c.rowSide}}) {
            if (!row.contains(QLatin1String(name))) {
                continue;
            }
            RowProfile p;
            if (!readRow(row.value(QLatin1String(name)).toObject(), path,
                    QStringLiteral("row.") + QLatin1String(name) + QLatin1Char('.'), &p, error)) {
                return std::nullopt;
            }
            *group = p;
        }
    }
    return c;
}

std::optional<DistanceProfile> loadDistanceProfile(const QString& path, QString* error)
{
    const auto c = loadDistanceCalibration(path, error);
    return c ? std::optional<DistanceProfile>(c->profile) : std::nullopt;
}

} // namespace tandem
