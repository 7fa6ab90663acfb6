#include "followcsv.h"

namespace tandem::cli {

namespace {

QString cell(const std::optional<double>& v)
{
    return v ? QString::number(*v, 'f', 2) : QString();
}

QString number(double v, int decimals = 2)
{
    return QString::number(v, 'f', decimals);
}

} // namespace

QString FollowCsv::header(bool truth)
{
    // The truth columns of follow --sim in their places; a real robot's run leaves them out.
    QStringList columns{QStringLiteral("t_s")};
    if (truth) {
        columns << QStringLiteral("true_distance_cm");
    }
    columns << QStringLiteral("raw_distance_cm") << QStringLiteral("ekf_distance_cm");
    if (truth) {
        columns << QStringLiteral("true_offset_cm");
    }
    columns << QStringLiteral("raw_offset_cm") << QStringLiteral("ekf_offset_cm")
            << QStringLiteral("median_distance_cm") << QStringLiteral("median_offset_cm")
            << QStringLiteral("left_cm_s") << QStringLiteral("right_cm_s")
            << QStringLiteral("tracking") << QStringLiteral("view_class");
    if (truth) {
        columns << QStringLiteral("true_yaw_deg");
    }
    columns << QStringLiteral("est_yaw_deg") << QStringLiteral("row_distance_cm")
            << QStringLiteral("inconsistent");
    if (truth) {
        columns << QStringLiteral("captured_distance_cm") << QStringLiteral("captured_offset_cm");
    }
    // Added last, so that readers of the older columns keep their places.
    columns << QStringLiteral("partial");
    return columns.join(QLatin1Char(','));
}

bool FollowCsv::open(const QString& path, bool truth, QString* error)
{
    m_file = std::make_unique<QSaveFile>(path);
    if (!m_file->open(QIODevice::WriteOnly | QIODevice::Text)) {
        *error = QStringLiteral("%1: cannot be written: %2").arg(path, m_file->errorString());
        m_file.reset();
        return false;
    }
    m_truth = truth;
    m_stream = std::make_unique<QTextStream>(m_file.get());
    *m_stream << header(truth) << '\n';
    return true;
}

void FollowCsv::write(double tS, const FollowStep& f, const QString& viewClass,
    const std::optional<double>& estimatedYawDeg, const FollowCsvTruth* truth)
{
    if (!m_stream) {
        return;
    }
    QTextStream& s = *m_stream;
    const bool t = m_truth && truth;
    s << number(tS) << ',';
    if (m_truth) {
        s << (t ? number(truth->distanceCm) : QString()) << ',';
    }
    s << cell(f.rawDistanceCm) << ',' << number(f.ekfDistanceCm) << ',';
    if (m_truth) {
        s << (t ? number(truth->offsetCm) : QString()) << ',';
    }
    s << cell(f.rawOffsetCm) << ',' << number(f.ekfOffsetCm) << ',' << number(f.medianDistanceCm)
      << ',' << number(f.medianOffsetCm) << ',' << number(f.leftCmS) << ',' << number(f.rightCmS)
      << ',' << (f.tracking ? 1 : 0) << ',' << viewClass << ',';
    if (m_truth) {
        s << (t ? number(truth->yawDeg, 1) : QString()) << ',';
    }
    s << cell(estimatedYawDeg) << ',' << cell(f.rowDistanceCm) << ',' << (f.inconsistent ? 1 : 0);
    if (m_truth) {
        s << ',' << (t ? cell(truth->capturedDistanceCm) : QString()) << ','
          << (t ? cell(truth->capturedOffsetCm) : QString());
    }
    s << ',' << (f.partial ? 1 : 0) << '\n';
}

bool FollowCsv::commit(QString* error)
{
    if (!m_stream) {
        return true;
    }
    m_stream->flush();
    const bool ok = m_file->commit();
    if (!ok) {
        *error
            = QStringLiteral("%1: write failed: %2").arg(m_file->fileName(), m_file->errorString());
    }
    m_stream.reset();
    m_file.reset();
    return ok;
}

} // namespace tandem::cli
