#pragma once

#include <QObject>
#include <QPointer>
#include <QString>
#include <map>
#include <string>
#include <vector>

namespace yalta::editor::diagram {
class DiagramScene;
class NodeItem;
} // namespace yalta::editor::diagram

namespace yalta::monitor {

class ControlButtonItem;
class RunSession;

// The operator's controls drawn on one diagram (gui.md §3), the main plan's (prefix "")
// or a composite body's ("ACTID:"): the branches of a pending alternative as buttons on
// its node, Send on a react box that awaits its event, Stop / End / Redo / Back /
// Terminate on a running or trapped action (those that do not apply disabled, so that
// each keeps its place: operator_choices.h), Confirm on a `semi` start. They make the same
// RunSession calls as the operator dock, and are rebuilt only when what the run waits for
// changes. A click applies to the state shown when the button went down, or is refused
// with refused().
class DiagramControls : public QObject {
    Q_OBJECT

public:
    DiagramControls(RunSession *session,
                    editor::diagram::DiagramScene *scene,
                    QString prefix,
                    QObject *parent = nullptr);
    ~DiagramControls() override;

    // The button of that name ("branch_1_2", "redo_take", ... as in the operator dock),
    // null when the diagram shows none.
    ControlButtonItem *button(const QString &name) const;
    std::vector<ControlButtonItem *> buttons() const;

signals:
    // A click that was not applied, and why, for the status bar.
    void refused(const QString &why);

private:
    void refresh();
    void rebuild();
    void clear();
    // A row of buttons on a node, from left to right.
    ControlButtonItem *add(editor::diagram::NodeItem *node,
                           const QString &name,
                           const QString &text,
                           const QString &tip);
    editor::diagram::NodeItem *localItem(const std::string &runId) const;

    RunSession *m_session;
    QPointer<editor::diagram::DiagramScene> m_scene;
    QString m_prefix;
    QString m_shownKey;
    std::vector<QPointer<ControlButtonItem>> m_buttons;
    std::map<QString, QString> m_pressedState; // row key: its state when a button went down
};

} // namespace yalta::monitor
