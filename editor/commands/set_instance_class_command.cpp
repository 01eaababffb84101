#include "editor/commands/set_instance_class_command.h"

#include "editor/commands/term_scope.h"

#include <QCoreApplication>

namespace yalta::editor::commands {

SetInstanceClassCommand::SetInstanceClassCommand(PlanDocument *document,
                                                 std::string instance,
                                                 std::string className,
                                                 std::string scope)
    : PlanCommand(document, QCoreApplication::translate("commands", "Set class"))
    , m_instance(std::move(instance))
    , m_className(std::move(className))
    , m_scope(std::move(scope)) {}

void SetInstanceClassCommand::redo() {
    const lang::ActionDecl *action = findInstance(program(), m_scope, m_instance);
    if (!applies(action && !m_className.empty() && action->className.text != m_className))
        return;
    m_oldClassName = action->className.text;
    setClass(m_className);
}

void SetInstanceClassCommand::undo() {
    setClass(m_oldClassName);
}

void SetInstanceClassCommand::setClass(const std::string &className) {
    editDeclarations([this, &className](lang::Program &program) {
        for (lang::ActionDecl &action : *instancesIn(program, m_scope))
            if (action.name.text == m_instance)
                action.className.text = className;
    });
}

} // namespace yalta::editor::commands
