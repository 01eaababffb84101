#pragma once

#include <QObject>
#include <QPointer>
#include <string>
#include <vector>

namespace yalta::editor {

class DiagnosticBadgeItem;
class PlanDocument;

namespace diagram {
class DiagramScene;
}

// The checker's diagnostics on the diagram: each is attached to its node
// (diagnosticNodeId) and every node with one gets a DiagnosticBadgeItem. Rebuilt when
// the document changes, after the diagram pane has laid the plan out again (so it must
// be made after the pane). A text with syntax errors leaves the last good diagram in
// place, whose nodes its places do not describe: it shows no badge. selectNodeAt()
// selects the node of a diagnostic's place, for the diagnostics dock. The document and
// the scene must outlive it.
class DiagnosticBadges : public QObject {
    Q_OBJECT

public:
    DiagnosticBadges(PlanDocument *document,
                     diagram::DiagramScene *scene,
                     QObject *parent = nullptr);
    ~DiagnosticBadges() override;

    const std::vector<DiagnosticBadgeItem *> &badges() const { return m_badges; }
    // The badge on a node, or null.
    DiagnosticBadgeItem *badge(const std::string &nodeId) const;

    // Selects (alone) the node a diagnostic at this place belongs to and brings it into
    // the scene's views; false when the place belongs to no node of the diagram.
    bool selectNodeAt(int line, int column);

private:
    void refresh();
    void removeBadges();

    PlanDocument *m_document;
    // The scene deletes its items when it dies, the badges included: then there is
    // nothing left to remove.
    QPointer<diagram::DiagramScene> m_scene;
    std::vector<DiagnosticBadgeItem *> m_badges;
};

} // namespace yalta::editor
