#pragma once

#include <QObject>
#include <QPointer>
#include <QString>
#include <map>
#include <string>

namespace yalta::editor::diagram {
class DiagramScene;
}

namespace yalta::monitor {

class BreakpointMarkItem;
class Breakpoints;

// Draws the breakpoints on one diagram: the main plan's (prefix "") or a composite body's
// (prefix "ACTID:"), a mark on each node that has one, kept in step with the set.
class BreakpointMarks : public QObject {
    Q_OBJECT

public:
    BreakpointMarks(Breakpoints *breakpoints,
                    editor::diagram::DiagramScene *scene,
                    QString prefix,
                    QObject *parent = nullptr);
    ~BreakpointMarks() override;

    const QString &prefix() const { return m_prefix; }
    // The mark on a node of this diagram (its local id), null when it has none.
    BreakpointMarkItem *mark(const std::string &localId) const;

private:
    void update();

    Breakpoints *m_breakpoints;
    QPointer<editor::diagram::DiagramScene> m_scene;
    QString m_prefix;
    std::map<std::string, BreakpointMarkItem *> m_marks; // by local id
};

} // namespace yalta::monitor
