#include "message_log.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QTime>
#include <QToolButton>
#include <QVBoxLayout>

namespace inkrig::studio {

namespace {

constexpr int kLinesShown = 3;

}  // namespace

MessageLog::MessageLog(QWidget* parent) : QWidget(parent) {
    m_list = new QListWidget(this);
    m_list->setObjectName("messageLog");
    m_list->setWordWrap(true);
    m_list->setSelectionMode(QAbstractItemView::ExtendedSelection);
    auto* clear = new QPushButton(tr("Clear"), this);
    connect(clear, &QPushButton::clicked, m_list, &QListWidget::clear);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(m_list);
    layout->addWidget(clear, 0, Qt::AlignRight);
}

void MessageLog::add(const QString& about, const QStringList& lines) {
    const QString when = QTime::currentTime().toString("HH:mm:ss");
    for (const QString& line : lines)
        m_list->addItem(QStringLiteral("%1  %2: %3").arg(when, about, line));
    m_list->scrollToBottom();
}

QStringList MessageLog::entries() const {
    QStringList texts;
    for (int i = 0; i < m_list->count(); ++i)
        texts << m_list->item(i)->text();
    return texts;
}

MessageBar::MessageBar(QWidget* parent) : QFrame(parent) {
    setObjectName("messageBar");
    setFrameShape(QFrame::StyledPanel);
    setAutoFillBackground(true);
    QPalette tint = palette();
    tint.setColor(QPalette::Window, QColor(255, 243, 205));
    tint.setColor(QPalette::WindowText, QColor(60, 45, 0));
    setPalette(tint);
    m_text = new QLabel(this);
    m_text->setObjectName("messageBarText");
    m_text->setWordWrap(true);
    m_text->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* all = new QPushButton(tr("Show All"), this);
    connect(all, &QPushButton::clicked, this, &MessageBar::showAllRequested);
    auto* close = new QToolButton(this);
    close->setObjectName("messageBarClose");
    close->setText(QStringLiteral("✕"));
    close->setToolTip(tr("Dismiss"));
    close->setAutoRaise(true);
    connect(close, &QToolButton::clicked, this, &QWidget::hide);
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(8, 4, 4, 4);
    layout->addWidget(m_text, 1);
    layout->addWidget(all);
    layout->addWidget(close);
    hide();
}

void MessageBar::showMessages(const QString& about, const QStringList& lines) {
    QStringList shown = lines.mid(0, kLinesShown);
    if (lines.size() > kLinesShown)
        shown << tr("and %n more (Show All)", nullptr, int(lines.size() - kLinesShown));
    m_text->setText(QStringLiteral("<b>%1</b><br>%2")
                        .arg(about.toHtmlEscaped(), shown.join("\n").toHtmlEscaped().replace(
                                                        "\n", "<br>")));
    show();
}

QString MessageBar::text() const {
    return m_text->text();
}

}  // namespace inkrig::studio
