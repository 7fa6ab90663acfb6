#pragma once

#include <QObject>
#include <QString>

class QAction;
class QWidget;

namespace tandem {

class LiveSession;

/**
 * @brief File > Record: the live run recorded into a session folder (frames, telemetry,
 *        settings) to replay, from the action, `tandem --record DIR` or a test.
 */
class RecordingControl : public QObject
{
    Q_OBJECT

public:
    /** @param window the parent, and that of the messages saying a recording failed */
    RecordingControl(LiveSession* session, QWidget* window);

    /** @brief The checkable action (F9), enabled while a run can be recorded. */
    QAction* action() const { return m_action; }
    /**
     * @brief Records the live run into a new session folder under @p parentDir (the saved
     *        recordings folder when empty).
     * @return the folder, empty (with a message) when nothing runs or it cannot be written
     */
    QString start(const QString& parentDir = {});
    /**
     * @brief Records the live run into the session folder @p dir itself (`tandem --record`);
     *        the action shows it.
     * @return false with @p error naming the folder when nothing runs or it cannot be written
     */
    bool recordInto(const QString& dir, QString* error);
    /** @brief Ends the recording; false (with a message) when a write failed. */
    bool stop();
    /** @brief A new live run: there is something to record. */
    void setAvailable();
    /** @brief The run ends: the recording is closed (saying where it is), nothing to record. */
    void end();

Q_SIGNALS:
    void statusMessage(const QString& message);

private:
    void toggle(bool on);

    LiveSession* m_session;
    QWidget* m_window;
    QAction* m_action = nullptr;
    QString m_dir;
};

} // namespace tandem
