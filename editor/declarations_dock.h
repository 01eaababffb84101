#pragma once

#include "editor/commands/declaration_ref.h"

#include <QDockWidget>

class QTabWidget;

namespace yalta::editor {

class DeclarationListPage;
class PlanDocument;

// The plan's conditions, events, relations, action instances, sync graphs and plan-wide
// rules, one tab each (gui.md §2); instances and sync graphs also those of a composite
// class. The classes have their own dock, the class library.
class DeclarationsDock : public QDockWidget {
    Q_OBJECT

public:
    explicit DeclarationsDock(PlanDocument *document, QWidget *parent = nullptr);

    // The page of that kind (any but Class), raised.
    DeclarationListPage *showPage(commands::DeclarationKind kind);
    DeclarationListPage *page(commands::DeclarationKind kind) const;

private:
    QTabWidget *m_tabs;
};

} // namespace yalta::editor
