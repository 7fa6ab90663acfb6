#include "estimation/profilefile.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

namespace tandem {

bool saveDistanceProfile(const QString& path, const DistanceProfile& p,
    const CalibrationResult* fit, int samples, QString* error)
{
    QJsonObject o{{QStringLiteral("model"), QStringLiteral("d(w) = a1 exp(-b1 w) + a2 exp(-b2 w)")},
        {QStringLiteral("a1"), p.a1}, {QStringLiteral("b1"), p.b1}, {QStringLiteral("a2"), p.a2},
        {QStringLiteral("b2"), p.b2}};
    if (fit) {
        o.insert(QStringLiteral("samples"), samples);
        o.insert(QStringLiteral("rms_residual_cm"), fit->rmsResidualCm);
        o.insert(QStringLiteral("max_abs_residual_cm"), fit->maxAbsResidualCm);
        o.insert(QStringLiteral("converged"), fit->converged);
    }
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)
        || file.write(QJsonDocument(o).toJson(QJsonDocument::Indented)) < 0 || !file.commit()) {
        *error = QStringLiteral("%1: cannot be written: %2").arg(path, file.errorString());
        return false;
    }
    return true;
}

std::optional<DistanceProfile> loadDistanceProfile(const QString& path, QString* error)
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
    const QJsonObject o = doc.object();
    DistanceProfile p;
    for (auto [name, value] : {std::pair{"a1", &p.a1}, std::pair{"b1", &p.b1},
             std::pair{"a2", &p.a2}, std::pair{"b2", &p.b2}}) {
        const QJsonValue v = o.value(QLatin1String(name));
        if (!v.isDouble() || !(v.toDouble() > 0)) {
            *error = QStringLiteral("%1: field '%2' must be a positive number")
                         .arg(path, QLatin1String(name));
            return std::nullopt;
        }
        *value = v.toDouble();
    }
    return p;
}

} // namespace tandem
