#include "connectdialog.h"

#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>

namespace tandem {

ConnectDialog::ConnectDialog(QWidget* parent)
    : QDialog(parent)
{
    setWindowTitle(tr("Connect to Wifibot"));
    setMinimumWidth(360);
    auto* form = new QFormLayout(this);
    auto* note = new QLabel(tr("A Wifibot on its network, or <tt>tandem-cli sim-serve</tt> "
                               "(127.0.0.1, port 15020)."),
        this);
    note->setWordWrap(true);
    form->addRow(note);
    m_host = new QLineEdit(this);
    m_host->setPlaceholderText(tr("host name or IP address"));
    form->addRow(tr("Host"), m_host);
    m_port = new QSpinBox(this);
    m_port->setRange(1, 65535);
    form->addRow(tr("Port"), m_port);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Connect"));
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_host, &QLineEdit::textChanged, this, [this, buttons](const QString& text) {
        buttons->button(QDialogButtonBox::Ok)->setEnabled(!text.trimmed().isEmpty());
    });
    form->addRow(buttons);
    setOptions(m_options);
}

TcpRobotLink::Options ConnectDialog::options() const
{
    TcpRobotLink::Options o = m_options;
    o.host = m_host->text().trimmed();
    o.port = quint16(m_port->value());
    return o;
}

void ConnectDialog::setOptions(const TcpRobotLink::Options& options)
{
    m_options = options;
    m_host->setText(options.host);
    m_port->setValue(options.port);
}

} // namespace tandem
