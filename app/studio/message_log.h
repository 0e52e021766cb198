#pragma once

#include <QFrame>
#include <QStringList>
#include <QWidget>

class QLabel;
class QListWidget;

namespace inkrig::studio {

/// What the studio has to tell the user beyond the moment: warnings from opening a file
/// (joint edits that no longer apply, specks dropped, outlines merged), refused edits, plugins
/// that did not load, failed autosaves. Each entry is the time, what it is about, and the
/// message; the list keeps them until Clear.
class MessageLog : public QWidget {
    Q_OBJECT

public:
    explicit MessageLog(QWidget* parent = nullptr);

    /// Adds one entry a line of `lines`, each under `about` ("Opened doll.inkrig").
    void add(const QString& about, const QStringList& lines);
    /// The entries' text, oldest first.
    QStringList entries() const;

private:
    QListWidget* m_list = nullptr;
};

/// A bar above the view that says what went wrong or was changed, until dismissed: a
/// warning is in front of the user's eyes, not only in a status bar that clears itself.
class MessageBar : public QFrame {
    Q_OBJECT

public:
    explicit MessageBar(QWidget* parent = nullptr);

    /// Shows `about` and `lines` (the first few, with a count of the rest).
    void showMessages(const QString& about, const QStringList& lines);
    QString text() const;

signals:
    /// The user asked to see every message (the Messages panel).
    void showAllRequested();

private:
    QLabel* m_text = nullptr;
};

}  // namespace inkrig::studio
