#include "recordingcontrol.h"

#include <QAction>
#include <QDateTime>
#include <QDir>
#include <QIcon>
#include <QMessageBox>
#include <QSettings>
#include <QSignalBlocker>
#include <QWidget>

#include "appsettings.h"
#include "liverun.h"
#include "livesession.h"

namespace tandem {

RecordingControl::RecordingControl(LiveSession* session, QWidget* window)
    : QObject(window)
    , m_session(session)
    , m_window(window)
{
    m_action = new QAction(tr("&Record"), this);
    m_action->setCheckable(true);
    m_action->setEnabled(false);
    m_action->setShortcut(QKeySequence(Qt::Key_F9));
    m_action->setIcon(QIcon(QStringLiteral(":/icons/record.png")));
    m_action->setToolTip(
        tr("Record the live run as a session folder (frames, telemetry, settings) to replay"));
    connect(m_action, &QAction::toggled, this, &RecordingControl::toggle);
}

QString RecordingControl::start(const QString& parentDir)
{
    if (!m_session->isLive()) {
        return {};
    }
    const QString parent
        = parentDir.isEmpty() ? appsettings::recordingsDir(QSettings()) : parentDir;
    const QString dir = QDir(parent).filePath(
        QStringLiteral("session-%1")
            .arg(QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss-zzz"))));
    QString error;
    if (!m_session->run()->startRecording(dir, &error)) {
        QMessageBox::warning(m_window, tr("Record"), tr("Cannot record:\n%1").arg(error));
        return {};
    }
    m_dir = dir;
    return dir;
}

bool RecordingControl::recordInto(const QString& dir, QString* error)
{
    if (!m_session->isLive()) {
        *error = tr("%1: nothing runs live to record").arg(dir);
        return false;
    }
    if (!m_session->run()->startRecording(dir, error)) {
        return false;
    }
    m_dir = dir;
    const QSignalBlocker block(m_action);
    m_action->setChecked(true); // File > Record shows it, and unticking it ends it
    return true;
}

bool RecordingControl::stop()
{
    LiveRun* run = m_session->run();
    if (!run || !run->isRecording()) {
        return true;
    }
    QString error;
    if (!run->stopRecording(&error)) {
        QMessageBox::warning(m_window, tr("Record"), tr("The recording failed:\n%1").arg(error));
        return false;
    }
    Q_EMIT statusMessage(tr("Recorded to %1").arg(m_dir));
    return true;
}

void RecordingControl::setAvailable()
{
    m_action->setEnabled(true);
}

void RecordingControl::end()
{
    if (m_action->isChecked()) {
        m_action->setChecked(false); // closes the recording and says where it is
    }
    m_action->setEnabled(false); // nothing left to record
}

void RecordingControl::toggle(bool on)
{
    if (on) {
        if (start().isEmpty()) {
            const QSignalBlocker block(m_action);
            m_action->setChecked(false);
        }
    } else {
        stop();
    }
}

} // namespace tandem
