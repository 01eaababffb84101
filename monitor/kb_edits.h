#pragma once

#include "kb/fact.h"
#include "util/result.h"

#include <QObject>
#include <string>
#include <vector>

namespace yalta::control {
class Controller;
}
namespace yalta::kb {
class KnowledgeBase;
}
namespace yalta::lang {
struct Program;
}

namespace yalta::monitor {

// The operator's edits of the knowledge base during a run (the KB view, gui.md §3), at
// the controller's time: applied at once, logged as operator edits (the KB's own change
// lines follow), and seen by the rules before the next reaction. A bad edit is refused
// with the reason and changes nothing. Values and facts are typed as the language writes
// them (kb/value_text.h); a value keeps its path's type; a fact's relation must be one the
// plan declares. RunSession owns it; the controller, the KB and the program must outlive
// it. It emits stateChanged() after every edit: a rule may have asked for something.
class KbEdits : public QObject {
    Q_OBJECT

public:
    KbEdits(control::Controller &controller,
            kb::KnowledgeBase &kb,
            const lang::Program &program,
            QObject *parent = nullptr);

    Status defineClass(const std::string &name, const std::string &parent);
    Status createInstance(const std::string &name,
                          const std::string &className,
                          const std::string &container);
    Status setValueText(const std::string &path, const std::string &text);
    Status addFactText(const std::string &text);
    Status removeFactText(const std::string &text);
    // Stock (docs/decisions.md): `count` new instances of className put into the container
    // `stock`, named CLASS_K with the first free K, at the stock's position when it has
    // one. Returns their names.
    Result<std::vector<std::string>>
    addStock(const std::string &stock, const std::string &className, int count);

signals:
    void stateChanged();

private:
    Result<kb::Fact> declaredFact(const std::string &text) const;
    Status logged(const std::string &what);

    control::Controller &m_controller;
    kb::KnowledgeBase &m_kb;
    const lang::Program &m_program;
};

} // namespace yalta::monitor
