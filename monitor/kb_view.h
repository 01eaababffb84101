#pragma once

#include "kb/kb_observer.h"
#include "util/result.h"

#include <QDockWidget>
#include <QString>
#include <QTimer>
#include <map>
#include <set>
#include <string>

class QLabel;
class QTreeWidget;
class QTreeWidgetItem;

namespace yalta::monitor {

class RunSession;

// The KB view of Run mode (gui.md §3): the objects as a tree along `contains`, each with
// its attributes (its own, and greyed those its class gives it), the classes, the facts
// and the variables, live. Changes are gathered and shown at most every kRefreshMs of wall
// time: a value that changed updates its one row, a fact refills the facts, anything
// else rebuilds the tree (expansion kept). Values are edited in place; the buttons create a class
// or an instance, add or remove a fact, add stock. Every edit goes through the RunSession; what it
// refuses is shown with the reason and the row is put back.
class KbView : public QDockWidget, private kb::KbObserver {
    Q_OBJECT

public:
    static constexpr int kRefreshMs = 100;

    explicit KbView(RunSession *session, QWidget *parent = nullptr);
    ~KbView() override;

    QTreeWidget *tree() const { return m_tree; }
    QLabel *feedback() const { return m_feedback; }
    // The row showing a path's value ("bras1.position", "battery"), or a fact's row by its
    // text; nullptr when the tree shows none.
    QTreeWidgetItem *valueItem(const std::string &path) const;
    QTreeWidgetItem *factItem(const std::string &factText) const;
    // Shows the changes gathered so far now rather than at the next refresh.
    void refreshNow();

    // The view's edits (what its buttons and cells do), each shown in the feedback line.
    Status setValue(const std::string &path, const QString &text);
    Status createClass(const QString &name, const QString &parent);
    Status createInstance(const QString &name, const QString &className, const QString &container);
    Status addFact(const QString &text);
    Status removeFact(const QString &text);
    Status addStock(const QString &stock, const QString &className, int count);

private:
    void changed(const kb::Change &change) override;
    void rebuild();
    void fillFacts();
    void addObject(QTreeWidgetItem *parent, const std::string &name);
    QTreeWidgetItem *addValueRow(QTreeWidgetItem *parent,
                                 const std::string &label,
                                 const std::string &path,
                                 bool inherited);
    void showValue(QTreeWidgetItem *item, const std::string &path);
    void cellEdited(QTreeWidgetItem *item, int column);
    Status report(const Status &status, const QString &done);
    // The dialogs behind the buttons.
    void askClass();
    void askInstance();
    void askFact(bool add);
    void askStock();

    RunSession *m_session;
    QTreeWidget *m_tree;
    QLabel *m_feedback;
    QTimer m_refresh;
    bool m_rebuild = false;
    bool m_factsChanged = false;
    QTreeWidgetItem *m_factsRoot = nullptr;
    bool m_filling = false; // the view writes its own cells: not an edit
    std::set<std::string> m_dirty;
    std::map<std::string, QTreeWidgetItem *> m_values; // by path
    std::map<std::string, QTreeWidgetItem *> m_facts;  // by fact text
};

} // namespace yalta::monitor
