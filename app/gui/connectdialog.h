#pragma once

#include <QDialog>

#include "robot/tcprobotlink.h"

class QLineEdit;
class QSpinBox;

namespace tandem {

/** @brief Asks where the Wifibot is: host and port (the real robot's 15020 by default). */
class ConnectDialog : public QDialog
{
    Q_OBJECT

public:
    explicit ConnectDialog(QWidget* parent = nullptr);

    /** @brief The link options with the host and port entered; the rest as given. */
    TcpRobotLink::Options options() const;
    void setOptions(const TcpRobotLink::Options& options);

private:
    TcpRobotLink::Options m_options;
    QLineEdit* m_host = nullptr;
    QSpinBox* m_port = nullptr;
};

} // namespace tandem
