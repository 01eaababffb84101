#include "control/backup_program.h"

namespace yalta::control {

Result<std::shared_ptr<lang::Program>> backupProgram(const lang::Program &main,
                                                     const std::string &action) {
    using Failure = Result<std::shared_ptr<lang::Program>>;
    const lang::ActionDecl *decl = main.findAction(action);
    if (!decl)
        return Failure::failure("no action instance '" + action + "' is declared");
    const lang::ClassDecl *cls = main.findClass(decl->className.text);
    if (!cls || cls->kind != lang::ClassKind::Composite)
        return Failure::failure("'" + action + "' is not a composite action");
    auto program = std::make_shared<lang::Program>(main);
    program->checkpoint.reset();
    lang::Node act;
    act.kind = lang::NodeKind::Act;
    act.actType = lang::ActType::Comp;
    act.name.text = action;
    lang::PlanDecl &plan = *program->plan;
    plan.name.text = "backup-" + action;
    plan.body = lang::Node::seq({std::move(act)});
    lang::assignIds(plan.body);
    return Failure::success(std::move(program));
}

} // namespace yalta::control
